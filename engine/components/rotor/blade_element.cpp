// The closed forms of blade_element.h, integrated symbolically term by term from the integrands there
// (azimuth first, then span, as eq. 2.134). tests/unit/rotor_quadrature_test.cpp checks each against a
// Gauss quadrature of the same integrands.
#include "components/rotor/blade_element.h"

#include <cmath>

namespace kestrel {
namespace {

struct Powers {
    double b, b2, b3, b4, b5;
    explicit Powers(double B) : b(B), b2(B * B), b3(B * B * B), b4(b2 * b2), b5(b4 * B) {}
};

} // namespace

Flapping solve_flapping(const BladeFlow& f, const BladeProperties& blade)
{
    const Powers B(blade.tip_loss);
    const double g = blade.lock, nu2 = blade.flap_frequency_squared, mu2 = f.mu * f.mu;
    // Coning (the mean): ν²·β_0 = γ/2·(mean flap moment) − weight (eq. 2.200 with the twist).
    const double c0 = g * (B.b3 * f.lambda / 6.0 + B.b3 * f.mu * f.p / 12.0 + f.theta_0 * (B.b4 + B.b2 * mu2) / 8.0 +
                           f.twist * (B.b5 / 10.0 + B.b3 * mu2 / 12.0)) -
                      blade.weight;
    // The cos Ψ and sin Ψ harmonics (eq. 2.198): the 2×2 system of β_1c and β_1s, with β_0 in the second.
    const double k = 0.5 * (nu2 - 1.0);
    const double a11 = k, a12 = g * (B.b4 / 16.0 + B.b2 * mu2 / 32.0);
    const double a21 = g * (B.b2 * mu2 / 32.0 - B.b4 / 16.0), a22 = k;
    const double a10 = g * B.b3 * f.mu / 12.0;
    const double c1 = g * B.b4 * (f.q - f.lambda_1c) / 16.0 + f.p;
    const double c2 = g * (B.b2 * f.lambda * f.mu / 8.0 + B.b3 * f.mu * f.theta_0 / 6.0 + B.b4 * f.mu * f.twist / 8.0 +
                           B.b4 * f.p / 16.0) -
                      f.q;
    Flapping out;
    out.beta_0 = c0 / nu2;
    const double r1 = c1 - a10 * out.beta_0;
    const double det = a11 * a22 - a12 * a21; // > 0: a12 > 0 > a21 while μ² < 2B²
    out.beta_1c = (r1 * a22 - a12 * c2) / det;
    out.beta_1s = (a11 * c2 - a21 * r1) / det;
    return out;
}

double thrust_integral(const BladeFlow& f, double tip_loss)
{
    const Powers B(tip_loss);
    const double mu2 = f.mu * f.mu;
    return B.b2 * f.lambda / 2.0 + B.b2 * f.mu * f.p / 4.0 + f.theta_0 * (B.b3 / 3.0 + B.b * mu2 / 2.0) +
           f.twist * (B.b4 + B.b2 * mu2) / 4.0;
}

double torque_integral(const BladeFlow& f, const Flapping& fl, double tip_loss, double kd)
{
    const Powers B(tip_loss);
    const double mu = f.mu, mu2 = mu * mu, lam = f.lambda, l1c = f.lambda_1c, p = f.p, q = f.q;
    const double b0 = fl.beta_0, b1c = fl.beta_1c, b1s = fl.beta_1s;
    const double profile = kd * (1.0 + mu2) / 4.0; // eq. 2.155
    const double induced =
        -lam * (B.b3 * f.theta_0 / 3.0 + B.b4 * f.twist / 4.0) - B.b2 * lam * lam / 2.0 + B.b2 * lam * mu * b1c / 2.0 -
        B.b2 * mu2 * b0 * b0 / 4.0 - b1c * b1c * (B.b4 / 8.0 + 3.0 * B.b2 * mu2 / 16.0) -
        b1s * b1s * (B.b4 / 8.0 + B.b2 * mu2 / 16.0) + B.b3 * mu * b0 * (q - b1s - l1c) / 3.0 +
        B.b4 * b1s * (q - l1c) / 4.0 - B.b4 * b1c * p / 4.0 - B.b4 * l1c * l1c / 8.0 + B.b4 * l1c * q / 4.0 -
        B.b4 * (p * p + q * q) / 8.0 - mu * p * (B.b3 * f.theta_0 / 6.0 + B.b4 * f.twist / 8.0);
    return profile + induced;
}

double longitudinal_force_integral(const BladeFlow& f, const Flapping& fl, double tip_loss, double kd)
{
    const Powers B(tip_loss);
    const double mu = f.mu, lam = f.lambda, l1c = f.lambda_1c, p = f.p, q = f.q;
    const double b0 = fl.beta_0, b1c = fl.beta_1c, b1s = fl.beta_1s;
    return f.theta_0 * (B.b3 * (b1c / 3.0 + p / 6.0) + B.b * lam * mu / 2.0) +
           f.twist * (B.b4 * (b1c / 4.0 + p / 8.0) + B.b2 * lam * mu / 4.0) + B.b2 * lam * (3.0 * b1c / 4.0 + p / 2.0) -
           B.b2 * mu * (b0 * b0 + b1c * b1c) / 4.0 - B.b2 * mu * b1c * p / 16.0 + B.b3 * b0 * (q - b1s - l1c) / 6.0 +
           B.b2 * mu * b1s * (l1c - q) / 16.0 - kd * mu / 2.0;
}

double lateral_force_integral(const BladeFlow& f, const Flapping& fl, double tip_loss)
{
    const Powers B(tip_loss);
    const double mu = f.mu, mu2 = mu * mu, lam = f.lambda, l1c = f.lambda_1c, p = f.p, q = f.q;
    const double b0 = fl.beta_0, b1c = fl.beta_1c, b1s = fl.beta_1s;
    return f.theta_0 * (B.b3 * (q - l1c - 2.0 * b1s) / 6.0 - 3.0 * B.b2 * mu * b0 / 4.0 - B.b * mu2 * b1s / 2.0) +
           f.twist * (B.b4 * (q - l1c - 2.0 * b1s) / 8.0 - B.b3 * mu * b0 / 2.0 - B.b2 * mu2 * b1s / 4.0) +
           lam * (B.b2 * (q - l1c) / 2.0 - 3.0 * B.b2 * b1s / 4.0 - 3.0 * B.b * mu * b0 / 2.0) +
           b0 * (B.b * mu2 * b1c - B.b3 * (b1c + p) / 6.0) +
           b1c * B.b2 * mu * (b1s / 4.0 + 7.0 * (l1c - q) / 16.0) - 5.0 * B.b2 * mu * b1s * p / 16.0;
}

} // namespace kestrel
