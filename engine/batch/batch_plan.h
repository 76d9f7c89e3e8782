// The flights of a batch, each a pure function of its index: which script, which parameter values, which
// edits. Shards are contiguous slices of the indices; the vehicles are shared through a cache.
#pragma once

#include "batch/batch_spec.h"
#include "script/scenario.h"

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace kestrel {

class Registry;

struct PlannedFlight {
    std::uint64_t index = 0;
    const BatchGroup* group = nullptr;
    std::vector<std::string> parameters; // one per BatchSpec::parameter_columns(); "" where not set
    std::vector<XmlEdit> script_edits, aircraft_edits;
    std::string reference;               // the reference file to compare with ("" for none)
};

// Flight `index` (0 ≤ index < spec.count()). A sweep's grid runs its first parameter slowest; a
// dispersion's draw of parameter p in its k-th flight is Random(seed, k, p).
PlannedFlight plan_flight(const BatchSpec& spec, std::uint64_t index);

// The K-th of N contiguous slices of [0, count): [first, end). Every index is in exactly one slice.
struct Shard {
    std::uint64_t k = 1, n = 1;
    std::uint64_t first(std::uint64_t count) const;
    std::uint64_t end(std::uint64_t count) const;
};

// Vehicles shared by the flights that fly the same aircraft file with the same edits. Thread-safe.
// `keep` holds each vehicle for the whole batch (a sweep: each distinct vehicle is loaded once); without
// it a vehicle lives while a flight holds it (a dispersion over aircraft values: every flight's own).
class VehicleCache {
public:
    VehicleCache(const Registry& registry, bool keep) : registry_(registry), keep_(keep) {}
    std::shared_ptr<const Vehicle> get(const std::filesystem::path& aircraft, const std::vector<XmlEdit>& edits);
    std::size_t loads() const;

private:
    const Registry& registry_;
    bool keep_;
    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<const Vehicle>> kept_;
    std::map<std::string, std::weak_ptr<const Vehicle>> shared_;
    std::size_t loads_ = 0;
};

// Whether the batch's distinct vehicles are few enough to keep all of them.
bool keep_vehicles(const BatchSpec& spec);

// Loads a planned flight's scenario. Throws LoadError.
Scenario load_flight(const PlannedFlight& flight, const Registry& registry, VehicleCache& vehicles);

// The checks made before any flight starts: the first flight of every group loads, the summary's
// signals exist with the dimension of their units, the compared output exists, and every reference
// file is there. Throws LoadError located in the batch file.
void check_batch(const BatchSpec& spec, const Registry& registry, VehicleCache& vehicles, const Shard& shard);

// The summary signal ids of `spec.values` in `vehicle`; throws LoadError at the value's element.
std::vector<SignalId> summary_signals(const BatchSpec& spec, const Vehicle& vehicle);

} // namespace kestrel
