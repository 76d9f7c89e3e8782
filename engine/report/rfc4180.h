// A CSV reader for text fields (RFC 4180): quoted fields may hold commas, doubled quotes and line
// breaks. The numeric reader io/csv_read.h is the one for engine outputs; this one is for files
// such as the batch summary, whose script paths and details are free text.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

struct TextCsv {
    std::string path;
    std::vector<std::vector<std::string>> records;  // the header is records[0]
    std::vector<std::size_t> lines;                 // 1-based line where each record starts
};

// Parses `text` (\n or \r\n line ends, a UTF-8 byte-order mark, blank lines skipped). Throws
// std::runtime_error "PATH:LINE: error: ..." for a quote that is never closed or text after a
// closing quote; `path` is only used in messages.
TextCsv parse_text_csv(std::string_view text, const std::string& path);

// Reads `path`; "PATH: error: cannot open file" when it cannot be read.
TextCsv read_text_csv(const std::string& path);

} // namespace kestrel
