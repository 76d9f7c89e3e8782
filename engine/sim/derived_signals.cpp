#include "sim/derived_signals.h"

#include "atmosphere/airspeed.h"
#include "components/aero/air_angles.h"
#include "sim/simulation.h"

#include <cmath>

namespace kestrel {

DerivedInputs derived_inputs(const Environment& env, const double* x, TableHint* wind_hints)
{
    DerivedInputs in;
    in.r_ecef = Eigen::Map<const Vec3>(x + rigid::pos);
    in.ecef2bas = quat_to_dcm(Eigen::Map<const Quat>(x + rigid::att));
    in.vel_bas = Eigen::Map<const Vec3>(x + rigid::vel);
    const GeodeticFrame frame = geodetic_frame(env.planet, in.r_ecef);
    in.geo = frame.geo;
    in.ecef2ned = frame.ecef2ned;
    in.wind_ned = env.wind.calm() ? Vec3::Zero() : env.wind.wind_ned(in.geo.h, wind_hints);
    in.ned2bas = in.ecef2bas * in.ecef2ned.transpose();
    return in;
}

void write_derived_signals(const CoreSignals& cs, const Environment& env, const DerivedInputs& in,
                           std::uint32_t groups, double* sig, const std::uint8_t* wanted)
{
    const auto want = [wanted](SignalId id) { return !wanted || wanted[id] != 0; };
    const Planet& planet = env.planet;
    if (groups & derived::position) {
        sig[cs.lat] = in.geo.lat;
        sig[cs.lon] = in.geo.lon;
        for (int i = 0; i < 3; ++i)
            sig[cs.ecef[i]] = in.r_ecef[i];
    }
    if (groups & derived::inertial) {
        // ECI coincides with ECEF at time 0 and the Earth has turned by ω·t since.
        const Mat3 eci2ecef = rotation_z(planet.omega * sig[cs.time]);
        const Vec3 vel_ecef = in.ecef2bas.transpose() * in.vel_bas;
        const Vec3 r_eci = eci2ecef.transpose() * in.r_ecef;
        const Vec3 vel_eci = eci2ecef.transpose() * (vel_ecef + Vec3(0.0, 0.0, planet.omega).cross(in.r_ecef));
        for (int i = 0; i < 3; ++i) {
            sig[cs.eci[i]] = r_eci[i];
            sig[cs.vel_eci[i]] = vel_eci[i];
        }
    }
    if (groups & derived::ned) {
        const Vec3 vel_ned = in.ned2bas.transpose() * in.vel_bas;
        for (int i = 0; i < 3; ++i)
            sig[cs.vel_ned[i]] = vel_ned[i];
        sig[cs.climb_rate] = -vel_ned.z();
        if (want(cs.ground_speed))
            sig[cs.ground_speed] = std::hypot(vel_ned.x(), vel_ned.y());
    }
    if (groups & derived::attitude) {
        const unsigned which = (want(cs.roll) ? euler_roll : 0u) | (want(cs.pitch) ? euler_pitch : 0u) |
                               (want(cs.yaw) ? euler_yaw : 0u);
        const EulerAngles euler = dcm_to_euler(in.ned2bas, which);
        sig[cs.roll] = euler.roll;
        sig[cs.pitch] = euler.pitch;
        sig[cs.yaw] = euler.yaw;
    }
    if (groups & derived::air_data) {
        if (want(cs.calibrated_airspeed))
            sig[cs.calibrated_airspeed] = calibrated_airspeed(sig[cs.mach], sig[cs.pressure]);
        if (want(cs.equivalent_airspeed))
            sig[cs.equivalent_airspeed] =
                sig[cs.true_airspeed] * std::sqrt(sig[cs.density] / StandardAtmosphere1976::sea_level_density);
    }
    if (groups & derived::air_angles) {
        const Vec3 vel_air_bas = in.vel_bas - in.ecef2bas * (in.ecef2ned.transpose() * in.wind_ned);
        const AirAngles angles = air_angles(vel_air_bas);
        if (want(cs.alpha))
            sig[cs.alpha] = angle_of_attack(angles);
        if (want(cs.beta))
            sig[cs.beta] = sideslip_angle(angles);
    }
    if (groups & derived::wind)
        for (int i = 0; i < 3; ++i)
            sig[cs.wind_ned[i]] = in.wind_ned[i];
}

} // namespace kestrel
