#include "components/gear/landing_gear.h"

#include "components/gear/contact.h"
#include "components/gear/tyre_friction.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <optional>

namespace kestrel {
namespace {

double non_negative_factor(const XmlNode& node, const char* name)
{
    const auto c = node.child(name);
    if (!c)
        return 1.0;
    const double f = c->quantity(dim::none);
    if (!(f >= 0.0))
        c->fail(std::string("<") + name + "> must be zero or positive");
    return f;
}

class Wheel final : public Component {
public:
    Wheel(const XmlNode& node, BuildContext& ctx)
        : Component("wheel", node.attribute("name").value_or("wheel"), Loads::other)
    {
        const XmlNode attachment = node.required_child("attachment");
        const XmlNode unloaded = node.required_child("unloaded");
        attachment_bas_ = attachment.vector3(dim::length);
        unloaded_bas_ = unloaded.vector3(dim::length);
        // Body z points down: the tyre end must be lower than where the strut is attached.
        if (!(unloaded_bas_.z() > attachment_bas_.z()))
            unloaded.fail("the unloaded tyre bottom must be below the attachment point (larger body z): z = " +
                          std::to_string(unloaded_bas_.z()) + " m is not greater than the attachment's " +
                          std::to_string(attachment_bas_.z()) + " m");

        const XmlNode stiffness = node.required_child("stiffness");
        stiffness_ = stiffness.quantity(dim::force / dim::length);
        if (!(stiffness_ > 0.0))
            stiffness.fail("<stiffness> must be positive");
        const XmlNode damping = node.required_child("damping");
        damping_ = damping.quantity(dim::force / dim::velocity);
        if (!(damping_ >= 0.0))
            damping.fail("<damping> must be zero or positive");

        // The bristle defaults to the strut's own spring and damper: its modes are then no faster than
        // the vertical ones, which the integrator step has to resolve anyway.
        friction_stiffness_ = stiffness_;
        if (auto t = node.child("tangential_stiffness")) {
            friction_stiffness_ = t->quantity(dim::force / dim::length);
            if (!(friction_stiffness_ > 0.0))
                t->fail("<tangential_stiffness> must be positive");
        }
        friction_damping_ = damping_;
        if (auto t = node.child("tangential_damping")) {
            friction_damping_ = t->quantity(dim::force / dim::velocity);
            if (!(friction_damping_ > 0.0))
                t->fail("<tangential_damping> must be positive");
        } else if (!(friction_damping_ > 0.0)) {
            damping.fail("with <damping> 0 the tyre friction needs a positive <tangential_damping>");
        }
        friction_factor_ = non_negative_factor(node, "friction_factor");
        rolling_factor_ = non_negative_factor(node, "rolling_factor");
        if (auto t = node.child("kinetic_speed")) {
            kinetic_speed_ = t->quantity(dim::velocity);
            if (!(kinetic_speed_ > 0.0))
                t->fail("<kinetic_speed> must be positive");
        }

        if (auto brake = node.attribute("brake")) {
            brake_ = ctx.read_signal(node, *brake);
            if (!(ctx.info(*brake_).dim == dim::none))
                node.fail("brake signal '" + *brake + "' must be dimensionless (0 released … 1 full braking)");
        }
        const auto steering = node.child("steering");
        const auto caster = node.child("caster");
        if (steering && caster)
            caster->fail("a wheel either steers or casters, not both");
        if (caster)
            caster_ = true;
        if (steering) {
            const std::string signal = steering->required_attribute("signal");
            steer_ = ctx.read_signal(*steering, signal);
            max_steer_ = steering->attribute_quantity("max", dim::angle);
            if (!(max_steer_ > 0.0) || !(max_steer_ < 0.5 * std::numbers::pi))
                steering->fail("attribute 'max' must be between 0 and 90 deg");
            const Dimension d = ctx.info(*steer_).dim;
            if (d == dim::angle)
                steer_is_angle_ = true;
            else if (!(d == dim::none))
                steering->fail("steering signal '" + signal + "' must be an angle (the wheel angle) or "
                               "dimensionless (−1 … 1 of 'max'); it is " + describe(d));
        }

        reach_ = std::max(attachment_bas_.norm(), unloaded_bas_.norm());
        limit_step(ctx);

        const std::string prefix = "gear/" + name() + "/";
        ctx.add_states({{prefix + "deflection-rolling", dim::length}, {prefix + "deflection-lateral", dim::length}});
        ctx.require_local_frame();
        out_normal_ = ctx.add_output(node, prefix + "normal-force", dim::force, "ground reaction along the ground normal");
        out_compression_ = ctx.add_output(node, prefix + "compression", dim::length, "strut compression from the unloaded tyre");
        out_compression_rate_ = ctx.add_output(node, prefix + "compression-rate", dim::velocity,
                                               "rate of compression: contact point velocity into the ground");
        out_friction_[0] = ctx.add_output(node, prefix + "friction-force-x", dim::force, "tyre friction, body x");
        out_friction_[1] = ctx.add_output(node, prefix + "friction-force-y", dim::force, "tyre friction, body y");
        out_friction_[2] = ctx.add_output(node, prefix + "friction-force-z", dim::force, "tyre friction, body z");
        out_on_ground_ = ctx.add_output(node, prefix + "on-ground", dim::none, "1 while the strut is compressed, else 0");
        out_slip_ = ctx.add_output(node, prefix + "slip-speed", dim::velocity,
                                   "sliding speed that the grip resists: lateral plus the braked share of rolling");
        out_rolling_ = ctx.add_output(node, prefix + "rolling-speed", dim::velocity,
                                      "contact point speed along the wheel's rolling direction");
        out_steer_ = ctx.add_output(node, prefix + "steer-angle", dim::angle, "wheel angle, positive nose right");
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        const Vec3& up_bas = flight.ground_up_bas;
        const double steer = steer_angle(io.signals);
        // Higher above the ground than the strut reaches from O, the tyre cannot touch it.
        const bool clear = flight.ground_distance > reach_;
        const StrutContact contact =
            clear ? StrutContact{} : strut_contact(attachment_bas_, unloaded_bas_, up_bas, flight.ground_distance);
        if (!contact.touching) {
            airborne(io, steer, out);
            return;
        }
        const Vec3 vel_contact_bas = flight.vel_bas + flight.omg_rel_bas.cross(contact.r_contact_bas);
        const double compression_rate = -up_bas.dot(vel_contact_bas);
        // Eq. 2.208 with the erratum: a tyre pushes, it never pulls.
        const double normal_force = std::max(0.0, stiffness_ * contact.compression + damping_ * compression_rate);
        // Contact axes: the wheel's heading (body x turned by the steering about body z) laid into the
        // ground plane, and the lateral axis to its right.
        const Vec3 heading_bas(std::cos(steer), std::sin(steer), 0.0);
        Vec3 rolling_bas = heading_bas - heading_bas.dot(up_bas) * up_bas;
        const double rolling_norm = rolling_bas.norm();
        rolling_bas = rolling_norm > 1e-9 ? Vec3(rolling_bas / rolling_norm) : up_bas.unitOrthogonal();
        const Vec3 lateral_bas = rolling_bas.cross(up_bas);

        TyreFrictionInput in;
        const Vec3 slip_bas = vel_contact_bas - vel_contact_bas.dot(up_bas) * up_bas;
        in.slip_velocity = Vec2(slip_bas.dot(rolling_bas), slip_bas.dot(lateral_bas));
        in.deflection = Vec2(io.x[0], io.x[1]);
        in.normal_force = normal_force;
        const Surface& surface = flight.ground->surface;
        in.mu_static = friction_factor_ * surface.mu_static;
        in.mu_kinetic = friction_factor_ * surface.mu_kinetic;
        in.mu_rolling = rolling_factor_ * surface.mu_rolling;
        in.kinetic_speed = kinetic_speed_;
        in.brake = brake_ ? std::clamp(io.signals[*brake_], 0.0, 1.0) : 0.0;
        in.caster = caster_;
        in.stiffness = friction_stiffness_;
        in.damping = friction_damping_;
        const TyreFrictionOutput friction = tyre_friction(in);
        io.xdot[0] = friction.deflection_rate.x();
        io.xdot[1] = friction.deflection_rate.y();

        const Vec3 friction_bas = friction.force.x() * rolling_bas + friction.force.y() * lateral_bas;
        const Vec3 for_bas = normal_force * up_bas + friction_bas;
        out.for_bas = for_bas;
        out.mom_bas = contact.r_contact_bas.cross(for_bas);
        if (!io.outputs_wanted)
            return;
        double* sig = io.signals;
        sig[out_normal_] = normal_force;
        sig[out_compression_] = contact.compression;
        sig[out_compression_rate_] = compression_rate;
        for (int i = 0; i < 3; ++i)
            sig[out_friction_[i]] = friction_bas[i];
        sig[out_on_ground_] = 1.0;
        sig[out_slip_] = friction.slip_speed;
        sig[out_rolling_] = in.slip_velocity.x();
        sig[out_steer_] = steer;
    }

private:
    // RK4 stays stable while |λ|·dt ≲ 2.8 for the fastest mode the strut and the tyre's bristle give on
    // the mass the contact point moves (schemas/wheel.md, "Step size"). That mass is at least
    // m_eff = 1/(1/m + d²/I_min), d the tyre's distance from the centre of mass; |λ| ≤ c/m_eff + √(k/m_eff)
    // bounds either root of m_eff·s² + c·s + k. The <mass> alone is the lightest the aircraft can be.
    void limit_step(BuildContext& ctx) const
    {
        const MassProperties& airframe = ctx.airframe();
        const double d2 = (unloaded_bas_ - airframe.cm_bas).squaredNorm();
        const double i_min = airframe.inertia_cm.diagonal().minCoeff();
        const double m_eff = 1.0 / (1.0 / airframe.mass + d2 / i_min);
        const auto rate = [m_eff](double k, double c) { return c / m_eff + std::sqrt(k / m_eff); };
        const double lambda = std::max(rate(stiffness_, damping_), rate(friction_stiffness_, friction_damping_));
        ctx.limit_step(2.8 / lambda, "wheel '" + name() + "': its strut and tyre on the aircraft's mass");
    }

    double steer_angle(const double* signals) const
    {
        if (!steer_)
            return 0.0;
        const double s = signals[*steer_];
        return steer_is_angle_ ? std::clamp(s, -max_steer_, max_steer_) : std::clamp(s, -1.0, 1.0) * max_steer_;
    }

    // Off the ground there is no normal force, so every friction limit is zero: F = 0 and the bristle
    // relaxes, δ̇ = −k_t·δ/c_t, which is what tyre_friction gives with F_N = 0.
    void airborne(const ComponentIo& io, double steer, ForceMoment& out) const
    {
        io.xdot[0] = -(friction_stiffness_ * io.x[0]) / friction_damping_;
        io.xdot[1] = -(friction_stiffness_ * io.x[1]) / friction_damping_;
        out = ForceMoment{};
        if (!io.outputs_wanted)
            return;
        double* sig = io.signals;
        for (SignalId id : {out_normal_, out_compression_, out_compression_rate_, out_friction_[0], out_friction_[1],
                            out_friction_[2], out_on_ground_, out_slip_, out_rolling_})
            sig[id] = 0.0;
        sig[out_steer_] = steer;
    }

    Vec3 attachment_bas_ = Vec3::Zero(), unloaded_bas_ = Vec3::Zero();
    double stiffness_ = 0.0, damping_ = 0.0;
    double friction_stiffness_ = 0.0, friction_damping_ = 0.0;
    double friction_factor_ = 1.0, rolling_factor_ = 1.0;
    double kinetic_speed_ = 0.5;
    std::optional<SignalId> brake_, steer_;
    bool steer_is_angle_ = false, caster_ = false;
    double max_steer_ = 0.0;
    double reach_ = 0.0; // the farthest point of the strut from O [m]
    SignalId out_normal_ = 0, out_compression_ = 0, out_compression_rate_ = 0, out_friction_[3] = {};
    SignalId out_on_ground_ = 0, out_slip_ = 0, out_rolling_ = 0, out_steer_ = 0;
};

} // namespace

void register_landing_gear(Registry& registry)
{
    registry.add(
        "wheel",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Wheel>(node, ctx);
        },
        "landing gear leg: strut spring-damper, bristle tyre friction, brakes, steering or castering");
}

} // namespace kestrel
