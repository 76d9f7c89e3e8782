#include "xml/units.h"

#include "xml/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <system_error>

namespace kestrel {
namespace {

struct NamedUnit {
    std::string_view name;
    double scale;
    double offset;
    Dimension dim;
};

// Exact definitions; slug is the NASA TM-2015-218675 check-case value.
constexpr double k_ft = 0.3048;
constexpr double k_in = 0.0254;
constexpr double k_mi = 1609.344;
constexpr double k_nmi = 1852.0;
constexpr double k_lbf = 4.4482216152605;
constexpr double k_pi = std::numbers::pi;

constexpr NamedUnit k_units[] = {
    // length
    {"m", 1.0, 0.0, dim::length},
    {"km", 1000.0, 0.0, dim::length},
    {"cm", 0.01, 0.0, dim::length},
    {"mm", 0.001, 0.0, dim::length},
    {"ft", k_ft, 0.0, dim::length},
    {"in", k_in, 0.0, dim::length},
    {"nmi", k_nmi, 0.0, dim::length},
    {"mi", k_mi, 0.0, dim::length},
    // mass
    {"kg", 1.0, 0.0, dim::mass},
    {"g", 1e-3, 0.0, dim::mass},
    {"slug", 14.59390294, 0.0, dim::mass},
    {"lbm", 0.45359237, 0.0, dim::mass},
    {"lb", 0.45359237, 0.0, dim::mass}, // pound as mass (the weight-and-balance pound); force is lbf
    // time ("h" is the hour)
    {"s", 1.0, 0.0, dim::time},
    {"min", 60.0, 0.0, dim::time},
    {"h", 3600.0, 0.0, dim::time},
    // force
    {"N", 1.0, 0.0, dim::force},
    {"kN", 1000.0, 0.0, dim::force},
    {"lbf", k_lbf, 0.0, dim::force},
    // pressure
    {"Pa", 1.0, 0.0, dim::pressure},
    {"hPa", 100.0, 0.0, dim::pressure},
    {"kPa", 1000.0, 0.0, dim::pressure},
    {"mbar", 100.0, 0.0, dim::pressure},
    {"psf", k_lbf / (k_ft * k_ft), 0.0, dim::pressure},
    {"psi", k_lbf / (k_in * k_in), 0.0, dim::pressure},
    {"inHg", 3386.389, 0.0, dim::pressure},
    // temperature
    {"K", 1.0, 0.0, dim::temperature},
    {"degR", 5.0 / 9.0, 0.0, dim::temperature},
    {"degC", 1.0, 273.15, dim::temperature},
    {"degF", 5.0 / 9.0, 459.67 * 5.0 / 9.0, dim::temperature},
    // angle and rotation
    {"rad", 1.0, 0.0, dim::angle},
    {"deg", k_pi / 180.0, 0.0, dim::angle},
    {"rpm", 2.0 * k_pi / 60.0, 0.0, dim::angular_velocity},
    {"Hz", 1.0, 0.0, dim::frequency},
    // speed
    {"kt", k_nmi / 3600.0, 0.0, dim::velocity},
    {"mph", k_mi / 3600.0, 0.0, dim::velocity},
    {"kph", 1000.0 / 3600.0, 0.0, dim::velocity},
    // energy and power
    {"J", 1.0, 0.0, dim::energy},
    {"W", 1.0, 0.0, dim::power},
    {"kW", 1e3, 0.0, dim::power},
    {"hp", 745.69987158227, 0.0, dim::power},
    // volume
    {"l", 1e-3, 0.0, dim::volume},
    {"gal", 3.785411784e-3, 0.0, dim::volume},
    // dimensionless
    {"%", 0.01, 0.0, dim::none},
    {"nd", 1.0, 0.0, dim::none},
};

struct NamedDimension {
    Dimension dim;
    std::string_view text;
};

constexpr NamedDimension k_dimension_names[] = {
    {dim::none, "dimensionless"},
    {dim::length, "length"},
    {dim::mass, "mass"},
    {dim::time, "time"},
    {dim::temperature, "temperature"},
    {dim::angle, "angle"},
    {dim::area, "area"},
    {dim::volume, "volume"},
    {dim::velocity, "velocity"},
    {dim::acceleration, "acceleration"},
    {dim::force, "force"},
    {dim::moment, "moment or energy"},
    {dim::power, "power"},
    {dim::pressure, "pressure"},
    {dim::density, "density"},
    {dim::inertia, "moment of inertia"},
    {dim::mass_flow, "mass flow"},
    {dim::frequency, "frequency"},
    {dim::angular_velocity, "angular velocity"},
    {dim::angular_acceleration, "angular acceleration"},
    {dim::dynamic_viscosity, "dynamic viscosity"},
    {dim::kinematic_viscosity, "kinematic viscosity"},
};

bool is_name_char(char c)
{
    const auto u = static_cast<unsigned char>(c);
    return (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || c == '%';
}

bool fail(std::string* why, std::string message)
{
    if (why)
        *why = std::move(message);
    return false;
}

std::string quoted(std::string_view s)
{
    std::string out;
    out.reserve(s.size() + 2);
    out.push_back('\'');
    out.append(s);
    out.push_back('\'');
    return out;
}

// Levenshtein distance in half-steps: a change of letter case costs 1, any other edit 2, so "FT"
// suggests "ft" rather than an unrelated two-letter name.
int edit_distance(std::string_view a, std::string_view b)
{
    std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        prev[j] = static_cast<int>(2 * j);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = static_cast<int>(2 * i);
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const char ca = a[i - 1], cb = b[j - 1];
            const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; };
            const int sub = ca == cb ? 0 : (lower(ca) == lower(cb) ? 1 : 2);
            cur[j] = std::min({prev[j] + 2, cur[j - 1] + 2, prev[j - 1] + sub});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

// The closest known names ("'lbm' or 'lbf'" on a tie), or empty when nothing is close enough
// to be a plausible typo.
std::string closest_names(std::string_view name)
{
    const int limit = 2 * std::max<int>(1, static_cast<int>(name.size()) / 2);
    int best = limit + 1;
    for (const auto& u : k_units)
        best = std::min(best, edit_distance(name, u.name));
    std::string out;
    for (const auto& u : k_units) {
        if (best <= limit && edit_distance(name, u.name) == best)
            out += (out.empty() ? "" : " or ") + quoted(u.name);
    }
    return out;
}

const NamedUnit* find_unit(std::string_view name)
{
    for (const auto& u : k_units)
        if (u.name == name)
            return &u;
    return nullptr;
}

// Parses the exponent suffix of a factor: "", "2", "^2", "^-1".
std::optional<int> parse_exponent(std::string_view s)
{
    if (s.empty())
        return 1;
    bool negative = false;
    if (s.front() == '^') {
        s.remove_prefix(1);
        if (!s.empty() && s.front() == '-') {
            negative = true;
            s.remove_prefix(1);
        }
    }
    if (s.empty() || s.size() > 2)
        return std::nullopt;
    int value = 0;
    for (char c : s) {
        if (c < '0' || c > '9')
            return std::nullopt;
        value = value * 10 + (c - '0');
    }
    if (value == 0)
        return std::nullopt;
    return negative ? -value : value;
}

} // namespace

namespace {

// Base units with exponents: "m^2*kg/s^2".
std::string base_units(const Dimension& d)
{
    const int exps[] = {d.length, d.mass, d.time, d.temperature, d.angle};
    const char* symbols[] = {"m", "kg", "s", "K", "rad"};
    std::string num, den;
    for (int i = 0; i < 5; ++i) {
        if (exps[i] == 0)
            continue;
        std::string& part = exps[i] > 0 ? num : den;
        if (!part.empty())
            part += '*';
        part += symbols[i];
        const int magnitude = std::abs(exps[i]);
        if (magnitude != 1) {
            part.push_back('^');
            part.append(std::to_string(magnitude));
        }
    }
    if (num.empty())
        num.push_back('1');
    if (!den.empty()) {
        num.push_back('/');
        num.append(den);
    }
    return num;
}

} // namespace

std::string describe(const Dimension& d)
{
    for (const auto& n : k_dimension_names)
        if (n.dim == d)
            return std::string(n.text);
    return base_units(d);
}

std::string si_unit_name(const Dimension& d)
{
    if (d == dim::none)
        return "1";
    if (d == dim::force)
        return "N";
    if (d == dim::pressure)
        return "Pa";
    if (d == dim::moment)
        return "N*m";
    if (d == dim::power)
        return "W";
    if (d == dim::dynamic_viscosity)
        return "Pa*s";
    return base_units(d);
}

std::optional<Unit> parse_unit(std::string_view text, std::string* why)
{
    const std::string_view whole = trim_space(text);
    Unit result;
    if (whole.empty())
        return result;

    int exps[5] = {};
    bool denominator = false;
    int factors = 0;
    const NamedUnit* offset_unit = nullptr;
    int offset_exponent = 0;
    std::size_t pos = 0;
    for (;;) {
        const std::size_t end = whole.find_first_of("*/", pos);
        const std::string_view token =
            trim_space(whole.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos));
        if (token.empty()) {
            fail(why, "missing unit factor in " + quoted(whole));
            return std::nullopt;
        }
        ++factors;
        if (token != "1") {
            std::size_t name_len = 0;
            while (name_len < token.size() && is_name_char(token[name_len]))
                ++name_len;
            const std::string_view name = token.substr(0, name_len);
            const auto exponent = parse_exponent(token.substr(name_len));
            if (name.empty() || !exponent) {
                fail(why, "malformed unit factor " + quoted(token) + " in " + quoted(whole) +
                              " (expected a name with an optional exponent, like 'ft2' or 'm^3')");
                return std::nullopt;
            }
            const NamedUnit* u = find_unit(name);
            if (!u) {
                std::string message = "unknown unit " + quoted(name) + " in " + quoted(whole);
                if (const auto guess = closest_names(name); !guess.empty())
                    message += "; did you mean " + guess + "?";
                fail(why, std::move(message));
                return std::nullopt;
            }
            const int e = denominator ? -*exponent : *exponent;
            if (u->offset != 0.0) {
                offset_unit = u;
                offset_exponent = e;
            }
            // Repeated multiplication keeps "ft2" bit-identical to 0.3048 * 0.3048.
            for (int i = 0; i < std::abs(e); ++i)
                result.scale = e > 0 ? result.scale * u->scale : result.scale / u->scale;
            exps[0] += e * u->dim.length;
            exps[1] += e * u->dim.mass;
            exps[2] += e * u->dim.time;
            exps[3] += e * u->dim.temperature;
            exps[4] += e * u->dim.angle;
        }
        if (end == std::string_view::npos)
            break;
        if (whole[end] == '/')
            denominator = true;
        pos = end + 1;
    }

    if (offset_unit) {
        // An offset only makes sense for an absolute temperature on its own; "degC/s" is ambiguous.
        if (factors != 1 || offset_exponent != 1) {
            fail(why, quoted(offset_unit->name) + " has an offset and may only be used alone, not in " +
                          quoted(whole) + "; use K or degR in compound units");
            return std::nullopt;
        }
        result.offset = offset_unit->offset;
    }
    for (int e : exps) {
        if (e < std::numeric_limits<std::int8_t>::min() || e > std::numeric_limits<std::int8_t>::max()) {
            fail(why, "exponent out of range in unit " + quoted(whole));
            return std::nullopt;
        }
    }
    if (!std::isfinite(result.scale) || result.scale == 0.0) {
        fail(why, "scale out of range in unit " + quoted(whole));
        return std::nullopt;
    }
    result.dim = {static_cast<std::int8_t>(exps[0]), static_cast<std::int8_t>(exps[1]),
                  static_cast<std::int8_t>(exps[2]), static_cast<std::int8_t>(exps[3]),
                  static_cast<std::int8_t>(exps[4])};
    return result;
}

std::optional<Quantity> parse_quantity(std::string_view text, std::string* why)
{
    const std::string_view s = trim_space(text);
    if (s.empty()) {
        fail(why, "empty quantity (expected a number with an optional unit, like '55 kt')");
        return std::nullopt;
    }
    const char* first = s.data();
    const char* last = first + s.size();
    if (*first == '+' && s.size() > 1 && s[1] != '-')
        ++first; // from_chars does not accept a leading '+'
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    const std::string_view rest(ptr, static_cast<std::size_t>(last - ptr));
    const bool unit_follows = rest.empty() || rest.front() == ' ' || rest.front() == '\t' ||
                              is_name_char(rest.front());
    if (ec == std::errc::invalid_argument || (ec == std::errc{} && !unit_follows)) {
        const std::string_view number = s.substr(0, s.find_first_of(" \t"));
        fail(why, "malformed number " + quoted(number) + " in quantity " + quoted(s));
        return std::nullopt;
    }
    if (ec == std::errc::result_out_of_range) {
        fail(why, "number out of range in quantity " + quoted(s));
        return std::nullopt;
    }
    if (!std::isfinite(value)) {
        fail(why, "number is not finite in quantity " + quoted(s));
        return std::nullopt;
    }
    const auto unit = parse_unit(rest, why);
    if (!unit)
        return std::nullopt;
    const auto si = checked_si(value, *unit, std::string_view(first, static_cast<std::size_t>(ptr - first)),
                               trim_space(rest), why);
    if (!si)
        return std::nullopt;
    return Quantity{*si, unit->dim};
}

std::vector<std::string_view> known_unit_names()
{
    std::vector<std::string_view> names;
    names.reserve(std::size(k_units));
    for (const auto& u : k_units)
        names.push_back(u.name);
    return names;
}

} // namespace kestrel
