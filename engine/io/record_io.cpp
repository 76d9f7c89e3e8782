#include "io/record_io.h"

#include "io/crc32.h"
#include "xml/error.h"

#include <algorithm>
#include <charconv>
#include <istream>
#include <ostream>

namespace kestrel {
namespace {

constexpr std::size_t crc_digits = 8;

std::string hex(double v)
{
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::hex);
    return std::string(buffer, r.ptr);
}

std::string crc_text(std::uint32_t crc)
{
    std::string out(crc_digits, '0');
    for (std::size_t i = crc_digits; i-- > 0; crc >>= 4)
        out[i] = "0123456789abcdef"[crc & 0xF];
    return out;
}

// Words separated by single spaces: the writer's layout, and nothing else, is accepted.
std::vector<std::string_view> words(std::string_view line)
{
    std::vector<std::string_view> out;
    for (std::size_t at = 0;;) {
        const auto space = line.find(' ', at);
        out.push_back(line.substr(at, space == std::string_view::npos ? std::string_view::npos : space - at));
        if (space == std::string_view::npos)
            return out;
        at = space + 1;
    }
}

bool whole_number(std::string_view text, std::uint64_t& v)
{
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    return !text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size();
}

std::string shown(std::string_view text) { return std::string(text.substr(0, 40)); }

} // namespace

void RecordWriter::line(std::string body, std::string_view bytes)
{
    const std::uint32_t crc = crc32(bytes, crc32(body));
    body += ' ';
    body += crc_text(crc);
    body += '\n';
    out_ << body;
}

void RecordWriter::doubles(const std::string& name, const double* values, std::size_t count)
{
    std::string body = name + ' ' + std::to_string(count);
    for (std::size_t i = 0; i < count; ++i)
        body += ' ' + hex(values[i]);
    line(std::move(body));
}

void RecordWriter::integers(const std::string& name, const std::vector<std::uint64_t>& values)
{
    std::string body = name + ' ' + std::to_string(values.size());
    for (auto v : values)
        body += ' ' + std::to_string(v);
    line(std::move(body));
}

void RecordWriter::text(const std::string& name, const std::string& bytes)
{
    line(name + ' ' + std::to_string(bytes.size()), bytes);
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out_ << '\n';
}

void RecordReader::fail_at(int line, const std::string& element, const std::string& message) const
{
    throw LoadError(file_, line, element, message);
}

const std::string& RecordReader::next_line(const std::string& name)
{
    ++line_;
    record_line_ = line_;
    if (!std::getline(in_, current_))
        fail(name, "the file ends where the record '" + name + "' was expected (a truncated checkpoint?)");
    return current_;
}

// The line without its checksum, once its name is `name` and it ends with a checksum; and that checksum.
std::pair<std::string_view, std::uint32_t> RecordReader::checked_body(const std::string& name, std::string_view line) const
{
    const auto found = line.substr(0, line.find(' '));
    if (found != name)
        fail(name, "expected the record '" + name + "', found '" + shown(found) + "'");
    const auto cut = line.rfind(' ');
    const auto digits = cut == std::string_view::npos ? std::string_view() : line.substr(cut + 1);
    std::uint32_t crc = 0;
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), crc, 16);
    if (digits.size() != crc_digits || r.ec != std::errc() || r.ptr != digits.data() + digits.size() ||
        crc_text(crc) != digits)
        fail(name, "the record does not end with its checksum (8 hexadecimal digits): the checkpoint is damaged");
    return {line.substr(0, cut), crc};
}

std::vector<std::string_view> RecordReader::fields(const std::string& name, std::size_t count, std::string_view line) const
{
    const auto [body, crc] = checked_body(name, line);
    if (crc32(body) != crc)
        fail(name, "the record's checksum does not match its content: the checkpoint is damaged");
    auto w = words(body);
    std::uint64_t n = 0;
    if (w.size() < 2 || !whole_number(w[1], n))
        fail(name, "the record has no count");
    if (count != npos && n != count)
        fail(name, "expected " + std::to_string(count) + " values, found " + std::to_string(n) +
                       " (was the checkpoint written for another vehicle?)");
    if (w.size() - 2 != n)
        fail(name, "the record says " + std::to_string(n) + " values and has " + std::to_string(w.size() - 2));
    w.erase(w.begin(), w.begin() + 2);
    return w;
}

std::vector<double> RecordReader::doubles(const std::string& name, std::size_t count)
{
    std::vector<double> out;
    for (const auto f : fields(name, count, next_line(name))) {
        double v = 0.0;
        const auto r = std::from_chars(f.data(), f.data() + f.size(), v, std::chars_format::hex);
        if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size())
            fail(name, "'" + shown(f) + "' is not a hexadecimal floating-point number");
        out.push_back(v);
    }
    return out;
}

std::vector<std::uint64_t> RecordReader::integers(const std::string& name, std::size_t count)
{
    std::vector<std::uint64_t> out;
    for (const auto f : fields(name, count, next_line(name))) {
        std::uint64_t v = 0;
        if (!whole_number(f, v))
            fail(name, "'" + shown(f) + "' is not a whole number");
        out.push_back(v);
    }
    return out;
}

std::uint64_t RecordReader::version(const std::string& name, std::uint64_t current, const std::string& advice)
{
    const std::string_view line = next_line(name);
    const auto w = words(line);
    if (w[0] != name)
        fail(name, "expected the record '" + name + "', found '" + shown(w[0]) + "'");
    std::uint64_t v = 0;
    if (w.size() < 3 || !whole_number(w[2], v))
        fail(name, "the record has no format version");
    if (v != current)
        fail(name, "format version " + std::to_string(v) + " is not this Kestrel's (" + std::to_string(current) + "); " +
                       advice);
    fields(name, 1, line);
    return v;
}

std::string RecordReader::text(const std::string& name)
{
    const std::string_view line = next_line(name);
    const auto [body, crc] = checked_body(name, line);
    const auto w = words(body);
    std::uint64_t bytes = 0;
    if (w.size() != 2 || !whole_number(w[1], bytes))
        fail(name, "expected the record '" + name + " BYTES', found '" + shown(body) + "'");
    // The size is checked against what is left of the file before anything is allocated.
    const auto here = in_.tellg();
    in_.seekg(0, std::ios::end);
    const auto left = static_cast<std::uint64_t>(in_.tellg() - here);
    in_.seekg(here);
    if (bytes >= left)
        fail(name, "the record says " + std::to_string(bytes) + " bytes and the file has " + std::to_string(left) +
                       " left (a truncated checkpoint?)");
    std::string out(bytes, '\0');
    in_.read(out.data(), static_cast<std::streamsize>(bytes));
    if (crc32(out, crc32(body)) != crc)
        fail(name, "the record's checksum does not match its content: the checkpoint is damaged");
    if (in_.get() != '\n')
        fail(name, "the text record does not end with a newline after its " + std::to_string(bytes) + " bytes");
    line_ += static_cast<int>(std::count(out.begin(), out.end(), '\n')) + 1;
    return out;
}

void RecordReader::finish(const std::string& name)
{
    if (in_.peek() != std::char_traits<char>::eof()) {
        ++line_;
        fail(name, "the file goes on after its last record");
    }
}

} // namespace kestrel
