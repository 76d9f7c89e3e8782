// XmlNode's values: numbers, quantities with units and lists of them, each converted to SI through
// checked_si (xml/units.h), so that no reader takes a value that is not finite once converted.
#include "xml/document.h"

#include "xml/number_list.h"
#include "xml/text.h"

#include <charconv>
#include <cmath>

namespace kestrel {
namespace {

// "a length", "an angle".
std::string with_article(const std::string& noun)
{
    const bool vowel = !noun.empty() && std::string_view("aeiou").find(noun.front()) != std::string_view::npos;
    return (vowel ? "an " : "a ") + noun;
}

} // namespace

std::optional<double> parse_number(std::string_view text)
{
    text = trim_space(text);
    if (text.empty())
        return std::nullopt;
    if (text.front() == '+')
        text.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

Unit XmlNode::unit(const Dimension& expected, const char* default_unit) const
{
    const auto written = attribute("unit");
    const std::string name = written ? *written : (default_unit ? default_unit : "");
    if (name.empty() && expected == dim::none)
        return Unit{1.0, 0.0, dim::none};
    if (name.empty())
        fail("missing unit: add unit=\"…\" with a unit of " + describe(expected));
    std::string why;
    const auto u = parse_unit(name, &why);
    if (!u)
        fail(why);
    if (!(u->dim == expected))
        fail("unit '" + name + "' is a unit of " + describe(u->dim) + "; expected a unit of " + describe(expected));
    return *u;
}

double XmlNode::si_value(double value, const Unit& u, std::string_view number, const char* default_unit,
                         int at_line) const
{
    const std::string name = attribute("unit").value_or(default_unit ? default_unit : "");
    std::string why;
    const auto si = checked_si(value, u, number, name, &why);
    if (!si)
        throw LoadError(file(), at_line > 0 ? at_line : line(), path(), why);
    return *si;
}

double XmlNode::quantity(const Dimension& expected, const char* default_unit) const
{
    const Unit u = unit(expected, default_unit);
    const std::string t = text();
    const auto v = parse_number(t);
    if (!v)
        fail(t.empty() ? "missing value: expected a number" : "'" + t + "' is not a number");
    return si_value(*v, u, t, default_unit);
}

double XmlNode::child_quantity(const char* name, const Dimension& expected, const char* default_unit) const
{
    return required_child(name).quantity(expected, default_unit);
}

std::optional<double> XmlNode::optional_child_quantity(const char* name, const Dimension& expected,
                                                       const char* default_unit) const
{
    if (auto c = child(name))
        return c->quantity(expected, default_unit);
    return std::nullopt;
}

std::vector<double> XmlNode::quantities(const Dimension& expected, const char* default_unit, std::size_t count) const
{
    const Unit u = unit(expected, default_unit);
    const std::string t = raw_text();
    std::vector<double> out;
    ListSeparator separator = ListSeparator::unknown;
    const auto e = split_number_list(t, separator, [&](std::string_view word, int at) {
        const auto v = parse_number(word);
        if (!v)
            throw LoadError(file(), line() + at, path(), "'" + std::string(word) + "' is not a number");
        out.push_back(si_value(*v, u, word, default_unit, line() + at));
    });
    if (e)
        throw LoadError(file(), line() + e->line, path(), e->message);
    if (count > 0 && out.size() != count)
        fail("expected " + std::to_string(count) + " numbers, got " + std::to_string(out.size()));
    return out;
}

Eigen::Vector3d XmlNode::vector3(const Dimension& expected, const char* default_unit) const
{
    const auto v = quantities(expected, default_unit, 3);
    return {v[0], v[1], v[2]};
}

double XmlNode::attribute_quantity(const char* name, const Dimension& expected, const char* default_unit) const
{
    const std::string text = required_attribute(name);
    std::string why;
    auto q = parse_quantity(text, &why);
    if (!q)
        fail(std::string("attribute '") + name + "': " + why);
    // A bare number takes the default unit; without one it must say its unit.
    const auto bare = parse_number(text);
    if (bare && !(expected == dim::none)) {
        if (!default_unit)
            fail(std::string("attribute '") + name + "' = '" + text + "' needs a unit of " + describe(expected));
        const auto u = parse_unit(default_unit);
        std::string why;
        const auto si = checked_si(*bare, *u, trim_space(text), default_unit, &why);
        if (!si)
            fail(std::string("attribute '") + name + "': " + why);
        q = Quantity{*si, u->dim};
    }
    if (!(q->dim == expected))
        fail(std::string("attribute '") + name + "' = '" + text + "' is " + with_article(describe(q->dim)) +
             "; expected " + with_article(describe(expected)));
    return q->value_si;
}

} // namespace kestrel
