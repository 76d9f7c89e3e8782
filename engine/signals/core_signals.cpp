#include "signals/core_signals.h"

namespace kestrel {

CoreSignals declare_core_signals(SignalCatalog& c)
{
    auto add = [&](const char* name, const Dimension& d, const char* description) {
        return c.add({name, d, SignalAccess::computed, 0.0, description});
    };
    CoreSignals s{};
    s.time = add("time", dim::time, "simulated time since the start");
    s.height = add("position/height", dim::length, "geometric height above the ellipsoid (or sphere)");
    s.height_agl = add("position/height-agl", dim::length, "height of the body reference point above the ground");
    s.u = add("velocity/u", dim::velocity, "velocity relative to the Earth along body x");
    s.v = add("velocity/v", dim::velocity, "velocity relative to the Earth along body y");
    s.w = add("velocity/w", dim::velocity, "velocity relative to the Earth along body z");
    s.p = add("rates/p", dim::angular_velocity, "roll rate relative to the Earth, body axes");
    s.q = add("rates/q", dim::angular_velocity, "pitch rate relative to the Earth, body axes");
    s.r = add("rates/r", dim::angular_velocity, "yaw rate relative to the Earth, body axes");
    s.p_inertial = add("rates/inertial-p", dim::angular_velocity, "roll rate relative to inertial space, body axes");
    s.q_inertial = add("rates/inertial-q", dim::angular_velocity, "pitch rate relative to inertial space, body axes");
    s.r_inertial = add("rates/inertial-r", dim::angular_velocity, "yaw rate relative to inertial space, body axes");
    s.temperature = add("atmosphere/temperature", dim::temperature, "static air temperature");
    s.pressure = add("atmosphere/pressure", dim::pressure, "static air pressure");
    s.density = add("atmosphere/density", dim::density, "air density");
    s.speed_of_sound = add("atmosphere/speed-of-sound", dim::velocity, "speed of sound");
    s.dynamic_viscosity = add("atmosphere/dynamic-viscosity", dim::dynamic_viscosity, "dynamic viscosity");
    s.kinematic_viscosity = add("atmosphere/kinematic-viscosity", dim::kinematic_viscosity, "kinematic viscosity");
    s.true_airspeed = add("velocity/true-airspeed", dim::velocity, "speed relative to the air");
    s.mach = add("velocity/mach", dim::none, "Mach number");
    s.dynamic_pressure = add("aero/dynamic-pressure", dim::pressure, "dynamic pressure ½ρV²");
    s.gravity = add("gravity/magnitude", dim::acceleration,
                    "magnitude of gravitation (central or J2) at the centre of mass, without the centrifugal term");
    const char* axes = "xyz";
    const char* moments = "lmn";
    for (int i = 0; i < 3; ++i) {
        s.aero_force[i] = add((std::string("aero/force-") + axes[i]).c_str(), dim::force,
                              "total aerodynamic force, body axes");
        s.aero_moment[i] = add((std::string("aero/moment-") + moments[i]).c_str(), dim::moment,
                               "total aerodynamic moment about the centre of mass, body axes");
    }
    s.mass = add("mass/total", dim::mass, "total mass");
    s.random_seed = c.add({"random/seed", dim::none, SignalAccess::input, 0.0,
                           "the run's random seed (a whole number; <random seed> in a script): every noise source "
                           "mixes it with its own seed"});
    for (int i = 0; i < 3; ++i)
        s.cg[i] = add((std::string("mass/cg-") + axes[i]).c_str(), dim::length,
                      "centre of mass from the body reference point, body axes");
    s.load_factor[0] = add("load-factor/axial", dim::none,
                           "specific force (all but gravitation) along body x, in g0 = 9.80665 m/s²");
    s.load_factor[1] = add("load-factor/side", dim::none, "specific force along body y, in g0");
    s.load_factor[2] = add("load-factor/normal", dim::none,
                           "specific force along body −z, in g0: 1 in level flight, what the pilot feels");
    s.limit_contact = add("limits/structure-contact", dim::none,
                          "1 while a <structure_point> of the aircraft's <limits> is at or below the ground");
    s.limit_overspeed = add("limits/overspeed", dim::none, "1 while the calibrated airspeed exceeds the <limits> maximum");
    s.limit_over_g = add("limits/over-g", dim::none, "1 while the normal load factor is outside the <limits> range");
    s.limit_any = add("limits/exceeded", dim::none, "1 while any of the aircraft's <limits> is exceeded");

    s.lat = add("position/latitude", dim::angle, "geodetic latitude");
    s.first_derived = s.lat;
    s.lon = add("position/longitude", dim::angle, "longitude");
    for (int i = 0; i < 3; ++i)
        s.eci[i] = add((std::string("position/eci-") + axes[i]).c_str(), dim::length,
                       "position in the Earth-centred inertial frame (coincides with ECEF at time 0)");
    for (int i = 0; i < 3; ++i)
        s.ecef[i] = add((std::string("position/ecef-") + axes[i]).c_str(), dim::length, "position in the Earth-centred, Earth-fixed frame");
    for (int i = 0; i < 3; ++i)
        s.vel_eci[i] = add((std::string("velocity/eci-") + axes[i]).c_str(), dim::velocity,
                           "velocity relative to inertial space, ECI axes");
    const char* ned[3] = {"north", "east", "down"};
    for (int i = 0; i < 3; ++i)
        s.vel_ned[i] = add((std::string("velocity/") + ned[i]).c_str(), dim::velocity,
                           "velocity relative to the Earth, local NED axes");
    s.roll = add("attitude/roll", dim::angle, "Euler roll angle Φ from local NED");
    s.pitch = add("attitude/pitch", dim::angle, "Euler pitch angle Θ from local NED");
    s.yaw = add("attitude/yaw", dim::angle, "Euler yaw angle Ψ (true heading) from local NED");
    s.climb_rate = add("velocity/climb-rate", dim::velocity, "rate of change of the height above the ellipsoid");
    s.calibrated_airspeed = add("velocity/calibrated-airspeed", dim::velocity,
                                "calibrated airspeed from the impact pressure (no position error: also the indicated)");
    s.equivalent_airspeed = add("velocity/equivalent-airspeed", dim::velocity, "true airspeed times sqrt(rho/rho0)");
    s.ground_speed = add("velocity/ground-speed", dim::velocity, "horizontal speed relative to the Earth");
    s.alpha = add("aero/alpha", dim::angle, "angle of attack atan2(w, u) of the air-relative velocity");
    s.beta = add("aero/beta", dim::angle, "sideslip angle asin(v / V) of the air-relative velocity");
    for (int i = 0; i < 3; ++i)
        s.wind_ned[i] = add((std::string("atmosphere/wind-") + ned[i]).c_str(), dim::velocity,
                            "wind velocity (air relative to the Earth), local NED axes");
    s.last_derived = s.wind_ned[2];
    for (SignalId id = s.first_derived; id <= s.last_derived; ++id)
        c.mutable_info(id).derived = true;
    for (int i = 0; i < 3; ++i) {
        c.mutable_info(s.aero_force[i]).component_readable = false;
        c.mutable_info(s.aero_moment[i]).component_readable = false;
    }
    c.mutable_info(s.gravity).component_readable = false;
    for (SignalId id : {s.load_factor[0], s.load_factor[1], s.load_factor[2], s.limit_contact, s.limit_overspeed,
                        s.limit_over_g, s.limit_any})
        c.mutable_info(id).component_readable = false;
    return s;
}

std::uint32_t derived_group(const CoreSignals& cs, SignalId id)
{
    const auto in = [id](const SignalId (&ids)[3]) { return id == ids[0] || id == ids[1] || id == ids[2]; };
    if (id == cs.lat || id == cs.lon || in(cs.ecef))
        return derived::position;
    if (in(cs.eci) || in(cs.vel_eci))
        return derived::inertial;
    if (in(cs.vel_ned) || id == cs.climb_rate || id == cs.ground_speed)
        return derived::ned;
    if (id == cs.roll || id == cs.pitch || id == cs.yaw)
        return derived::attitude;
    if (id == cs.calibrated_airspeed || id == cs.equivalent_airspeed)
        return derived::air_data;
    if (id == cs.alpha || id == cs.beta)
        return derived::air_angles;
    if (in(cs.wind_ned))
        return derived::wind;
    return 0;
}

} // namespace kestrel
