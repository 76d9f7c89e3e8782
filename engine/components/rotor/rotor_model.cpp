#include "components/rotor/rotor_model.h"

#include "components/rotor/inflow.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace kestrel {
namespace {

constexpr double g0 = 9.80665; // the blade weight's moment (eq. 2.175) uses standard gravity

// eq. 2.105 (counter-clockwise) and 2.106 (clockwise): rotor axes → control axes.
Mat3 rotor_to_control(double direction, double theta_1c, double theta_1s)
{
    const double c1 = std::cos(theta_1c), s1 = direction * std::sin(theta_1c);
    const double c2 = std::cos(theta_1s), s2 = std::sin(theta_1s);
    Mat3 roll, pitch;
    roll << 1.0, 0.0, 0.0, 0.0, c1, -s1, 0.0, s1, c1;
    pitch << c2, 0.0, -s2, 0.0, 1.0, 0.0, s2, 0.0, c2;
    return roll * pitch;
}

} // namespace

RotorPoint evaluate_rotor(const RotorModel& m, const RotorInput& in)
{
    RotorPoint out;
    const double omega = in.speed;
    if (!(omega > 0.0) || !(in.density > 0.0))
        return out; // a stopped rotor carries nothing (reversed flow is outside the model)
    const double tip_speed = omega * m.radius;

    // Hub velocity and rates in rotor, control and control-wind axes (eq. 2.101-2.108).
    const bool cyclic = in.cyclic_lateral != 0.0 || in.cyclic_longitudinal != 0.0; // never on a tail rotor
    const Mat3 bas2ctl =
        cyclic ? Mat3(rotor_to_control(m.direction, in.cyclic_lateral, in.cyclic_longitudinal) * m.bas2rot) : m.bas2rot;
    const Vec3 vel_ctl = bas2ctl * in.vel_hub_bas;
    const Vec3 omg_ctl = bas2ctl * in.omg_bas;
    const double u_horizontal = std::sqrt(vel_ctl.x() * vel_ctl.x() + vel_ctl.y() * vel_ctl.y());
    double cos_w = 1.0, sin_w = 0.0; // the wind's azimuth in the control axes, T(β) of eq. 2.107
    if (u_horizontal > 0.0) {
        cos_w = vel_ctl.x() / u_horizontal;
        sin_w = vel_ctl.y() / u_horizontal;
    }
    const double p_cw = cos_w * omg_ctl.x() + sin_w * omg_ctl.y();
    const double q_cw = -sin_w * omg_ctl.x() + cos_w * omg_ctl.y();

    BladeFlow flow;
    flow.mu = u_horizontal / tip_speed;      // eq. 2.121
    const double mu_z = vel_ctl.z() / tip_speed;
    flow.theta_0 = in.collective - m.twist * m.twist_reference;
    flow.twist = m.twist;
    flow.p = m.direction * p_cw / omega;     // the clockwise form of eq. 2.126 in the counter-clockwise one
    flow.q = q_cw / omega;

    // Thrust is linear in the uniform inflow and free of the flapping (blade_element.h). Momentum theory
    // acts on the lifting disc B²·πR² (the tip loss's effective area), so it sees C_T/B².
    const double sa2 = 0.5 * m.solidity * m.lift_slope, b2 = m.tip_loss * m.tip_loss;
    InflowProblem problem;
    problem.mu = flow.mu;
    problem.mu_z = mu_z;
    flow.lambda = mu_z;
    problem.thrust_at_zero = sa2 * thrust_integral(flow, m.tip_loss) / b2;
    problem.thrust_slope = sa2 * 0.5;
    problem.height_over_radius = m.ground_effect ? in.height_over_radius : 1e9;
    double lambda_m = in.lambda_m;
    if (m.inflow == RotorModel::Inflow::quasi_steady) {
        const InflowSolution s = solve_inflow(problem);
        out.inflow_iterations = s.iterations;
        out.inflow_converged = s.converged;
        lambda_m = s.lambda_momentum;
    }
    const double lambda_i = ground_effect_factor(problem.height_over_radius, flow.mu, lambda_m) * lambda_m;
    const double ct_disc = inflow_thrust(problem, lambda_m), ct = b2 * ct_disc;
    if (m.inflow == RotorModel::Inflow::dynamic) // dv_m/dt = ΩR·Ω·dλ_m/dΨ
        out.induced_velocity_rate = tip_speed * omega * dynamic_inflow_rate(problem, lambda_m, ct_disc);
    flow.lambda = mu_z - lambda_i; // eq. 2.122
    flow.lambda_1c = m.glauert ? glauert_lambda_1c(lambda_i, flow.mu, mu_z) : 0.0;

    // Flapping (eq. 2.200-2.205 as solved in blade_element.h), with the Lock number at this density.
    BladeProperties blade;
    blade.tip_loss = m.tip_loss;
    blade.lock = in.density * m.lock_per_density;
    blade.flap_frequency_squared = m.flap_frequency_squared;
    blade.weight = g0 * m.blade_first_moment / (m.blade_inertia * omega * omega);
    const Flapping flap = solve_flapping(flow, blade);

    // Forces along the control-wind axes, then into body axes.
    const double kd = (m.drag_0 + m.drag_2 * ct * ct) / m.lift_slope; // eq. 2.98, over a
    const double force_scale = in.density * m.disc_area * tip_speed * tip_speed * sa2;
    const double x_cw = force_scale * longitudinal_force_integral(flow, flap, m.tip_loss, kd);
    const double y_cw = force_scale * m.direction * lateral_force_integral(flow, flap, m.tip_loss);
    const double thrust = in.density * m.disc_area * tip_speed * tip_speed * ct;
    const Vec3 for_ctl(cos_w * x_cw - sin_w * y_cw, sin_w * x_cw + cos_w * y_cw, -thrust);
    const Mat3 ctl2bas = bas2ctl.transpose();
    out.for_bas = ctl2bas * for_ctl;

    // The disc's upward normal (the tip-path plane), from control-wind to rotor axes: β_1c > 0 tilts
    // it forward, β_1s > 0 lifts the blade at Ψ = 90°, the right side for a counter-clockwise rotor.
    const Vec3 n_cw(flap.beta_1c, -m.direction * flap.beta_1s, -1.0);
    const Vec3 n_ctl(cos_w * n_cw.x() - sin_w * n_cw.y(), sin_w * n_cw.x() + cos_w * n_cw.y(), n_cw.z());
    const Vec3 n_rot = m.bas2rot * (ctl2bas * n_ctl);
    if (in.want_angles) {
        out.disc_tilt_aft = std::atan2(-n_rot.x(), -n_rot.z());
        out.disc_tilt_right = std::atan2(n_rot.y(), -n_rot.z());
    }
    // The hinge offset's hub moment: each blade's centrifugal pull, at offset e from the shaft, tilted
    // with the disc: N_b/2·e·S_B·Ω² per rad (roll with a right tilt, pitch up with an aft tilt).
    const double k_hub = m.hub_stiffness * omega * omega;
    const Vec3 hub_rot(k_hub * n_rot.y() / -n_rot.z(), k_hub * -n_rot.x() / -n_rot.z(), 0.0);

    const double cq = sa2 * torque_integral(flow, flap, m.tip_loss, kd);
    out.torque = in.density * m.disc_area * tip_speed * tip_speed * m.radius * cq;
    // On the airframe: the force at the hub, the hub moment, and the air's torque on the rotor (its
    // reaction through the engines is inside the drivetrain; see engine/README.md, Shafts).
    out.mom_bas = m.hub_bas.cross(out.for_bas) + m.bas2rot.transpose() * hub_rot - out.torque * m.spin_bas;

    out.thrust = thrust;
    out.thrust_coefficient = ct;
    out.torque_coefficient = cq;
    out.mu = flow.mu;
    out.mu_z = mu_z;
    out.lambda_i = lambda_i;
    out.lambda_1c = flow.lambda_1c;
    out.lambda_m = lambda_m;
    if (in.want_angles)
        out.wake_skew = std::atan2(flow.mu, lambda_i - mu_z);
    out.lock_number = blade.lock;
    out.flapping = flap;
    if (!out.inflow_converged) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        out.for_bas.setConstant(nan);
        out.mom_bas.setConstant(nan);
        out.torque = nan;
    }
    return out;
}

} // namespace kestrel
