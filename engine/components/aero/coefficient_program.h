// The coefficients of one aerodynamic surface compiled at load for evaluation (section 2.5): constants
// folded, each kind of term in a flat list of its own (no switch per term), and one interval search
// per table axis that several tables share: a wing's drag, lift and pitching-moment tables are all of
// α on the same breakpoints. It gives what summing each Coefficient's terms gives, but for the order of
// the additions; a term whose multiplier is zero (flaps up) adds nothing and costs no search.
#pragma once

#include "components/aero/coefficient.h"

#include <array>
#include <cstdint>
#include <vector>

namespace kestrel {

class CoefficientProgram {
public:
    CoefficientProgram() = default;
    // From up to six coefficients: coefficient i adds to out[i]. The tables are those the terms index.
    CoefficientProgram(const Coefficient (&coefficients)[6], const CoefficientTables& tables);

    void add_to(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints, double out[6]) const
    {
        for (int i = 0; i < 6; ++i)
            out[i] += constant_[i];
        std::array<Table1D::Point, max_axes> at;
        std::uint32_t located = 0; // bit a: at[a] holds axis a's point
        for (const Lookup& l : lookups_) {
            const double f = l.multiplied ? l.factor.value(in) : 1.0;
            if (f == 0.0)
                continue; // adds ±0, which leaves the sum as it is
            if (!(located & (1u << l.axis))) {
                const Axis& axis = axes_[l.axis];
                const double q = axis.var.value(in);
                TableHint& hint = hints[axis.hint];
                const TableHint i = hint;
                // Table1D::locate's fast path on the breakpoints themselves; its own search otherwise.
                at[l.axis] = i < axis.intervals && q >= axis.x[i] && q < axis.x[i + 1]
                                 ? Table1D::Point{i, i + 1, (q - axis.x[i]) / (axis.x[i + 1] - axis.x[i])}
                                 : tables.t1[axis.table].locate_slow(q, hint);
                located |= 1u << l.axis;
            }
            const Table1D::Point& p = at[l.axis];
            const double v = l.y[p.lo] + p.t * (l.y[p.hi] - l.y[p.lo]); // Table1D::at
            out[l.out] += l.multiplied ? v * f : v;
        }
        for (const Linear& t : linear_) {
            const double f = t.multiplied ? t.factor.value(in) : 1.0;
            const double v = t.gain * (t.rate_axis >= 0 ? in.rate_hat[t.rate_axis] : t.var.value(in));
            out[t.out] += t.multiplied ? v * f : v;
        }
        for (const General& g : general_)
            out[g.out] += g.terms.evaluate(in, tables, hints);
    }

private:
    static constexpr std::size_t max_axes = 32; // bits of `located`; more axes go to the general terms
    // The breakpoints and values are read through pointers into the tables' own arrays, which stay put
    // when CoefficientTables grows (its vectors move their Table1Ds) and which it never copies.
    struct Axis {
        CoefficientVariable var;
        std::uint32_t table = 0, hint = 0; // the first table on these breakpoints, and its hint
        const double* x = nullptr;         // its breakpoints
        std::uint32_t intervals = 0;       // their count less one
    };
    struct Lookup { // a 1-D table
        std::uint32_t axis = 0;
        const double* y = nullptr; // its values
        std::uint8_t out = 0;
        bool multiplied = false;
        CoefficientVariable factor;
    };
    struct Linear { // gain × variable: a derivative, or a damping term when rate_axis >= 0
        double gain = 0.0;
        CoefficientVariable var;
        std::int8_t rate_axis = -1;
        std::uint8_t out = 0;
        bool multiplied = false;
        CoefficientVariable factor;
    };
    struct General { // 2-D and 3-D tables, as the coefficient sums them
        Coefficient terms;
        std::uint8_t out = 0;
    };
    double constant_[6] = {};
    std::vector<Axis> axes_;
    std::vector<Lookup> lookups_;
    std::vector<Linear> linear_;
    std::vector<General> general_;
};

} // namespace kestrel
