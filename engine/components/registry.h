// The registry of component factories, keyed by XML element name. It is an object, not a global:
// register_builtin_components() fills one, and an embedding program may add its own kinds to its own.
#pragma once

#include "components/component.h"
#include "dynamics/mass_properties.h"
#include "signals/signal_catalog.h"
#include "xml/document.h"

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kestrel {

// A shaft's own rotating parts (BuildContext::add_shaft): what turns at the shaft's speed ω.
struct ShaftSpec {
    std::string prefix;             // of its state and signals, e.g. "propulsion/crankshaft/"
    double inertia = 0.0;           // about its axis [kg·m²]
    Vec3 spin_bas = Vec3::UnitX();  // unit vector along which its angular momentum points for ω > 0
};
// How a component's axle turns with a shaft (BuildContext::attach_shaft): at gear_ratio·ω, with its
// own inertia spinning along spin_bas (the shaft's own direction when not given).
struct ShaftAttachment {
    double gear_ratio = 1.0;
    double inertia = 0.0;
    std::optional<Vec3> spin_bas;
    // An engine drives the shaft; a rotor needs one that does (a helicopter's drivetrain with no engine
    // is refused at load). Anything else (a propeller, a load, a governor) is neither.
    enum class Role { other, engine, rotor } role = Role::other;
};

// What a factory declares while it builds its component. The loader derives everything else (where
// each array slice lies, what is constant over a step, what runs in RK4 stages 2-4) from these.
class BuildContext {
public:
    // `airframe`: the aircraft's <mass>, read before its components (for limits such as limit_step).
    BuildContext(SignalCatalog& signals, const MassProperties& airframe) : signals_(signals), airframe_(airframe) {}

    // A signal the component writes each evaluation; errors are reported at `where`.
    SignalId add_output(const XmlNode& where, const std::string& name, const Dimension& dim, std::string description);
    // A signal the component reads, the only way for a component to have a SignalId: it must already
    // exist (core signals, the aircraft's inputs, or the outputs of components declared above this one).
    // Reading a derived signal (attitude, climb rate, calibrated airspeed, …) makes the simulation compute
    // it (and those computed with it) at every evaluation for this vehicle.
    SignalId read_signal(const XmlNode& where, const std::string& name);
    // What a read signal is (its dimension, whether an input, …), and whether a name exists at all.
    const SignalInfo& info(SignalId id) const { return signals_.info(id); }
    // (A name's info gives no SignalId: reads go through read_signal, so the loader sees every one.)
    const SignalInfo* existing(const std::string& name) const
    {
        const auto id = signals_.find(name);
        return id ? &signals_.info(*id) : nullptr;
    }
    // True if `id` keeps its value through the RK4 stages of every step: an input, or an output of a
    // component above this one that the loader found constant over a step. For the step cache.
    bool step_constant(SignalId id) const { return id < step_constant_.size() && step_constant_[id]; }

    // Continuous states (named for health messages and scripts), table hints, discrete states (named for
    // save files) and the step cache (Component::fill_cache). A component reaches its own through
    // ComponentIo, which starts at its first.
    struct StateInfo {
        std::string name; // e.g. "propulsion/crankshaft/speed"; a script may set it in <initial><state>
        Dimension dim;
    };
    void add_states(const std::vector<StateInfo>& states);
    void add_hints(std::uint32_t count) { hints_ += count; }
    void add_discrete_states(const std::vector<std::string>& names);
    void add_cache(std::uint32_t count) { cache_ += count; }

    // A shaft: one speed state, PREFIX + "speed", integrated from the torques of every component attached
    // to it (I·dω/dt = Σ g_i·Q_i, I = I_shaft + Σ g_i²·I_i), with their angular momentum's reaction on
    // the airframe; its outputs PREFIX + "acceleration" and "moment-l|m|n" (that reaction) are written
    // by the simulation. `where` names it in errors.
    void add_shaft(const XmlNode& where, const std::string& name, const ShaftSpec& spec);
    // Attaches the component's axle to the shaft called `shaft` (declared above); its ComponentIo::shafts
    // gets one link per call, in order.
    void attach_shaft(const XmlNode& where, const std::string& shaft, const ShaftAttachment& attachment);

    // Asks for FlightView::ned2bas to be filled at every evaluation (landing gear needs the ground's normal).
    void require_local_frame() { local_frame_ = true; }

    // A limit the run is checked against: the largest step [s] at which the component's equations stay
    // stable under RK4 (a stiff contact sets one), and why. The vehicle keeps the smallest; a script
    // whose step exceeds it is warned at its <run>.
    void limit_step(double max_step, std::string why);
    // The rigid body's <mass> alone (no point masses or fuel: the lightest the aircraft can be).
    const MassProperties& airframe() const { return airframe_; }

    // The loader's record of the declarations.
    struct Shaft {
        std::string name;
        std::uint32_t state = 0; // among the component states
        double inertia = 0.0;    // I_shaft + Σ g_i²·I_i
        Vec3 spin_bas = Vec3::UnitX(); // the shaft's own spin direction
        Vec3 spin_moment_bas = Vec3::Zero(); // Σ g_i·I_i·s_i (with the shaft's own): h = ω·this
        std::vector<std::pair<std::uint32_t, double>> links; // (link index, gear ratio)
        bool has_engine = false;
        std::string rotor; // the first rotor attached, as errors name it ("" if none)
        SignalId out_acceleration = 0, out_moment[3] = {0, 0, 0};
    };
    std::uint32_t state_count() const { return static_cast<std::uint32_t>(states_.size()); }
    std::uint32_t hint_count() const { return hints_; }
    std::uint32_t discrete_count() const { return static_cast<std::uint32_t>(discrete_names_.size()); }
    std::uint32_t cache_count() const { return cache_; }
    std::uint32_t link_count() const { return links_; }
    std::uint32_t shaft_count() const { return static_cast<std::uint32_t>(shafts_.size()); }
    const std::vector<StateInfo>& states() const { return states_; }
    const std::vector<std::string>& discrete_names() const { return discrete_names_; }
    const std::vector<Shaft>& shafts() const { return shafts_; }
    const std::vector<SignalId>& reads() const { return reads_; } // every read, in order
    const std::vector<SignalId>& derived_reads() const { return derived_reads_; }
    bool local_frame_required() const { return local_frame_; }
    double max_step() const { return max_step_; }
    const std::string& max_step_reason() const { return max_step_reason_; }

private:
    // What is constant over a step is the loader's finding (model/vehicle.cpp), never a component's.
    friend struct VehicleLoader;
    void mark_step_constant(SignalId id, bool constant)
    {
        if (id >= step_constant_.size())
            step_constant_.resize(id + 1, false);
        step_constant_[id] = constant;
    }

    SignalCatalog& signals_;
    const MassProperties& airframe_;
    double max_step_ = std::numeric_limits<double>::infinity();
    std::string max_step_reason_;
    std::vector<StateInfo> states_;
    std::vector<std::string> discrete_names_;
    std::vector<Shaft> shafts_;
    std::uint32_t hints_ = 0, cache_ = 0, links_ = 0;
    std::vector<bool> step_constant_; // by SignalId
    bool local_frame_ = false;
    std::vector<SignalId> derived_reads_;
    std::vector<SignalId> reads_;
};

using ComponentFactory = std::function<std::unique_ptr<Component>(const XmlNode&, BuildContext&)>;

class Registry {
public:
    void add(const std::string& element, ComponentFactory factory, std::string summary);
    const ComponentFactory* find(const std::string& element) const;
    std::vector<std::string> names() const;
    const std::string& summary(const std::string& element) const;

private:
    struct Entry {
        ComponentFactory factory;
        std::string summary;
    };
    std::map<std::string, Entry> entries_;
};

// Fills `registry` with every component kind the engine ships.
void register_builtin_components(Registry& registry);

} // namespace kestrel
