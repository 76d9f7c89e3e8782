#include "components/aero/coefficient_program.h"

#include <limits>

namespace kestrel {
namespace {

bool same_variable(const CoefficientVariable& a, const CoefficientVariable& b)
{
    return a.kind == b.kind && (a.kind != CoefficientVariable::Kind::signal || a.signal == b.signal);
}

// True if the term is a function of step-constant signals alone (damping terms read the rates).
bool held_term(const CoefficientTerm& t, const CoefficientProgram::StepConstant& step_constant)
{
    const auto constant = [&](const CoefficientVariable& v) {
        return v.kind == CoefficientVariable::Kind::signal && step_constant(v.signal);
    };
    int vars = 0;
    switch (t.kind) {
    case CoefficientTerm::Kind::constant:
    case CoefficientTerm::Kind::damping: return false;
    case CoefficientTerm::Kind::derivative:
    case CoefficientTerm::Kind::table1: vars = 1; break;
    case CoefficientTerm::Kind::table2: vars = 2; break;
    case CoefficientTerm::Kind::table3: vars = 3; break;
    }
    for (int i = 0; i < vars; ++i)
        if (!constant(t.vars[i]))
            return false;
    return !t.multiplied || constant(t.factor);
}

} // namespace

CoefficientProgram::CoefficientProgram(const Coefficient (&coefficients)[6], const CoefficientTables& tables,
                                       const StepConstant& step_constant)
{
    Coefficient varying[6], held[6];
    for (int i = 0; i < 6; ++i)
        for (const CoefficientTerm& t : coefficients[i].terms)
            (step_constant && held_term(t, step_constant) ? held : varying)[i].terms.push_back(t);
    varying_ = Terms(varying, tables);
    held_ = Terms(held, tables);
    has_held_ = !held_.empty();
}

void CoefficientProgram::fill_cache(const double* signals, const CoefficientTables& tables, TableHint* hints,
                                    double* cache) const
{
    if (!has_held_)
        return;
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    CoefficientInputs in;
    in.alpha = in.beta = in.mach = nan;
    in.rate_hat[0] = in.rate_hat[1] = in.rate_hat[2] = nan;
    in.signals = signals;
    for (int i = 0; i < 6; ++i)
        cache[i] = 0.0;
    held_.add_to(in, tables, hints, cache);
}

bool CoefficientProgram::Terms::empty() const
{
    for (double c : constant_)
        if (c != 0.0)
            return false;
    return groups_.empty() && linear_.empty() && general_.empty();
}

CoefficientProgram::Terms::Terms(const Coefficient (&coefficients)[6], const CoefficientTables& tables)
{
    // The 1-D tables as found, each on an axis: a variable and breakpoints, whose search the first
    // table found on them (and its hint) serves.
    struct Found {
        std::size_t axis;
        bool multiplied;
        CoefficientVariable factor;
        std::uint32_t table;
        std::uint8_t out;
    };
    struct Axis {
        CoefficientVariable var;
        std::uint32_t table, hint;
    };
    std::vector<Found> found;
    std::vector<Axis> axes;
    for (std::uint8_t i = 0; i < 6; ++i) {
        Coefficient general;
        for (const CoefficientTerm& t : coefficients[i].terms) {
            switch (t.kind) {
            case CoefficientTerm::Kind::constant: constant_[i] += t.gain; break;
            case CoefficientTerm::Kind::damping:
                linear_.push_back({t.gain, {}, static_cast<std::int8_t>(t.rate_axis), i, false, {}});
                break;
            case CoefficientTerm::Kind::derivative:
                linear_.push_back({t.gain, t.vars[0], -1, i, t.multiplied, t.factor});
                break;
            case CoefficientTerm::Kind::table1: {
                const auto& x = tables.t1[t.table].x();
                std::size_t axis = 0;
                while (axis < axes.size() &&
                       !(same_variable(axes[axis].var, t.vars[0]) && tables.t1[axes[axis].table].x() == x))
                    ++axis;
                if (axis == axes.size())
                    axes.push_back({t.vars[0], t.table, t.hint});
                found.push_back({axis, t.multiplied, t.factor, t.table, i});
                break;
            }
            case CoefficientTerm::Kind::table2:
            case CoefficientTerm::Kind::table3: general.terms.push_back(t); break;
            }
        }
        if (!general.terms.empty())
            general_.push_back({std::move(general), i});
    }

    // Per axis: its unmultiplied tables, then those of each multiplier, each multiplier's group with a
    // search of its own when no unmultiplied group found the point first.
    std::vector<bool> placed(found.size(), false);
    for (std::size_t a = 0; a < axes.size(); ++a) {
        const auto& x = tables.t1[axes[a].table].x();
        bool located = false;
        for (bool multiplied : {false, true}) {
            for (std::size_t j = 0; j < found.size(); ++j) {
                if (placed[j] || found[j].axis != a || found[j].multiplied != multiplied)
                    continue;
                Group g;
                g.multiplied = multiplied;
                g.locate = !located;
                g.factor = found[j].factor;
                g.var = axes[a].var;
                g.hint = axes[a].hint;
                g.intervals = static_cast<std::uint32_t>(x.size() - 1);
                g.table = axes[a].table;
                g.x = x.data();
                g.first = static_cast<std::uint32_t>(lerps_.size());
                for (std::size_t k = j; k < found.size(); ++k) {
                    if (placed[k] || found[k].axis != a || found[k].multiplied != multiplied ||
                        (multiplied && !same_variable(found[k].factor, found[j].factor)))
                        continue;
                    lerps_.push_back({tables.t1[found[k].table].y().data(), found[k].out});
                    placed[k] = true;
                }
                g.end = static_cast<std::uint32_t>(lerps_.size());
                groups_.push_back(g);
                located = located || !multiplied;
            }
        }
    }
}

} // namespace kestrel
