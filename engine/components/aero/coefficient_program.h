// The coefficients of one aerodynamic surface compiled at load for evaluation (section 2.5): constants
// folded, each kind of term in a flat list of its own (no switch per term), and the 1-D tables grouped
// by axis and multiplier. A wing's drag, lift and pitching-moment tables are all of α on the same
// breakpoints: one interval search serves them, and their values, interleaved breakpoint by breakpoint,
// are read from two adjacent rows. A group whose multiplier is zero (the flap tables, flaps up) adds
// nothing and costs neither search nor read. It gives what summing each Coefficient's terms gives, but
// for the order of the additions.
//
// Terms that are functions of step-constant signals alone (control deflections set by inputs or by
// sampled control laws: BuildContext::step_constant) are held: summed at a step's first evaluation and
// reused in RK4 stages 2-4, where they cannot have changed. Both evaluations add the same held sums,
// so the stages see the values to the bit.
#pragma once

#include "components/aero/coefficient.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace kestrel {

class CoefficientProgram {
public:
    // True for a signal constant over every step.
    using StepConstant = std::function<bool(SignalId)>;

    CoefficientProgram() = default;
    // From up to six coefficients: coefficient i adds to out[i]. The tables are those the terms index.
    // Without `step_constant` nothing is held.
    CoefficientProgram(const Coefficient (&coefficients)[6], const CoefficientTables& tables,
                       const StepConstant& step_constant = {});

    // The held values the program needs (ComponentIo::held): six sums, or none when no term is held.
    std::uint32_t held_count() const { return has_held_ ? 6 : 0; }

    // Adds each coefficient to out[i]. `held` (held_count() values) is written unless `reuse`, when it
    // holds what the step's first evaluation wrote (FlightView::inner_stage).
    void add_to(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints, double* held,
                bool reuse, double out[6]) const
    {
        if (has_held_) {
            if (!reuse) {
                for (int i = 0; i < 6; ++i)
                    held[i] = 0.0;
                held_.add_to(in, tables, hints, held);
            }
            for (int i = 0; i < 6; ++i)
                out[i] += held[i];
        }
        varying_.add_to(in, tables, hints, out);
    }
    // The same with the held sums found afresh (a program evaluated on its own).
    void add_to(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints, double out[6]) const
    {
        double held[6];
        add_to(in, tables, hints, held, false, out);
    }

private:
    // The breakpoints are read through a pointer into the table's own array, which stays put when
    // CoefficientTables grows (its vectors move their Table1Ds) and which it never copies.
    struct Axis {
        CoefficientVariable var;
        std::uint32_t table = 0, hint = 0; // the first table on these breakpoints, and its hint
        const double* x = nullptr;         // its breakpoints
        std::uint32_t intervals = 0;       // their count less one
        std::uint32_t first_group = 0, end_group = 0; // its groups in groups_
    };
    // The 1-D tables of one axis with one multiplier (or none): their values in values_ from `values`,
    // breakpoint by breakpoint (n = end - first of them per breakpoint), and the coefficient each adds to
    // in outs_[first, end).
    struct Group {
        bool multiplied = false;
        CoefficientVariable factor;
        std::uint32_t first = 0, end = 0, values = 0;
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

    // One set of compiled terms: the held ones, or the others.
    class Terms {
    public:
        Terms() = default;
        Terms(const Coefficient (&coefficients)[6], const CoefficientTables& tables);
        bool empty() const;
        void add_to(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints,
                    double out[6]) const
        {
            for (int i = 0; i < 6; ++i)
                out[i] += constant_[i];
            for (const Axis& axis : axes_) {
                Table1D::Point p{0, 0, 0.0};
                bool located = false;
                for (std::uint32_t g = axis.first_group; g < axis.end_group; ++g) {
                    const Group& group = groups_[g];
                    // An unmultiplied group's factor is 1, and v·1 is v to the bit.
                    const double f = group.multiplied ? group.factor.value(in) : 1.0;
                    if (f == 0.0)
                        continue; // adds ±0, which leaves the sums as they are
                    if (!located) {
                        const double q = axis.var.value(in);
                        TableHint& hint = hints[axis.hint];
                        const TableHint i = hint;
                        // Table1D::locate's fast path on the breakpoints themselves; its own search otherwise.
                        p = i < axis.intervals && q >= axis.x[i] && q < axis.x[i + 1]
                                ? Table1D::Point{i, i + 1, (q - axis.x[i]) / (axis.x[i + 1] - axis.x[i])}
                                : tables.t1[axis.table].locate_slow(q, hint);
                        located = true;
                    }
                    const std::uint32_t n = group.end - group.first;
                    const double* lo = values_.data() + group.values + p.lo * n;
                    const double* hi = values_.data() + group.values + p.hi * n;
                    for (std::uint32_t k = 0; k < n; ++k) {
                        const double v = lo[k] + p.t * (hi[k] - lo[k]); // Table1D::at
                        out[outs_[group.first + k]] += v * f;
                    }
                }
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
        double constant_[6] = {};
        std::vector<Axis> axes_;
        std::vector<Group> groups_;
        std::vector<std::uint8_t> outs_;
        std::vector<double> values_;
        std::vector<Linear> linear_;
        std::vector<General> general_;
    };

    Terms varying_, held_;
    bool has_held_ = false;
};

} // namespace kestrel
