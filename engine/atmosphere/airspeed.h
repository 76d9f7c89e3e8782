// Calibrated airspeed: the speed at which sea-level standard air gives the impact pressure the pitot
// tube measures (isentropic below Mach 1, Rayleigh's pitot formula above). No position error is
// modelled, so this is also the indicated airspeed.
#pragma once

#include "atmosphere/us1976.h"

#include <cmath>

namespace kestrel {

// Impact pressure q_c = p_t − p for a Mach number and static pressure (γ = 1.4).
inline double impact_pressure(double mach, double pressure)
{
    const double m2 = mach * mach;
    if (mach < 1.0) {
        const double x = 1.0 + 0.2 * m2;
        return pressure * (x * x * x * std::sqrt(x) - 1.0); // x^3.5, a few ulp from pow and far cheaper
    }
    // Behind a normal shock: p_t2/p = (1.2 M²)^3.5 · (6 / (7M² − 1))^2.5.
    return pressure * (std::pow(1.2 * m2, 3.5) * std::pow(6.0 / (7.0 * m2 - 1.0), 2.5) - 1.0);
}

// y^(2/7). On [1, 2] (impact pressures up to a calibrated airspeed of 1.05 a0) a quartic in y − 1.5
// (relative error 1.3e-5) and two Newton steps on z⁷ = y² (each takes the error e to about 3e²): within
// an ulp or two of pow's, for a fifth of its instructions. Elsewhere pow itself.
inline double pow_two_sevenths(double y)
{
    if (!(y >= 1.0 && y <= 2.0))
        return std::pow(y, 2.0 / 7.0);
    const double t = y - 1.5;
    double z = 1.122824261993551 +
               t * (0.2137781858054511 + t * (-0.050872659006189466 + t * (0.02086155065501902 + t * -0.00954576945279462)));
    const double y2 = y * y;
    for (int i = 0; i < 2; ++i) {
        const double z3 = z * z * z, z6 = z3 * z3;
        z -= (z6 * z - y2) / (7.0 * z6);
    }
    return z;
}

inline double calibrated_airspeed(double mach, double pressure)
{
    using Atm = StandardAtmosphere1976;
    const double a0 = std::sqrt(Atm::gamma * Atm::R_star * Atm::T0 / Atm::M0); // 340.29 m/s (eq. 2.42)
    const double qc = impact_pressure(mach, pressure);
    const double ratio = qc / Atm::p0;
    // Invert the subsonic relation; above CAS = a0 it is where the supersonic branch would be needed,
    // far beyond any aircraft this engine models today.
    return a0 * std::sqrt(5.0 * (pow_two_sevenths(ratio + 1.0) - 1.0));
}

} // namespace kestrel
