// <shaft>: one rotating speed that several components share, with the inertia of its own parts. The
// simulation integrates it from the torques of every component attached to it (BuildContext::add_shaft):
//   (I_shaft + Σ g_i²·I_i)·dω/dt = Σ g_i·Q_i,
// and adds the reaction of the rotating parts' angular momentum on the airframe. It writes the speed;
// the simulation writes its acceleration and that reaction; the torques belong to the components that
// make them.
#include "components/propulsion/propulsion.h"

#include <string>

namespace kestrel {
namespace {

class Shaft final : public Component {
public:
    Shaft(const XmlNode& node, BuildContext& ctx) : Component("shaft", node.attribute("name").value_or("shaft"), Loads::none)
    {
        ShaftSpec spec;
        const std::string p = "propulsion/" + name() + "/";
        spec.prefix = p;
        spec.inertia = non_negative_child(node, "inertia", dim::inertia, 0.0);
        Vec3 direction = Vec3::UnitX();
        if (const auto d = node.child("direction")) {
            const Vec3 v = d->vector3(dim::none);
            if (!(v.norm() > 1e-9))
                d->fail("<direction> must not be the zero vector: it is the shaft's axis in body axes");
            direction = v.normalized();
        }
        // As a propeller's: clockwise seen from behind, looking along the direction.
        const bool clockwise =
            node.choice_attribute("rotation", {"clockwise", "counterclockwise"}, "clockwise") == "clockwise";
        spec.spin_bas = clockwise ? direction : Vec3(-direction);
        initial_speed_ = non_negative_child(node, "initial_rpm", dim::angular_velocity, 0.0, "rpm");
        ctx.add_shaft(node, name(), spec);
        out_rpm_ = ctx.add_output(node, p + "rpm", dim::angular_velocity, "shaft speed (output it with unit=\"rpm\")");
    }

    void initial_state(double* x) const override { x[0] = initial_speed_; }

    void evaluate(const FlightView&, const ComponentIo& io, ForceMoment&) const override
    {
        if (io.outputs_wanted)
            io.signals[out_rpm_] = std::max(io.x[0], 0.0);
    }

private:
    double initial_speed_ = 0.0; // [rad/s]
    SignalId out_rpm_ = 0;
};

} // namespace

double non_negative_child(const XmlNode& node, const char* name, const Dimension& d, double fallback,
                          const char* default_unit)
{
    const auto c = node.child(name);
    if (!c)
        return fallback;
    const double v = c->quantity(d, default_unit);
    if (!(v >= 0.0) || !std::isfinite(v))
        c->fail("<" + std::string(name) + "> must be finite and not negative");
    return v;
}

double gear_ratio_child(const XmlNode& node)
{
    const auto g = node.child("gear_ratio");
    if (!g)
        return 1.0;
    const double ratio = g->quantity(dim::none);
    if (!(ratio > 0.0) || !std::isfinite(ratio))
        g->fail("<gear_ratio> (this axle's speed over the shaft's) must be positive and finite");
    return ratio;
}

void register_shaft(Registry& registry)
{
    registry.add(
        "shaft",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Shaft>(node, ctx);
        },
        "a rotating speed shared by engines, propellers and rotors, integrated from their torques");
}

void register_propulsion(Registry& registry)
{
    register_shaft(registry);
    register_piston_engine(registry);
    register_propeller(registry);
    register_turboshaft(registry);
    register_governor(registry);
    register_shaft_load(registry);
}

} // namespace kestrel
