// <propeller>: the fixed-pitch propeller of propeller_model.h (eq. 2.219-2.222) on a <shaft>. Its hub
// turns at the shaft's speed times <gear_ratio>; the air's torque resists it there. On the airframe it
// puts its thrust at the hub, r × T, and the air's torque on its disc, −Q·s (s its spin vector); the
// shaft adds the reaction of the spinning parts' angular momentum, −(dh/dt + Ω × h).
#include "components/propulsion/propulsion.h"

#include "components/propulsion/propeller_model.h"

#include <numbers>
#include <string>

namespace kestrel {
namespace {

class Propeller final : public Component {
public:
    Propeller(const XmlNode& node, BuildContext& ctx)
        : Component("propeller", node.attribute("name").value_or("propeller"), Loads::other)
    {
        prop_ = read_propeller(node);
        spin_bas_ = prop_.spin_sign * prop_.axis_bas;
        ctx.attach_shaft(node, node.required_attribute("shaft"), {gear_ratio_child(node), prop_.inertia, spin_bas_});
        ctx.add_hints(4);

        const std::string p = "propulsion/" + name() + "/";
        auto out = [&](const char* what, const Dimension& d, const char* description) {
            return ctx.add_output(node, p + what, d, description);
        };
        out_.rpm = out("rpm", dim::angular_velocity, "propeller speed, gear ratio × shaft speed");
        out_.thrust = out("thrust", dim::force, "thrust along the thrust axis (eq. 2.219)");
        out_.torque = out("torque", dim::moment, "air torque against the propeller (eq. 2.222)");
        out_.power = out("power", dim::power, "power the propeller takes from the shaft (eq. 2.220)");
        out_.advance_ratio = out("advance-ratio", dim::none, "J = V/(n·D) (eq. 2.221)");
        out_.efficiency = out("efficiency", dim::none, "efficiency J·C_T/C_P (0 when not producing thrust)");
        for (int i = 0; i < 3; ++i) {
            out_.force[i] = ctx.add_output(node, p + "force-" + "xyz"[i], dim::force, "its force, body axes");
            out_.moment[i] = ctx.add_output(node, p + "moment-" + "lmn"[i], dim::moment,
                                            "its moment about the body reference point, body axes");
        }
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        // The air reaches the disc with the body's air-relative velocity at the hub.
        const Vec3& r = prop_.position_bas;
        const Vec3 vel_hub_bas = flight.vel_air_bas + flight.omg_rel_bas.cross(r);
        const double omega = io.shafts[0].speed;
        const PropellerPoint pp = evaluate_propeller(prop_, flight.air.density, omega / (2.0 * std::numbers::pi),
                                                     vel_hub_bas.dot(prop_.axis_bas), io.hints);
        io.shafts[0].torque = -pp.torque;

        const Vec3 thrust_bas = pp.thrust * prop_.axis_bas;
        out.for_bas = thrust_bas;
        out.mom_bas = r.cross(thrust_bas) - pp.torque * spin_bas_;
        if (!io.outputs_wanted)
            return;
        double* s = io.signals;
        s[out_.rpm] = omega;
        s[out_.thrust] = pp.thrust;
        s[out_.torque] = pp.torque;
        s[out_.power] = pp.power;
        s[out_.advance_ratio] = pp.advance_ratio;
        s[out_.efficiency] = pp.efficiency;
        for (int i = 0; i < 3; ++i) {
            s[out_.force[i]] = out.for_bas[i];
            s[out_.moment[i]] = out.mom_bas[i];
        }
    }

private:
    PropellerModel prop_;
    Vec3 spin_bas_ = Vec3::UnitX();
    struct Outputs {
        SignalId rpm, thrust, torque, power, advance_ratio, efficiency;
        SignalId force[3], moment[3];
    } out_{};
};

} // namespace

void register_propeller(Registry& registry)
{
    registry.add(
        "propeller",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Propeller>(node, ctx);
        },
        "fixed-pitch propeller (eq. 2.219-2.222) on a <shaft>: thrust, and the air's torque against it");
}

} // namespace kestrel
