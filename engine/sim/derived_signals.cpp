#include "sim/derived_signals.h"

#include "atmosphere/airspeed.h"
#include "components/aero/air_angles.h"
#include "earth/geodetic.h"
#include "sim/simulation.h"

#include <cmath>

namespace kestrel {

void write_derived_signals(const CoreSignals& cs, const Environment& env, const double* x, TableHint* wind_hints,
                           double* sig)
{
    const Planet& planet = env.planet;
    const Vec3 r_ecef = Eigen::Map<const Vec3>(x + rigid::pos);
    const Mat3 ecef2bas = quat_to_dcm(Eigen::Map<const Quat>(x + rigid::att));
    const Vec3 vel_bas = Eigen::Map<const Vec3>(x + rigid::vel);
    const Geodetic geo = ecef_to_geodetic(planet, r_ecef);
    const Mat3 ecef2ned_m = ecef2ned(geo.lat, geo.lon);

    const Vec3 vel_ecef = ecef2bas.transpose() * vel_bas;
    const Vec3 vel_ned = ecef2ned_m * vel_ecef;
    const EulerAngles euler = dcm_to_euler(ecef2bas * ecef2ned_m.transpose());
    // ECI coincides with ECEF at time 0 and the Earth has turned by ω·t since.
    const Mat3 eci2ecef = rotation_z(planet.omega * sig[cs.time]);
    const Vec3 r_eci = eci2ecef.transpose() * r_ecef;
    const Vec3 vel_eci = eci2ecef.transpose() * (vel_ecef + Vec3(0.0, 0.0, planet.omega).cross(r_ecef));
    const Vec3 wind_ned = env.wind.calm() ? Vec3::Zero() : env.wind.wind_ned(geo.h, wind_hints);
    const Vec3 vel_air_bas = vel_bas - ecef2bas * (ecef2ned_m.transpose() * wind_ned);
    const AirAngles angles = air_angles(vel_air_bas);

    for (int i = 0; i < 3; ++i) {
        sig[cs.eci[i]] = r_eci[i];
        sig[cs.ecef[i]] = r_ecef[i];
        sig[cs.vel_eci[i]] = vel_eci[i];
        sig[cs.vel_ned[i]] = vel_ned[i];
        sig[cs.wind_ned[i]] = wind_ned[i];
    }
    sig[cs.lat] = geo.lat;
    sig[cs.lon] = geo.lon;
    sig[cs.roll] = euler.roll;
    sig[cs.pitch] = euler.pitch;
    sig[cs.yaw] = euler.yaw;
    sig[cs.climb_rate] = -vel_ned.z();
    sig[cs.ground_speed] = std::hypot(vel_ned.x(), vel_ned.y());
    sig[cs.calibrated_airspeed] = calibrated_airspeed(sig[cs.mach], sig[cs.pressure]);
    sig[cs.equivalent_airspeed] =
        sig[cs.true_airspeed] * std::sqrt(sig[cs.density] / StandardAtmosphere1976::sea_level_density);
    sig[cs.alpha] = angle_of_attack(angles);
    sig[cs.beta] = sideslip_angle(angles);
}

} // namespace kestrel
