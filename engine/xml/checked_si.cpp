// The one conversion to SI of every value a file gives, with its range check (xml/units.h).
#include "xml/units.h"

#include <cmath>

namespace kestrel {
namespace {

std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

void refuse(std::string* why, std::string message)
{
    if (why)
        *why = std::move(message);
}

} // namespace

std::optional<double> checked_si(double value, const Unit& u, std::string_view number, std::string_view unit_name,
                                 std::string* why)
{
    const double si = to_si(value, u);
    const std::string written = quote(unit_name.empty() ? number : std::string(number) + " " + std::string(unit_name));
    const std::string si_name = si_unit_name(u.dim);
    if (!std::isfinite(si)) {
        refuse(why, written + " is out of range once converted to SI (" + si_name + "): beyond the largest double");
        return std::nullopt;
    }
    // An offset unit may reach zero on purpose (-273.15 degC); only a lost scale is refused.
    const double scaled = value * u.scale;
    if (value != 0.0 && (std::fpclassify(scaled) == FP_SUBNORMAL || scaled == 0.0 || std::fpclassify(si) == FP_SUBNORMAL)) {
        refuse(why, written + " is too small once converted to SI (" + si_name +
                      "): below the smallest normal double, 2.2e-308; write 0 for zero");
        return std::nullopt;
    }
    return si;
}

} // namespace kestrel
