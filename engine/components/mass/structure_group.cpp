// <structure_group>: one structure group of the empty aircraft (section 2.7) — a homogeneous simple
// shape (box, cylinder or tube, sphere or hollow sphere) with a mass and the location of its centre.
// Its closed-form inertia is moved to O by Steiner's theorem (eq. 2.210) and summed with the rest
// (eq. 2.211). The groups add to the body that <mass> gives; they do not replace it.
#include "components/mass/mass_items.h"
#include "components/mass/shape_inertia.h"

#include <sstream>

namespace kestrel {
namespace {

// A length child of a shape element; the shape's `unit` is the default for its children.
double length_of(const XmlNode& shape, const char* child, const char* unit, bool required, double fallback = 0.0)
{
    if (!required) {
        const auto c = shape.child(child);
        return c ? c->quantity(dim::length, unit) : fallback;
    }
    return shape.child_quantity(child, dim::length, unit);
}

std::string metres(double v)
{
    std::ostringstream out;
    out << v << " m";
    return out.str();
}

Mat3 read_shape(const XmlNode& node, double m)
{
    const auto box = node.child("box");
    const auto cylinder = node.child("cylinder");
    const auto sphere = node.child("sphere");
    const int count = (box ? 1 : 0) + (cylinder ? 1 : 0) + (sphere ? 1 : 0);
    if (count != 1)
        node.fail(count == 0 ? "missing the shape: give one of <box>, <cylinder>, <sphere>"
                             : "give only one shape (<box>, <cylinder> or <sphere>) per structure group");
    if (box) {
        // Edge lengths along body x, y and z.
        const Vec3 edges = box->vector3(dim::length);
        if (!(edges.minCoeff() > 0.0))
            box->fail("every edge of a box must be positive");
        return box_inertia(m, edges.x(), edges.y(), edges.z());
    }
    const XmlNode& shape = cylinder ? *cylinder : *sphere;
    const auto u = shape.attribute("unit");
    const char* unit = u ? u->c_str() : nullptr;
    const double r_out = length_of(shape, "radius", unit, true);
    const double r_in = length_of(shape, "inner_radius", unit, false);
    if (!(r_out > 0.0))
        shape.fail("the radius must be positive, got " + metres(r_out));
    if (!(r_in >= 0.0 && r_in < r_out))
        shape.fail("the inner radius (" + metres(r_in) + ") must be at least 0 and less than the radius (" +
                   metres(r_out) + ")");
    if (sphere)
        return sphere_inertia(m, r_out, r_in);
    const double length = length_of(shape, "length", unit, true);
    if (!(length >= 0.0))
        shape.fail("the length must not be negative, got " + metres(length));
    const auto axis = shape.choice_attribute("axis", {"x", "y", "z"}, nullptr);
    return cylinder_inertia(m, r_out, r_in, length, axis == "x" ? 0 : axis == "y" ? 1 : 2);
}

class StructureGroup final : public Component {
public:
    StructureGroup(const XmlNode& node, BuildContext&)
        : Component("structure_group", node.attribute("name").value_or("structure_group"), Loads::none)
    {
        const auto m = node.required_child("mass");
        const double mass = m.quantity(dim::mass);
        if (!(mass > 0.0))
            m.fail("the mass of a structure group must be positive, got " + std::to_string(mass) + " kg");
        const Vec3 centre_bas = node.required_child("location").vector3(dim::length);
        // Fixed at load: the part's share of eq. 2.210-2.212 about O.
        part_.mass = mass;
        part_.first_moment_bas = mass * centre_bas;
        part_.inertia_o = steiner(read_shape(node, mass), mass, centre_bas);
    }

    void evaluate(const FlightView&, const ComponentIo&, ForceMoment&) const override {}

    bool has_mass() const override { return true; }
    bool mass_from_inputs() const override { return true; }
    void add_mass(const double*, const double*, MassSum& sum) const override
    {
        sum.mass += part_.mass;
        sum.first_moment_bas += part_.first_moment_bas;
        sum.inertia_o += part_.inertia_o;
    }

private:
    MassSum part_;
};

} // namespace

void register_structure_group(Registry& registry)
{
    registry.add(
        "structure_group",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<StructureGroup>(node, ctx);
        },
        "a homogeneous box, cylinder or sphere of the empty aircraft, added by Steiner's theorem (eq. 2.210)");
}

} // namespace kestrel
