// Writes CSV rows into a buffer with format_double (io/number_format.h): the shortest text that reads
// back to the same double, as std::to_chars writes it at under half the cost, no locale, no
// allocation per row. The file is written as NAME.partial.csv and renamed to NAME.csv only when the
// run succeeds, so a failed run never leaves a file that looks complete. The partial file is created
// afresh (never through a symbolic link, never one another process made meanwhile), and when a write
// fails (a full disk, a file-size limit) it is cut back to its last whole row: what is on disk always
// reads back as rows that were written.
#pragma once

#include "io/number_format.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace kestrel {

class CsvWriter {
public:
    CsvWriter() = default;
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;
    ~CsvWriter();

    // Opens `final_path` (as its .partial.csv) and writes the header; throws std::runtime_error.
    void open(const std::filesystem::path& final_path, const std::vector<std::string>& header);
    // Opens `final_path` (as its .partial.csv) holding `text` already: a run resumed from a checkpoint.
    void open_with(const std::filesystem::path& final_path, const std::string& text, std::size_t rows);
    // Everything written so far, header included (flushed to the file first).
    std::string text();

    void value(double v)
    {
        if (pos_ > value_limit_)
            flush();
        char* p = pos_; // a local: the comma's store could alias pos_ and force a reload
        if (!first_in_row_)
            *p++ = ',';
        first_in_row_ = false;
        pos_ = format_double(p, v);
    }
    void end_row()
    {
        *pos_++ = '\n';
        row_end_ = pos_;
        first_in_row_ = true;
        ++rows_;
    }

    // Flushes and renames the partial file to its final name.
    void commit();
    // Flushes and leaves the partial file where it is; returns its path.
    std::filesystem::path abandon();

    const std::filesystem::path& final_path() const { return final_; }
    std::size_t rows() const { return rows_; }

    static std::filesystem::path partial_path(const std::filesystem::path& final_path);

private:
    static constexpr std::ptrdiff_t max_value_chars = 40;
    // value() writes a comma, then format_double scribbles up to format_double_room bytes.
    static_assert(max_value_chars >= 1 + format_double_room);
    void flush();
    void close();
    void create(const std::filesystem::path& final_path);

    int fd_ = -1;
    std::uint64_t written_ = 0; // bytes in the file
    std::uint64_t whole_ = 0;   // bytes in the file up to the end of its last whole row
    char* row_end_ = nullptr;   // in the buffer: just past the last '\n' (null: none since the last flush)
    std::filesystem::path final_, partial_;
    std::vector<char> buffer_;
    char* pos_ = nullptr;
    char* end_ = nullptr;
    char* value_limit_ = nullptr; // end_ - max_value_chars: the last pos_ with room for a value
    bool first_in_row_ = true;
    std::size_t rows_ = 0;
};

} // namespace kestrel
