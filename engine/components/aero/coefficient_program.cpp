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
    return axes_.empty() && linear_.empty() && general_.empty();
}

CoefficientProgram::Terms::Terms(const Coefficient (&coefficients)[6], const CoefficientTables& tables)
{
    // The 1-D tables as found, before they are grouped: axis (variable and breakpoints), then multiplier.
    struct Found {
        std::uint32_t axis;
        bool multiplied;
        CoefficientVariable factor;
        std::uint32_t table;
        std::uint8_t out;
    };
    std::vector<Found> found;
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
                std::uint32_t axis = 0;
                while (axis < axes_.size() &&
                       !(same_variable(axes_[axis].var, t.vars[0]) && tables.t1[axes_[axis].table].x() == x))
                    ++axis;
                if (axis == axes_.size())
                    axes_.push_back({t.vars[0], t.table, t.hint, x.data(), static_cast<std::uint32_t>(x.size() - 1)});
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
    std::vector<bool> placed(found.size(), false);
    for (std::uint32_t a = 0; a < axes_.size(); ++a) {
        axes_[a].first_group = static_cast<std::uint32_t>(groups_.size());
        for (std::size_t j = 0; j < found.size(); ++j) {
            if (placed[j] || found[j].axis != a)
                continue;
            // j opens a group: it and every later table of this axis with the same multiplier.
            Group g{found[j].multiplied, found[j].factor, static_cast<std::uint32_t>(outs_.size()), 0, 0};
            std::vector<const double*> y;
            for (std::size_t k = j; k < found.size(); ++k) {
                if (placed[k] || found[k].axis != a || found[k].multiplied != g.multiplied ||
                    (g.multiplied && !same_variable(found[k].factor, g.factor)))
                    continue;
                placed[k] = true;
                outs_.push_back(found[k].out);
                y.push_back(tables.t1[found[k].table].y().data());
            }
            g.end = static_cast<std::uint32_t>(outs_.size());
            g.values = static_cast<std::uint32_t>(values_.size());
            for (std::uint32_t b = 0; b <= axes_[a].intervals; ++b)
                for (const double* column : y)
                    values_.push_back(column[b]);
            groups_.push_back(g);
        }
        axes_[a].end_group = static_cast<std::uint32_t>(groups_.size());
    }
}

} // namespace kestrel
