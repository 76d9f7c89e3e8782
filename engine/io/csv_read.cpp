#include "io/csv_read.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unordered_set>

namespace kestrel {

namespace {

[[noreturn]] void fail_at(const std::string& path, std::size_t line, const std::string& what)
{
    throw std::runtime_error(path + ":" + std::to_string(line) + ": error: " + what);
}

std::string_view trim(std::string_view s)
{
    const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; };
    while (!s.empty() && is_space(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && is_space(s.back()))
        s.remove_suffix(1);
    return s;
}

// Splits `line` at commas into trimmed fields (no quoting inside data rows: they are numeric).
void split_fields(std::string_view line, std::vector<std::string_view>& fields)
{
    fields.clear();
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        if (comma == std::string_view::npos) {
            fields.push_back(trim(line.substr(start)));
            return;
        }
        fields.push_back(trim(line.substr(start, comma - start)));
        start = comma + 1;
    }
}

bool parse_double(std::string_view s, double& value)
{
    if (!s.empty() && s.front() == '+') {
        s.remove_prefix(1);
        if (s.empty() || s.front() == '-')
            return false;
    }
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return ec == std::errc() && end == s.data() + s.size();
}

std::string quote_field(std::string_view s)
{
    constexpr std::size_t limit = 40;
    std::string out = "'";
    out += s.size() > limit ? std::string(s.substr(0, limit)) + "..." : std::string(s);
    out += "'";
    return out;
}

} // namespace

std::optional<std::size_t> CsvTable::find(std::string_view name) const
{
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name)
            return i;
    return std::nullopt;
}

CsvTable parse_csv(std::string_view text, const std::string& path)
{
    CsvTable table;
    table.path = path;
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);

    std::vector<std::string_view> fields;
    std::size_t line_no = 0;
    std::size_t pos = 0;
    bool have_header = false;
    while (pos < text.size()) {
        std::size_t eol = text.find('\n', pos);
        if (eol == std::string_view::npos)
            eol = text.size();
        const std::string_view line = trim(text.substr(pos, eol - pos));
        pos = eol + 1;
        ++line_no;
        if (line.empty())
            continue;

        split_fields(line, fields);
        if (!have_header) {
            std::unordered_set<std::string> seen;
            for (std::size_t i = 0; i < fields.size(); ++i) {
                std::string_view name = fields[i];
                if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
                    name = trim(name.substr(1, name.size() - 2));
                if (name.empty())
                    fail_at(path, line_no, "header field " + std::to_string(i + 1) + " is empty");
                std::string owned(name);
                if (!seen.insert(owned).second)
                    fail_at(path, line_no, "duplicate column name " + quote_field(owned));
                table.header.push_back(std::move(owned));
            }
            table.columns.resize(table.header.size());
            // Reserve from a cheap estimate of the row count, so 100k-row files do not reallocate much.
            const std::size_t estimate = text.size() / (line.size() + 1) + 1;
            for (auto& column : table.columns)
                column.reserve(estimate);
            have_header = true;
            continue;
        }

        if (fields.size() != table.header.size())
            fail_at(path, line_no,
                    "row has " + std::to_string(fields.size()) + " fields but the header has " +
                        std::to_string(table.header.size()));
        for (std::size_t i = 0; i < fields.size(); ++i) {
            double value = 0.0;
            if (!parse_double(fields[i], value))
                fail_at(path, line_no,
                        "field " + std::to_string(i + 1) + " (" + table.header[i] + ") is not a number: " +
                            quote_field(fields[i]));
            table.columns[i].push_back(value);
        }
        table.row_lines.push_back(line_no);
    }
    if (!have_header)
        throw std::runtime_error(path + ": error: empty file, no header row");
    return table;
}

CsvTable read_csv(const std::string& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw std::runtime_error(path + ": error: is a directory, not a CSV file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error(path + ": error: cannot open file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad())
        throw std::runtime_error(path + ": error: read failed");
    const std::string text = std::move(buffer).str();
    return parse_csv(text, path);
}

} // namespace kestrel
