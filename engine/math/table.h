// Linear interpolation tables in 1, 2 and 3 dimensions, clamped at the ends (no extrapolation).
// A table is immutable after construction and shared read-only by many simulations on many
// threads, so the caller keeps the lookup hint (last interval index), one per axis per use site.
// Lookups never allocate. A NaN input returns NaN and leaves the hints unchanged.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace kestrel {

// Index of the interval found by the previous lookup; any value is safe (it is clamped), 0 is a
// good start. Nearby queries then cost one or two comparisons instead of a binary search.
using TableHint = std::uint32_t;

// Breakpoints must be finite and strictly increasing, at least one (one breakpoint makes the axis
// constant), and values finite; otherwise constructors throw std::invalid_argument naming the
// offending index and values.
class Table1D {
public:
    Table1D(std::vector<double> x, std::vector<double> y);

    double operator()(double x, TableHint& hint) const noexcept;

    const std::vector<double>& x() const noexcept { return x_; }
    const std::vector<double>& y() const noexcept { return y_; }
    std::size_t size() const noexcept { return x_.size(); }

private:
    std::vector<double> x_, y_;
};

// values are row-major: x.size() rows, y.size() columns, value(i, j) = values[i * y.size() + j].
class Table2D {
public:
    Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values_row_major);
    // One inner vector per x breakpoint; a row of the wrong length is reported by its index.
    static Table2D from_rows(std::vector<double> x, std::vector<double> y,
                             const std::vector<std::vector<double>>& rows);

    double operator()(double x, double y, TableHint& hint_x, TableHint& hint_y) const noexcept;

    const std::vector<double>& x() const noexcept { return x_; }
    const std::vector<double>& y() const noexcept { return y_; }
    const std::vector<double>& values() const noexcept { return v_; }
    double at(std::size_t i, std::size_t j) const noexcept { return v_[i * y_.size() + j]; }

private:
    std::vector<double> x_, y_, v_;
};

// values ordered [i][j][k], k fastest: value(i, j, k) = values[(i * y.size() + j) * z.size() + k].
class Table3D {
public:
    Table3D(std::vector<double> x, std::vector<double> y, std::vector<double> z,
            std::vector<double> values);

    double operator()(double x, double y, double z, TableHint& hint_x, TableHint& hint_y,
                      TableHint& hint_z) const noexcept;

    const std::vector<double>& x() const noexcept { return x_; }
    const std::vector<double>& y() const noexcept { return y_; }
    const std::vector<double>& z() const noexcept { return z_; }
    const std::vector<double>& values() const noexcept { return v_; }
    double at(std::size_t i, std::size_t j, std::size_t k) const noexcept
    {
        return v_[(i * y_.size() + j) * z_.size() + k];
    }

private:
    std::vector<double> x_, y_, z_, v_;
};

} // namespace kestrel
