// The flights the benchmarks time: a scenario loaded from the repository, started at its initial state.
#pragma once

#include "script/scenario.h"
#include "sim/simulation.h"

#include <filesystem>
#include <string>

namespace kestrel::bench {

inline std::filesystem::path source_dir() { return KESTREL_SOURCE_DIR; }

struct BenchCase {
    const char* name;
    const char* script; // relative to the source folder
};

// The NASA sphere of check case 6 and the C172 in cruise.
inline constexpr BenchCase cases[] = {
    {"sphere", "scripts/nasa/atmos_06.xml"},
    {"c172", "scripts/c172/cruise.xml"},
};

inline Scenario load_case(const BenchCase& c) { return load_scenario(source_dir() / c.script); }

} // namespace kestrel::bench
