// <shaft_load>: what a drivetrain loses on the way to its rotors, as a drag on a <shaft> (schemas/
// shaft_load.md): accessories (generators, hydraulic pumps, the oil cooler fan) drawing a constant power P,
// and friction in the gearboxes as a constant torque Q0. On its axle, turning at <gear_ratio> times the
// shaft's speed ω:
//   Q = −(torque_of_power(P, g·ω) + Q0)   (−P/(g·ω) − Q0 above <min_speed>, power_torque.h).
// A stopped shaft is held by the shaft's own rule (it never turns backwards). The torque is internal to
// the aircraft, as an engine's is: no moment of its own on the airframe.
#include "components/propulsion/propulsion.h"

#include "components/propulsion/power_torque.h"

#include <string>

namespace kestrel {
namespace {

class ShaftLoad final : public Component {
public:
    ShaftLoad(const XmlNode& node, BuildContext& ctx)
        : Component("shaft_load", node.attribute("name").value_or("load"), Loads::none)
    {
        power_ = non_negative_child(node, "power", dim::power, 0.0);
        torque_ = non_negative_child(node, "torque", dim::moment, 0.0);
        if (!node.child("power") && !node.child("torque"))
            node.fail("a <shaft_load> draws a <power>, a <torque> or both: give at least one");
        min_speed_ = min_speed_child(node);
        const double inertia = non_negative_child(node, "inertia", dim::inertia, 0.0);
        ctx.attach_shaft(node, node.required_attribute("shaft"), {gear_ratio_child(node), inertia, std::nullopt});

        const std::string p = "propulsion/" + name() + "/";
        out_power_ = ctx.add_output(node, p + "power", dim::power, "power drawn from the shaft, −Q·ω on its axle");
        out_torque_ = ctx.add_output(node, p + "torque", dim::moment, "torque on its axle, ≤ 0 (it brakes)");
    }

    void evaluate(const FlightView&, const ComponentIo& io, ForceMoment&) const override
    {
        const double speed = io.shafts[0].speed;
        const double torque = -(torque_of_power(power_, speed, min_speed_) + torque_);
        io.shafts[0].torque = torque;
        if (!io.outputs_wanted)
            return;
        io.signals[out_power_] = -torque * speed;
        io.signals[out_torque_] = torque;
    }

private:
    double power_ = 0.0;     // P [W]
    double torque_ = 0.0;    // Q0 [N·m]
    double min_speed_ = 0.0; // [rad/s], at the axle
    SignalId out_power_ = 0, out_torque_ = 0;
};

} // namespace

void register_shaft_load(Registry& registry)
{
    registry.add(
        "shaft_load",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<ShaftLoad>(node, ctx);
        },
        "accessories and transmission losses: a constant power and/or torque drawn from a <shaft>");
}

} // namespace kestrel
