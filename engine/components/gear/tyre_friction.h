// Tyre friction in the ground plane as a bristle: a spring k_t and damper c_t between the contact point
// and the ground, in series with a Coulomb slider that lets go at the friction limit (eq. 2.209,
// F_T ≤ μ·F_N). The bristle's deflection δ is a state, so a parked aircraft is held by a spring and
// does not creep as a velocity-regularised Coulomb law does.
//
//   F_stick = −k_t·δ − c_t·v          (what the bristle would give if it held)
//   F       = F_stick clamped to the limits (rolling axis, lateral axis, then the friction circle)
//   δ̇       = −(F + k_t·δ)/c_t        (= v while it holds; relaxes toward −F/k_t while it slips)
//
// While it holds, the eigenvalues are those of the spring-damper on the aircraft's mass; while it slips,
// δ relaxes at the rate k_t/c_t whatever the slip speed, so high slip speeds (a rolling wheel, a skid)
// add no stiffness for the integrator.
#pragma once

#include <Eigen/Core>

namespace kestrel {

using Vec2 = Eigen::Vector2d;

struct TyreFrictionInput {
    Vec2 slip_velocity = Vec2::Zero(); // contact point over the ground: [rolling direction, lateral right] [m/s]
    Vec2 deflection = Vec2::Zero();    // bristle deflection δ, same axes [m]
    double normal_force = 0.0;         // F_N ≥ 0 [N]
    double mu_static = 0.0, mu_kinetic = 0.0, mu_rolling = 0.0;
    double kinetic_speed = 0.5;        // slip speed at which μ is halfway from static to kinetic [m/s]
    double brake = 0.0;                // 0: free rolling, 1: full braking friction along the rolling axis
    bool caster = false;               // free to swivel: the rolling limit applies in every direction
    double stiffness = 0.0;            // k_t > 0 [N/m]
    double damping = 0.0;              // c_t > 0 [N·s/m]
};

struct TyreFrictionOutput {
    Vec2 force = Vec2::Zero();           // on the aircraft, [rolling, lateral] [N]
    Vec2 deflection_rate = Vec2::Zero(); // δ̇ [m/s]
    double slip_speed = 0.0;             // the part of the slip that the grip resists [m/s]
    bool slipping = false;               // the bristle is at a limit
};

// Friction coefficient between static (no slip) and kinetic (slip ≫ kinetic_speed).
double friction_coefficient(double mu_static, double mu_kinetic, double slip_speed, double kinetic_speed);

TyreFrictionOutput tyre_friction(const TyreFrictionInput& in);

} // namespace kestrel
