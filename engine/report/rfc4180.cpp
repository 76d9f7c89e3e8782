#include "report/rfc4180.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace kestrel {

TextCsv parse_text_csv(std::string_view text, const std::string& path)
{
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    TextCsv csv;
    csv.path = path;
    const auto fail = [&](std::size_t line, const std::string& what) {
        throw std::runtime_error(path + ":" + std::to_string(line) + ": error: " + what);
    };
    std::size_t line = 1, i = 0;
    while (i < text.size()) {
        // A blank line is no record.
        if (text[i] == '\n' || (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
            i += text[i] == '\r' ? 2 : 1;
            ++line;
            continue;
        }
        std::vector<std::string> record;
        const std::size_t start_line = line;
        for (;;) {
            std::string field;
            if (i < text.size() && text[i] == '"') {
                const std::size_t quote_line = line;
                ++i;
                for (;;) {
                    if (i >= text.size())
                        fail(quote_line, "a quoted field is not closed (missing '\"')");
                    if (text[i] == '"') {
                        if (i + 1 < text.size() && text[i + 1] == '"') {
                            field += '"';
                            i += 2;
                            continue;
                        }
                        ++i;
                        break;
                    }
                    if (text[i] == '\n')
                        ++line;
                    field += text[i++];
                }
                if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
                    fail(line, "text after the closing quote of a field");
            } else {
                while (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
                    if (text[i] == '"')
                        fail(line, "a quote inside an unquoted field (quote the whole field and double the quote)");
                    field += text[i++];
                }
            }
            record.push_back(std::move(field));
            if (i < text.size() && text[i] == ',') {
                ++i;
                continue;
            }
            if (i < text.size() && text[i] == '\r')
                ++i;
            if (i < text.size() && text[i] == '\n') {
                ++i;
                ++line;
            }
            break;
        }
        csv.records.push_back(std::move(record));
        csv.lines.push_back(start_line);
    }
    return csv;
}

TextCsv read_text_csv(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error(path + ": error: cannot open file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return parse_text_csv(text, path);
}

} // namespace kestrel
