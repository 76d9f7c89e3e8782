#include "report/nice_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace kestrel {

namespace {

double nice_step(double raw)
{
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / magnitude;
    const double nice = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0;
    return nice * magnitude;
}

} // namespace

Ticks nice_ticks(double lo, double hi, int target)
{
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = 0.0;
        hi = 1.0;
    }
    if (lo > hi)
        std::swap(lo, hi);
    // A constant column still needs a y range: widen by a tenth of its magnitude (or 1 about zero).
    if (!(hi - lo > 1e-12 * std::max(std::abs(lo), std::abs(hi)))) {
        const double half = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
        lo -= half;
        hi += half;
    }
    // Guards a span too wide for a double (e.g. -1e308 to 1e308).
    const double span = std::isfinite(hi - lo) ? hi - lo : std::numeric_limits<double>::max();
    Ticks t;
    t.step = nice_step(span / std::max(target - 1, 1));
    // A range that ends a round-off past a tick (a run's time column at 30.000000000001 s) ends there.
    t.lo = std::floor(lo / t.step + 1e-9) * t.step;
    t.hi = std::ceil(hi / t.step - 1e-9) * t.step;
    if (!std::isfinite(t.lo) || !std::isfinite(t.hi) || !(t.hi > t.lo)) {
        t.lo = lo;
        t.hi = hi;
        t.step = (hi - lo) / 4.0;
    }
    const int n = static_cast<int>(std::llround((t.hi - t.lo) / t.step));
    for (int i = 0; i <= n && i <= 100; ++i)
        t.values.push_back(t.lo + i * t.step);
    return t;
}

std::string tick_label(double value, double step)
{
    char buf[48];
    if (std::abs(value) < 1e-9 * step)
        value = 0.0;
    const double big = std::max(std::abs(value), step);
    if (big >= 1e7 || step < 1e-5) {
        const int digits = std::clamp(static_cast<int>(std::ceil(std::log10(big / step))) + 1, 1, 15);
        std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    } else {
        const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 10);
        std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    }
    std::string s = buf;
    if (s == "-0")
        s = "0";
    return s;
}

} // namespace kestrel
