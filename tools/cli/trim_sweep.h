// kestrel trim SCRIPT --sweep NAME=FROM:TO:STEP -o FILE.csv: the script's trim at every point of a
// sweep, each from the last converged point (trim/trim_sweep.h), one CSV row per point
// (schemas/trim.md, "Sweeps").
#pragma once

#include "script/scenario.h"
#include "trim/trim_sweep.h"

#include <filesystem>

// Trims, writes `out` whole at the end and returns the exit code: 0 every point trimmed, 2 a sweep
// this trim cannot take or an `out` that is the script or its aircraft, 3 a point that did not trim
// (every point is written all the same), 1 a file that cannot be written.
int run_trim_sweep(const kestrel::Scenario& scenario, const kestrel::TrimTarget& target,
                   const kestrel::TrimSweep& sweep, const std::filesystem::path& out);
