#include "components/aero/coefficient_program.h"

namespace kestrel {
namespace {

bool same_variable(const CoefficientVariable& a, const CoefficientVariable& b)
{
    return a.kind == b.kind && (a.kind != CoefficientVariable::Kind::signal || a.signal == b.signal);
}

} // namespace

CoefficientProgram::CoefficientProgram(const Coefficient (&coefficients)[6], const CoefficientTables& tables)
{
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
                if (axis == axes_.size()) {
                    if (axes_.size() == max_axes) {
                        general.terms.push_back(t);
                        break;
                    }
                    axes_.push_back(
                        {t.vars[0], t.table, t.hint, x.data(), static_cast<std::uint32_t>(x.size() - 1)});
                }
                lookups_.push_back({axis, tables.t1[t.table].y().data(), i, t.multiplied, t.factor});
                break;
            }
            case CoefficientTerm::Kind::table2:
            case CoefficientTerm::Kind::table3: general.terms.push_back(t); break;
            }
        }
        if (!general.terms.empty())
            general_.push_back({std::move(general), i});
    }
}

} // namespace kestrel
