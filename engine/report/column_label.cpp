#include "report/column_label.h"

#include "xml/text.h"
#include "xml/units.h"

namespace kestrel {

namespace {

bool is_dimensioned_unit(const std::string& text)
{
    const auto u = parse_unit(text);
    return u && !(u->dim == dim::none);
}

// The longest tail of tokens[1 .. end) that parses as a unit, joined with '/'; the name keeps the rest.
std::optional<ColumnLabel> nasa_suffix(const std::vector<std::string_view>& tokens, std::size_t end)
{
    for (std::size_t first = 1; first < end; ++first) {
        std::string unit;
        for (std::size_t k = first; k < end; ++k)
            unit += (k == first ? "" : "/") + std::string(tokens[k]);
        if (is_dimensioned_unit(unit)) {
            std::string name;
            for (std::size_t k = 0; k < first; ++k)
                name += (k == 0 ? "" : "_") + std::string(tokens[k]);
            for (std::size_t k = end; k < tokens.size(); ++k)
                name += "_" + std::string(tokens[k]);
            return ColumnLabel{name, unit};
        }
    }
    return std::nullopt;
}

} // namespace

ColumnLabel column_label(std::string_view header)
{
    const std::string_view h = trim_space(header);
    if (!h.empty() && h.back() == ']') {
        const std::size_t open = h.rfind('[');
        if (open != std::string_view::npos && open > 0) {
            const std::string_view unit = trim_space(h.substr(open + 1, h.size() - open - 2));
            if (!unit.empty())
                return {std::string(trim_space(h.substr(0, open))), std::string(unit)};
        }
    }
    std::vector<std::string_view> tokens;
    for (std::size_t start = 0;;) {
        const std::size_t us = h.find('_', start);
        tokens.push_back(h.substr(start, us == std::string_view::npos ? std::string_view::npos : us - start));
        if (us == std::string_view::npos)
            break;
        start = us + 1;
    }
    if (tokens.size() >= 2 && !tokens[0].empty()) {
        if (auto label = nasa_suffix(tokens, tokens.size()))
            return *label;
        if (tokens.size() >= 3)
            if (auto label = nasa_suffix(tokens, tokens.size() - 1))
                return *label;
    }
    return {std::string(h), {}};
}

std::string axis_title(std::string_view header)
{
    const ColumnLabel label = column_label(header);
    return label.unit.empty() ? label.name : label.name + " [" + label.unit + "]";
}

std::optional<std::size_t> find_column(const std::vector<std::string>& header, std::string_view wanted)
{
    for (std::size_t c = 0; c < header.size(); ++c)
        if (header[c] == wanted)
            return c;
    std::optional<std::size_t> found;
    for (std::size_t c = 0; c < header.size(); ++c)
        if (column_label(header[c]).name == wanted) {
            if (found)
                return std::nullopt;
            found = c;
        }
    return found;
}

std::string list_columns(const std::vector<std::string>& header)
{
    std::string s;
    for (const auto& h : header)
        s += (s.empty() ? "" : ", ") + h;
    return s;
}

std::vector<std::string> split_list(std::string_view text)
{
    std::vector<std::string> items;
    for (std::size_t start = 0; start <= text.size();) {
        std::size_t comma = text.find(',', start);
        if (comma == std::string_view::npos)
            comma = text.size();
        const std::string_view item = trim_space(text.substr(start, comma - start));
        if (!item.empty())
            items.emplace_back(item);
        start = comma + 1;
    }
    return items;
}

} // namespace kestrel

namespace kestrel {

std::size_t require_column(const std::vector<std::string>& header, std::string_view wanted, const std::string& option,
                           const std::string& file)
{
    if (const auto c = find_column(header, wanted))
        return *c;
    throw ColumnError(option + ": " + file + " has no column '" + std::string(wanted) +
                      "'; its columns: " + list_columns(header));
}

} // namespace kestrel
