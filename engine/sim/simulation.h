// A simulation: one vehicle (shared, read-only) flown in one environment, with all that changes while
// flying in arrays of its own, sized once at construction: no allocation happens in a step.
//
// Formulation (engine/README.md, "Equations of motion"): the state is the ECEF position of the body
// reference point O, the attitude quaternion ECEF→body, the velocity of O relative to the Earth in
// body axes and the body angular velocity relative to inertial space in body axes. The translational
// and rotational equations of eq. 2.19-2.20 get the frame terms of a rotating Earth (Coriolis and
// centrifugal) and are solved with the factorised mass matrix of eq. 2.24; position and attitude follow
// eq. 2.26 (with the erratum: ṙ_ECEF = T_BAS→ECEF·V) and eq. 2.28 with the body rates relative to ECEF.
#pragma once

#include "dynamics/mass_model.h"
#include "dynamics/rigid_body.h"
#include "sim/environment.h"
#include "sim/initial_conditions.h"
#include "sim/shafts.h"
#include "sim/snapshot.h"
#include "model/stage_plan.h"
#include "model/vehicle.h"

#include <memory>
#include <string>
#include <vector>

namespace kestrel {

enum class SimStatus { ok, non_finite };

class Simulation {
public:
    // `schedule`: Schedule::unscheduled evaluates everything at every stage (model/stage_plan.h), the
    // reference for checking that the derived schedule changes nothing.
    Simulation(std::shared_ptr<const Vehicle> vehicle, Environment environment, double step,
               Schedule schedule = Schedule::derived);
    // Its stage loop points into its own arrays: a move keeps them, a copy would not (snapshot() instead).
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;
    Simulation(Simulation&&) noexcept = default;
    Simulation& operator=(Simulation&&) noexcept = default;

    // Puts the vehicle at its initial state at `start_time` and evaluates it there.
    void reset(const InitialConditions& ic, double start_time = 0.0);

    // One RK4 step (eq. 2.32-2.36) of every continuous state. Returns false, and keeps the state from
    // before the step, once a state has gone non-finite; failure() then says which and when.
    bool step();

    double time() const { return start_time_ + static_cast<double>(steps_) * dt_; }
    double step_size() const { return dt_; }
    std::uint64_t steps() const { return steps_; }
    SimStatus status() const { return status_; }
    const std::string& failure() const { return failure_; }

    // Signal values at the current time. Derived signals (Euler angles, ECI, NED velocity, …) are
    // computed on the first read after a step; so is any signal a step does not keep current (see
    // sim/stage_plan.h) unless it was watched.
    double signal(SignalId id)
    {
        if (!k1_valid_)
            ensure_evaluated();
        if (!full_valid_ && !plan_.kept(id))
            ensure_full();
        if (id >= vehicle_->core.first_derived && id <= vehicle_->core.last_derived)
            refresh_derived();
        return signals_[id];
    }
    // Keeps signal `id` current at every step, so that reading it costs no extra evaluation: for the
    // signals a run writes out or tests. Any signal may be read without it.
    void watch(SignalId id);
    // Sets an input signal; the current state is evaluated again before the next read or step.
    void set_input(SignalId id, double value);

    const Vehicle& vehicle() const { return *vehicle_; }
    const Environment& environment() const { return env_; }
    const std::vector<double>& state() const { return x_; }
    const std::vector<double>& discrete_state() const { return z_; }
    const MassModel& mass_model() const { return mass_; }
    // The aircraft's <limits> at the current state (also the limits/* signals), and in words.
    const LimitCheck& limit_check() const { return limit_check_; }
    std::string limit_message() const { return describe(vehicle_->limits, limit_check_); }
    // Name of state i, for messages.
    std::string state_name(std::size_t i) const;

    void refresh_derived();

    // For trim and linearisation: replace the whole state (same layout as state()) and evaluate the
    // derivative there, at the current time and inputs. Signals then describe that state.
    void set_state(const std::vector<double>& x);
    void derivative(std::vector<double>& xdot);

    // Save and restore (see sim/snapshot.h). restore() throws std::invalid_argument when the snapshot's
    // sizes are not this vehicle's; afterwards the status is ok and the run goes on from the snapshot.
    SimulationSnapshot snapshot() const;
    void restore(const SimulationSnapshot& s);

private:
    void update_mass();
    void evaluate(const double* x, double* xdot, double t, StageKind kind);
    void ensure_evaluated();
    void ensure_full(); // the current state evaluated again with every signal written
    bool check_finite(const std::vector<double>& x);
    void check_vehicle_limits();

    std::shared_ptr<const Vehicle> vehicle_;
    Environment env_;
    MassModel mass_;
    double dt_;
    double start_time_ = 0.0;
    std::uint64_t steps_ = 0;
    SimStatus status_ = SimStatus::ok;
    std::string failure_;

    std::vector<double> x_, k1_, k2_, k3_, k4_, stage_;
    std::vector<double> z_, z_next_; // discrete states now and after this step
    std::vector<double> signals_;
    std::vector<TableHint> hints_; // components' first, then the wind's three
    std::vector<double> cache_;    // the components' step caches (ComponentIo::cache)
    std::vector<ShaftLink> links_; // the components' shaft links (ComponentIo::shafts)
    std::vector<SignalId> inputs_;
    StagePlan plan_;
    struct MassComponent {
        const Component* component;
        std::uint32_t state_offset; // into the whole state vector
    };
    // The components that carry mass: those whose mass only inputs set (point masses), summed with the
    // rigid body's own once per change of an input; and the others (fuel), added every step.
    std::vector<MassComponent> input_mass_components_, state_mass_components_;
    MassSum base_mass_;              // the rigid body's own, about O
    MassSum input_mass_;             // base_mass_ and the input-set components
    bool input_mass_valid_ = false;  // false after any input changes
    Vec3 ground_anchor_ecef_ = Vec3::Zero(); // a point of sloped ground
    Vec3 ground_up_ecef_ = Vec3::Zero();     // its upward normal
    bool k1_valid_ = false;
    bool derived_valid_ = false;
    bool full_valid_ = false; // the last evaluation of the current state wrote every signal
    // The ground plane as the last evaluation saw it, for the structure points of <limits>.
    Vec3 last_ground_up_bas_ = Vec3(0.0, 0.0, -1.0);
    double last_ground_distance_ = 0.0;
    LimitCheck limit_check_;
    AirAnchor air_anchor_; // the air at the step's start, for its later stages
    FlightView view_;      // what components see at the evaluation under way
    GeodeticFrame frame_;  // the local frame of that evaluation's state
    // The core signals RK4 stages 2-4 write, by family: only those some component reads (see
    // StagePlan::wanted); the step's first evaluation writes them all. The load totals are never read
    // by components (the loader refuses them), so those stages never write them.
    struct CoreWrites {
        bool motion = true, air = true;
    } later_writes_;
    std::uint32_t derived_inner_groups_ = 0; // the derived groups RK4 stages 2-4 compute
    bool has_shafts_ = false;
    bool unscheduled_ = false; // Schedule::unscheduled
    Shafts shafts_;
    std::vector<std::pair<const Component*, std::uint32_t>> discrete_; // those with discrete states, their z
};

} // namespace kestrel
