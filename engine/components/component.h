// The component contract: everything a component author needs, in eight concepts.
//
//  1. Component     one XML element's model (a wing, a wheel, an engine, a control law), immutable after
//                   load; evaluate() gives its loads, its state derivatives and its outputs.
//  2. BuildContext  what its factory declares at load (components/registry.h): the signals it reads (the
//                   only way to a SignalId) and writes, its states, shafts, table hints, step cache, and
//                   limits the run is checked against (the largest stable step).
//  3. Needs         what an evaluation depends on: the flight (a FlightView is given), or signals alone
//                   (a SignalMap: no view, no continuous state). The loader derives the schedule from
//                   this and the reads: what is constant over a step, what runs in RK4 stages 2-4.
//  4. FlightView    the flight at one evaluation: velocities, frames, air, ground.
//  5. ComponentIo   its own slice of the simulation's arrays: states, derivatives, hints, discrete
//                   states, signals, step cache, shaft links.
//  6. ForceMoment   its force and moment in body axes about the body reference point, added to the
//                   aerodynamic or the other total (Loads).
//  7. MassSum       the mass, first moment and inertia it adds (point masses, fuel).
//  8. Discrete states  z, held through a step and advanced once a step (filters, integrators); a
//                   sampled law is evaluated at step ends and held through the next step's stages.
//
// Everything that changes lives in the simulation's arrays, so one vehicle may be flown by many
// simulations on many threads. Where a component's slices lie is the loader's business (Vehicle::layout).
#pragma once

#include "atmosphere/us1976.h"
#include "dynamics/mass_sum.h"
#include "earth/ground.h"
#include "math/rotation.h"
#include "math/table.h"
#include "signals/signal_catalog.h"

#include <cstdint>
#include <string>

namespace kestrel {

// The flight as a component that needs it sees it at one evaluation (one RK4 stage).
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
};

// A component's link to a shaft (BuildContext::attach_shaft): its own axle's speed, and the torque it
// applies to that axle (positive in the sense of rotation: an engine's drive; a propeller's is negative).
struct ShaftLink {
    double speed = 0.0;  // [rad/s], written by the simulation before the component is evaluated
    double torque = 0.0; // [N·m], written by the component
};

// What a component owns in the simulation's arrays, for one evaluation.
struct ComponentIo {
    const double* x = nullptr;    // its continuous states
    double* xdot = nullptr;       // their derivatives, to be written
    TableHint* hints = nullptr;   // its table interval hints
    const double* z = nullptr;    // its discrete states, held through the step (see update_discrete)
    double* signals = nullptr;    // every signal by SignalId: it reads those it declared, writes its outputs
    const double* cache = nullptr; // its step cache (BuildContext::add_cache), filled by fill_cache
    ShaftLink* shafts = nullptr;  // its shaft links, in the order it attached them
    // False when nothing reads this component's outputs at this evaluation (the schedule knows): it may
    // then skip writing them. Its loads and derivatives are always due.
    bool outputs_wanted = true;
};

struct ForceMoment {
    Vec3 for_bas = Vec3::Zero(); // [N]
    Vec3 mom_bas = Vec3::Zero(); // [N·m] about the body reference point
};

// Which total a component's loads add to (each total is a signal family, e.g. aero/force-x); `none`
// for components that make no force (control laws, mass items, shafts), whose ForceMoment is not read.
enum class Loads { aerodynamic, other, none };

// What an evaluation of the component depends on. `signals`: only the signals it read at load, its
// discrete states and its table hints (a SignalMap; it is given nothing else, so it cannot read more).
// `flight`: the FlightView and its continuous states as well.
enum class Needs { flight, signals };

// The empty defaults are defined out of line (component.cpp): seen inline, GCC guards every call
// through the base with a test for them.
class Component {
public:
    virtual ~Component() = default;
    // Its loads, the derivatives of its states and its outputs at one evaluation.
    virtual void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const = 0;
    // Writes the component's continuous states at the start of a run (they start at zero otherwise).
    virtual void initial_state(double* x) const;

    // The step cache (BuildContext::add_cache): filled once a step, before the step's first evaluation
    // of this component (and any full one), from signals the schedule holds constant over the step
    // (BuildContext::step_constant) and the hints; every evaluation of the step reads it through
    // ComponentIo::cache. What it holds must be what evaluate would compute from those signals at any
    // stage: the suite flies every bundled aircraft with the cache filled at every stage as well
    // (Schedule::unscheduled, model/stage_plan.h) and requires the same output to the bit.
    virtual void fill_cache(const double* signals, TableHint* hints, double* cache) const;

    // Components that carry mass (point masses, fuel tanks) add it here. It is read at the start of
    // each step, from the states and signals then, so the mass matrix changes at most once a step.
    virtual bool has_mass() const { return false; }
    virtual void add_mass(const double* x, const double* signals, MassSum& sum) const;
    // True when that mass is fixed or set by <inputs> signals alone (not by states): the simulation
    // then sums it again only after an input changes.
    virtual bool mass_from_inputs() const { return false; }

    // Discrete-time parts (filters, integrators and controllers written as data) keep discrete states z,
    // zero at the start unless initial_discrete says otherwise. Within a step every evaluation sees z_n;
    // once per step, before the RK4 stages, the simulation asks for z_{n+1} from z_n and the signals at
    // the step's start (t_n), and installs it after the step.
    virtual void update_discrete(double dt, const double* z, double* z_next, const double* signals) const;
    virtual void initial_discrete(double* z) const;
    // True for a sampled component (sampling="step" on a control law): evaluated at each step's end (and
    // in any full evaluation), its outputs held through the next step's RK4 stages, as a flight computer
    // samples and holds. A sampled signal map is constant over a step whatever it reads.
    virtual bool sampled() const { return false; }

    const std::string& name() const { return name_; }
    const std::string& kind() const { return kind_; }
    Loads loads() const { return loads_; }
    Needs needs() const { return needs_; }

protected:
    Component(std::string kind, std::string name, Loads loads)
        : name_(std::move(name)), kind_(std::move(kind)), loads_(loads), needs_(Needs::flight)
    {
    }

private:
    friend class SignalMap; // the one kind that needs signals alone
    struct SignalsAlone {};
    Component(std::string kind, std::string name, SignalsAlone)
        : name_(std::move(name)), kind_(std::move(kind)), loads_(Loads::none), needs_(Needs::signals)
    {
    }

    std::string name_;
    std::string kind_;
    Loads loads_;
    Needs needs_;
};

// The base of the components that need signals alone (Needs::signals): control laws, control channels,
// point masses. No loads, no continuous state, no view of the flight: evaluate_signals is all they have.
class SignalMap : public Component {
public:
    virtual void evaluate_signals(double* signals, const double* z, TableHint* hints) const = 0;
    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const final;

protected:
    SignalMap(std::string kind, std::string name) : Component(std::move(kind), std::move(name), SignalsAlone{}) {}
};

} // namespace kestrel
