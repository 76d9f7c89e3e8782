// <main_rotor> and <tail_rotor>: the rotor of rotor_model.h on a <shaft>. The hub turns at the shaft's
// speed times <gear_ratio>; the air's torque resists it there. On the airframe the rotor puts its force
// at the hub, the hinge offset's hub moment and the air's torque on its disc; the shaft adds the
// reaction of the blades' angular momentum. A tail rotor is the same rotor with no cyclic.
#include "components/rotor/rotor.h"

#include "components/rotor/rotor_model.h"

#include <cmath>
#include <numbers>
#include <string>

namespace kestrel {
namespace {

class Rotor final : public Component {
public:
    Rotor(const XmlNode& node, BuildContext& ctx, bool tail)
        : Component(tail ? "tail_rotor" : "main_rotor",
                    node.attribute("name").value_or(tail ? "tail-rotor" : "main-rotor"), Loads::other),
          model_(read_rotor(node, tail))
    {
        double ratio = 1.0;
        if (const auto g = node.child("gear_ratio")) {
            ratio = g->quantity(dim::none);
            if (!(ratio > 0.0) || !std::isfinite(ratio))
                g->fail("<gear_ratio> (the rotor's speed over the shaft's) must be positive and finite");
        }
        ctx.attach_shaft(node, node.required_attribute("shaft"),
                         {ratio, model_.polar_inertia, model_.spin_bas, ShaftAttachment::Role::rotor});
        collective_ = ctx.read_signal(node, node.required_attribute("collective"));
        if (!tail) {
            cyclic_lateral_ = ctx.read_signal(node, node.required_attribute("cyclic_lateral"));
            cyclic_longitudinal_ = ctx.read_signal(node, node.required_attribute("cyclic_longitudinal"));
        }
        for (SignalId s : {collective_, cyclic_lateral_, cyclic_longitudinal_})
            if (s != none && !(ctx.info(s).dim == dim::angle))
                node.fail("signal '" + ctx.info(s).name + "' is not an angle: the rotor reads blade angles in rad");
        if (model_.ground_effect)
            ctx.require_local_frame();
        const std::string p = "rotor/" + name() + "/";
        if (model_.inflow == RotorModel::Inflow::dynamic) {
            ctx.add_states({{p + "induced-velocity", dim::velocity}});
            // The inflow's time constant is shortest at high advance ratio; at μ = 0.5 RK4 needs
            // Δt < 2.78·τ (its stability bound on the real axis).
            const double tau = 8.0 / (3.0 * std::numbers::pi) / (4.0 * model_.nominal_speed * 0.5);
            ctx.limit_step(2.78 * tau, "rotor '" + name() + "': its dynamic inflow at μ = 0.5 (use inflow=\"quasi-steady\" for larger steps)");
        }
        auto out = [&](const char* what, const Dimension& d, const char* description) {
            return ctx.add_output(node, p + what, d, description);
        };
        out_.thrust = out("thrust", dim::force, "thrust along the control axes' −z (eq. 2.149)");
        out_.torque = out("torque", dim::moment, "the air's torque against the rotor (eq. 2.162)");
        out_.power = out("power", dim::power, "power taken from the shaft, torque × speed");
        out_.speed = out("rpm", dim::angular_velocity, "rotor speed (output it with unit=\"rpm\")");
        out_.speed_ratio = out("speed-ratio", dim::none, "rotor speed over <nominal_rpm>");
        out_.ct = out("thrust-coefficient", dim::none, "C_T = T/(ρ·πR²·(ΩR)²) (eq. 2.74)");
        out_.cq = out("torque-coefficient", dim::none, "C_Q = Q/(ρ·πR²·(ΩR)²·R)");
        out_.coning = out("coning", dim::angle, "β_0 (eq. 2.200)");
        out_.tilt_aft = out("flapping-aft", dim::angle, "the disc's tilt aft of the shaft (longitudinal flapping)");
        out_.tilt_right = out("flapping-right", dim::angle, "the disc's tilt to the right of the shaft (lateral flapping)");
        out_.beta_1c = out("beta-1c", dim::angle, "β_1c in the control-wind axes (eq. 2.201)");
        out_.beta_1s = out("beta-1s", dim::angle, "β_1s in the control-wind axes (eq. 2.202)");
        out_.induced = out("induced-velocity", dim::velocity, "uniform induced velocity v_i0, ground effect included");
        out_.lambda = out("inflow-ratio", dim::none, "λ = (w − v_i0)/(ΩR) (eq. 2.122)");
        out_.lambda_1c = out("inflow-1c", dim::none, "Glauert's λ_1c (eq. 2.92-2.93)");
        out_.mu = out("advance-ratio", dim::none, "μ = u_cw/(ΩR) (eq. 2.121)");
        out_.wake_skew = out("wake-skew", dim::angle, "the wake's angle from the shaft, χ (eq. 2.94)");
        out_.lock = out("lock-number", dim::none, "γ = ρ·a·c·R⁴/J_B at the local density");
        out_.iterations = out("inflow-iterations", dim::none, "Newton iterations of the quasi-steady inflow (0 if dynamic)");
        for (int i = 0; i < 3; ++i) {
            out_.force[i] = ctx.add_output(node, p + "force-" + "xyz"[i], dim::force, "its force, body axes");
            out_.moment[i] = ctx.add_output(node, p + "moment-" + "lmn"[i], dim::moment,
                                            "its moment about the body reference point, body axes");
        }
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        const double* s = io.signals;
        RotorInput in;
        in.speed = io.shafts[0].speed;
        in.density = flight.air.density;
        in.vel_hub_bas = flight.vel_air_bas + flight.omg_rel_bas.cross(model_.hub_bas); // eq. 2.101
        in.omg_bas = flight.omg_rel_bas;
        in.collective = s[collective_];
        if (cyclic_lateral_ != none) {
            in.cyclic_lateral = s[cyclic_lateral_];
            in.cyclic_longitudinal = s[cyclic_longitudinal_];
        }
        if (model_.ground_effect) {
            const double height = flight.ground_distance + flight.ground_up_bas.dot(model_.hub_bas);
            in.height_over_radius = height / model_.radius;
        }
        const bool dynamic = model_.inflow == RotorModel::Inflow::dynamic;
        const double tip_speed = in.speed * model_.radius;
        if (dynamic && tip_speed > 0.0)
            in.lambda_m = io.x[0] / tip_speed;
        in.want_angles = io.outputs_wanted;
        const RotorPoint r = evaluate_rotor(model_, in);
        if (dynamic)
            io.xdot[0] = tip_speed > 0.0 ? r.induced_velocity_rate : -io.x[0];
        io.shafts[0].torque = -r.torque;
        out.for_bas = r.for_bas;
        out.mom_bas = r.mom_bas;
        if (!io.outputs_wanted)
            return;
        double* w = io.signals;
        w[out_.thrust] = r.thrust;
        w[out_.torque] = r.torque;
        w[out_.power] = r.torque * in.speed;
        w[out_.speed] = in.speed;
        w[out_.speed_ratio] = in.speed / model_.nominal_speed;
        w[out_.ct] = r.thrust_coefficient;
        w[out_.cq] = r.torque_coefficient;
        w[out_.coning] = r.flapping.beta_0;
        w[out_.tilt_aft] = r.disc_tilt_aft;
        w[out_.tilt_right] = r.disc_tilt_right;
        w[out_.beta_1c] = r.flapping.beta_1c;
        w[out_.beta_1s] = r.flapping.beta_1s;
        w[out_.induced] = r.lambda_i * tip_speed;
        w[out_.lambda] = r.mu_z - r.lambda_i;
        w[out_.lambda_1c] = r.lambda_1c;
        w[out_.mu] = r.mu;
        w[out_.wake_skew] = r.wake_skew;
        w[out_.iterations] = r.inflow_iterations;
        w[out_.lock] = r.lock_number;
        for (int i = 0; i < 3; ++i) {
            w[out_.force[i]] = out.for_bas[i];
            w[out_.moment[i]] = out.mom_bas[i];
        }
    }

private:
    static constexpr SignalId none = static_cast<SignalId>(-1);
    RotorModel model_;
    SignalId collective_ = none, cyclic_lateral_ = none, cyclic_longitudinal_ = none;
    struct Outputs {
        SignalId thrust, torque, power, speed, speed_ratio, ct, cq, coning, tilt_aft, tilt_right, beta_1c, beta_1s;
        SignalId induced, lambda, lambda_1c, mu, wake_skew, lock, iterations;
        SignalId force[3], moment[3];
    } out_{};
};

} // namespace

void register_rotors(Registry& registry)
{
    registry.add(
        "main_rotor",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Rotor>(node, ctx, false);
        },
        "helicopter main rotor (section 2.5.4): momentum inflow, blade-element thrust and torque, flapping");
    registry.add(
        "tail_rotor",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Rotor>(node, ctx, true);
        },
        "helicopter tail rotor (section 2.5.4): the main rotor's model with collective pitch only");
}

} // namespace kestrel
