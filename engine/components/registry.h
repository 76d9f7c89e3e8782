// The registry of component factories, keyed by XML element name. It is an object, not a global:
// register_builtin_components() fills one, and an embedding program may add its own kinds to its own.
#pragma once

#include "components/component.h"
#include "sim/signal_catalog.h"
#include "xml/document.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kestrel {

// What a factory may declare while it builds its component.
class BuildContext {
public:
    explicit BuildContext(SignalCatalog& signals) : signals_(signals) {}

    // A signal the component writes each evaluation; errors are reported at `where`.
    SignalId add_output(const XmlNode& where, const std::string& name, const Dimension& dim, std::string description);
    // A signal the component reads: it must already exist (core signals, the aircraft's inputs, or the
    // outputs of components declared above this one).
    // Reading a derived signal (attitude, climb rate, calibrated airspeed, …) makes the simulation compute
    // it (and those computed with it) at every evaluation for this vehicle.
    SignalId read_signal(const XmlNode& where, const std::string& name) const;
    const std::vector<SignalId>& derived_reads() const { return derived_reads_; }
    const std::vector<SignalId>& reads() const { return reads_; } // every read, in order
    const SignalCatalog& signals() const { return signals_; }

    // Reserves continuous states (named for health messages) and table hints. A component reaches its
    // own through ComponentIo, which starts at its first; the builder records the offsets.
    struct StateInfo {
        std::string name; // e.g. "propulsion/engine/shaft-speed"; a script may set it in <initial><state>
        Dimension dim;
    };
    std::uint32_t add_states(const std::vector<StateInfo>& states);
    std::uint32_t add_hints(std::uint32_t count);
    // Discrete states (see Component::update_discrete), named for save files and messages.
    std::uint32_t add_discrete_states(const std::vector<std::string>& names);
    std::uint32_t discrete_count() const { return static_cast<std::uint32_t>(discrete_names_.size()); }
    const std::vector<std::string>& discrete_names() const { return discrete_names_; }

    // Values a component computes at each step's first evaluation (and any full one) and reuses in RK4
    // stages 2-4, where what they depend on has not changed (ComponentIo::held): the coefficient terms
    // of step-constant signals alone (CoefficientSet::hold_constant_terms), an engine's lever settings.
    std::uint32_t add_held(std::uint32_t count);
    std::uint32_t held_count() const { return held_; }
    // True if `id` keeps its value through the RK4 stages of every step: an input, or an output of a
    // step-constant component (Component::step_constant) above the one being built. The loader marks them.
    bool step_constant(SignalId id) const { return id < step_constant_.size() && step_constant_[id]; }
    void mark_step_constant(SignalId id, bool constant)
    {
        if (id >= step_constant_.size())
            step_constant_.resize(id + 1, false);
        step_constant_[id] = constant;
    }

    // Asks for FlightView::ned2bas to be filled at every evaluation (landing gear needs the ground's normal).
    void require_local_frame() { local_frame_ = true; }
    bool local_frame_required() const { return local_frame_; }

    std::uint32_t state_count() const { return static_cast<std::uint32_t>(states_.size()); }
    std::uint32_t hint_count() const { return hints_; }
    const std::vector<StateInfo>& states() const { return states_; }

private:
    SignalCatalog& signals_;
    std::vector<StateInfo> states_;
    std::vector<std::string> discrete_names_;
    std::uint32_t hints_ = 0, held_ = 0;
    std::vector<bool> step_constant_; // by SignalId
    bool local_frame_ = false;
    mutable std::vector<SignalId> derived_reads_; // facts found while reading, not part of the context's identity
    mutable std::vector<SignalId> reads_;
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
