#include "components/gear/tyre_friction.h"

#include <algorithm>
#include <cmath>

namespace kestrel {

double friction_coefficient(double mu_static, double mu_kinetic, double slip_speed, double kinetic_speed)
{
    const double s = slip_speed / kinetic_speed;
    return mu_kinetic + (mu_static - mu_kinetic) / (1.0 + s * s);
}

TyreFrictionOutput tyre_friction(const TyreFrictionInput& in)
{
    TyreFrictionOutput out;
    const double b = std::clamp(in.brake, 0.0, 1.0);
    const Vec2& v = in.slip_velocity;
    // A free-rolling wheel slides only sideways; braking adds its share of the rolling-axis slip. A
    // caster slides only as far as it is braked.
    out.slip_speed = in.caster ? b * v.norm() : std::hypot(b * v.x(), v.y());
    const double mu_grip = friction_coefficient(in.mu_static, in.mu_kinetic, out.slip_speed, in.kinetic_speed);
    const double fn = std::max(in.normal_force, 0.0);
    // Brakes blend rolling friction into full braking friction.
    const double limit_rolling = fn * ((1.0 - b) * in.mu_rolling + b * mu_grip);
    const double limit_lateral = in.caster ? limit_rolling : fn * mu_grip;
    const double limit_total = std::max(limit_rolling, limit_lateral);

    const Vec2 stick = -in.stiffness * in.deflection - in.damping * v;
    // A caster has one limit in every direction: only the circle, so the force stays along the slip.
    Vec2 f = in.caster ? stick
                       : Vec2(std::clamp(stick.x(), -limit_rolling, limit_rolling),
                              std::clamp(stick.y(), -limit_lateral, limit_lateral));
    const double magnitude = f.norm();
    if (magnitude > limit_total)
        f *= limit_total / magnitude;
    out.force = f;
    out.slipping = f != stick;
    out.deflection_rate = -(f + in.stiffness * in.deflection) / in.damping;
    return out;
}

} // namespace kestrel
