// A vehicle as loaded from XML: immutable, shared read-only by any number of simulations.
#pragma once

#include "dynamics/mass_properties.h"
#include "components/registry.h"
#include "signals/core_signals.h"
#include "model/limits.h"
#include "signals/signal_catalog.h"
#include "xml/xml_edit.h"

#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace kestrel {

// Where one component's slices of the simulation's arrays lie, and how the schedule treats it: all
// found by the loader from the component's declarations (BuildContext), none of it the component's.
struct ComponentLayout {
    std::uint32_t state_offset = 0, state_count = 0; // among the component states
    std::uint32_t hint_offset = 0, hint_count = 0;
    std::uint32_t discrete_offset = 0, discrete_count = 0;
    std::uint32_t cache_offset = 0, cache_count = 0;
    std::uint32_t link_offset = 0, link_count = 0;   // shaft links
    std::uint32_t shaft_count = 0;                   // shafts it declared: states the simulation integrates
    SignalId output_offset = 0, output_count = 0;    // the signals it declared, consecutive
    // A signal map that is sampled or reads only step-constant signals: evaluated at step ends only.
    bool step_constant = false;
    // Runs in RK4 stages 2-4: not step-constant, and with loads, a state of its own (not a shaft's,
    // which the simulation integrates), a shaft link or an output that a component running there
    // reads (model/stage_plan.h).
    bool in_stages = false;
};

class Vehicle {
public:
    std::string name;
    std::filesystem::path file;
    MassProperties mass;
    SignalCatalog signals;
    CoreSignals core{};
    std::vector<std::unique_ptr<Component>> components;
    std::vector<ComponentLayout> layout; // one per component, in the same order
    std::vector<BuildContext::Shaft> shafts;
    // The largest stable step its components state (BuildContext::limit_step), and why; infinite if none.
    double max_step = std::numeric_limits<double>::infinity();
    std::string max_step_reason;
    Limits limits; // <limits>: structure points, never-exceed speed, load factors
    std::vector<BuildContext::StateInfo> component_state_info; // in state-vector order after the rigid body
    std::uint32_t component_states = 0;
    std::uint32_t component_hints = 0;
    std::uint32_t component_cache = 0; // BuildContext::add_cache
    std::uint32_t component_links = 0; // BuildContext::attach_shaft
    std::vector<std::string> discrete_names; // discrete states, in order
    std::vector<std::size_t> discrete_components; // the indices of those with discrete states, in order
    bool needs_local_frame = false; // some component reads FlightView::ned2bas
    bool variable_mass = false;     // some component adds mass
    bool derived_in_stage = false;  // some component reads a derived signal: compute it every evaluation
    std::uint32_t derived_stage_groups = 0; // the groups of those signals (sim/derived_signals.h)
    std::uint32_t derived_inner_groups = 0; // those of the signals read by components in RK4 stages 2-4
    // By SignalId: 1 for the signals some component reads, and all ones.
    std::vector<std::uint8_t> read_by_components, every_signal;
    // 1 for the signals read by the components that run in RK4 stages 2-4 (ComponentLayout::in_stages).
    std::vector<std::uint8_t> read_in_stages;
};

// True if `flags` (by SignalId) is set for any of the component's outputs.
inline bool any_output(const ComponentLayout& c, const std::vector<std::uint8_t>& flags)
{
    for (SignalId id = c.output_offset; id < c.output_offset + c.output_count; ++id)
        if (flags[id])
            return true;
    return false;
}

// The index among the vehicle's component states of the state called `name`; fails at `where`, listing
// the states, when there is none.
std::size_t component_state_index(const Vehicle& vehicle, const XmlNode& where, const std::string& name);

// Loads an aircraft file. Throws LoadError naming file, line and element for any bad input.
std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path, const Registry& registry);

// The same with the built-in components.
std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path);

// The same with value edits applied to the file first (xml/xml_edit.h: a batch's aircraft sweep).
std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path, const Registry& registry,
                                            const std::vector<XmlEdit>& edits);

// The same from XML text in memory (tests, embedding programs): errors and Vehicle::file name
// `display_name` (e.g. "inline.xml") where they would name the file. An aircraft names no other file
// today; one that did would resolve it against the current directory (XmlDocument::from_text).
std::shared_ptr<const Vehicle> load_vehicle_text(const std::string& xml, const std::string& display_name,
                                                 const Registry& registry);

class Diagnostics;
// The same, going on after an error (kestrel validate, xml/diagnostics.h): every error goes to
// `diagnostics`, none is thrown. The vehicle holds what loaded, to resolve a script's names against and
// never to fly; it is null when the file cannot be read as an aircraft at all.
std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path, const Registry& registry,
                                            Diagnostics& diagnostics);
std::shared_ptr<const Vehicle> load_vehicle_text(const std::string& xml, const std::string& display_name,
                                                 const Registry& registry, Diagnostics& diagnostics);

} // namespace kestrel
