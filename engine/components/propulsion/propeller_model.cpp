#include "components/propulsion/propeller_model.h"

#include "xml/table_reader.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace kestrel {
namespace {

// <thrust_coefficient> or <power_coefficient>: breakpoints of advance_ratio, then optionally of pitch.
PropellerCoefficient read_coefficient(const XmlNode& node, bool& two_d)
{
    PropellerCoefficient c;
    if (node.attribute("factor")) {
        c.factor = node.attribute_quantity("factor", dim::none);
        if (!std::isfinite(c.factor))
            node.fail("attribute 'factor' must be finite");
    }
    int axis_index = 0;
    auto loaded = read_table(
        node,
        [&](const XmlNode& axis, const std::string& of) {
            const char* expected = axis_index++ == 0 ? "advance_ratio" : "pitch";
            if (of != expected)
                axis.fail("breakpoint axis " + std::to_string(axis_index) + " of a propeller coefficient must be of=\"" +
                          expected + "\" (J first, then the blade pitch), not '" + of + "'");
            return axis_index == 1 ? dim::none : dim::angle;
        },
        dim::none);
    if (std::holds_alternative<Table3D>(loaded.table))
        node.fail("a propeller coefficient is a table of advance_ratio and at most pitch");
    two_d = std::holds_alternative<Table2D>(loaded.table);
    if (two_d)
        c.table = std::move(std::get<Table2D>(loaded.table));
    else
        c.table = std::move(std::get<Table1D>(loaded.table));
    return c;
}

} // namespace

PropellerPoint evaluate_propeller(const PropellerModel& m, double density, double n, double v_axial,
                                  TableHint* hints)
{
    PropellerPoint out;
    n = std::max(n, 0.0);
    const double d = m.diameter;
    out.advance_ratio = v_axial / (std::max(n, PropellerModel::min_rps) * d); // eq. 2.221
    if (m.shared_advance_axis) {
        // One search of J for both tables (the same breakpoints): what each table's own gives.
        const auto& ct = std::get<Table1D>(m.thrust_coefficient.table);
        const Table1D::Point p = ct.locate(out.advance_ratio, hints[0]);
        out.ct = m.thrust_coefficient.factor * ct.at(p);
        out.cp = m.power_coefficient.factor * std::get<Table1D>(m.power_coefficient.table).at(p);
    } else {
        out.ct = m.thrust_coefficient(out.advance_ratio, m.pitch, hints);
        out.cp = m.power_coefficient(out.advance_ratio, m.pitch, hints + 2);
    }
    const double d2 = d * d, d4 = d2 * d2;
    const double rho_n2 = density * n * n;
    out.thrust = rho_n2 * d4 * out.ct;                                   // eq. 2.219
    out.torque = rho_n2 * d4 * d * out.cp / (2.0 * std::numbers::pi);    // eq. 2.220 with 2.222
    out.power = 2.0 * std::numbers::pi * n * out.torque;
    out.efficiency = (out.ct > 0.0 && out.cp > 0.0 && out.advance_ratio > 0.0)
                         ? out.advance_ratio * out.ct / out.cp
                         : 0.0;
    return out;
}

PropellerModel read_propeller(const XmlNode& node)
{
    PropellerModel m;
    const auto diameter = node.required_child("diameter");
    m.diameter = diameter.quantity(dim::length);
    if (!(m.diameter > 0.0))
        diameter.fail("<diameter> must be positive");
    if (auto p = node.child("position"))
        m.position_bas = p->vector3(dim::length);
    if (auto a = node.child("direction")) {
        const Vec3 v = a->vector3(dim::none);
        if (!(v.norm() > 1e-9))
            a->fail("<direction> must not be the zero vector: it is the thrust axis in body axes");
        m.axis_bas = v.normalized();
    }
    m.spin_sign = node.choice_attribute("rotation", {"clockwise", "counterclockwise"}, "clockwise") == "clockwise"
                      ? 1.0
                      : -1.0;
    if (auto i = node.child("inertia")) {
        m.inertia = i->quantity(dim::inertia);
        if (!(m.inertia >= 0.0))
            i->fail("<inertia> must not be negative");
    }
    bool ct_2d = false, cp_2d = false;
    m.thrust_coefficient = read_coefficient(node.required_child("thrust_coefficient"), ct_2d);
    m.power_coefficient = read_coefficient(node.required_child("power_coefficient"), cp_2d);
    if (auto p = node.child("pitch"))
        m.pitch = p->quantity(dim::angle);
    else if (ct_2d || cp_2d)
        node.fail("missing required element <pitch>: a coefficient table has a pitch axis");
    const auto* ct = std::get_if<Table1D>(&m.thrust_coefficient.table);
    const auto* cp = std::get_if<Table1D>(&m.power_coefficient.table);
    m.shared_advance_axis = ct && cp && ct->x() == cp->x();
    return m;
}

} // namespace kestrel
