#include "report/html_page.h"

#include "report/markup.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace kestrel {

namespace {

constexpr const char* style = R"(
body { font-family: sans-serif; margin: 24px; color: #111; background: #fff; max-width: 1100px; }
h1 { font-size: 22px; margin: 0 0 12px; }
h2 { font-size: 17px; margin: 24px 0 8px; }
table { border-collapse: collapse; font-size: 13px; margin: 6px 0 12px; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; }
th { background: #f0f0f0; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass, .status-ok { background: #d8f3dc; color: #14532d; }
.fail, .status-bad { background: #fde2e1; color: #8a1c1c; }
.verdict { display: inline-block; font-size: 20px; font-weight: bold; padding: 4px 14px; border-radius: 4px; }
.note { color: #555; font-size: 13px; }
figure.plot-box { margin: 12px 0 20px; }
svg.plot { display: block; border: 1px solid #ddd; }
)";

} // namespace

std::string html_page(std::string_view title, std::string_view body)
{
    std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    escape_markup(title) + "</title>\n<style>" + style + "</style>\n</head>\n<body>\n";
    s += body;
    s += "</body>\n</html>\n";
    return s;
}

std::string cell_number(double v, const char* format)
{
    if (std::isnan(v))
        return "&#8212;";
    char buf[48];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

std::string file_name(const std::string& path)
{
    const std::string name = std::filesystem::path(path).filename().string();
    return name.empty() ? path : name;
}

} // namespace kestrel
