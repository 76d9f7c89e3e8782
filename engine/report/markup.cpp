#include "report/markup.h"

#include <cmath>
#include <cstdio>

namespace kestrel {

std::string escape_markup(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default:
            if ((c == 'h' || c == 'H') && i + 4 <= text.size() && lower(text[i + 1]) == 't' &&
                lower(text[i + 2]) == 't' && lower(text[i + 3]) == 'p')
                out += c == 'h' ? "&#104;" : "&#72;";
            else
                out += c;
        }
    }
    return out;
}

std::string coord(double v)
{
    if (!std::isfinite(v))
        return "0";
    const double r = std::round(v * 10.0) / 10.0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", r == 0.0 ? 0.0 : r);
    std::string s = buf;
    if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0)
        s.resize(s.size() - 2);
    return s;
}

} // namespace kestrel
