#include "components/rotor/inflow.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace kestrel {

double axial_inflow(double mu_z, double lambda_h)
{
    if (mu_z <= 0.0)
        return 0.5 * mu_z + std::sqrt(0.25 * mu_z * mu_z + lambda_h * lambda_h);
    if (mu_z <= 1.5 * lambda_h)
        return lambda_h + mu_z;
    if (mu_z <= 2.0 * lambda_h)
        return 7.0 * lambda_h - 3.0 * mu_z;
    return 0.5 * mu_z - std::sqrt(std::max(0.25 * mu_z * mu_z - lambda_h * lambda_h, 0.0));
}

double descent_weight(double mu, double mu_z)
{
    if (!(mu_z > 0.0))
        return 0.0;
    return std::clamp(1.0 - std::sqrt(8.0) * mu / mu_z, 0.0, 1.0);
}

double ground_effect_factor(double height_over_radius, double mu, double lambda_i)
{
    const double z = std::max(height_over_radius, 0.5);
    const double r4z = 1.0 / (4.0 * z);
    const double l2 = lambda_i * lambda_i;
    return 1.0 - r4z * r4z * l2 / (l2 + mu * mu + std::numeric_limits<double>::min());
}

double glauert_lambda_1c(double lambda_i0, double mu, double mu_z)
{
    // With χ = atan2(μ, d), d = λ_i0 − μ_z, and r = √(μ² + d²): tan(χ/2) = μ/(r + d) = (r − d)/μ, whose
    // first form is exact for χ < π/2 (d > 0) and the second's reciprocal, cot(χ/2) = (r + d)/μ, beyond.
    const double d = lambda_i0 - mu_z, r = std::sqrt(mu * mu + d * d);
    if (d > 0.0)
        return lambda_i0 * mu / (r + d);
    return mu > 0.0 ? lambda_i0 * (r + d) / mu : 0.0;
}

double inflow_thrust(const InflowProblem& pb, double lambda_m)
{
    const double k = ground_effect_factor(pb.height_over_radius, pb.mu, lambda_m);
    return pb.thrust_at_zero - pb.thrust_slope * k * lambda_m;
}

double momentum_inflow_target(const InflowProblem& pb, double lambda_m, double thrust)
{
    // Momentum theory holds for the magnitude of the thrust; a reversed thrust reverses the flow.
    const double sign = thrust < 0.0 ? -1.0 : 1.0;
    const double mu_z = sign * pb.mu_z, lm = sign * lambda_m, half_ct = 0.5 * sign * thrust;
    const double w = descent_weight(pb.mu, mu_z);
    double target = 0.0;
    if (w < 1.0) {
        const double v = std::sqrt(pb.mu * pb.mu + (mu_z - lm) * (mu_z - lm)); // V'/(ΩR) (eq. 2.84)
        target += (1.0 - w) * half_ct / std::max(v, 1e-9);
    }
    if (w > 0.0)
        target += w * axial_inflow(mu_z, std::sqrt(half_ct));
    return sign * target;
}

double dynamic_inflow_rate(const InflowProblem& pb, double lambda_m, double thrust)
{
    const double sign = thrust < 0.0 ? -1.0 : 1.0;
    const double mu_z = sign * pb.mu_z, lm = sign * lambda_m, half_ct = 0.5 * sign * thrust;
    const double w = descent_weight(pb.mu, mu_z);
    const double v = std::sqrt(pb.mu * pb.mu + (mu_z - lm) * (mu_z - lm));
    double forcing = 2.0 * (1.0 - w) * half_ct - 2.0 * v * lm;
    if (w > 0.0)
        forcing += 2.0 * v * w * axial_inflow(mu_z, std::sqrt(half_ct));
    return sign * 3.0 * std::numbers::pi / 8.0 * forcing;
}

namespace {

// dR/dλ_m of R = λ_m − target(λ_m, C_T(k·λ_m)): exact where eq. 2.90 alone sets the target (w = 0),
// R = λ − C_T/(2V) with V = √(μ² + (μ_z − λ)²); by central differences in descent's blend.
template <class Residual>
double residual_slope(const InflowProblem& pb, double lm, const Residual& residual)
{
    const double ct = inflow_thrust(pb, lm);
    if (descent_weight(pb.mu, ct < 0.0 ? -pb.mu_z : pb.mu_z) > 0.0) {
        const double h = 1e-7 * std::max(std::abs(lm), 1e-3);
        return (residual(lm + h) - residual(lm - h)) / (2.0 * h);
    }
    const double z = std::max(pb.height_over_radius, 0.5), g2 = 1.0 / (16.0 * z * z);
    const double l2 = lm * lm, m2 = pb.mu * pb.mu, den = l2 + m2 + std::numeric_limits<double>::min();
    const double k = 1.0 - g2 * l2 / den, dk = -g2 * 2.0 * lm * m2 / (den * den);
    const double dct = -pb.thrust_slope * (k + lm * dk);
    const double dz = pb.mu_z - lm, v = std::max(std::sqrt(m2 + dz * dz), 1e-9);
    return 1.0 - (0.5 * dct / v + 0.5 * ct * dz / (v * v * v));
}

} // namespace

InflowSolution solve_inflow(const InflowProblem& pb)
{
    auto residual = [&](double lm) { return lm - momentum_inflow_target(pb, lm, inflow_thrust(pb, lm)); };
    InflowSolution s;
    // Bracket: the residual is −target(0) at zero, and grows without bound in the thrust's direction.
    const double ct0 = pb.thrust_at_zero;
    const double dir = ct0 < 0.0 ? -1.0 : 1.0;
    double lo = 0.0, r_lo = residual(0.0);
    if (r_lo == 0.0) {
        s.converged = true;
        return s;
    }
    double hi = dir * (std::sqrt(0.5 * std::abs(ct0)) + std::abs(pb.mu_z) + 1e-6), r_hi = residual(hi);
    for (int k = 0; k < 60 && (r_hi > 0.0) == (r_lo > 0.0); ++k) {
        lo = hi;
        r_lo = r_hi;
        hi *= 2.0;
        r_hi = residual(hi);
    }
    if ((r_hi > 0.0) == (r_lo > 0.0))
        return s;
    // Newton from the hover estimate, falling back to bisection whenever a step leaves the bracket.
    double x = std::clamp(dir * std::sqrt(0.5 * std::abs(ct0)), std::min(lo, hi), std::max(lo, hi));
    double r = residual(x);
    for (s.iterations = 1; s.iterations <= inflow_max_iterations; ++s.iterations) {
        if ((r > 0.0) == (r_lo > 0.0)) {
            lo = x;
            r_lo = r;
        } else {
            hi = x;
        }
        const double slope = residual_slope(pb, x, residual);
        double next = x - r / slope;
        const bool inside = slope != 0.0 && next > std::min(lo, hi) && next < std::max(lo, hi);
        if (!inside)
            next = 0.5 * (lo + hi);
        const double step = next - x;
        x = next;
        r = residual(x);
        if (std::abs(step) <= inflow_tolerance || r == 0.0) {
            s.converged = true;
            break;
        }
    }
    s.lambda_momentum = x;
    s.lambda_i = ground_effect_factor(pb.height_over_radius, pb.mu, x) * x;
    s.thrust = inflow_thrust(pb, x);
    return s;
}

} // namespace kestrel
