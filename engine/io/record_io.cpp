#include "io/record_io.h"

#include "xml/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>

namespace kestrel {
namespace {

std::string hex(double v)
{
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::hex);
    return std::string(buffer, r.ptr);
}

} // namespace

void RecordWriter::doubles(const std::string& name, const double* values, std::size_t count)
{
    out_ << name << ' ' << count;
    for (std::size_t i = 0; i < count; ++i)
        out_ << ' ' << hex(values[i]);
    out_ << '\n';
}

void RecordWriter::integers(const std::string& name, const std::vector<std::uint64_t>& values)
{
    out_ << name << ' ' << values.size();
    for (auto v : values)
        out_ << ' ' << v;
    out_ << '\n';
}

void RecordWriter::text(const std::string& name, const std::string& bytes)
{
    out_ << name << ' ' << bytes.size() << '\n';
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out_ << '\n';
}

void RecordReader::fail(const std::string& element, const std::string& message) const
{
    throw LoadError(file_, line_, element, message);
}

std::string RecordReader::next_line(const std::string& name)
{
    std::string line;
    ++line_;
    if (!std::getline(in_, line))
        fail(name, "the file ends where the record '" + name + "' was expected (a truncated checkpoint?)");
    return line;
}

std::vector<std::string> RecordReader::fields(const std::string& name, std::size_t count)
{
    std::istringstream words(next_line(name));
    std::string found;
    std::size_t n = 0;
    words >> found >> n;
    if (found != name)
        fail(name, "expected the record '" + name + "', found '" + found.substr(0, 40) + "'");
    if (!words)
        fail(name, "the record has no count");
    if (count != npos && n != count)
        fail(name, "expected " + std::to_string(count) + " values, found " + std::to_string(n) +
                       " (was the checkpoint written for another vehicle?)");
    std::vector<std::string> out;
    out.reserve(std::min<std::size_t>(n, 1 << 16)); // a corrupt count must not allocate
    std::string word;
    while (words >> word)
        out.push_back(word);
    if (out.size() != n)
        fail(name, "the record says " + std::to_string(n) + " values and has " + std::to_string(out.size()));
    return out;
}

std::vector<double> RecordReader::doubles(const std::string& name, std::size_t count)
{
    std::vector<double> out;
    for (const auto& f : fields(name, count)) {
        double v = 0.0;
        const auto r = std::from_chars(f.data(), f.data() + f.size(), v, std::chars_format::hex);
        if (r.ec != std::errc() || r.ptr != f.data() + f.size())
            fail(name, "'" + f.substr(0, 40) + "' is not a hexadecimal floating-point number");
        out.push_back(v);
    }
    return out;
}

std::vector<std::uint64_t> RecordReader::integers(const std::string& name, std::size_t count)
{
    std::vector<std::uint64_t> out;
    for (const auto& f : fields(name, count)) {
        std::uint64_t v = 0;
        const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
        if (r.ec != std::errc() || r.ptr != f.data() + f.size())
            fail(name, "'" + f.substr(0, 40) + "' is not a whole number");
        out.push_back(v);
    }
    return out;
}

std::string RecordReader::text(const std::string& name)
{
    const std::string line = next_line(name);
    std::istringstream words(line);
    std::string found;
    std::uint64_t bytes = 0;
    words >> found >> bytes;
    if (found != name || !words)
        fail(name, "expected the record '" + name + " BYTES', found '" + line.substr(0, 40) + "'");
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
    if (in_.get() != '\n')
        fail(name, "the text record does not end with a newline after its " + std::to_string(bytes) + " bytes");
    line_ += static_cast<int>(std::count(out.begin(), out.end(), '\n')) + 1;
    return out;
}

} // namespace kestrel
