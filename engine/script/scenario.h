// A scripted flight as loaded from a script file: the vehicle, the world, the initial state, the
// events and the outputs, every signal already resolved to its slot.
#pragma once

#include "sim/environment.h"
#include "sim/initial_conditions.h"
#include "sim/vehicle.h"
#include "xml/units.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace kestrel {

struct OutputColumn {
    SignalId signal = 0;
    Unit unit;          // the unit written
    std::string header; // the column's name in the CSV
};

struct OutputSpec {
    std::string file;            // relative to the run's output folder
    std::uint64_t every_steps = 1;
    std::vector<OutputColumn> columns;
    int line = 0;
};

struct EventAction {
    enum class Kind { set, ramp } kind = Kind::set;
    SignalId signal = 0;
    double value = 0.0;    // SI; the target of a ramp
    double duration = 0.0; // ramp
};

struct EventSpec {
    std::string name;
    double time = 0.0;
    std::vector<EventAction> actions;
};

struct Scenario {
    std::filesystem::path file;
    std::string name;
    std::shared_ptr<const Vehicle> vehicle;
    Environment environment;
    InitialConditions initial;
    double start_time = 0.0;
    double step = 0.01;
    std::uint64_t step_count = 0; // steps from start to end
    std::vector<EventSpec> events; // in time order
    std::vector<OutputSpec> outputs;
    std::vector<std::string> notes; // resolved paths and other facts the run log shows
    double end_time() const { return start_time + static_cast<double>(step_count) * step; }
};

class Registry;

// Loads a script and the aircraft it names. Throws LoadError for any bad input.
Scenario load_scenario(const std::filesystem::path& path, const Registry& registry);
Scenario load_scenario(const std::filesystem::path& path);

} // namespace kestrel
