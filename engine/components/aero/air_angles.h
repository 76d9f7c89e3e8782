// Angle of attack and sideslip from the air-relative velocity in body axes, as the errata give them
// for eq. 2.48-2.49: α = atan2(w, u), β = asin(v / V), valid over the full ±180° of the tables.
#pragma once

#include "math/rotation.h"

#include <cmath>

namespace kestrel {

struct AirAngles {
    double airspeed = 0.0;
    // The sines and cosines that T(α, β) of eq. 2.47 needs, found without trigonometric calls.
    double sin_alpha = 0.0, cos_alpha = 1.0, sin_beta = 0.0, cos_beta = 1.0;
};

inline AirAngles air_angles(const Vec3& vel_air_bas)
{
    AirAngles a;
    const double u = vel_air_bas.x(), v = vel_air_bas.y(), w = vel_air_bas.z();
    const double uw = std::sqrt(u * u + w * w);
    a.airspeed = std::sqrt(uw * uw + v * v);
    if (uw > 0.0) {
        a.sin_alpha = w / uw;
        a.cos_alpha = u / uw;
    }
    if (a.airspeed > 0.0) {
        a.sin_beta = v / a.airspeed;
        a.cos_beta = uw / a.airspeed;
    }
    return a;
}

inline double angle_of_attack(const AirAngles& a) { return fast_atan2(a.sin_alpha, a.cos_alpha); }
inline double sideslip_angle(const AirAngles& a) { return fast_atan2(a.sin_beta, a.cos_beta); }

// Eq. 2.47 applied to a vector in aerodynamic axes (x aft along the air velocity, z up): body axes.
inline Vec3 aero_to_body(const AirAngles& a, const Vec3& v_aero)
{
    const double ca = a.cos_alpha, sa = a.sin_alpha, cb = a.cos_beta, sb = a.sin_beta;
    return {-ca * cb * v_aero.x() - ca * sb * v_aero.y() + sa * v_aero.z(),
            -sb * v_aero.x() + cb * v_aero.y(),
            -sa * cb * v_aero.x() - sa * sb * v_aero.y() - ca * v_aero.z()};
}

} // namespace kestrel
