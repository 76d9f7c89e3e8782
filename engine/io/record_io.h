// A plain-text file of named records, for checkpoints: each record is one line "NAME COUNT V1 V2 … CRC",
// doubles in hexadecimal floating point (exact in both directions, NaN and infinities included), or
// "NAME BYTES CRC" followed by that many raw bytes and a newline. CRC is the record's CRC-32
// (io/crc32.h) as 8 hexadecimal digits: of the line before it, then of a text record's bytes. Readers
// check it before anything else in the record and name the file and line of whatever does not match
// what they expect.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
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
    void line(std::string body, std::string_view bytes = {});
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
    // The first record, "NAME 1 VERSION": the version is compared with `current` before the checksum,
    // which files of older versions do not have; `advice` ends the error of another version.
    std::uint64_t version(const std::string& name, std::uint64_t current, const std::string& advice);
    // Nothing may follow the last record.
    void finish(const std::string& name);

    [[noreturn]] void fail(const std::string& element, const std::string& message) const { fail_at(line_, element, message); }
    [[noreturn]] void fail_at(int line, const std::string& element, const std::string& message) const;
    const std::string& file() const { return file_; }
    // The line the last record read begins on, for errors found when later records are read.
    int line() const { return record_line_; }

    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

private:
    const std::string& next_line(const std::string& name);
    std::pair<std::string_view, std::uint32_t> checked_body(const std::string& name, std::string_view line) const;
    std::vector<std::string_view> fields(const std::string& name, std::size_t count, std::string_view line) const;

    std::istream& in_;
    std::string file_;
    int line_ = 0;
    int record_line_ = 0;
    std::string current_; // the line being read, which fields() returns views into
};

} // namespace kestrel
