// The frame of a self-contained report page: one HTML file with its CSS inline, no script and no
// reference to anything outside it, so that it opens the same anywhere, offline.
#pragma once

#include <string>
#include <string_view>

namespace kestrel {

// The whole page: doctype, head with `title` (escaped) and the style sheet, then `body` as given.
std::string html_page(std::string_view title, std::string_view body);

// A number for a table cell: "%.3e", or "—" when it is NaN (no such time, nothing compared).
std::string cell_number(double v, const char* format = "%.3e");

// The file name of a path, for legends: "out/run.csv" gives "run.csv".
std::string file_name(const std::string& path);

} // namespace kestrel
