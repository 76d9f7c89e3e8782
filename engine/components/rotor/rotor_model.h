// A helicopter rotor (model document section 2.5.4): what <main_rotor> and <tail_rotor> read, and one
// evaluation of it, free of the component plumbing so it can be tested on its own.
//
// Axes (section 2.5.4, "Coordinate Systems"): the rotor axes sit at the hub with z down along the
// shaft; they are the body axes pitched forward by the shaft inclination ε (eq. 2.103) and rolled by
// the cant (a tail rotor's). The control axes are the rotor axes turned by the swashplate's cyclic
// angles (eq. 2.104-2.106), so there is no cyclic feathering in them; the control-wind axes are those
// turned about z into the hub's relative wind (eq. 2.107-2.108). The flapping and the blade-element
// integrals (blade_element.h) live in the control-wind axes; the disc (tip-path plane) is the control
// plane tilted by the flapping.
#pragma once

#include "components/rotor/blade_element.h"
#include "math/rotation.h"
#include "xml/document.h"

namespace kestrel {

struct RotorModel {
    enum class Inflow { quasi_steady, dynamic };

    double direction = 1.0;        // +1 counter-clockwise seen from above (from −z_rotor), −1 clockwise
    Vec3 hub_bas = Vec3::Zero();   // [m], from the body reference point
    Mat3 bas2rot = Mat3::Identity();
    int blades = 0;
    double radius = 0.0, chord = 0.0, hinge_offset = 0.0; // [m]
    double blade_mass = 0.0, blade_first_moment = 0.0, blade_inertia = 0.0; // about the hinge: kg, kg·m, kg·m²
    double lift_slope = 0.0;       // a [1/rad]
    double tip_loss = 1.0;         // B
    double drag_0 = 0.0, drag_2 = 0.0; // C_D = δ0 + δ2·C_T² (eq. 2.98)
    double twist = 0.0;            // θ_t [rad] from root to tip (linear)
    double twist_reference = 0.0;  // r/R where the collective signal is the blade's pitch
    double nominal_speed = 0.0;    // Ω at 100 % [rad/s], of the rotor (not of the shaft)
    double polar_inertia = 0.0;    // of the blades and hub about the shaft [kg·m²]
    Inflow inflow = Inflow::dynamic;
    bool glauert = true;           // Glauert's λ_1c (eq. 2.91-2.94)
    bool ground_effect = true;

    // Derived at load.
    double solidity = 0.0;         // σ = N_b·c/(πR)
    double disc_area = 0.0;        // πR²
    double hub_stiffness = 0.0;    // N_b/2·e·S_B: hub moment per rad of disc tilt, per Ω² [kg·m²]
    double flap_frequency_squared = 1.0; // ν² = 1 + e·S_B/J_B
    double lock_per_density = 0.0; // a·c·R⁴/J_B: the Lock number per kg/m³
    Vec3 spin_bas = Vec3::UnitZ(); // the rotor's angular velocity direction in body axes
};

// The swashplate and the hub's flow, one evaluation.
struct RotorInput {
    double speed = 0.0;          // Ω [rad/s]
    double density = 0.0;        // [kg/m³]
    Vec3 vel_hub_bas = Vec3::Zero(); // the hub's velocity relative to the air (eq. 2.101)
    Vec3 omg_bas = Vec3::Zero();     // body rates relative to the air (eq. 2.102)
    double collective = 0.0;     // blade pitch at the twist reference [rad]
    double cyclic_lateral = 0.0; // θ_1c [rad] (eq. 2.105-2.106)
    double cyclic_longitudinal = 0.0; // θ_1s [rad]: positive tilts the control axes (and the disc) aft
    double height_over_radius = 1e9; // hub over the ground along the shaft, over R
    double lambda_m = 0.0;       // dynamic inflow: the state λ_m = v_i/(ΩR) before the ground effect
    bool want_angles = true;     // compute the disc's tilt and the wake skew (outputs only)
};

struct RotorPoint {
    Vec3 for_bas = Vec3::Zero(), mom_bas = Vec3::Zero(); // on the airframe, about the body reference point
    double torque = 0.0;          // the air's torque against the rotation [N·m]
    double thrust = 0.0;          // along −z of the control axes [N]
    double thrust_coefficient = 0.0, torque_coefficient = 0.0;
    double mu = 0.0, mu_z = 0.0, lambda_i = 0.0, lambda_1c = 0.0, lambda_m = 0.0;
    double lock_number = 0.0;     // γ at this density
    double wake_skew = 0.0;       // χ = atan(μ/(λ_i − μ_z)) (eq. 2.94), 0 in hover, π/2 edgewise
    Flapping flapping;            // in the control-wind axes
    double disc_tilt_aft = 0.0, disc_tilt_right = 0.0; // the disc against the rotor axes (the shaft) [rad]
    double induced_velocity_rate = 0.0; // dynamic inflow: dv_m/dt of the state v_m = λ_m·ΩR [m/s²]
    int inflow_iterations = 0;
    bool inflow_converged = true;
};

RotorPoint evaluate_rotor(const RotorModel& m, const RotorInput& in);

// Reads the rotor's parameters; `tail` for <tail_rotor> (no cyclic). Errors are located at `node`.
RotorModel read_rotor(const XmlNode& node, bool tail);

} // namespace kestrel
