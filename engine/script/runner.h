// Flies a Scenario: fires its events at their times, writes its outputs at their rates, and reports.
#pragma once

#include "script/scenario.h"
#include "sim/simulation.h"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace kestrel {

struct Checkpoint;

struct RunOptions {
    // Write a checkpoint at the first step whose time reaches save_at (before its events) and fly on.
    std::optional<double> save_at;
    std::filesystem::path save_file;
    // Go on from this checkpoint (see script/checkpoint.h) instead of starting.
    const Checkpoint* resume = nullptr;
};

struct RunResult {
    bool ok = false;
    std::string failure;               // why the run stopped early
    double simulated_time = 0.0;       // [s]
    std::uint64_t steps = 0;
    double wall_seconds = 0.0;
    std::vector<std::filesystem::path> outputs; // written (complete) files, or partial ones on failure
    std::filesystem::path checkpoint;           // written, when one was asked for
    std::string limit;                          // the first aircraft limit exceeded, in words ("" if none)
};

// Runs `scenario`, writing its outputs under `out_dir`, and logs events to `log` (may be null).
// `sim` is reset here; after the call it holds the final state.
RunResult run_scenario(const Scenario& scenario, Simulation& sim, const std::filesystem::path& out_dir,
                       std::ostream* log, const RunOptions& options = {});

// The same with a simulation of its own.
RunResult run_scenario(const Scenario& scenario, const std::filesystem::path& out_dir, std::ostream* log,
                       const RunOptions& options = {});

} // namespace kestrel
