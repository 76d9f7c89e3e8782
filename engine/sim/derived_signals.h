// The derived signals: what outputs, events and some components read but the equations of motion do
// not need (Euler angles, ECI and NED velocity, latitude and longitude, air data). They are computed from
// a state vector and the stage signals already written (time, height, Mach, pressure, density, TAS).
#pragma once

#include "math/table.h"
#include "sim/core_signals.h"
#include "sim/environment.h"

namespace kestrel {

// `wind_hints`: the three table hints of the wind profile.
void write_derived_signals(const CoreSignals& cs, const Environment& env, const double* x, TableHint* wind_hints,
                           double* sig);

} // namespace kestrel
