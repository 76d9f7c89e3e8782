#include "components/propulsion/turboshaft_model.h"

#include <algorithm>
#include <cmath>

namespace kestrel {

double power_available(const TurboshaftModel& m, double pressure, double temperature)
{
    const double ratio = TurboshaftModel::sea_level_temperature / std::max(temperature, 1.0);
    const double n = m.temperature_exponent;
    // The default exponent is a square root; skip the general power for it and the other common ones.
    const double lapse = n == 0.5 ? std::sqrt(ratio) : n == 0.0 ? 1.0 : n == 1.0 ? ratio : std::pow(ratio, n);
    return m.rated_power * (pressure / TurboshaftModel::sea_level_pressure) * lapse;
}

TurboshaftModel read_turboshaft_model(const XmlNode& node)
{
    TurboshaftModel m;
    const XmlNode rated = node.required_child("rated_power");
    m.rated_power = rated.quantity(dim::power);
    if (!(m.rated_power > 0.0))
        rated.fail("<rated_power> (sea level, standard day) must be positive");
    if (const auto c = node.child("temperature_exponent")) {
        m.temperature_exponent = c->quantity(dim::none);
        if (!(m.temperature_exponent >= 0.0 && m.temperature_exponent <= 2.0))
            c->fail("<temperature_exponent> (n in (T0/T)^n) must be between 0 and 2");
    }
    if (const auto c = node.child("time_constant")) {
        m.time_constant = c->quantity(dim::time);
        if (!(m.time_constant > 0.0))
            c->fail("<time_constant> (the lag of the delivered power behind the command) must be positive");
    }
    if (const auto c = node.child("specific_fuel_consumption")) {
        m.sfc = c->quantity(dim::mass / dim::energy);
        if (!(m.sfc >= 0.0))
            c->fail("<specific_fuel_consumption> must not be negative");
    }
    return m;
}

} // namespace kestrel
