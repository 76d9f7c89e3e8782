// The coefficients of one aerodynamic surface compiled at load for evaluation (section 2.5): constants
// folded, each kind of term in a flat list of its own (no switch per term), and the 1-D tables grouped
// by axis and multiplier. A wing's drag, lift and pitching-moment tables are all of α on the same
// breakpoints: one interval search serves them. A group whose multiplier is zero (the flap tables,
// flaps up) adds nothing and costs neither search nor read. It gives what summing each Coefficient's
// terms gives, but for the order of the additions.
//
// Terms that are functions of step-constant signals alone (control deflections set by inputs or by
// sampled control laws: BuildContext::step_constant) are held: summed once a step into the component's
// step cache (Component::fill_cache) and added from there at every stage, where they cannot have
// changed. The sums are those of the same terms added afresh, to the bit.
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

    // The step cache the program needs: six sums, or none when no term is held.
    std::uint32_t cache_count() const { return has_held_ ? 6 : 0; }

    // Sums the held terms into cache[0..5] from the signals alone: the flow angles, Mach number and
    // rates are NaN here, so a held term that read one would show at once.
    void fill_cache(const double* signals, const CoefficientTables& tables, TableHint* hints, double* cache) const;

    // Adds each coefficient to out[i]: the held sums from `cache` (as fill_cache left it), the rest afresh.
    void add_to(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints, const double* cache,
                double out[6]) const
    {
        if (has_held_)
            for (int i = 0; i < 6; ++i)
                out[i] += cache[i];
        varying_.add_to(in, tables, hints, out);
    }
    // The same with the held sums found afresh (a program evaluated on its own).
    void add_to(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints, double out[6]) const
    {
        double cache[6] = {};
        if (has_held_)
            held_.add_to(in, tables, hints, cache);
        add_to(in, tables, hints, cache, out);
    }

private:
    // The 1-D tables in groups: those of one axis (a variable and breakpoints) with one multiplier or
    // none, each group a search of the axis (unless an unmultiplied group of the axis, run first, found the
    // point already) and the interpolation of its tables there. A group whose multiplier is zero is
    // skipped whole. Breakpoints and values are read through pointers into the tables' own arrays, which
    // stay put when CoefficientTables grows (its vectors move their Table1Ds) and which it never copies.
    struct Group {
        bool multiplied = false, locate = true;
        CoefficientVariable factor, var; // the multiplier; the axis variable
        std::uint32_t hint = 0;          // the axis's hint
        std::uint32_t intervals = 0;     // its breakpoints less one
        std::uint32_t table = 0;         // a table on these breakpoints, for its own search
        const double* x = nullptr;       // the breakpoints
        std::uint32_t first = 0, end = 0; // its tables in lerps_
    };
    struct Lerp {
        const double* y = nullptr; // the table's values
        std::uint8_t out = 0;      // the coefficient it adds to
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
            Table1D::Point p{0, 0, 0.0};
            for (const Group& g : groups_) {
                // An unmultiplied group's factor is 1, and v·1 is v to the bit.
                const double f = g.multiplied ? g.factor.value(in) : 1.0;
                if (f == 0.0)
                    continue; // adds ±0, which leaves the sums as they are
                if (g.locate) {
                    const double q = g.var.value(in);
                    TableHint& hint = hints[g.hint];
                    const TableHint i = hint;
                    const double* x = g.x;
                    // Table1D::locate's fast path on the breakpoints themselves; its own search otherwise.
                    p = i < g.intervals && q >= x[i] && q < x[i + 1]
                            ? Table1D::Point{i, i + 1, (q - x[i]) / (x[i + 1] - x[i])}
                            : tables.t1[g.table].locate_slow(q, hint);
                }
                for (const Lerp* l = lerps_.data() + g.first, *end = lerps_.data() + g.end; l < end; ++l)
                    out[l->out] += (l->y[p.lo] + p.t * (l->y[p.hi] - l->y[p.lo])) * f; // Table1D::at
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
        std::vector<Group> groups_;
        std::vector<Lerp> lerps_;
        std::vector<Linear> linear_;
        std::vector<General> general_;
    };

    Terms varying_, held_;
    bool has_held_ = false;
};

} // namespace kestrel
