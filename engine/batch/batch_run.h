// Flies a batch's flights (or one shard of them) on N threads: each flight loads, flies into a folder
// of its own, is compared with its reference, and gives one outcome. A failing flight never stops the
// others; an interrupt stops the flights in progress and starts no more.
#pragma once

#include "batch/batch_plan.h"

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace kestrel {

enum class FlightStatus { ok, load_error, non_finite, limit_exceeded, compare_failed, run_failed, interrupted };
const char* status_name(FlightStatus s);

struct FlightOutcome {
    bool finished = false; // flown to an outcome (any status); false for a flight never started
    FlightStatus status = FlightStatus::run_failed;
    std::uint64_t steps = 0;
    double time = 0.0;          // [s] simulated
    std::vector<double> values; // the summary values, each in its unit (none for a flight not flown)
    std::string compare;        // "pass", "fail" or "" (no reference)
    std::string detail;         // why it failed, in one line
};

struct BatchProgress {
    std::uint64_t done = 0, failed = 0, total = 0;
    double elapsed = 0.0; // [s] wall
};

struct BatchOptions {
    unsigned threads = 0; // 0: every core
    Shard shard;
    std::filesystem::path out; // flights go to out/flights/NNNN/
    const std::atomic<bool>* interrupt = nullptr;
    // Called on the calling thread about ten times a second while flights fly, and once at the end.
    std::function<void(const BatchProgress&)> progress;
};

struct BatchResult {
    std::uint64_t first = 0;            // the index of flights[0]
    std::vector<FlightOutcome> flights; // one per index of the shard
    bool interrupted = false;
    std::size_t vehicle_loads = 0;
    std::uint64_t steps = 0;
    double wall_seconds = 0.0;
};

// The folder of flight `index` of a batch of `count` flights, relative to the batch's output folder:
// "flights/0042" (at least four digits, as many as the largest index needs).
std::filesystem::path flight_folder(std::uint64_t index, std::uint64_t count);

// Runs the shard's flights. check_batch must have passed.
BatchResult run_batch(const BatchSpec& spec, const Registry& registry, VehicleCache& vehicles, const BatchOptions& options);

} // namespace kestrel
