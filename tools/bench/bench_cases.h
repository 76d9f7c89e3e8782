// The flights the benchmarks time: a scenario loaded from the repository, started as its script starts it.
#pragma once

#include "script/scenario.h"
#include "sim/simulation.h"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace kestrel::bench {

inline std::filesystem::path source_dir() { return KESTREL_SOURCE_DIR; }

struct BenchCase {
    const char* name;
    const char* script; // relative to the source folder
};

// The NASA sphere of check case 6, the C172 in cruise and the UH-60A in level flight at 100 kt (its script
// is this folder's: the repository has no UH-60 flight script yet).
inline constexpr BenchCase cases[] = {
    {"sphere", "scripts/nasa/atmos_06.xml"},
    {"c172", "scripts/c172/cruise.xml"},
    {"uh60", "tools/bench/uh60_100kt.xml"},
};

inline Scenario load_case(const BenchCase& c) { return load_scenario(source_dir() / c.script); }

// The case's state at its start as its script flies it: trimmed when the script trims, with the inputs
// its events set at the start (the C172 cruise engages its autopilot there). Flights restore it.
inline SimulationSnapshot start_state(const Scenario& s)
{
    Simulation sim(s.vehicle, s.environment, s.step);
    sim.reset(s.initial, s.start_time);
    if (s.trim) {
        const TrimResult r = trim(sim, s.initial, *s.trim, s.start_time);
        if (!r.ok)
            throw std::runtime_error(s.file.string() + ": the trim failed: " + r.message);
        apply_trim(sim, r, s.start_time);
    }
    if (s.random_seed != 0)
        sim.set_input(s.vehicle->core.random_seed, static_cast<double>(s.random_seed));
    for (const auto& e : s.events)
        if (e.time && *e.time <= s.start_time + 0.5 * s.step)
            for (const auto& a : e.actions)
                if (a.kind == EventAction::Kind::set && a.target.kind == ValueRef::Kind::signal)
                    sim.set_input(a.target.index, a.value);
    return sim.snapshot();
}

} // namespace kestrel::bench
