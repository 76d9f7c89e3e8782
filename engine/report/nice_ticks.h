// Axis ranges and ticks at round numbers (1, 2 or 5 times a power of ten).
#pragma once

#include <string>
#include <vector>

namespace kestrel {

struct Ticks {
    double lo = 0.0, hi = 1.0;  // the axis range: the data range widened to whole steps
    double step = 0.2;
    std::vector<double> values;  // lo, lo + step, ..., hi
};

// Ticks for data in [lo, hi], about `target` of them. A range of zero width (a constant column) is
// widened around its value; non-finite bounds (no finite data) give [0, 1].
Ticks nice_ticks(double lo, double hi, int target = 6);

// A tick value as a label: as many decimals as the step needs ("0.25", "1500", "-3"), scientific
// ("1.5e+07") for very large or small magnitudes; a tick at round-off from zero is "0".
std::string tick_label(double value, double step);

} // namespace kestrel
