// A plain-text file of named records, for checkpoints: each record is one line "NAME COUNT V1 V2 …",
// doubles in hexadecimal floating point (exact in both directions, NaN and infinities included), or
// "NAME BYTES" followed by that many raw bytes and a newline. Readers name the file and line of
// whatever does not match what they expect.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel {

class RecordWriter {
public:
    explicit RecordWriter(std::ostream& out) : out_(out) {}
    void doubles(const std::string& name, const double* values, std::size_t count);
    void doubles(const std::string& name, const std::vector<double>& values) { doubles(name, values.data(), values.size()); }
    void integers(const std::string& name, const std::vector<std::uint64_t>& values);
    void integer(const std::string& name, std::uint64_t value) { integers(name, {value}); }
    void text(const std::string& name, const std::string& bytes);

private:
    std::ostream& out_;
};

class RecordReader {
public:
    RecordReader(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {}
    // Each reads the next record, which must be called `name` (and have `count` values when given).
    std::vector<double> doubles(const std::string& name, std::size_t count = npos);
    std::vector<std::uint64_t> integers(const std::string& name, std::size_t count = npos);
    std::uint64_t integer(const std::string& name) { return integers(name, 1)[0]; }
    std::string text(const std::string& name);
    [[noreturn]] void fail(const std::string& element, const std::string& message) const;
    const std::string& file() const { return file_; }

    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

private:
    std::string next_line(const std::string& name);
    std::vector<std::string> fields(const std::string& name, std::size_t count);

    std::istream& in_;
    std::string file_;
    int line_ = 0;
};

} // namespace kestrel
