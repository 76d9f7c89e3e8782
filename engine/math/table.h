// Linear interpolation tables in 1, 2 and 3 dimensions, clamped at the ends (no extrapolation).
// A table is immutable after construction and shared read-only by many simulations on many
// threads, so the caller keeps the lookup hint (last interval index), one per axis per use site.
// Lookups never allocate. A NaN input returns NaN and leaves the hints unchanged.
//
// A query inside the hinted interval (nearly every one in a simulation) is interpolated inline in the
// caller; anything else goes to the out-of-line search, which gives the same result to the bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace kestrel {

// Index of the interval found by the previous lookup; any value is safe (it is clamped), 0 is a
// good start. Nearby queries then cost one or two comparisons instead of a binary search.
using TableHint = std::uint32_t;

namespace table_detail {

// x[i] <= q < x[i + 1]: q lies in interval i (never for NaN, nor for a one-breakpoint axis).
inline bool in_interval(const std::vector<double>& x, TableHint i, double q) noexcept
{
    return static_cast<std::size_t>(i) + 1 < x.size() && q >= x[i] && q < x[i + 1];
}

inline double weight(const std::vector<double>& x, TableHint i, double q) noexcept
{
    return (q - x[i]) / (x[i + 1] - x[i]);
}

// Exact at t == 0, which is what breakpoints and clamped ends produce.
inline double lerp(double a, double b, double t) noexcept { return a + t * (b - a); }

} // namespace table_detail

// Breakpoints must be finite and strictly increasing, at least one (one breakpoint makes the axis
// constant), and values finite; otherwise constructors throw std::invalid_argument naming the
// offending index and values.
class Table1D {
public:
    Table1D(std::vector<double> x, std::vector<double> y);

    double operator()(double x, TableHint& hint) const noexcept
    {
        using namespace table_detail;
        const TableHint i = hint;
        if (in_interval(x_, i, x))
            return lerp(y_[i], y_[i + 1], weight(x_, i, x));
        return lookup(x, hint);
    }

    // Where x falls: the entries to interpolate between and the weight; operator() is at(locate()), to
    // the bit. Tables on the same breakpoints may share one locate (a NaN x gives a NaN weight).
    struct Point { // trivial, so that an array of them costs nothing until filled
        TableHint lo, hi;
        double t;
    };
    Point locate(double x, TableHint& hint) const noexcept
    {
        using namespace table_detail;
        const TableHint i = hint;
        if (in_interval(x_, i, x))
            return {i, i + 1, weight(x_, i, x)};
        return locate_slow(x, hint);
    }
    double at(const Point& p) const noexcept { return table_detail::lerp(y_[p.lo], y_[p.hi], p.t); }

    const std::vector<double>& x() const noexcept { return x_; }
    const std::vector<double>& y() const noexcept { return y_; }
    std::size_t size() const noexcept { return x_.size(); }

    // locate's search when x is not in the hinted interval (out of line; the same result).
    Point locate_slow(double x, TableHint& hint) const noexcept;

private:
    double lookup(double x, TableHint& hint) const noexcept;

    std::vector<double> x_, y_;
};

// values are row-major: x.size() rows, y.size() columns, value(i, j) = values[i * y.size() + j].
class Table2D {
public:
    Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values_row_major);
    // One inner vector per x breakpoint; a row of the wrong length is reported by its index.
    static Table2D from_rows(std::vector<double> x, std::vector<double> y,
                             const std::vector<std::vector<double>>& rows);

    double operator()(double x, double y, TableHint& hint_x, TableHint& hint_y) const noexcept
    {
        using namespace table_detail;
        const TableHint i = hint_x, j = hint_y;
        if (in_interval(x_, i, x) && in_interval(y_, j, y)) {
            const double ty = weight(y_, j, y);
            const double lo = lerp(at(i, j), at(i, j + 1), ty);
            const double hi = lerp(at(i + 1, j), at(i + 1, j + 1), ty);
            return lerp(lo, hi, weight(x_, i, x));
        }
        return lookup(x, y, hint_x, hint_y);
    }

    const std::vector<double>& x() const noexcept { return x_; }
    const std::vector<double>& y() const noexcept { return y_; }
    const std::vector<double>& values() const noexcept { return v_; }
    double at(std::size_t i, std::size_t j) const noexcept { return v_[i * y_.size() + j]; }

private:
    double lookup(double x, double y, TableHint& hint_x, TableHint& hint_y) const noexcept;

    std::vector<double> x_, y_, v_;
};

// values ordered [i][j][k], k fastest: value(i, j, k) = values[(i * y.size() + j) * z.size() + k].
class Table3D {
public:
    Table3D(std::vector<double> x, std::vector<double> y, std::vector<double> z,
            std::vector<double> values);

    double operator()(double x, double y, double z, TableHint& hint_x, TableHint& hint_y,
                      TableHint& hint_z) const noexcept
    {
        using namespace table_detail;
        const TableHint i = hint_x, j = hint_y, k = hint_z;
        if (in_interval(x_, i, x) && in_interval(y_, j, y) && in_interval(z_, k, z)) {
            const double ty = weight(y_, j, y), tz = weight(z_, k, z);
            const auto plane = [&](std::size_t ii) {
                const double lo = lerp(at(ii, j, k), at(ii, j, k + 1), tz);
                const double hi = lerp(at(ii, j + 1, k), at(ii, j + 1, k + 1), tz);
                return lerp(lo, hi, ty);
            };
            return lerp(plane(i), plane(i + 1), weight(x_, i, x));
        }
        return lookup(x, y, z, hint_x, hint_y, hint_z);
    }

    const std::vector<double>& x() const noexcept { return x_; }
    const std::vector<double>& y() const noexcept { return y_; }
    const std::vector<double>& z() const noexcept { return z_; }
    const std::vector<double>& values() const noexcept { return v_; }
    double at(std::size_t i, std::size_t j, std::size_t k) const noexcept
    {
        return v_[(i * y_.size() + j) * z_.size() + k];
    }

private:
    double lookup(double x, double y, double z, TableHint& hint_x, TableHint& hint_y,
                  TableHint& hint_z) const noexcept;

    std::vector<double> x_, y_, z_, v_;
};

} // namespace kestrel
