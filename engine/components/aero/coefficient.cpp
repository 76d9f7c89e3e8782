#include "components/aero/coefficient.h"

#include "xml/table_reader.h"

namespace kestrel {
namespace {

Dimension inverse(const Dimension& d)
{
    Dimension r;
    r.length = static_cast<std::int8_t>(-d.length);
    r.mass = static_cast<std::int8_t>(-d.mass);
    r.time = static_cast<std::int8_t>(-d.time);
    r.temperature = static_cast<std::int8_t>(-d.temperature);
    r.angle = static_cast<std::int8_t>(-d.angle);
    return r;
}

CoefficientVariable read_variable(const XmlNode& where, const std::string& of, BuildContext& ctx,
                                  Dimension& dim)
{
    CoefficientVariable v;
    if (of == "alpha") {
        v.kind = CoefficientVariable::Kind::alpha;
        dim = dim::angle;
    } else if (of == "beta") {
        v.kind = CoefficientVariable::Kind::beta;
        dim = dim::angle;
    } else if (of == "mach") {
        v.kind = CoefficientVariable::Kind::mach;
        dim = dim::none;
    } else {
        v.kind = CoefficientVariable::Kind::signal;
        v.signal = ctx.read_signal(where, of);
        dim = ctx.info(v.signal).dim;
    }
    return v;
}

// The optional multiply="X" of a <table> or <derivative>: sets the term's factor and returns the
// dimension of X (dimensionless when absent).
Dimension read_multiplier(const XmlNode& term, BuildContext& ctx, CoefficientTerm& t)
{
    const auto of = term.attribute("multiply");
    if (!of)
        return dim::none;
    Dimension d;
    t.factor = read_variable(term, *of, ctx, d);
    t.multiplied = true;
    return d;
}

// The unit a gain is read in when none is written: per radian for each angle it multiplies.
const char* default_inverse_unit(const Dimension& d)
{
    if (d == dim::angle)
        return "1/rad";
    if (d == dim::angle * dim::angle)
        return "1/rad2";
    return nullptr;
}

} // namespace

double Coefficient::sum_terms(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints) const
{
    double sum = 0.0;
    for (const auto& t : terms) {
        // A term times zero (flaps up) adds ±0, which leaves the sum as it is (never -0: it starts at +0):
        // skipped, it costs no table lookup.
        const double factor = t.multiplied ? t.factor.value(in) : 1.0;
        if (factor == 0.0)
            continue;
        double v = 0.0;
        switch (t.kind) {
        case CoefficientTerm::Kind::constant: v = t.gain; break;
        case CoefficientTerm::Kind::damping: v = t.gain * in.rate_hat[t.rate_axis]; break;
        case CoefficientTerm::Kind::derivative: v = t.gain * t.vars[0].value(in); break;
        case CoefficientTerm::Kind::table1: v = tables.t1[t.table](t.vars[0].value(in), hints[t.hint]); break;
        case CoefficientTerm::Kind::table2:
            v = tables.t2[t.table](t.vars[0].value(in), t.vars[1].value(in), hints[t.hint], hints[t.hint + 1]);
            break;
        case CoefficientTerm::Kind::table3:
            v = tables.t3[t.table](t.vars[0].value(in), t.vars[1].value(in), t.vars[2].value(in), hints[t.hint],
                                   hints[t.hint + 1], hints[t.hint + 2]);
            break;
        }
        sum += t.multiplied ? v * factor : v;
    }
    return sum;
}

bool Coefficient::uses(CoefficientVariable::Kind kind) const
{
    for (const auto& t : terms) {
        const int n = t.kind == CoefficientTerm::Kind::derivative ? 1
                      : t.kind == CoefficientTerm::Kind::table1   ? 1
                      : t.kind == CoefficientTerm::Kind::table2   ? 2
                      : t.kind == CoefficientTerm::Kind::table3   ? 3
                                                                  : 0;
        for (int i = 0; i < n; ++i)
            if (t.vars[i].kind == kind)
                return true;
        if (t.multiplied && t.factor.kind == kind)
            return true;
    }
    return false;
}

Coefficient read_coefficient(const XmlNode& node, BuildContext& ctx, CoefficientTables& tables,
                             std::uint32_t& next_hint)
{
    Coefficient c;
    for (const auto& term : node.all_children()) {
        CoefficientTerm t;
        const std::string kind(term.name());
        if (kind == "constant") {
            t.kind = CoefficientTerm::Kind::constant;
            t.gain = term.quantity(dim::none);
        } else if (kind == "damping") {
            t.kind = CoefficientTerm::Kind::damping;
            const auto rate = term.choice_attribute("rate", {"p", "q", "r"}, nullptr);
            t.rate_axis = static_cast<std::uint8_t>(rate == "p" ? 0 : rate == "q" ? 1 : 2);
            t.gain = term.quantity(inverse(dim::angle), "1/rad");
        } else if (kind == "derivative") {
            t.kind = CoefficientTerm::Kind::derivative;
            Dimension d;
            t.vars[0] = read_variable(term, term.required_attribute("of"), ctx, d);
            const Dimension per = d * read_multiplier(term, ctx, t);
            t.gain = term.quantity(inverse(per), default_inverse_unit(per));
        } else if (kind == "table") {
            // Values of a multiplied table are per unit of the multiplier (e.g. dC_L/dδ per radian).
            const Dimension per = read_multiplier(term, ctx, t);
            std::vector<CoefficientVariable> vars;
            auto loaded = read_table(
                term,
                [&](const XmlNode& axis, const std::string& of) {
                    Dimension d;
                    vars.push_back(read_variable(axis, of, ctx, d));
                    return d;
                },
                inverse(per), default_inverse_unit(per));
            for (std::size_t i = 0; i < vars.size(); ++i)
                t.vars[i] = vars[i];
            t.hint = next_hint;
            next_hint += static_cast<std::uint32_t>(vars.size());
            ctx.add_hints(static_cast<std::uint32_t>(vars.size()));
            if (auto* t1 = std::get_if<Table1D>(&loaded.table)) {
                t.kind = CoefficientTerm::Kind::table1;
                t.table = static_cast<std::uint32_t>(tables.t1.size());
                tables.t1.push_back(std::move(*t1));
            } else if (auto* t2 = std::get_if<Table2D>(&loaded.table)) {
                t.kind = CoefficientTerm::Kind::table2;
                t.table = static_cast<std::uint32_t>(tables.t2.size());
                tables.t2.push_back(std::move(*t2));
            } else {
                t.kind = CoefficientTerm::Kind::table3;
                t.table = static_cast<std::uint32_t>(tables.t3.size());
                tables.t3.push_back(std::move(std::get<Table3D>(loaded.table)));
            }
        } else {
            term.fail("unknown coefficient term <" + kind +
                      ">; expected one of <constant>, <damping rate=\"p|q|r\">, <derivative of=\"…\">, <table>");
        }
        c.terms.push_back(t);
    }
    if (c.terms.empty())
        node.fail("empty coefficient: give at least one <constant>, <damping>, <derivative> or <table>");
    c.constant_only = true;
    for (const auto& t : c.terms) {
        c.constant_only = c.constant_only && t.kind == CoefficientTerm::Kind::constant;
        c.constant_sum += t.gain; // the order sum_terms adds them in
    }
    return c;
}

} // namespace kestrel
