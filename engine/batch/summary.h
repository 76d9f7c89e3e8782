// The batch summary CSV (schemas/batch.md, "The summary"): one row per flight, and the merge of shards.
#pragma once

#include "batch/batch_run.h"

#include <filesystem>
#include <string>
#include <vector>

namespace kestrel {

// The header: index, script, the parameters, status, steps, time [s], the summary values, compare, detail.
std::string summary_header(const BatchSpec& spec);

// The rows of every finished flight of `result`, in index order, each ending in a line break.
std::string summary_rows(const BatchSpec& spec, const BatchResult& result);

// What a shard's folder records beside its summary so that a merge can check the shards belong
// together and cover the batch: the batch's fingerprint, its flight count, K and N, complete or not.
struct ShardRecord {
    std::string fingerprint;
    std::uint64_t flights = 0, k = 1, n = 1;
    bool complete = false;
};
std::string fingerprint_batch(const BatchSpec& spec);
void write_shard_record(const std::filesystem::path& folder, const ShardRecord& r);

// Joins the summaries of shard folders into one summary, equal byte for byte to the unsharded batch's.
// Throws std::runtime_error naming the folder for shards of different batches, a missing, repeated or
// incomplete shard (with the command to run it again), or a damaged summary.
std::string merge_shards(const std::vector<std::filesystem::path>& folders);

} // namespace kestrel
