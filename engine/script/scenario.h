// A scripted flight as loaded from a script file: the vehicle, the world, the initial state, the
// events and the outputs, every signal already resolved to its slot.
#pragma once

#include "script/condition.h"
#include "sim/environment.h"
#include "sim/initial_conditions.h"
#include "trim/trim.h"
#include "model/vehicle.h"
#include "xml/units.h"
#include "xml/xml_edit.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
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
    enum class Kind { set, ramp, approach, increment, notify, trim, end } kind = Kind::set;
    ValueRef target;          // an input signal or a script variable (set, ramp, approach, increment)
    double value = 0.0;       // SI: the value set, a ramp's or an approach's target, the increment
    std::optional<ValueRef> source; // set from="…": the value of this signal or variable when it fires
    double duration = 0.0;    // ramp: its duration; approach: its time constant [s]
    std::string message;      // notify
    std::vector<OutputColumn> shown; // notify: signals printed with the message
    std::optional<TrimTarget> trim;  // trim: from where the aircraft is, the run goes on trimmed
};

struct EventSpec {
    std::string name;
    int line = 0;
    std::optional<double> time;     // fires at the first step whose time reaches it …
    std::optional<Condition> when;  // … or when this becomes true
    bool repeat = false;            // each time the condition becomes true, not only the first
    double delay = 0.0;             // [s] between the trigger and the actions
    std::vector<EventAction> actions;
};

struct VariableSpec {
    std::string name;
    Dimension dim;
    double initial = 0.0; // SI
};

// What a run does when the aircraft exceeds one of its <limits> (a crash, an overspeed, an over-g).
enum class LimitAction {
    end,      // the flight ends there; the outputs are complete; kestrel run exits 4
    fail,     // the run fails; the outputs are kept as .partial.csv; exit 3
    carry_on, // logged, and the flight goes on
};

struct Scenario {
    std::filesystem::path file;
    std::string name;
    std::shared_ptr<const Vehicle> vehicle;
    Environment environment;
    InitialConditions initial;
    std::optional<TrimTarget> trim; // <trim>: the run starts from the trimmed state
    std::uint64_t random_seed = 0;  // <random seed>: mixed into every noise source
    double start_time = 0.0;
    double step = 0.01;
    std::uint64_t step_count = 0; // steps from start to end
    std::vector<VariableSpec> variables;
    std::vector<EventSpec> events;       // in file order
    std::optional<Condition> end_when;   // <end when="…"/>: stops the run, successfully
    LimitAction on_limit = LimitAction::end; // <limits action="…"/>
    std::vector<OutputSpec> outputs;
    std::vector<std::string> notes; // resolved paths and other facts the run log shows
    double end_time() const { return start_time + static_cast<double>(step_count) * step; }
};

class Registry;

// Loads a script and the aircraft it names. Throws LoadError for any bad input.
Scenario load_scenario(const std::filesystem::path& path, const Registry& registry);
Scenario load_scenario(const std::filesystem::path& path);

// How a batch loads one of its flights: value edits to the script and to its aircraft, and where the
// vehicle comes from (flights that fly the same aircraft file with the same edits share one).
struct ScenarioEdits {
    std::vector<XmlEdit> script;
    std::vector<XmlEdit> aircraft;
    // Gives the vehicle of the resolved aircraft file with `aircraft` applied; load_vehicle when empty.
    std::function<std::shared_ptr<const Vehicle>(const std::filesystem::path& aircraft_file)> vehicle;
};
Scenario load_scenario(const std::filesystem::path& path, const Registry& registry, const ScenarioEdits& edits);

class Diagnostics;
// The same, going on after an error (kestrel validate, xml/diagnostics.h): every error, the aircraft's
// too, goes to `diagnostics` and none is thrown. What loaded is returned, to inspect and never to fly.
Scenario load_scenario(const std::filesystem::path& path, const Registry& registry, Diagnostics& diagnostics);

} // namespace kestrel
