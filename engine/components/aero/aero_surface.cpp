#include "components/aero/aero_surface.h"

#include "xml/table_reader.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace kestrel {

bool CoefficientSet::damps(int rate_axis) const
{
    for (const auto& coefficient : c)
        for (const auto& t : coefficient.terms)
            if (t.kind == CoefficientTerm::Kind::damping && t.rate_axis == rate_axis)
                return true;
    return false;
}

CoefficientSet read_coefficient_set(const XmlNode& node, BuildContext& ctx, CoefficientTables& tables,
                                    std::uint32_t& next_hint, unsigned allowed, const char* why_not)
{
    CoefficientSet set;
    for (int i = 0; i < 6; ++i) {
        const auto element = node.child(coefficient_element[i]);
        if (!element)
            continue;
        if (!(allowed & (1u << i)))
            element->fail(std::string("<") + coefficient_element[i] + "> is not allowed here: " + why_not);
        set.c[i] = read_coefficient(*element, ctx, tables, next_hint);
    }
    set.program = CoefficientProgram(set.c, tables);
    return set;
}

void CoefficientSet::hold_constant_terms(BuildContext& ctx, const CoefficientTables& tables)
{
    program = CoefficientProgram(c, tables, step_constant_in(ctx));
    ctx.add_cache(program.cache_count());
}

void GroundEffect::read(const XmlNode& parent, BuildContext& ctx, std::uint32_t& next_hint)
{
    const auto node = parent.child("ground_effect");
    if (!node)
        return;
    auto read_factor = [&](const char* name) -> std::optional<Table1D> {
        const auto factor = node->child(name);
        if (!factor)
            return std::nullopt;
        const XmlNode table = factor->required_child("table");
        auto loaded = read_table(
            table,
            [](const XmlNode& axis, const std::string& of) {
                if (of != "height_agl")
                    axis.fail("a ground-effect table is a function of of=\"height_agl\" only (height of the body "
                              "reference point above the ground), not '" + of + "'");
                return dim::length;
            },
            dim::none);
        auto* t1 = std::get_if<Table1D>(&loaded.table);
        if (!t1)
            table.fail("a ground-effect table has one axis, of=\"height_agl\"");
        for (double v : t1->y())
            if (!(v > 0.0))
                table.required_child("values").fail("a ground-effect factor must be positive");
        return std::move(*t1);
    };
    lift_ = read_factor("lift");
    drag_ = read_factor("drag");
    if (!lift_ && !drag_)
        node->fail("empty <ground_effect>: give a <lift> or a <drag> factor table");
    // Above the last breakpoint of each table both factors are their end values (a missing one is 1).
    for (const auto* table : {&lift_, &drag_})
        if (*table)
            flat_above_ = std::max(flat_above_, (*table)->x().back());
    lift_far_ = lift_ ? lift_->y().back() : 1.0;
    drag_far_ = drag_ ? drag_->y().back() : 1.0;
    hint_ = next_hint;
    next_hint += 2;
    ctx.add_hints(2);
}

void Compressibility::read(const XmlNode& parent)
{
    const auto node = parent.child("compressibility");
    if (!node)
        return;
    on_ = true;
    if (node->attribute("max_mach")) {
        max_mach_ = node->attribute_quantity("max_mach", dim::none);
        if (!(max_mach_ > 0.0 && max_mach_ < 1.0))
            node->fail("max_mach must lie between 0 and 1 (the Prandtl–Glauert factor is infinite at M = 1)");
    }
}

void require_damping_lengths(const XmlNode& node, const CoefficientSet& set, double span, double chord,
                             const char* span_name, const char* chord_name)
{
    for (int i = 0; i < 6; ++i)
        for (const auto& t : set.c[i].terms) {
            if (t.kind != CoefficientTerm::Kind::damping)
                continue;
            const bool q = t.rate_axis == 1;
            if (!((q ? chord : span) > 0.0))
                node.child(coefficient_element[i])
                    ->fail(std::string("<damping rate=\"") + "pqr"[t.rate_axis] + "\"> needs a positive <" +
                           (q ? chord_name : span_name) + "> here (it multiplies " + "pqr"[t.rate_axis] + "·" +
                           (q ? "c" : "b") + "/2V)");
        }
}

void LoadSignals::declare(const XmlNode& node, BuildContext& ctx, const std::string& prefix)
{
    for (int i = 0; i < 3; ++i) {
        force[i] = ctx.add_output(node, prefix + "force-" + "xyz"[i], dim::force, "this component's force, body axes");
        moment[i] = ctx.add_output(node, prefix + "moment-" + "lmn"[i], dim::moment,
                                   "this component's moment about the body reference point, body axes");
    }
}

} // namespace kestrel
