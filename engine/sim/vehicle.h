// A vehicle as loaded from XML: immutable, shared read-only by any number of simulations.
#pragma once

#include "components/mass/mass_properties.h"
#include "components/registry.h"
#include "sim/core_signals.h"
#include "sim/limits.h"
#include "sim/signal_catalog.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace kestrel {

class Vehicle {
public:
    std::string name;
    std::filesystem::path file;
    MassProperties mass;
    SignalCatalog signals;
    CoreSignals core{};
    std::vector<std::unique_ptr<Component>> components;
    Limits limits; // <limits>: structure points, never-exceed speed, load factors
    std::vector<BuildContext::StateInfo> component_state_info; // in state-vector order after the rigid body
    std::uint32_t component_states = 0;
    std::uint32_t component_hints = 0;
    std::uint32_t component_held = 0; // BuildContext::add_held
    std::vector<std::string> discrete_names; // discrete states, in order
    std::vector<const Component*> discrete_components; // those with discrete states, in order
    bool needs_local_frame = false; // some component reads FlightView::ned2bas
    bool variable_mass = false;     // some component adds mass
    bool derived_in_stage = false;  // some component reads a derived signal: compute it every evaluation
    std::uint32_t derived_stage_groups = 0; // the groups of those signals (sim/derived_signals.h)
    std::uint32_t derived_inner_groups = 0; // those of the signals read by components in RK4 stages 2-4
    // By SignalId: 1 for the signals some component reads (FlightView::wanted in RK4 stages 2-4), and
    // all ones (at a step's first evaluation).
    std::vector<std::uint8_t> read_by_components, every_signal;
    // 1 for the signals read by the components that run in RK4 stages 2-4 (Component::in_stages):
    // FlightView::wanted there.
    std::vector<std::uint8_t> read_in_stages;
};

// True if `flags` (by SignalId) is set for any of the component's outputs.
inline bool any_output(const Component& c, const std::vector<std::uint8_t>& flags)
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

} // namespace kestrel
