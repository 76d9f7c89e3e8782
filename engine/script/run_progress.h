// How far a scripted run has got, apart from the simulation itself: what a checkpoint must hold for
// the runner to go on exactly where it was.
#pragma once

#include "script/condition.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace kestrel {

// A ramp or an exponential approach in progress on one target.
struct Motion {
    ValueRef target;
    bool ramp = true;
    double from = 0.0, to = 0.0, start = 0.0, duration = 0.0; // duration: the time constant of an approach
};

struct EventState {
    bool fired = false;    // a once-only event that has fired
    bool was_true = false; // the condition at the previous step (repeating events fire on its rise)
    double pending = std::numeric_limits<double>::quiet_NaN(); // time its delayed actions are due
};

struct RunProgress {
    std::uint64_t iteration = 0;        // the runner's step count at which the run goes on
    std::vector<double> variables;      // script variables, SI
    std::vector<EventState> events;     // one per event, in file order
    std::vector<Motion> motions;
    bool limit_was_exceeded = false;    // an aircraft limit was exceeded at the previous step
    std::vector<std::string> outputs;   // each output file's text so far, header included
    std::vector<std::uint64_t> output_rows;
};

} // namespace kestrel
