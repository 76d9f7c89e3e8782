// Reads a numeric CSV file with one header row (e.g. engine output, NASA check-case trajectories).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

// A numeric table stored column by column: columns[c][r] is row r of the column named header[c].
struct CsvTable {
    std::string path;                        // as given to read_csv; used in error messages
    std::vector<std::string> header;         // names, surrounding spaces and double quotes stripped
    std::vector<std::vector<double>> columns;
    std::vector<std::size_t> row_lines;      // 1-based line in the file of each data row

    std::size_t rows() const { return row_lines.size(); }
    // Index of the column named exactly `name`, if any.
    std::optional<std::size_t> find(std::string_view name) const;
};

// Reads `path`. Accepts \n or \r\n line ends, a UTF-8 byte-order mark, blank lines (skipped), spaces
// around fields, and numbers in any form std::from_chars reads (plus a leading '+'), e.g.
// 2.09556463255E7, 0.10000000000000007, nan, inf.
// Throws std::runtime_error "PATH:LINE: error: ..." for a ragged row, an empty or non-numeric field,
// an empty or duplicate header name; "PATH: error: ..." if the file cannot be read or has no header.
CsvTable read_csv(const std::string& path);

// Same, parsing `text` already in memory; `path` is only used in messages.
CsvTable parse_csv(std::string_view text, const std::string& path);

} // namespace kestrel
