// The signals every simulation has, whatever its vehicle: time, position, velocity, attitude, rates,
// gravity, air data and force totals. Their SI units are given by dimension; see `kestrel signals`.
#pragma once

#include "signals/signal_catalog.h"

#include <cstdint>

namespace kestrel {

struct CoreSignals {
    SignalId time;
    // Written at every evaluation: what the dynamics needs anyway.
    SignalId height;
    SignalId height_agl;                // above the ground, vertically
    SignalId u, v, w;                   // velocity relative to the Earth, body axes
    SignalId p, q, r;                   // body rates relative to the Earth
    SignalId p_inertial, q_inertial, r_inertial;
    SignalId temperature, pressure, density, speed_of_sound, dynamic_viscosity, kinematic_viscosity;
    SignalId true_airspeed, mach, dynamic_pressure;
    SignalId gravity;                   // magnitude of gravitation at the centre of mass
    SignalId aero_force[3], aero_moment[3]; // aerodynamic totals, body axes, moment about the centre of mass
    SignalId mass;
    SignalId random_seed;               // input: the run's seed, mixed into every noise source's own
    SignalId cg[3];                     // centre of mass from the body reference point, body axes
    SignalId load_factor[3];            // axial, side, normal: specific force / g0 (normal = −f_z/g0)
    // The aircraft's <limits>, checked at every step's state: 1 while exceeded, else 0.
    SignalId limit_contact, limit_overspeed, limit_over_g, limit_any;
    // Derived on demand, before outputs and events read them.
    SignalId lat, lon;
    SignalId eci[3], ecef[3], vel_eci[3], vel_ned[3];
    SignalId roll, pitch, yaw;
    SignalId climb_rate;
    SignalId calibrated_airspeed, equivalent_airspeed, ground_speed;
    SignalId alpha, beta;
    SignalId wind_ned[3];
    SignalId first_derived;             // every signal from this id up to last_derived is derived
    SignalId last_derived;
};

CoreSignals declare_core_signals(SignalCatalog& catalog);

// Signals computed together, as bits of a mask.
namespace derived {
inline constexpr std::uint32_t position = 1;    // latitude, longitude, ECEF
inline constexpr std::uint32_t inertial = 2;    // ECI position and velocity
inline constexpr std::uint32_t ned = 4;         // NED velocity, climb rate, ground speed
inline constexpr std::uint32_t attitude = 8;    // Euler angles
inline constexpr std::uint32_t air_data = 16;   // calibrated and equivalent airspeed
inline constexpr std::uint32_t air_angles = 32; // angle of attack, sideslip
inline constexpr std::uint32_t wind = 64;       // wind in NED
inline constexpr std::uint32_t all = 127;
} // namespace derived

// The group a derived signal belongs to (0 for any other signal).
std::uint32_t derived_group(const CoreSignals& cs, SignalId id);

} // namespace kestrel
