#include "components/aero/aero_surface.h"

#include "xml/table_reader.h"

#include <algorithm>
#include <cmath>

namespace kestrel {

bool CoefficientSet::damps(int rate_axis) const
{
    for (const auto& coefficient : c)
        for (const auto& t : coefficient.terms)
            if (t.kind == CoefficientTerm::Kind::damping && t.rate_axis == rate_axis)
                return true;
    return false;
}

void CoefficientSet::add_to(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints,
                            double out[6]) const
{
    for (int i = 0; i < 6; ++i)
        if (!c[i].empty())
            out[i] += c[i].evaluate(in, tables, hints);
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
    return set;
}

LocalFlow local_flow(const FlightView& flight, const Vec3& r_bas)
{
    LocalFlow f;
    // Eq. 2.50: the air-relative velocity of the point; the air mass does not rotate with the body.
    f.vel_bas = flight.vel_air_bas + flight.omg_rel_bas.cross(r_bas);
    f.angles = air_angles(f.vel_bas);
    f.alpha = angle_of_attack(f.angles);
    f.beta = sideslip_angle(f.angles);
    f.qbar = 0.5 * flight.air.density * f.angles.airspeed * f.angles.airspeed;
    f.mach = f.angles.airspeed / flight.air.speed_of_sound;
    return f;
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
    hint_ = next_hint;
    next_hint += 2;
    ctx.add_hints(2);
}

void GroundEffect::factors(double height_agl, TableHint* hints, double& lift, double& drag) const
{
    lift = lift_ ? (*lift_)(height_agl, hints[hint_]) : 1.0;
    drag = drag_ ? (*drag_)(height_agl, hints[hint_ + 1]) : 1.0;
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

double Compressibility::drag_factor(double mach) const
{
    if (!on_)
        return 1.0;
    const double m = std::min(std::abs(mach), max_mach_);
    return 1.0 / std::sqrt(1.0 - m * m);
}

ForceMoment surface_loads(const LocalFlow& flow, const Vec3& r_ac_bas, double area, double length, const double coef[6])
{
    ForceMoment fm;
    const double q_s = flow.qbar * area;
    // Eq. 2.53-2.55 along the aerodynamic axes, eq. 2.59 into body axes.
    fm.for_bas = aero_to_body(flow.angles, q_s * Vec3(coef[c_drag], coef[c_side], coef[c_lift]));
    // Eq. 2.56-2.58 about body axes at the aerodynamic centre, then the arm of the force (eq. 2.60).
    fm.mom_bas = q_s * length * Vec3(coef[c_roll], coef[c_pitch], coef[c_yaw]) + r_ac_bas.cross(fm.for_bas);
    return fm;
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
