// The rotor's blade-element integrals in closed form (model document section 2.5.4, "Blade Element
// Theory", with the errata's rule that the closed forms must equal a quadrature of the same integrals).
//
// Everything is non-dimensional and in the control-wind axes: the no-feathering plane (the control axes
// of eq. 2.104-2.106) turned about its z axis so that the hub's air velocity has no lateral part
// (eq. 2.107-2.108). Velocities are divided by ΩR, rates by Ω, the span station by R (x = r/R). The
// azimuth Ψ is zero over the tail and grows in the sense of rotation. The integrands are those of
// eq. 2.95-2.133 and 2.150-2.157 under their small-angle assumptions (eq. 2.115-2.116, 2.127-2.129,
// 2.151-2.152):
//   u_T = x + μ·sinΨ                                                        (eq. 2.123)
//   u_P = λ − λ_1c·x·cosΨ − x·dβ/dΨ − μ·β·cosΨ + p̄·x·sinΨ + q̄·x·cosΨ     (eq. 2.124, 2.91)
//   θ(x) = θ_0 + θ_t·x                                   (linear twist; no cyclic in these axes)
//   β(Ψ) = β_0 + β_1c·cosΨ + β_1s·sinΨ                                      (eq. 2.138)
// Lift acts over 0 ≤ x ≤ B (the tip-loss factor, eq. 2.134), profile drag over the whole blade.
// The formulas are written for a counter-clockwise rotor; a clockwise one uses them with p̄ negated
// (eq. 2.126 against 2.124, 2.166 against 2.165) and its lateral force negated (rotor.cpp).
//
// Where these differ from the document's printed results (tests/unit/rotor_quadrature_test.cpp shows
// each against a numerical quadrature):
// - thrust (eq. 2.148-2.149): the printed β_1c·μ·B/4 term is not in the integral. The −μβcosΨ·x and
//   −x·(dβ/dΨ)·μ·sinΨ parts of u_P·u_T cancel in the mean; the term is the first of the two alone.
// - torque (eq. 2.159-2.162): the squared flapping terms (β_1c² + β_1s²)/8 and μ²(3β_1c² + β_1s²)/16
//   enter with a minus sign, as the −u_P² part of eq. 2.157 requires; the printed signs are plus.
// - flapping (eq. 2.200-2.205): the same harmonic balance, extended with the twist, Glauert's λ_1c,
//   and the flap frequency ν² = 1 + e·S_B/J_B of a hinge at offset e; with ν² = 1, θ_t = λ_1c = 0 it is
//   the printed result.
#pragma once

namespace kestrel {

struct BladeFlow {
    double mu = 0.0;     // μ = u_cw/(ΩR), advance ratio in the disc's plane (eq. 2.121)
    double lambda = 0.0; // λ = (w_cw − v_i0)/(ΩR), inflow through the disc, positive up (eq. 2.122)
    double lambda_1c = 0.0; // Glauert's longitudinal inflow harmonic (eq. 2.91)
    double theta_0 = 0.0;   // blade pitch at x = 0 [rad]
    double twist = 0.0;     // θ_t, pitch change from x = 0 to x = 1 [rad]
    double p = 0.0, q = 0.0; // p_cw/Ω, q_cw/Ω (counter-clockwise form: a clockwise rotor passes −p)
};

struct BladeProperties {
    double tip_loss = 1.0;  // B
    double lock = 8.0;      // γ = ρ·a·c·R⁴/J_B
    double flap_frequency_squared = 1.0; // ν² = 1 + e·S_B/J_B
    double weight = 0.0;    // g·S_B/(J_B·Ω²), the blade weight's moment about the hinge (eq. 2.175)
};

struct Flapping {
    double beta_0 = 0.0, beta_1c = 0.0, beta_1s = 0.0; // [rad], relative to the no-feathering plane
};

// The harmonic balance of the flapping equation (eq. 2.181 with ν²):
//   d²β/dΨ² + ν²·β = (γ/2)·∫₀ᴮ x·(θ·u_T² + u_P·u_T) dx + 2·(p̄·cosΨ − q̄·sinΨ) − g·S_B/(J_B·Ω²),
// projected on 1, cosΨ and sinΨ: three linear equations in β_0, β_1c, β_1s, solved exactly.
Flapping solve_flapping(const BladeFlow& flow, const BladeProperties& blade);

// The means over Ψ of the span integrals, each to be multiplied by σ·a/2 (σ the solidity, a the lift
// slope) for the coefficient:
//   thrust  C_T = σa/2 · T̄,  T̄ = mean ∫₀ᴮ (θ·u_T² + u_P·u_T) dx                      (eq. 2.134-2.135)
//   torque  C_Q = σa/2 · Q̄,  Q̄ = mean [∫₀¹ x·(C_D/a)·u_T² dx − ∫₀ᴮ x·(θ·u_P·u_T + u_P²) dx]  (eq. 2.154-2.157)
//   in-plane forces along x_cw (forward) and y_cw (right), from each element's lift tilted with its
//   flapping, the in-plane part of lift (φ·dL) and profile drag:
//   X̄ = mean [∫₀ᴮ (β·cosΨ·(θu_T² + u_Pu_T) + sinΨ·(θu_Pu_T + u_P²)) dx − ∫₀¹ (C_D/a)·u_T²·sinΨ dx]
//   Ȳ = mean [∫₀ᴮ (−β·sinΨ·(θu_T² + u_Pu_T) + cosΨ·(θu_Pu_T + u_P²)) dx − ∫₀¹ (C_D/a)·u_T²·cosΨ dx]
// The force coefficients are per ρ·πR²·(ΩR)², the torque's per ρ·πR²·(ΩR)²·R.
double thrust_integral(const BladeFlow& flow, double tip_loss);
double torque_integral(const BladeFlow& flow, const Flapping& flap, double tip_loss, double drag_over_slope);
double longitudinal_force_integral(const BladeFlow& flow, const Flapping& flap, double tip_loss, double drag_over_slope);
double lateral_force_integral(const BladeFlow& flow, const Flapping& flap, double tip_loss);

} // namespace kestrel
