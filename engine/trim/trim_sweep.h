// A trim swept over one attribute of its target (kestrel trim --sweep, schemas/trim.md "Sweeps"): the
// points in order, each trimmed from the last converged point's solution. That continuation is what
// carries a helicopter from a hover to its top speed; from the script's first guess alone the far
// points would not converge.
#pragma once

#include "trim/trim.h"
#include "xml/units.h"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

class Simulation;

struct TrimSweep {
    // The <trim> attribute set at each point. airspeed and calibrated_airspeed set the speed and its
    // kind, whichever the script gave.
    enum class Quantity { airspeed, calibrated_airspeed, height, climb_rate } quantity = Quantity::airspeed;
    std::string name;           // as written: airspeed, calibrated_airspeed, height, climb_rate
    std::string unit;           // STEP's unit as written: the unit of `values`
    Unit to;                    // that unit
    std::vector<double> values; // FROM, then toward TO in steps of STEP, in `unit`
    double si(std::size_t i) const { return to_si(values[i], to); }
};

// The most points one sweep may have.
inline constexpr std::size_t max_sweep_points = 10000;

// Reads NAME=FROM:TO:STEP, each of FROM, TO and STEP a quantity ("airspeed=0:150:10kt",
// "height=0ft:10000ft:1000ft"). STEP needs a unit; FROM and TO without one take STEP's. STEP > 0; TO
// below FROM sweeps downward. The points are FROM + k·STEP up to TO (TO itself when a whole number of
// steps reaches it). Throws std::invalid_argument saying what is wrong and what is expected.
TrimSweep parse_trim_sweep(std::string_view text);

// `target` with the swept attribute set to `value` (SI).
TrimTarget swept_target(const TrimTarget& target, TrimSweep::Quantity quantity, double value);

// The first point whose target cannot be trimmed whatever the vehicle (target_error), in words:
// "airspeed = -10 kt: ..."; empty when every point can be tried.
std::string sweep_error(const TrimTarget& target, const TrimSweep& sweep);

// The parametrization of every point of the sweep: the target's own, or for `auto` attitude when any
// point's airspeed (as given, true or calibrated) is below attitude_below_airspeed, so that the points
// share their unknowns and each starts from the last.
TrimTarget::Unknowns sweep_unknowns(const TrimTarget& target, const TrimSweep& sweep);

struct TrimSweepPoint {
    double value = 0.0;          // in the sweep's unit
    TrimResult result;           // ok false with the reason in message when it did not converge
    std::vector<double> signals; // SI, at the trimmed state (at the best point found when it failed)
};

// Trims `target` at every point of `sweep`: the first from the target's own first guess, each later one
// from the last converged point's solution. `signals` are read at each trimmed state. `on_point` is
// called as each point is done. A target the trim refuses at one point (std::invalid_argument: a
// calibrated airspeed that is supersonic at a height) is that point's failure; the sweep goes on.
std::vector<TrimSweepPoint> trim_sweep(Simulation& sim, const InitialConditions& base, const TrimTarget& target,
                                       const TrimSweep& sweep, const std::vector<SignalId>& signals,
                                       double start_time = 0.0,
                                       const std::function<void(const TrimSweepPoint&)>& on_point = {});

} // namespace kestrel
