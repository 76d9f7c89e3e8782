#include "report/decimate.h"

#include <algorithm>
#include <cmath>

namespace kestrel {

std::vector<std::vector<PlotPoint>> decimate(std::span<const double> x, std::span<const double> y, double x_lo,
                                             double x_hi, int columns)
{
    std::vector<std::vector<PlotPoint>> runs;
    const std::size_t n = std::min(x.size(), y.size());
    const double width = x_hi > x_lo ? x_hi - x_lo : 1.0;
    columns = std::max(columns, 1);
    const auto slice = [&](double xv) {
        return std::clamp(static_cast<long>(std::floor((xv - x_lo) / width * columns)), 0L, long{columns} - 1);
    };
    std::size_t i = 0;
    while (i < n) {
        while (i < n && !(std::isfinite(x[i]) && std::isfinite(y[i])))
            ++i;
        if (i == n)
            break;
        std::vector<std::size_t> keep{i};  // indices, increasing
        std::size_t last = i;
        while (i < n && std::isfinite(x[i]) && std::isfinite(y[i])) {
            // One slice: from i to the first point of another slice (or the end of the run).
            const long s = slice(x[i]);
            std::size_t lo = i, hi = i;
            for (; i < n && std::isfinite(x[i]) && std::isfinite(y[i]) && slice(x[i]) == s; ++i) {
                if (y[i] < y[lo])
                    lo = i;
                if (y[i] > y[hi])
                    hi = i;
                last = i;
            }
            for (const std::size_t k : {std::min(lo, hi), std::max(lo, hi)})
                if (k != keep.back())
                    keep.push_back(k);
        }
        if (last != keep.back())
            keep.push_back(last);
        std::vector<PlotPoint> run;
        run.reserve(keep.size());
        for (const std::size_t k : keep)
            run.push_back({x[k], y[k]});
        runs.push_back(std::move(run));
    }
    return runs;
}

} // namespace kestrel
