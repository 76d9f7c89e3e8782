// Flies a Scenario: fires its events at their times, writes its outputs at their rates, and reports.
#pragma once

#include "script/scenario.h"
#include "sim/simulation.h"

#include <atomic>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace kestrel {

struct Checkpoint;

// Signals followed over a whole run, every step from the start: their extremes, in SI.
struct RunWatch {
    std::vector<SignalId> signals;
    std::vector<double> min, max; // filled by the run, one per signal (NaN once a value was NaN)
};

struct RunOptions {
    // Write a checkpoint at the first step whose time reaches save_at (before its events) and fly on.
    std::optional<double> save_at;
    std::filesystem::path save_file;
    // Go on from this checkpoint (see script/checkpoint.h) instead of starting.
    const Checkpoint* resume = nullptr;
    // Set by another thread (a Ctrl-C handler) to stop the run at its next step, as interrupted.
    const std::atomic<bool>* interrupt = nullptr;
    RunWatch* watch = nullptr;
    // Called every 1024 steps with the simulated time and the end time [s] (a progress line).
    std::function<void(double time, double end_time)> progress;
};

// How a run ended.
enum class RunEnd {
    completed,   // to its end time, or by <end when> or an <end> action
    limit_ended, // an aircraft limit ended the flight (<limits action="end">): complete outputs
    non_finite,  // a state went non-finite
    failed,      // a trim that did not converge, <limits action="fail">, a checkpoint not reached
    interrupted, // RunOptions::interrupt was set
};

struct RunResult {
    bool ok = false;
    RunEnd end = RunEnd::failed;
    std::string failure;               // why the run stopped early
    double simulated_time = 0.0;       // [s]
    std::uint64_t steps = 0;
    double wall_seconds = 0.0;
    std::vector<std::filesystem::path> outputs; // written (complete) files, or partial ones on failure
    std::filesystem::path checkpoint;           // written, when one was asked for
    std::string limit;                          // the first aircraft limit exceeded, in words ("" if none)
};

// Runs `scenario`, writing its outputs under `out_dir`, and logs events to `log` (may be null).
// `sim` is reset here; after the call it holds the final state. The run holds `out_dir`'s lock
// (io/output_lock.h) throughout: simulations flown side by side, in threads or processes, each need a
// folder of their own, and a second run into a held folder throws std::runtime_error at once. So does
// an output that would go through a symbolic link below `out_dir` or overwrite the script or aircraft.
RunResult run_scenario(const Scenario& scenario, Simulation& sim, const std::filesystem::path& out_dir,
                       std::ostream* log, const RunOptions& options = {});

// The same with a simulation of its own.
RunResult run_scenario(const Scenario& scenario, const std::filesystem::path& out_dir, std::ostream* log,
                       const RunOptions& options = {});

} // namespace kestrel
