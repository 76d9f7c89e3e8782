// Trim: the controls, attitude and component states of a steady flight, found by a bounded
// Levenberg–Marquardt solve (math/bounded_lm.h) on the state-derivative residual of the simulation.
//
// Steady means: the air-relative velocity in body axes, the body rates relative to the Earth and every
// trimmed component state are constant, and the Euler angles from local NED are constant except the
// yaw, which turns at the turn rate. So the body rates relative to the Earth are set to the rotation of
// the local NED frame (the transport rate of flying over a curved Earth) plus the turn rate about the
// local down axis, both in body axes, and the residuals are
//   d/dt vel_air_bas = V̇ + Ω_rel × V_wind,bas            (zero for a body turning with its air velocity)
//   d/dt Ω_rel_bas   = Ω̇ + Ω_rel × (C_ecef→bas ω_earth)   (the state holds inertial rates)
//   ẋ_i of every trimmed component state, and, in level flight and turns, the climb rate.
//
// Two parametrizations of the flight (schemas/trim.md, "What is solved"). air_angles: α is an unknown and
// the air-relative velocity is V along (α, β) in body axes; the climb rate is a residual. attitude (a
// hover, a helicopter): no α; the air-relative velocity is given in NED by V, the climb rate and the
// track χ of its horizontal direction relative to the heading, and β is a residual:
//   vel_air_ned = V·(cosγ·cos(ψ+χ), cosγ·sin(ψ+χ), −sinγ),  V·sinγ = climb rate + wind down
#pragma once

#include "sim/initial_conditions.h"
#include "signals/signal_catalog.h"
#include "xml/units.h"

#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace kestrel {

class Simulation;

// An input signal the trim sets to balance the aircraft, within [min, max].
struct TrimControl {
    SignalId signal = 0;
    double min = -1.0, max = 1.0;  // SI, min < max
    std::optional<double> initial; // first guess; default: the middle of the range
};

// An input held at a value during the trim (the throttle of a climb, the brakes on the ground).
struct TrimSetting {
    SignalId signal = 0;
    double value = 0.0; // SI
};

struct TrimTarget {
    // level: straight and level at `airspeed`; climb: straight, wings free, climb rate free (the
    // settings fix the throttle); turn: level coordinated turn at `bank`, turn rate free;
    // ground: at rest on the ground, height, pitch and roll found with the controls held.
    enum class Mode { level, climb, turn, ground } mode = Mode::level;
    enum class Airspeed { true_airspeed, calibrated } airspeed_kind = Airspeed::true_airspeed;
    double airspeed = 0.0;          // [m/s], relative to the air (not used on the ground)
    std::optional<double> height;   // geometric [m]; default: the base's. On the ground: the first guess.
    std::optional<double> heading;  // yaw angle Ψ [rad]; default: the base's heading, else its yaw
    double bank = 0.0;              // roll angle Φ of a turn [rad]
    double sideslip = 0.0;          // β held in flight [rad]
    double climb_rate = 0.0;        // level flight and turns: the climb rate held [m/s], relative to the Earth
    // air_angles: α, pitch and roll (level) are unknowns. attitude: pitch, roll (level) and, in flight,
    // the track χ; for a hover and helicopters, where α means nothing. automatic: attitude below
    // attitude_below_airspeed (true), else air_angles. A climb is always air_angles, the ground neither.
    enum class Unknowns { automatic, air_angles, attitude } unknowns = Unknowns::automatic;
    // Which equations are balanced in flight. longitudinal: u̇, ẇ, q̇ with the wings level, for controls
    // that act in the plane of symmetry only; all: the six. automatic: all when there are as many
    // controls as the six need (level: 4, climb with the throttle set: 3), else longitudinal; a turn
    // and the ground are always all.
    enum class Axes { automatic, all, longitudinal } axes = Axes::automatic;
    std::vector<TrimControl> controls;
    std::vector<TrimSetting> settings;
    std::vector<std::size_t> held_states; // component states (index among them) left out of the trim
    // Every residual below this, in SI. Default 1e-8, on the ground 1e-6: stiff gear turns the last bit
    // of a height in ECEF (about 1e-9 m) into some 1e-7 m/s².
    std::optional<double> tolerance;
    int max_iterations = 100;
    // Bounds of the flight unknowns.
    double max_alpha = 30.0 * std::numbers::pi / 180.0;
    double max_pitch = 85.0 * std::numbers::pi / 180.0;
    double max_roll = 85.0 * std::numbers::pi / 180.0;
    double max_turn_rate = 1.0;     // [rad/s]
};

// Below this true airspeed [m/s], Unknowns::automatic trims with the attitude unknowns.
inline constexpr double attitude_below_airspeed = 1.0;

// The parametrization a flight target gets at this true airspeed: air_angles or attitude.
TrimTarget::Unknowns resolved_unknowns(const TrimTarget& target, double true_airspeed);

// What makes `target` impossible whatever the vehicle (a negative airspeed, a climb rate above the
// airspeed, α unknown at zero airspeed), in words; empty when there is nothing.
std::string target_error(const TrimTarget& target);

struct TrimVariable {
    std::string name; // the control's signal, aero/alpha, attitude/pitch, attitude/roll, velocity/air-track,
                      // attitude/turn-rate, position/height or a component state's name
    Dimension dim;
    double value = 0.0, min = 0.0, max = 0.0;
    int at_limit = 0; // -1 at its minimum, +1 at its maximum
};

struct TrimResidual {
    std::string name; // velocity/u-dot … rates/r-dot, velocity/climb-rate, aero/beta-error, STATE-dot
    Dimension dim;
    double value = 0.0;
};

struct TrimResult {
    bool ok = false;
    int iterations = 0;    // Jacobians taken by the solve that gave this result
    int starts = 1;        // solves tried: from the first guess, then with the controls at max and at min
    int evaluations = 0;   // state derivatives evaluated, in all starts
    double residual = 0.0; // the largest |residual|, SI
    std::string message;   // on failure: why, the largest residual and which unknowns hit their limits
    std::vector<TrimVariable> variables; // controls first, in the target's order
    std::vector<TrimResidual> residuals;

    // The trimmed flight. α, β and the track χ are 0 at zero airspeed.
    TrimTarget::Unknowns unknowns = TrimTarget::Unknowns::air_angles; // as solved (never automatic)
    double airspeed = 0.0, alpha = 0.0, beta = 0.0, track = 0.0;
    double roll = 0.0, pitch = 0.0, heading = 0.0, height = 0.0;
    double turn_rate = 0.0, climb_rate = 0.0, flight_path = 0.0;
    // Simulation::reset(initial) followed by set_input of every `inputs` entry reproduces the trimmed
    // state; `initial` sets every component state by value.
    InitialConditions initial;
    std::vector<TrimSetting> inputs; // the controls as trimmed and the settings
};

// Trims `sim`'s vehicle at the position, component states and start time of `base`, and leaves `sim`
// at the trimmed state (at the best point found when the trim fails). Throws std::invalid_argument
// for a target that makes no sense (a control that is not an input, min >= max, target_error).
// Every unknown named in `first_guess` starts from its value there (clamped to its bounds): a sweep
// starts each point from the last one's solution.
TrimResult trim(Simulation& sim, const InitialConditions& base, const TrimTarget& target, double start_time = 0.0,
                std::span<const TrimVariable> first_guess = {});

// Puts `sim` at a trimmed state: reset to result.initial, then every input of result.inputs.
void apply_trim(Simulation& sim, const TrimResult& result, double start_time = 0.0);

const char* trim_mode_name(TrimTarget::Mode mode);
const char* trim_unknowns_name(TrimTarget::Unknowns unknowns); // auto, air_angles, attitude

} // namespace kestrel
