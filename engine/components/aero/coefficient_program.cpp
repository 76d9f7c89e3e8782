#include "components/aero/coefficient_program.h"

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

bool CoefficientProgram::Terms::empty() const
{
    for (double c : constant_)
        if (c != 0.0)
            return false;
    return ops_.empty() && linear_.empty() && general_.empty();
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

    // Per axis: its search and its unmultiplied tables, then each multiplier's tables behind a factor
    // step that skips them (with a search of their own when no unmultiplied table found the point).
    std::vector<bool> placed(found.size(), false);
    for (std::size_t a = 0; a < axes.size(); ++a) {
        const auto& x = tables.t1[axes[a].table].x();
        Op locate;
        locate.kind = Op::Kind::locate;
        locate.hint = axes[a].hint;
        locate.intervals = static_cast<std::uint32_t>(x.size() - 1);
        locate.table = axes[a].table;
        locate.var = axes[a].var;
        locate.data = x.data();
        const auto lerp = [&](const Found& t, Op::Kind kind) {
            Op op;
            op.kind = kind;
            op.out = t.out;
            op.data = tables.t1[t.table].y().data();
            ops_.push_back(op);
        };
        bool located = false;
        for (std::size_t j = 0; j < found.size(); ++j) {
            if (found[j].axis != a || found[j].multiplied)
                continue;
            if (!located)
                ops_.push_back(locate);
            located = true;
            lerp(found[j], Op::Kind::lerp);
            placed[j] = true;
        }
        for (std::size_t j = 0; j < found.size(); ++j) {
            if (placed[j] || found[j].axis != a)
                continue;
            const std::size_t factor_at = ops_.size();
            Op factor;
            factor.kind = Op::Kind::factor;
            factor.var = found[j].factor;
            ops_.push_back(factor);
            if (!located)
                ops_.push_back(locate);
            for (std::size_t k = j; k < found.size(); ++k) {
                if (placed[k] || found[k].axis != a || !same_variable(found[k].factor, found[j].factor))
                    continue;
                lerp(found[k], Op::Kind::lerp_times_factor);
                placed[k] = true;
            }
            ops_[factor_at].skip = static_cast<std::uint32_t>(ops_.size() - factor_at - 1);
        }
    }
}

} // namespace kestrel
