// Fewer points for a long series, so that a page stays small and its spikes stay visible.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace kestrel {

struct PlotPoint {
    double x, y;
};

// The finite points of (x[i], y[i]) as runs broken at every non-finite x or y (a gap in the curve).
// Within a run, the points that fall in one of `columns` equal slices of [x_lo, x_hi] (a pixel
// column) are reduced to the slice's lowest and highest point, in their order, and each run keeps
// its first and last point: at most 2 * columns + 2 points per run, however many rows there are,
// and a one-sample spike keeps its height. x and y have the same length.
std::vector<std::vector<PlotPoint>> decimate(std::span<const double> x, std::span<const double> y, double x_lo,
                                             double x_hi, int columns);

} // namespace kestrel
