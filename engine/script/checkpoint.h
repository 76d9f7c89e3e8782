// Checkpoints of scripted runs (kestrel run --save-at T FILE, --resume FILE): the simulation's
// snapshot and the runner's progress in one text file of records (io/record_io.h). A fingerprint of the
// script and aircraft files and of the vehicle's layout makes a resume with anything else an error, as
// the run could not then be the one that was saved; each record's CRC-32 finds accidental damage and
// cross-checks of the records against each other find records that are whole but not of one run.
#pragma once

#include "script/run_progress.h"
#include "script/scenario.h"
#include "sim/simulation.h"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace kestrel {

struct Checkpoint {
    std::filesystem::path script; // the script it was saved from (written absolute)
    double time = 0.0;            // simulated time it was saved at [s]
    std::uint64_t fingerprint = 0;
    SimulationSnapshot sim;
    RunProgress run;
};

// FNV-1a over the script and aircraft texts and the vehicle's signal and state names.
std::uint64_t scenario_fingerprint(const Scenario& s);

// Written as FILE.partial and renamed, so a checkpoint file is complete or absent. The script's path
// is written absolute (against the working folder), so a resume from any folder finds it.
// Throws std::runtime_error when the file cannot be written.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c);

// The script a checkpoint file names (its first records only). Throws LoadError, also when that
// script is not there.
std::filesystem::path checkpoint_script(const std::filesystem::path& file);

// Reads the whole checkpoint for `s`, flown by simulations like `sim`. Throws LoadError naming the
// file, line and record that is wrong: damaged (a checksum), of another format version, of another
// script (the fingerprint), or not consistent with itself or the script (time, steps, events, outputs).
Checkpoint read_checkpoint(const std::filesystem::path& file, const Scenario& s, const Simulation& sim);
// The same, from text already open; `name` stands for the file in messages (the fuzz target's entry).
Checkpoint read_checkpoint(std::istream& text, const std::string& name, const Scenario& s, const Simulation& sim);

// What a checkpoint written to `file` during the run of `s` into `out_dir` would overwrite: "the
// script …", "the aircraft …", "the output …" (or its partial file), "a folder"; empty if nothing.
// Paths are compared as files, through symlinks, "..", and hard links.
std::string checkpoint_overwrites(const std::filesystem::path& file, const Scenario& s,
                                  const std::filesystem::path& out_dir);

} // namespace kestrel
