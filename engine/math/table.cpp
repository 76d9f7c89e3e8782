#include "math/table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kestrel {
namespace {

// Shortest round-trip text, so messages show "0.2" rather than "0.20000000000000001".
std::string num(double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

[[noreturn]] void reject(const std::string& axis, const std::string& message)
{
    throw std::invalid_argument(axis.empty() ? message : axis + " axis: " + message);
}

void check_axis(const std::vector<double>& x, const std::string& axis)
{
    if (x.empty())
        reject(axis, "a table needs at least 1 breakpoint");
    if (x.size() > std::numeric_limits<TableHint>::max())
        reject(axis, "too many breakpoints (" + std::to_string(x.size()) + ")");
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]))
            reject(axis, "breakpoint " + std::to_string(i) + " (" + num(x[i]) + ") is not finite");
        if (i > 0 && !(x[i] > x[i - 1]))
            reject(axis, "breakpoint " + std::to_string(i) + " (" + num(x[i]) +
                             ") is not greater than breakpoint " + std::to_string(i - 1) + " (" +
                             num(x[i - 1]) + ")");
    }
}

void check_values(const std::vector<double>& v, std::size_t expected, const std::string& shape)
{
    if (v.size() != expected)
        throw std::invalid_argument("table has " + std::to_string(v.size()) + " values but needs " +
                                    std::to_string(expected) + " (" + shape + ")");
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            throw std::invalid_argument("value " + std::to_string(i) + " (" + num(v[i]) +
                                        ") is not finite");
}

// Interpolation between entries lo and hi with weight t; lo == hi and t == 0 at a clamped end.
struct Bracket {
    std::size_t lo, hi;
    double t;
};

// How many single steps from the hint before giving up and bisecting.
constexpr int k_max_steps = 3;

// Finds i with x[i] <= q < x[i+1], or clamps. The caller has rejected NaN q.
inline Bracket bracket(const std::vector<double>& xs, double q, TableHint& hint) noexcept
{
    const double* x = xs.data();
    const auto n = static_cast<TableHint>(xs.size());
    if (n == 1 || q <= x[0]) {
        hint = 0;
        return {0, 0, 0.0};
    }
    const TableHint last = n - 1;
    if (q >= x[last]) {
        hint = last - 1;
        return {last, last, 0.0};
    }
    // Now x[0] < q < x[last], so the interval exists and every step below stays in bounds.
    TableHint i = hint < last ? hint : last - 1;
    if (q >= x[i]) {
        for (int s = 0; s < k_max_steps && q >= x[i + 1]; ++s)
            ++i;
        if (q >= x[i + 1])
            i = static_cast<TableHint>(std::upper_bound(x + i + 1, x + last, q) - x - 1);
    } else {
        for (int s = 0; s < k_max_steps && q < x[i]; ++s)
            --i;
        if (q < x[i])
            i = static_cast<TableHint>(std::upper_bound(x + 1, x + i, q) - x - 1);
    }
    hint = i;
    return {i, i + 1, (q - x[i]) / (x[i + 1] - x[i])};
}

using table_detail::lerp;

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

} // namespace

Table1D::Table1D(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y))
{
    check_axis(x_, "");
    check_values(y_, x_.size(), "one per breakpoint");
}

double Table1D::lookup(double x, TableHint& hint) const noexcept
{
    if (std::isnan(x))
        return k_nan;
    const Bracket b = bracket(x_, x, hint);
    return lerp(y_[b.lo], y_[b.hi], b.t);
}

Table1D::Point Table1D::locate_slow(double x, TableHint& hint) const noexcept
{
    if (std::isnan(x))
        return {0, 0, k_nan};
    const Bracket b = bracket(x_, x, hint);
    return {static_cast<TableHint>(b.lo), static_cast<TableHint>(b.hi), b.t};
}

Table2D::Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values)
    : x_(std::move(x)), y_(std::move(y)), v_(std::move(values))
{
    check_axis(x_, "x");
    check_axis(y_, "y");
    check_values(v_, x_.size() * y_.size(),
                 std::to_string(x_.size()) + " x " + std::to_string(y_.size()) + " breakpoints");
}

Table2D Table2D::from_rows(std::vector<double> x, std::vector<double> y,
                           const std::vector<std::vector<double>>& rows)
{
    if (rows.size() != x.size())
        throw std::invalid_argument("table has " + std::to_string(rows.size()) + " rows but " +
                                    std::to_string(x.size()) + " x breakpoints");
    std::vector<double> flat;
    flat.reserve(x.size() * y.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].size() != y.size())
            throw std::invalid_argument("row " + std::to_string(i) + " has " +
                                        std::to_string(rows[i].size()) + " values but there are " +
                                        std::to_string(y.size()) + " y breakpoints");
        flat.insert(flat.end(), rows[i].begin(), rows[i].end());
    }
    return Table2D(std::move(x), std::move(y), std::move(flat));
}

double Table2D::lookup(double x, double y, TableHint& hint_x, TableHint& hint_y) const noexcept
{
    if (std::isnan(x) || std::isnan(y))
        return k_nan;
    const Bracket bx = bracket(x_, x, hint_x);
    const Bracket by = bracket(y_, y, hint_y);
    const double lo = lerp(at(bx.lo, by.lo), at(bx.lo, by.hi), by.t);
    const double hi = lerp(at(bx.hi, by.lo), at(bx.hi, by.hi), by.t);
    return lerp(lo, hi, bx.t);
}

Table3D::Table3D(std::vector<double> x, std::vector<double> y, std::vector<double> z,
                 std::vector<double> values)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)), v_(std::move(values))
{
    check_axis(x_, "x");
    check_axis(y_, "y");
    check_axis(z_, "z");
    check_values(v_, x_.size() * y_.size() * z_.size(),
                 std::to_string(x_.size()) + " x " + std::to_string(y_.size()) + " x " +
                     std::to_string(z_.size()) + " breakpoints");
}

double Table3D::lookup(double x, double y, double z, TableHint& hint_x, TableHint& hint_y,
                       TableHint& hint_z) const noexcept
{
    if (std::isnan(x) || std::isnan(y) || std::isnan(z))
        return k_nan;
    const Bracket bx = bracket(x_, x, hint_x);
    const Bracket by = bracket(y_, y, hint_y);
    const Bracket bz = bracket(z_, z, hint_z);
    const auto plane = [&](std::size_t i) {
        const double lo = lerp(at(i, by.lo, bz.lo), at(i, by.lo, bz.hi), bz.t);
        const double hi = lerp(at(i, by.hi, bz.lo), at(i, by.hi, bz.hi), bz.t);
        return lerp(lo, hi, by.t);
    };
    return lerp(plane(bx.lo), plane(bx.hi), bx.t);
}

} // namespace kestrel
