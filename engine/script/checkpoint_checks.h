// The cross-checks of a checkpoint's records against each other and against the script: the time,
// the step counts, the event states and the outputs written so far must be those of one run of it at
// one step. The records' checksums find accidental damage; these find a record that is whole but is
// not the run's (a hand edit, a file put together from two checkpoints).
#pragma once

#include "io/record_io.h"
#include "script/checkpoint.h"

#include <vector>

namespace kestrel {

// Where each record checked was read, so that an error names its line, and the values of the records
// whose flags Checkpoint holds as bools.
struct CheckpointLines {
    int script = 0, time = 0, iteration = 0, events = 0, motions = 0, limit = 0, output_rows = 0;
    std::vector<int> outputs; // each run.output record's first line
    std::vector<double> events_read, motions_read;
};

// Throws LoadError at the line of the record that does not agree with the others or with `s`.
void cross_check(const RecordReader& in, const CheckpointLines& lines, const Checkpoint& c, const Scenario& s);

} // namespace kestrel
