// The rotor's uniform induced inflow from momentum theory (model document section 2.5.4, "Momentum
// Theory", eq. 2.63-2.94, with the errata to eq. 2.79-2.81), and the corrections applied to it.
//
// Velocities are divided by the tip speed ΩR. λ_i is the induced inflow, positive down through the
// disc; μ the advance ratio in the disc's plane; μ_z = w/(ΩR) the hub's velocity along the rotor's z axis
// (down), so μ_z > 0 is a descent through the disc and μ_z < 0 a climb (μ_C = −μ_z of eq. 2.73).
#pragma once

namespace kestrel {

// Axial flight (μ = 0), continuous in μ_z, with λ_h = √(C_T/2) (eq. 2.76):
//   climb and hover, μ_z ≤ 0:       λ_i = μ_z/2 + √((μ_z/2)² + λ_h²)        (eq. 2.78)
//   0 < μ_z ≤ 1.5·λ_h:               λ_i = λ_h + μ_z                          (eq. 2.80, errata's range)
//   1.5·λ_h < μ_z ≤ 2·λ_h:           λ_i = 7·λ_h − 3·μ_z                      (eq. 2.81, errata's range)
//   windmill brake, μ_z > 2·λ_h:     λ_i = μ_z/2 − √((μ_z/2)² − λ_h²)        (eq. 2.79, errata's sign)
// The branches meet at 0 (λ_h), 1.5·λ_h (2.5·λ_h) and 2·λ_h (λ_h).
double axial_inflow(double mu_z, double lambda_h);

// The weight of the axial descent formulas against forward flight's eq. 2.90 at (μ, μ_z): 0 outside
// descent, 1 in axial descent, falling linearly to 0 where μ reaches μ_z/√8. Beyond that eq. 2.90 has
// one root, λ_i·√(μ² + (μ_z − λ_i)²) being monotonic in λ_i; closer to the axis the vortex-ring and
// windmill states are where momentum theory in forward flight has no unique answer.
double descent_weight(double mu, double mu_z);

// Cheeseman and Bennett's ground effect on the induced velocity, k = 1 − (R/4z)²/(1 + (μ/λ_i)²), for
// the hub at height z over the ground along the rotor axis; the height is floored at R/2.
double ground_effect_factor(double height_over_radius, double mu, double lambda_i);

// Glauert's longitudinal harmonic λ_1c (eq. 2.91-2.94), from the wake angle χ = atan(μ/(λ_i0 − μ_z)) in
// [0, π]: λ_1c = λ_i0·tan(χ/2) for χ < π/2, λ_i0·cot(χ/2) beyond (the two meet at π/2).
double glauert_lambda_1c(double lambda_i0, double mu, double mu_z);

// The rotor's thrust coefficient falls linearly with the induced inflow at fixed controls and
// flapping-free flow: C_T = thrust_at_zero − thrust_slope·λ_i (blade_element.h: σa/2·B²/2 per λ).
struct InflowProblem {
    double mu = 0.0, mu_z = 0.0;
    double thrust_at_zero = 0.0, thrust_slope = 0.0; // C_T at λ_i = 0, and −dC_T/dλ_i (≥ 0)
    double height_over_radius = 1e9;                 // for the ground effect
};

struct InflowSolution {
    double lambda_i = 0.0;       // the induced inflow, ground effect included
    double lambda_momentum = 0.0; // λ_m, the momentum-theory value before the ground effect (λ_i = k·λ_m)
    double thrust = 0.0;         // C_T at λ_i
    int iterations = 0;
    bool converged = false;
};

// What momentum theory asks of λ_m at thrust C_T: the descent weight's mix of the axial formula and
// eq. 2.90 written as λ_m = C_T/(2·√(μ² + (μ_z − λ_m)²)).
double momentum_inflow_target(const InflowProblem& problem, double lambda_m, double thrust);

// Pitt and Peters' uniform dynamic inflow, (8/3π)·dλ_m/dΨ = 2V'·(target − λ_m), written without dividing
// by the mass-flow velocity V' = √(μ² + (μ_z − λ_m)²) so that it stays finite where V' = 0 (a rotor
// started with no inflow). Returns dλ_m/dΨ; its time constant in hover is (8/3π)/(4·λ·Ω) seconds.
double dynamic_inflow_rate(const InflowProblem& problem, double lambda_m, double thrust);

// C_T at λ_m, with the ground effect's λ_i = k·λ_m.
double inflow_thrust(const InflowProblem& problem, double lambda_m);

// Solves λ_m = momentum_inflow_target(λ_m, C_T(k·λ_m)) by Newton's method safeguarded by bisection on a
// bracket of the root, to |Δλ| ≤ inflow_tolerance, in at most inflow_max_iterations. A solve that does
// not converge says so (converged = false); the rotor then makes its loads NaN, so the run stops
// instead of flying an unbalanced inflow.
constexpr double inflow_tolerance = 1e-12;
constexpr int inflow_max_iterations = 60;
InflowSolution solve_inflow(const InflowProblem& problem);

} // namespace kestrel
