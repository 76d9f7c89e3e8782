// A run's CSV outputs before the first row: checked against the inputs and the folder, then opened.
#pragma once

#include "io/csv_writer.h"
#include "script/run_progress.h"
#include "script/scenario.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace kestrel {

// Throws std::runtime_error when an output would be written through a symbolic link below `out_dir`
// or would overwrite the script or its aircraft.
void check_outputs(const Scenario& s, const std::filesystem::path& out_dir);

// One writer per output, its header written, or holding a checkpoint's rows (`resume`).
std::vector<std::unique_ptr<CsvWriter>> open_outputs(const Scenario& s, const std::filesystem::path& out_dir,
                                                     const RunProgress* resume);

} // namespace kestrel
