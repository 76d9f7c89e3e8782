// The derived signals: what outputs, events and some components read but the equations of motion do
// not need (Euler angles, ECI and NED velocity, latitude and longitude, air data). They are computed from
// a state vector and the stage signals already written (time, height, Mach, pressure, density, TAS), in
// groups, so that a vehicle whose components read a few of them at every RK4 stage pays for those only.
#pragma once

#include "earth/geodetic.h"
#include "math/rotation.h"
#include "math/table.h"
#include "signals/core_signals.h"
#include "sim/environment.h"

#include <cstdint>

namespace kestrel {

// What every group is computed from.
struct DerivedInputs {
    Vec3 r_ecef;
    Mat3 ecef2bas;
    Vec3 vel_bas;   // relative to the Earth
    Geodetic geo;
    Mat3 ecef2ned;
    Vec3 wind_ned;
    Mat3 ned2bas; // ecef2bas · ecef2ned^T, as the stage has it already
};

// From a state vector. `wind_hints`: the three table hints of the wind profile.
DerivedInputs derived_inputs(const Environment& env, const double* x, TableHint* wind_hints);

// Writes the signals of `groups`. With `wanted` (by SignalId, as StagePlan::wanted) a signal whose
// flag is 0 may be left unwritten, and the work behind it skipped; null writes them all.
void write_derived_signals(const CoreSignals& cs, const Environment& env, const DerivedInputs& in,
                           std::uint32_t groups, double* sig, const std::uint8_t* wanted = nullptr);

} // namespace kestrel
