// <piston_engine>: the engine (piston_engine_model.h) turns the propeller (propeller_model.h) through a
// gearbox of ratio g = n_propeller / n_engine. One continuous state, the engine shaft speed ω, obeys
//   (I_engine + I_gearbox + g²·I_propeller)·dω/dt = Q_engine − g·Q_propeller,
// integrated by the simulation's RK4 with the rigid body. It is kept at zero or above: ω ≤ 0 with a
// falling derivative has the derivative set to zero, and every output uses max(ω, 0).
//
// Moments on the airframe, from the angular momentum of airframe plus rotor about O: the rigid body
// equations carry the airframe's inertia only, so this component adds for the rotor (spin unit vector s,
// h = (I_engine + I_gearbox + g·I_propeller)·ω, all parts turning the same way):
//   r_prop × T                       thrust along the thrust axis at the hub,
//   −(Q_propeller + dh/dt)·s         the torque reaction; in steady running it is −Q_engine·s, opposite
//                                    to the rotation; while the rotor spins up it carries that too,
//   −Ω × h·s                         the gyroscopic moment, Ω the inertial body rate.
#include "components/propulsion/propulsion.h"

#include "components/propulsion/piston_engine_model.h"
#include "components/propulsion/propeller_model.h"

#include <algorithm>
#include <numbers>
#include <string>

namespace kestrel {
namespace {

constexpr double rad_s_to_rpm = 30.0 / std::numbers::pi;
constexpr double min_torque_speed = 1.0; // floor on ω in Q_engine = P_N/ω [rad/s]; P_N ∝ ω² below it

double non_negative_child(const XmlNode& node, const char* name, const Dimension& d, double fallback,
                          const char* default_unit = nullptr)
{
    const auto c = node.child(name);
    if (!c)
        return fallback;
    const double v = c->quantity(d, default_unit);
    if (!(v >= 0.0))
        c->fail("<" + std::string(name) + "> must not be negative");
    return v;
}

class PistonEngine final : public Component {
public:
    PistonEngine(const XmlNode& node, BuildContext& ctx)
        : Component("piston_engine", node.attribute("name").value_or("engine"), ForceGroup::other)
    {
        throttle_ = ctx.read_signal(node, node.required_attribute("throttle"));
        mixture_ = ctx.read_signal(node, node.required_attribute("mixture"));
        if (const auto fuel = node.attribute("fuel")) {
            fuel_ = ctx.read_signal(node, *fuel);
            has_fuel_signal_ = true;
        }
        engine_ = read_engine_model(node);
        engine_inertia_ = non_negative_child(node, "inertia", dim::inertia, 0.0);
        gearbox_inertia_ = non_negative_child(node, "gearbox_inertia", dim::inertia, 0.0);
        if (const auto g = node.child("gear_ratio")) {
            gear_ = g->quantity(dim::none);
            if (!(gear_ > 0.0))
                g->fail("<gear_ratio> (propeller speed over engine speed) must be positive");
        }
        initial_speed_ = non_negative_child(node, "initial_rpm", dim::angular_velocity, 0.0, "rpm");
        prop_ = read_propeller(node.required_child("propeller"));

        shaft_inertia_ = engine_inertia_ + gearbox_inertia_ + gear_ * gear_ * prop_.inertia;
        spin_inertia_ = engine_inertia_ + gearbox_inertia_ + gear_ * prop_.inertia;
        if (!(shaft_inertia_ > 0.0))
            node.fail("the rotating parts need a positive total inertia: give <inertia> (engine) or the "
                      "<propeller>'s <inertia>");

        const std::string p = "propulsion/" + name() + "/";
        ctx.add_states({{p + "shaft-speed", dim::angular_velocity}});
        ctx.add_hints(7); // engine 0-1, propeller 2-5, throttle map 6
        // Levers constant over a step (inputs, sampled laws) are looked up once a step.
        levers_held_ = ctx.step_constant(throttle_) && ctx.step_constant(mixture_);
        if (levers_held_)
            ctx.add_held(3);
        auto out = [&](const char* what, const Dimension& d, const char* description) {
            return ctx.add_output(node, p + what, d, description);
        };
        out_.rpm = out("rpm", dim::angular_velocity, "engine shaft speed (output it with unit=\"rpm\")");
        out_.prop_rpm = out("propeller-rpm", dim::angular_velocity, "propeller speed, gear ratio × engine speed");
        out_.map = out("manifold-pressure", dim::pressure, "manifold absolute pressure (eq. 2.214, bounded)");
        out_.far = out("fuel-air-ratio", dim::none, "fuel-air ratio (eq. 2.215, erratum)");
        out_.power_factor = out("power-factor", dim::none, "F_p of the fuel-air ratio (eq. 2.218)");
        out_.power = out("power", dim::power, "net engine shaft power P_N (eq. 2.218)");
        out_.engine_torque = out("engine-torque", dim::moment, "engine torque P_N/ω on the shaft");
        out_.fuel_flow = out("fuel-flow", dim::mass_flow, "fuel mass flow, SFC × max(P_N, 0)");
        out_.thrust = out("thrust", dim::force, "propeller thrust along the thrust axis (eq. 2.219)");
        out_.prop_torque = out("propeller-torque", dim::moment, "air torque against the propeller (eq. 2.222)");
        out_.prop_power = out("propeller-power", dim::power, "power the propeller takes from the shaft (eq. 2.220)");
        out_.advance_ratio = out("advance-ratio", dim::none, "J = V/(n·D) (eq. 2.221)");
        out_.efficiency = out("efficiency", dim::none, "propeller efficiency J·C_T/C_P (0 when not producing thrust)");
        for (int i = 0; i < 3; ++i) {
            out_.force[i] = ctx.add_output(node, p + "force-" + "xyz"[i], dim::force,
                                           "this component's force, body axes");
            out_.moment[i] = ctx.add_output(node, p + "moment-" + "lmn"[i], dim::moment,
                                            "this component's moment about the body reference point, body axes");
        }
    }

    void initial_state(double* x) const override { x[0] = initial_speed_; }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        const double* sig = flight.signals;
        const double omega = std::max(io.x[0], 0.0);
        EngineLevers levers;
        if (levers_held_ && flight.inner_stage) {
            levers = {io.held[0], io.held[1], io.held[2]};
        } else {
            levers = engine_levers(engine_, sig[throttle_], sig[mixture_], io.hints);
            if (levers_held_) {
                io.held[0] = levers.throttle;
                io.held[1] = levers.map_ratio;
                io.held[2] = levers.sea_level_far;
            }
        }
        EngineInputs in;
        in.rpm = omega * rad_s_to_rpm;
        in.pressure = flight.air.pressure;
        in.density = flight.air.density;
        in.temperature = flight.air.temperature;
        in.fuel = !has_fuel_signal_ || sig[fuel_] > 0.5;
        const EnginePoint e = evaluate_engine(engine_, levers, in, io.hints);
        const double q_engine = e.power / std::max(omega, min_torque_speed);

        // The air reaches the disc with the body's air-relative velocity at the hub.
        const Vec3& r = prop_.position_bas;
        const Vec3 vel_hub_bas = flight.vel_air_bas + flight.omg_rel_bas.cross(r);
        const double omega_prop = gear_ * omega;
        const PropellerPoint pp = evaluate_propeller(prop_, flight.air.density, omega_prop / (2.0 * std::numbers::pi),
                                                     vel_hub_bas.dot(prop_.axis_bas), io.hints + 2);

        double omega_dot = (q_engine - gear_ * pp.torque) / shaft_inertia_;
        if (io.x[0] <= 0.0 && omega_dot < 0.0)
            omega_dot = 0.0; // no negative rotation
        io.xdot[0] = omega_dot;

        const Vec3 spin_bas = prop_.spin_sign * prop_.axis_bas;
        const Vec3 thrust_bas = pp.thrust * prop_.axis_bas;
        const Vec3 reaction_bas = -(pp.torque + spin_inertia_ * omega_dot) * spin_bas;
        const Vec3 gyro_bas = -flight.omg_bas.cross(spin_inertia_ * omega * spin_bas);
        out.for_bas = thrust_bas;
        out.mom_bas = r.cross(thrust_bas) + reaction_bas + gyro_bas;

        double* s = io.signals;
        s[out_.rpm] = omega;
        s[out_.prop_rpm] = omega_prop;
        s[out_.map] = e.map;
        s[out_.far] = e.fuel_air_ratio;
        s[out_.power_factor] = e.power_factor;
        s[out_.power] = e.power;
        s[out_.engine_torque] = q_engine;
        s[out_.fuel_flow] = e.fuel_flow;
        s[out_.thrust] = pp.thrust;
        s[out_.prop_torque] = pp.torque;
        s[out_.prop_power] = pp.power;
        s[out_.advance_ratio] = pp.advance_ratio;
        s[out_.efficiency] = pp.efficiency;
        for (int i = 0; i < 3; ++i) {
            s[out_.force[i]] = out.for_bas[i];
            s[out_.moment[i]] = out.mom_bas[i];
        }
    }

private:
    PistonEngineModel engine_;
    PropellerModel prop_;
    double engine_inertia_ = 0.0, gearbox_inertia_ = 0.0, gear_ = 1.0;
    double shaft_inertia_ = 0.0, spin_inertia_ = 0.0;
    double initial_speed_ = 0.0; // engine shaft [rad/s]
    SignalId throttle_ = 0, mixture_ = 0, fuel_ = 0;
    bool has_fuel_signal_ = false;
    bool levers_held_ = false; // EngineLevers in ComponentIo::held
    struct Outputs {
        SignalId rpm, prop_rpm, map, far, power_factor, power, engine_torque, fuel_flow, thrust, prop_torque,
            prop_power, advance_ratio, efficiency;
        SignalId force[3], moment[3];
    } out_{};
};

} // namespace

void register_propulsion(Registry& registry)
{
    registry.add(
        "piston_engine",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<PistonEngine>(node, ctx);
        },
        "piston engine (eq. 2.214-2.218) driving a fixed-pitch <propeller> (eq. 2.219-2.222); shaft speed integrated");
}

} // namespace kestrel
