// Unit strings ("slug*ft2", "lbf/ft2", "deg/s") parsed into an SI scale, offset and dimension.
// Used once at load time: the engine works in SI and never sees these strings per step.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

// Exponents of the base dimensions. Angle is a dimension of its own so that "deg" given where a
// length is expected is caught as a mismatch, and "deg/s" differs from "1/s".
struct Dimension {
    std::int8_t length = 0, mass = 0, time = 0, temperature = 0, angle = 0;
    constexpr bool operator==(const Dimension&) const = default;
};

constexpr Dimension operator*(Dimension a, Dimension b)
{
    return {static_cast<std::int8_t>(a.length + b.length), static_cast<std::int8_t>(a.mass + b.mass),
            static_cast<std::int8_t>(a.time + b.time),
            static_cast<std::int8_t>(a.temperature + b.temperature),
            static_cast<std::int8_t>(a.angle + b.angle)};
}

constexpr Dimension operator/(Dimension a, Dimension b)
{
    return {static_cast<std::int8_t>(a.length - b.length), static_cast<std::int8_t>(a.mass - b.mass),
            static_cast<std::int8_t>(a.time - b.time),
            static_cast<std::int8_t>(a.temperature - b.temperature),
            static_cast<std::int8_t>(a.angle - b.angle)};
}

// Human text for error messages: a name ("velocity", "angular velocity", "dimensionless") when the
// dimension has one, otherwise base units such as "m^2*kg/s^2".
std::string describe(const Dimension& d);
// The SI unit of a dimension as this engine writes it: "m/s", "N", "Pa", "rad/s", "1".
std::string si_unit_name(const Dimension& d);

namespace dim {
// Fields: length, mass, time, temperature, angle.
inline constexpr Dimension none{};
inline constexpr Dimension length{1};
inline constexpr Dimension mass{0, 1};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension temperature{0, 0, 0, 1};
inline constexpr Dimension angle{0, 0, 0, 0, 1};
inline constexpr Dimension area{2};
inline constexpr Dimension volume{3};
inline constexpr Dimension velocity{1, 0, -1};
inline constexpr Dimension acceleration{1, 0, -2};
inline constexpr Dimension force{1, 1, -2};
inline constexpr Dimension moment{2, 1, -2};
inline constexpr Dimension energy{2, 1, -2}; // same exponents as moment
inline constexpr Dimension power{2, 1, -3};
inline constexpr Dimension pressure{-1, 1, -2};
inline constexpr Dimension density{-3, 1};
inline constexpr Dimension inertia{2, 1};
inline constexpr Dimension mass_flow{0, 1, -1};
inline constexpr Dimension frequency{0, 0, -1};
inline constexpr Dimension angular_velocity{0, 0, -1, 0, 1};
inline constexpr Dimension angular_acceleration{0, 0, -2, 0, 1};
inline constexpr Dimension dynamic_viscosity{-1, 1, -1};
inline constexpr Dimension kinematic_viscosity{2, 0, -1};
} // namespace dim

// si = value * scale + offset. Only a lone temperature unit (degC, degF) has a nonzero offset.
struct Unit {
    double scale = 1.0;
    double offset = 0.0;
    Dimension dim;
};

// Grammar: factors separated by '*' or '/'. Everything after the first '/' is in the denominator,
// so "a*b/c*d" means a*b/(c*d) and "a/b/c" means a/(b*c); there are no parentheses.
// A factor is a unit name with an optional integer exponent, as digits ("m2", "ft3") or with a
// caret ("m^2", "s^-1"). "1" is a factor ("1/s"). Names are case-sensitive. Empty text (and
// "nd") is dimensionless. degC/degF carry an offset and are rejected inside a compound unit.
// On failure returns nullopt and, if why != nullptr, explains (with a suggested name for a typo).
std::optional<Unit> parse_unit(std::string_view text, std::string* why = nullptr);

constexpr double to_si(double value, const Unit& u) { return value * u.scale + u.offset; }
constexpr double from_si(double si, const Unit& u) { return (si - u.offset) / u.scale; }

// `value`, written as `number` in the unit named `unit_name`, in SI: the one conversion every reader of
// a file makes. It refuses a result that is not finite ('1e308 slug') or that a nonzero value turned
// subnormal or zero ('1e-310 mm'): such numbers overflow or lose all precision in the first products
// and inverses of a step, and subnormals slow every operation on them. nullopt (with `why`) then.
std::optional<double> checked_si(double value, const Unit& u, std::string_view number, std::string_view unit_name,
                                 std::string* why);

// "55 kt", "-3.2e4 N/m", "15 degC", "30000" (bare number: dimensionless). The unit may follow the
// number directly ("55kt"). The number must be finite.
struct Quantity {
    double value_si;
    Dimension dim;
};
std::optional<Quantity> parse_quantity(std::string_view text, std::string* why = nullptr);

// Every unit name parse_unit knows, in table order (for documentation and suggestions).
std::vector<std::string_view> known_unit_names();

} // namespace kestrel
