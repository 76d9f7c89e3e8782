// <governor>: a rotor-speed governor, the fuel control's proportional-integral law on a <shaft>'s speed ω
// (schemas/governor.md). With the speed error e = ω_ref − ω and its integral I, a continuous state:
//   u = Kp·e + Ki·I + b,   demand = clamp(u, 0, 1),   dI/dt = e,
// except that I stops while the demand is saturated in the direction e drives it (u > 1 with e > 0, or
// u < 0 with e < 0): the anti-windup that lets it leave saturation at once when the error turns. I is
// integrated by RK4 with the rigid body (eq. 2.32-2.36), so a trim solves it: its derivative e is a
// residual, and a trimmed helicopter turns at exactly ω_ref. The governor reads ω through a link of its
// own at gear ratio 1 with no inertia, and applies no torque; engines declared below it read its demand.
#include "components/propulsion/propulsion.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace kestrel {
namespace {

class Governor final : public Component {
public:
    Governor(const XmlNode& node, BuildContext& ctx)
        : Component("governor", node.attribute("name").value_or("governor"), Loads::none)
    {
        const XmlNode reference = node.required_child("reference_rpm");
        reference_speed_ = reference.quantity(dim::angular_velocity, "rpm");
        if (!(reference_speed_ > 0.0) || !std::isfinite(reference_speed_))
            reference.fail("<reference_rpm> (the shaft speed the governor holds) must be positive and finite");
        const XmlNode kp = node.required_child("proportional");
        proportional_ = kp.quantity(dim::time / dim::angle, "s/rad");
        if (!(proportional_ >= 0.0))
            kp.fail("<proportional> (demand per rad/s of speed error) must not be negative");
        const XmlNode ki = node.required_child("integral");
        integral_ = ki.quantity(dim::none / dim::angle, "1/rad");
        if (!(integral_ > 0.0))
            ki.fail("<integral> (demand per rad of integrated speed error) must be positive: without it the "
                    "governor does not hold its reference speed");
        if (const auto b = node.child("bias"))
            bias_ = b->quantity(dim::none);
        double initial_demand = 0.5;
        if (const auto d = node.child("initial_demand")) {
            initial_demand = d->quantity(dim::none);
            if (!(initial_demand >= 0.0 && initial_demand <= 1.0))
                d->fail("<initial_demand> must be between 0 and 1");
        }
        // At ω = ω_ref the demand is Ki·I + b: start I where that is the initial demand.
        initial_integral_ = (initial_demand - bias_) / integral_;
        if (!std::isfinite(initial_integral_))
            node.fail("the initial integral (<initial_demand> − <bias>)/<integral> is not finite");

        ctx.attach_shaft(node, node.required_attribute("shaft"), {1.0, 0.0, std::nullopt});
        const std::string p = "propulsion/" + name() + "/";
        ctx.add_states({{p + "integral", dim::angle}});
        out_demand_ = ctx.add_output(node, p + "demand", dim::none, "fuel demand clamp(Kp·e + Ki·I + b, 0, 1)");
    }

    void initial_state(double* x) const override { x[0] = initial_integral_; }

    void evaluate(const FlightView&, const ComponentIo& io, ForceMoment&) const override
    {
        io.shafts[0].torque = 0.0; // it only senses the speed
        const double error = reference_speed_ - io.shafts[0].speed;
        const double u = proportional_ * error + integral_ * io.x[0] + bias_;
        const bool winding_up = (u > 1.0 && error > 0.0) || (u < 0.0 && error < 0.0);
        io.xdot[0] = winding_up ? 0.0 : error;
        if (io.outputs_wanted)
            io.signals[out_demand_] = std::clamp(u, 0.0, 1.0);
    }

private:
    double reference_speed_ = 0.0;  // ω_ref [rad/s]
    double proportional_ = 0.0;     // Kp [s/rad]
    double integral_ = 0.0;         // Ki [1/rad]
    double bias_ = 0.0;             // b
    double initial_integral_ = 0.0; // [rad]
    SignalId out_demand_ = 0;
};

} // namespace

void register_governor(Registry& registry)
{
    registry.add(
        "governor",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Governor>(node, ctx);
        },
        "rotor-speed governor: a PI law with anti-windup on a <shaft>'s speed, the demand of its engines");
}

} // namespace kestrel
