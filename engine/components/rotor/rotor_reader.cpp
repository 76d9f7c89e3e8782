// Reads <main_rotor> and <tail_rotor> (schemas/main_rotor.md): every value checked where it is read.
#include "components/rotor/rotor_model.h"

#include <cmath>
#include <numbers>
#include <string>

namespace kestrel {
namespace {

double positive_child(const XmlNode& node, const char* name, const Dimension& d, const char* what,
                      const char* default_unit = nullptr)
{
    const XmlNode c = node.required_child(name);
    const double v = c.quantity(d, default_unit);
    if (!(v > 0.0))
        c.fail(std::string("<") + name + "> (" + what + ") must be positive");
    return v;
}

std::optional<double> optional_positive(const XmlNode& node, const char* name, const Dimension& d, const char* what)
{
    const auto c = node.child(name);
    if (!c)
        return std::nullopt;
    const double v = c->quantity(d);
    if (!(v > 0.0))
        c->fail(std::string("<") + name + "> (" + what + ") must be positive");
    return v;
}

bool flag(const XmlNode& node, const char* name, bool fallback)
{
    return node.choice_attribute(name, {"true", "false"}, fallback ? "true" : "false") == "true";
}

} // namespace

RotorModel read_rotor(const XmlNode& node, bool tail)
{
    RotorModel m;
    m.direction = node.choice_attribute("rotation", {"counterclockwise", "clockwise"}, nullptr) == "counterclockwise"
                      ? 1.0 : -1.0;
    m.hub_bas = node.required_child("hub").vector3(dim::length);

    const XmlNode blades = node.required_child("blades");
    const double nb = blades.quantity(dim::none);
    if (!(nb >= 1.0) || nb != std::floor(nb) || nb > 64.0)
        blades.fail("<blades> must be a whole number of blades, 1 to 64");
    m.blades = static_cast<int>(nb);
    m.radius = positive_child(node, "radius", dim::length, "the blade tip's distance from the shaft");
    m.chord = positive_child(node, "chord", dim::length, "the blade chord");
    if (const auto e = node.child("hinge_offset")) {
        m.hinge_offset = e->quantity(dim::length);
        if (!(m.hinge_offset >= 0.0) || !(m.hinge_offset < m.radius))
            e->fail("<hinge_offset> must lie from 0 up to the radius (" + std::to_string(m.radius) + " m), not beyond");
    }
    m.blade_mass = positive_child(node, "blade_mass", dim::mass, "one blade's mass");
    // A blade with no first moment or inertia given is taken as a uniform rod from the hinge to the tip.
    const double span = m.radius - m.hinge_offset;
    m.blade_first_moment = optional_positive(node, "blade_first_moment", Dimension{1, 1}, "S_B, about the hinge")
                               .value_or(0.5 * m.blade_mass * span);
    m.blade_inertia = optional_positive(node, "blade_inertia", dim::inertia, "J_B, about the hinge")
                          .value_or(m.blade_mass * span * span / 3.0);
    m.lift_slope = positive_child(node, "lift_slope", Dimension{0, 0, 0, 0, -1}, "a, per radian", "1/rad");
    if (const auto b = node.child("tip_loss")) {
        m.tip_loss = b->quantity(dim::none);
        if (!(m.tip_loss > 0.5) || !(m.tip_loss <= 1.0))
            b->fail("<tip_loss> (B, the lifting fraction of the span) must lie in (0.5, 1]");
    }
    m.drag_0 = node.child_quantity("profile_drag", dim::none);
    if (!(m.drag_0 >= 0.0))
        node.required_child("profile_drag").fail("<profile_drag> (δ0 of eq. 2.98) must not be negative");
    if (const auto d2 = node.child("drag_thrust_factor")) {
        m.drag_2 = d2->quantity(dim::none);
        if (!(m.drag_2 >= 0.0))
            d2->fail("<drag_thrust_factor> (δ2 of eq. 2.98) must not be negative");
    }
    if (const auto t = node.child("twist"))
        m.twist = t->quantity(dim::angle);
    if (const auto r = node.child("twist_reference")) {
        m.twist_reference = r->quantity(dim::none);
        if (!(m.twist_reference >= 0.0) || !(m.twist_reference <= 1.0))
            r->fail("<twist_reference> (r/R where the collective is the blade's pitch) must lie in [0, 1]");
    }
    m.nominal_speed = positive_child(node, "nominal_rpm", dim::angular_velocity, "the rotor's speed at 100 %", "rpm");

    const double incl = node.optional_child_quantity("shaft_inclination", dim::angle).value_or(0.0);
    const double cant = node.optional_child_quantity("cant", dim::angle).value_or(0.0);
    Mat3 pitch, roll;
    pitch << std::cos(incl), 0.0, std::sin(incl), 0.0, 1.0, 0.0, -std::sin(incl), 0.0, std::cos(incl); // eq. 2.103
    roll << 1.0, 0.0, 0.0, 0.0, std::cos(cant), std::sin(cant), 0.0, -std::sin(cant), std::cos(cant);
    m.bas2rot = roll * pitch;
    m.spin_bas = m.bas2rot.transpose() * Vec3(0.0, 0.0, -m.direction);

    const std::string inflow = node.choice_attribute("inflow", {"dynamic", "quasi-steady"}, "dynamic");
    m.inflow = inflow == "dynamic" ? RotorModel::Inflow::dynamic : RotorModel::Inflow::quasi_steady;
    m.glauert = flag(node, "glauert", true);
    m.ground_effect = flag(node, "ground_effect", !tail);

    m.solidity = m.blades * m.chord / (std::numbers::pi * m.radius);
    m.disc_area = std::numbers::pi * m.radius * m.radius;
    m.hub_stiffness = 0.5 * m.blades * m.hinge_offset * m.blade_first_moment;
    m.flap_frequency_squared = 1.0 + m.hinge_offset * m.blade_first_moment / m.blade_inertia;
    m.lock_per_density = m.lift_slope * m.chord * std::pow(m.radius, 4) / m.blade_inertia;
    const double e = m.hinge_offset;
    m.polar_inertia = m.blades * (m.blade_inertia + 2.0 * e * m.blade_first_moment + e * e * m.blade_mass);
    if (const auto h = node.child("hub_inertia")) {
        const double ih = h->quantity(dim::inertia);
        if (!(ih >= 0.0))
            h->fail("<hub_inertia> must not be negative");
        m.polar_inertia += ih;
    }
    return m;
}

} // namespace kestrel
