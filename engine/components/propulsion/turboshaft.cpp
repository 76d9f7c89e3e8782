// <turboshaft>: the engine of turboshaft_model.h on a <shaft>, through an overrunning clutch. Its power
// turbine turns at the shaft's speed times <gear_ratio>; its fuel control sets P_cmd = demand·P_av, and the
// delivered power P, its state, follows with the time constant τ. It drives its axle with
// Q = torque_of_power(max(P, 0), ω) ≥ 0 (P/ω above <min_speed>, power_torque.h) and never brakes it: the
// freewheel lets the rotor turn faster than a failed or idling engine, and autorotate. Like the piston
// engine's, its torque acts between its mounts and its shaft, both part of the aircraft, so it puts no
// moment of its own on the airframe; the shaft adds the reaction of the spinning parts.
#include "components/propulsion/propulsion.h"

#include "components/propulsion/power_torque.h"
#include "components/propulsion/turboshaft_model.h"

#include <algorithm>
#include <string>

namespace kestrel {
namespace {

// RK4 is stable on dP/dt = −P/τ for steps up to about 2.78·τ.
constexpr double rk4_stable_steps = 2.78;

class Turboshaft final : public Component {
public:
    Turboshaft(const XmlNode& node, BuildContext& ctx)
        : Component("turboshaft", node.attribute("name").value_or("engine"), Loads::none)
    {
        demand_ = read_flag(node, ctx, "demand", node.required_attribute("demand"),
                            "0 idle … 1 all the power available");
        if (const auto failed = node.attribute("failed")) {
            failed_ = read_flag(node, ctx, "failed", *failed, "above 0.5 while the engine has failed");
            has_failed_signal_ = true;
        }
        model_ = read_turboshaft_model(node);
        min_speed_ = min_speed_child(node);
        ctx.attach_shaft(node, node.required_attribute("shaft"),
                         {gear_ratio_child(node), non_negative_child(node, "inertia", dim::inertia, 0.0), std::nullopt,
                          ShaftAttachment::Role::engine});

        const std::string p = "propulsion/" + name() + "/";
        ctx.add_states({{p + "power", dim::power}});
        ctx.limit_step(rk4_stable_steps * model_.time_constant, "turboshaft '" + name() + "': its <time_constant>");
        auto out = [&](const char* what, const Dimension& d, const char* description) {
            return ctx.add_output(node, p + what, d, description);
        };
        out_.power = out("power", dim::power, "delivered shaft power max(P, 0), P the engine's state");
        out_.available = out("power-available", dim::power, "P_av = P_rated·(p/p0)·(T0/T)^n");
        out_.torque = out("torque", dim::moment, "torque on the engine's axle, ≥ 0 (the freewheel)");
        out_.fuel_flow = out("fuel-flow", dim::mass_flow, "fuel mass flow, SFC × delivered power");
        out_.failed = out("failed", dim::none, "1 while the engine has failed, else 0");
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment&) const override
    {
        const double* sig = io.signals;
        const bool failed = has_failed_signal_ && sig[failed_] > 0.5;
        const double available = power_available(model_, flight.air.pressure, flight.air.temperature);
        const double commanded = failed ? 0.0 : std::clamp(sig[demand_], 0.0, 1.0) * available;
        const double power = io.x[0];
        io.xdot[0] = power_rate(model_, commanded, power);
        // A state set below zero (by a script or a trim's step) delivers nothing: the clutch cannot brake.
        const double delivered = std::max(power, 0.0);
        const double torque = torque_of_power(delivered, io.shafts[0].speed, min_speed_);
        io.shafts[0].torque = torque;
        if (!io.outputs_wanted)
            return;
        double* s = io.signals;
        s[out_.power] = delivered;
        s[out_.available] = available;
        s[out_.torque] = torque;
        s[out_.fuel_flow] = model_.sfc * delivered;
        s[out_.failed] = failed ? 1.0 : 0.0;
    }

private:
    // A dimensionless signal named by attribute `attribute`.
    static SignalId read_flag(const XmlNode& node, BuildContext& ctx, const char* attribute, const std::string& signal,
                              const char* meaning)
    {
        const SignalId id = ctx.read_signal(node, signal);
        if (!(ctx.info(id).dim == dim::none))
            node.fail(std::string(attribute) + " signal '" + signal + "' must be dimensionless (" + meaning +
                      "); it is " + describe(ctx.info(id).dim));
        return id;
    }

    TurboshaftModel model_;
    double min_speed_ = 0.0; // [rad/s], at the axle
    SignalId demand_ = 0, failed_ = 0;
    bool has_failed_signal_ = false;
    struct Outputs {
        SignalId power, available, torque, fuel_flow, failed;
    } out_{};
};

} // namespace

void register_turboshaft(Registry& registry)
{
    registry.add(
        "turboshaft",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Turboshaft>(node, ctx);
        },
        "turboshaft engine: power lapsed with the air, lagging its fuel demand, driving a <shaft> through a freewheel");
}

} // namespace kestrel
