// <piston_engine>: the engine of piston_engine_model.h (eq. 2.214-2.218) as a torque on a <shaft>.
// Its axle turns at the shaft's speed times <gear_ratio>; it applies Q = P_N/ω there. That torque is
// internal to airframe and rotor (its reaction acts on the engine's mounts), so the engine puts no
// moment on the airframe: the shaft adds the reaction of the rotating parts' angular momentum, and the
// air's torque on a propeller is the propeller's.
#include "components/propulsion/propulsion.h"

#include "components/propulsion/piston_engine_model.h"

#include <algorithm>
#include <numbers>
#include <string>

namespace kestrel {
namespace {

constexpr double rad_s_to_rpm = 30.0 / std::numbers::pi;
constexpr double min_torque_speed = 1.0; // floor on ω in Q_engine = P_N/ω [rad/s]; P_N ∝ ω² below it

class PistonEngine final : public Component {
public:
    PistonEngine(const XmlNode& node, BuildContext& ctx)
        : Component("piston_engine", node.attribute("name").value_or("engine"), Loads::none)
    {
        throttle_ = ctx.read_signal(node, node.required_attribute("throttle"));
        mixture_ = ctx.read_signal(node, node.required_attribute("mixture"));
        if (const auto fuel = node.attribute("fuel")) {
            fuel_ = ctx.read_signal(node, *fuel);
            has_fuel_signal_ = true;
        }
        engine_ = read_engine_model(node);
        ctx.attach_shaft(node, node.required_attribute("shaft"),
                         {gear_ratio_child(node), non_negative_child(node, "inertia", dim::inertia, 0.0), std::nullopt,
                          ShaftAttachment::Role::engine});
        ctx.add_hints(3); // mixture 0, power factor 1, throttle map 2
        // Levers constant over a step (inputs, sampled laws) are looked up once a step.
        levers_cached_ = ctx.step_constant(throttle_) && ctx.step_constant(mixture_);
        if (levers_cached_)
            ctx.add_cache(3);

        const std::string p = "propulsion/" + name() + "/";
        auto out = [&](const char* what, const Dimension& d, const char* description) {
            return ctx.add_output(node, p + what, d, description);
        };
        out_.rpm = out("rpm", dim::angular_velocity, "engine speed (output it with unit=\"rpm\")");
        out_.map = out("manifold-pressure", dim::pressure, "manifold absolute pressure (eq. 2.214, bounded)");
        out_.far = out("fuel-air-ratio", dim::none, "fuel-air ratio (eq. 2.215, erratum)");
        out_.power_factor = out("power-factor", dim::none, "F_p of the fuel-air ratio (eq. 2.218)");
        out_.power = out("power", dim::power, "net engine shaft power P_N (eq. 2.218)");
        out_.torque = out("engine-torque", dim::moment, "engine torque P_N/ω on its axle");
        out_.fuel_flow = out("fuel-flow", dim::mass_flow, "fuel mass flow, SFC × max(P_N, 0)");
    }

    void fill_cache(const double* signals, TableHint* hints, double* cache) const override
    {
        if (!levers_cached_)
            return;
        const EngineLevers levers = engine_levers(engine_, signals[throttle_], signals[mixture_], hints);
        cache[0] = levers.throttle;
        cache[1] = levers.map_ratio;
        cache[2] = levers.sea_level_far;
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment&) const override
    {
        const double* sig = io.signals;
        const double omega = io.shafts[0].speed;
        const EngineLevers levers = levers_cached_ ? EngineLevers{io.cache[0], io.cache[1], io.cache[2]}
                                                   : engine_levers(engine_, sig[throttle_], sig[mixture_], io.hints);
        EngineInputs in;
        in.rpm = omega * rad_s_to_rpm;
        in.pressure = flight.air.pressure;
        in.density = flight.air.density;
        in.temperature = flight.air.temperature;
        in.fuel = !has_fuel_signal_ || sig[fuel_] > 0.5;
        const EnginePoint e = evaluate_engine(engine_, levers, in, io.hints);
        const double q_engine = e.power / std::max(omega, min_torque_speed);
        io.shafts[0].torque = q_engine;

        double* s = io.signals;
        s[out_.rpm] = omega;
        s[out_.map] = e.map;
        s[out_.far] = e.fuel_air_ratio;
        s[out_.power_factor] = e.power_factor;
        s[out_.power] = e.power;
        s[out_.torque] = q_engine;
        s[out_.fuel_flow] = e.fuel_flow;
    }

private:
    PistonEngineModel engine_;
    SignalId throttle_ = 0, mixture_ = 0, fuel_ = 0;
    bool has_fuel_signal_ = false;
    bool levers_cached_ = false; // EngineLevers in the step cache
    struct Outputs {
        SignalId rpm, map, far, power_factor, power, torque, fuel_flow;
    } out_{};
};

} // namespace

void register_piston_engine(Registry& registry)
{
    registry.add(
        "piston_engine",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<PistonEngine>(node, ctx);
        },
        "piston engine (eq. 2.214-2.218): a torque on a <shaft>");
}

} // namespace kestrel
