// The torque that a power makes on an axle, Q = P/ω, kept finite at low speed: a turboshaft's drive and a
// shaft load's drag (schemas/turboshaft.md, schemas/shaft_load.md). Above the floor ω_min it is exact; below
// it a parabola joins it with the same value and slope (C¹), flat at rest:
//   Q = P/ω                            for ω ≥ ω_min,
//   Q = P·(3 − (ω/ω_min)²)/(2·ω_min)   for 0 ≤ ω < ω_min.
// At rest Q = 1.5·P/ω_min, so a stopped shaft that is given power starts, and the torque is never larger:
// ω_min = 1.5·P/Q_max makes it a torque limit Q_max at power P.
#pragma once

#include "xml/document.h"

namespace kestrel {

inline double torque_of_power(double power, double speed, double min_speed)
{
    if (speed >= min_speed)
        return power / speed;
    const double s = speed / min_speed;
    return power * (3.0 - s * s) / (2.0 * min_speed);
}

// The floor of 10 rpm: 4 % of a main rotor's speed (the UH-60's 258 rpm), a fraction of a percent of a
// power turbine's; an axle at a few rpm is starting or stopping, where the torque it gets matters little.
inline constexpr double default_min_speed = 10.0 * 3.14159265358979323846 / 30.0; // [rad/s]

// <min_speed> (angular velocity, default unit rpm, > 0): ω_min of torque_of_power, at the axle's speed.
double min_speed_child(const XmlNode& node);

} // namespace kestrel
