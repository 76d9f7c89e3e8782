// A component: one XML element that makes forces or holds state. It reads its parameters once, at load,
// declares the states, table hints and signals it owns, and then computes its force and moment in body
// axes about the body reference point from a read-only view of the flight. Components are immutable
// after load; everything that changes lives in the simulation's arrays, so one vehicle may be flown
// by many simulations on many threads.
#pragma once

#include "atmosphere/us1976.h"
#include "earth/ground.h"
#include "math/rotation.h"
#include "math/table.h"
#include "sim/signal_catalog.h"

#include <cstdint>
#include <string>

namespace kestrel {

// The flight as every component sees it at one evaluation (one RK4 stage).
struct FlightView {
    double time = 0.0;
    Vec3 vel_bas = Vec3::Zero();     // velocity of the body reference point relative to the Earth, body axes
    Vec3 vel_air_bas = Vec3::Zero(); // ... relative to the air (wind removed)
    Vec3 omg_bas = Vec3::Zero();     // body angular velocity relative to inertial space
    Vec3 omg_rel_bas = Vec3::Zero(); // ... relative to the Earth (and so to the air mass)
    Mat3 ecef2bas = Mat3::Identity();
    // Local NED → body. Filled only for vehicles whose components asked for the local frame at load
    // (BuildContext::require_local_frame) or when there is wind; identity otherwise.
    Mat3 ned2bas = Mat3::Identity();
    double height = 0.0;             // geometric height of the body reference point above the ellipsoid [m]
    double height_agl = 0.0;         // ... above the ground, vertically [m]
    // The ground plane: its upward unit normal in body axes, and the distance of the body reference point
    // from it along that normal (positive above). A point r_bas is at ground_distance + ground_up_bas·r_bas.
    // Filled with the local frame (see ned2bas).
    Vec3 ground_up_bas = Vec3(0.0, 0.0, -1.0);
    double ground_distance = 0.0;
    const Ground* ground = nullptr;  // never null during an evaluation
    AirState air{};
    double airspeed = 0.0;           // true airspeed [m/s]
    double mach = 0.0;
    double dynamic_pressure = 0.0;   // [Pa]
    const double* signals = nullptr; // every signal, by SignalId
    // By SignalId, whether this evaluation must write the signal: in RK4 stages 2-4 those some component
    // reads; at a step's end those and what the run watches; all of them when an unwatched signal is
    // read (sim/stage_plan.h). A component may skip the work behind an output that is not wanted.
    // Null (a view made by hand) wants everything.
    const std::uint8_t* wanted = nullptr;
    bool want(SignalId id) const { return !wanted || wanted[id] != 0; }
    // RK4 stages 2-4: ComponentIo::held holds what this step's first evaluation put there.
    bool inner_stage = false;
};

// What a component owns in the simulation's arrays, for one evaluation.
struct ComponentIo {
    const double* x = nullptr;  // its continuous states
    double* xdot = nullptr;     // their derivatives, to be written
    TableHint* hints = nullptr; // its table interval hints
    const double* z = nullptr;  // its discrete states, held through the step (see update_discrete)
    double* signals = nullptr;  // the signal array: a component writes only the signals it declared
    // Its held values (BuildContext::add_held): written at a step's first evaluation, read in its
    // stages 2-4 (FlightView::inner_stage).
    double* held = nullptr;
    // False when this evaluation wants none of this component's outputs (FlightView::wanted): it may
    // then skip writing them. Its force and derivatives are always due.
    bool outputs_wanted = true;
};

// Mass, first moment and inertia about the body reference point O, summed over parts (eq. 2.210-2.213).
struct MassSum {
    double mass = 0.0;                        // [kg]
    Vec3 first_moment_bas = Vec3::Zero();     // S = Σ m·r [kg·m]
    Mat3 inertia_o = Mat3::Zero();            // about O, body axes [kg·m²]

    // Adds a point mass (eq. 2.210 with I_0 = 0).
    void add_point(double m, const Vec3& r_bas)
    {
        mass += m;
        first_moment_bas += m * r_bas;
        inertia_o += m * (r_bas.squaredNorm() * Mat3::Identity() - r_bas * r_bas.transpose());
    }
};

struct ForceMoment {
    Vec3 for_bas = Vec3::Zero(); // [N]
    Vec3 mom_bas = Vec3::Zero(); // [N·m] about the body reference point
};

// Which total a component's force adds to (each total is a signal family, e.g. aero/force-x); `none`
// for components that make no force at all (control laws, mass items), whose ForceMoment is not read.
enum class ForceGroup { aerodynamic, other, none };

// The empty defaults of the per-step calls are defined out of line (component.cpp): seen inline, GCC
// guards every call through the base with a test for them.
class Component {
public:
    virtual ~Component() = default;
    virtual void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const = 0;
    // Components that carry mass (point masses, fuel tanks) add it here. It is read at the start of
    // each step, from the states and signals then, so the mass matrix changes at most once a step.
    virtual bool has_mass() const { return false; }
    virtual void add_mass(const double* x, const double* signals, MassSum& sum) const;
    // True when that mass is fixed or set by <inputs> signals alone (not by states): the simulation
    // then sums it again only after an input changes.
    virtual bool mass_from_inputs() const { return false; }

    // Discrete-time parts (filters, integrators and controllers written as data) keep discrete states z.
    // Within a step every evaluation sees z_n; once per step, before the RK4 stages, the simulation asks
    // for z_{n+1} from z_n and the signals at the step's start (t_n), and installs it after the step.
    virtual void update_discrete(double dt, const double* z, double* z_next, const double* signals) const;
    virtual void initial_discrete(double* z) const
    {
        for (std::uint32_t i = 0; i < discrete_count; ++i)
            z[i] = 0.0;
    }

    // True when the component's outputs are a function only of the signals it read at load (through
    // BuildContext::read_signal) and of its discrete states: it reads nothing of the FlightView and has
    // no continuous state. Such a component fed only by inputs and other such components gives the same
    // outputs at every RK4 stage of a step, so it is evaluated once per step (see step_constant).
    virtual bool pure() const { return false; }

    // True for a sampled component (sampling="step" on a control law): evaluated at each step's end (and
    // in any full evaluation) from that state, its outputs held through the next step's RK4 stages, as a
    // flight computer samples and holds. A pure component that is sampled is constant over a step
    // whatever it reads.
    virtual bool sampled() const { return false; }

    // A signal map: outputs from signals, discrete states and table hints alone (control laws, control
    // channels, point masses), with no FlightView, no continuous state and no force. The stage loop calls
    // evaluate_signals for these directly, with no view or force to build and no force to add up.
    virtual bool maps_signals() const { return false; }
    virtual void evaluate_signals(double* signals, const double* z, TableHint* hints) const;

    // Writes the component's continuous states at the start of a run (zero unless overridden).
    virtual void initial_state(double* x) const
    {
        for (std::uint32_t i = 0; i < state_count; ++i)
            x[i] = 0.0;
    }

    const std::string& name() const { return name_; }
    const std::string& kind() const { return kind_; }
    ForceGroup group() const { return group_; }

    // Offsets into the simulation's arrays, set by the builder.
    std::uint32_t state_offset = 0, state_count = 0;
    std::uint32_t hint_offset = 0, hint_count = 0;
    std::uint32_t discrete_offset = 0, discrete_count = 0;
    std::uint32_t held_offset = 0, held_count = 0;
    SignalId output_offset = 0, output_count = 0; // the signals it declared, consecutive
    bool step_constant = false; // pure() and sampled, or every signal it reads is constant over a step
    // Runs in RK4 stages 2-4: not step-constant, and with a force, a state or an output that a component
    // running there reads (sim/stage_plan.h).
    bool in_stages = false;

protected:
    Component(std::string kind, std::string name, ForceGroup group)
        : name_(std::move(name)), kind_(std::move(kind)), group_(group)
    {
    }

private:
    std::string name_;
    std::string kind_;
    ForceGroup group_;
};

// The base of the signal maps (Component::maps_signals): no force, and an evaluate that is
// evaluate_signals.
class SignalMap : public Component {
public:
    // Out of line for the reason Component's defaults are.
    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const final;
    bool maps_signals() const final { return true; }

protected:
    SignalMap(std::string kind, std::string name) : Component(std::move(kind), std::move(name), ForceGroup::none) {}
};

} // namespace kestrel
