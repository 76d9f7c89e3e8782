// The rotor's closed forms (blade_element.h) against a numerical quadrature of the same blade-element
// integrals, as the errata ask of eq. 2.148-2.162: Gauss-Legendre along the span, the trapezoid rule
// over the azimuth (exact for the trigonometric polynomials here), and the flapping's harmonic balance
// projected numerically. Then the whole rotor (rotor_model.h) against forces summed blade element by
// blade element from their velocity vectors, for both directions of rotation.
#include <catch2/catch.hpp>

#include "components/rotor/blade_element.h"
#include "components/rotor/inflow.h"
#include "components/rotor/rotor_model.h"

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

using namespace kestrel;

namespace {

constexpr double pi = std::numbers::pi;

// Gauss-Legendre nodes and weights on [a, b].
struct Gauss {
    std::vector<double> x, w;
    Gauss(int n, double a, double b)
    {
        for (int i = 0; i < n; ++i) {
            double t = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
            for (int k = 0; k < 100; ++k) {
                double p0 = 1.0, p1 = t;
                for (int j = 2; j <= n; ++j) {
                    const double p2 = ((2.0 * j - 1.0) * t * p1 - (j - 1.0) * p0) / j;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n * (t * p1 - p0) / (t * t - 1.0);
                const double dt = p1 / dp;
                t -= dt;
                if (std::abs(dt) < 1e-16)
                    break;
            }
            x.push_back(0.5 * (a + b) + 0.5 * (b - a) * t);
            w.push_back((b - a) / ((1.0 - t * t) * dp * dp));
        }
    }
};

constexpr int azimuths = 64;

// mean over Ψ of ∫ f(x, Ψ) dx on [a, b].
double integral(double a, double b, const std::function<double(double, double)>& f)
{
    const Gauss g(10, a, b);
    double sum = 0.0;
    for (int k = 0; k < azimuths; ++k) {
        const double psi = 2.0 * pi * k / azimuths;
        for (std::size_t i = 0; i < g.x.size(); ++i)
            sum += g.w[i] * f(g.x[i], psi);
    }
    return sum / azimuths;
}

struct Integrand {
    BladeFlow f;
    Flapping b;
    double beta(double psi) const { return b.beta_0 + b.beta_1c * std::cos(psi) + b.beta_1s * std::sin(psi); }
    double dbeta(double psi) const { return b.beta_1s * std::cos(psi) - b.beta_1c * std::sin(psi); }
    double ut(double x, double psi) const { return x + f.mu * std::sin(psi); }
    double up(double x, double psi) const
    {
        return f.lambda - f.lambda_1c * x * std::cos(psi) - x * dbeta(psi) - f.mu * beta(psi) * std::cos(psi) +
               f.p * x * std::sin(psi) + f.q * x * std::cos(psi);
    }
    double theta(double x) const { return f.theta_0 + f.twist * x; }
    double lift(double x, double psi) const { return theta(x) * ut(x, psi) * ut(x, psi) + up(x, psi) * ut(x, psi); }
    double lift_phi(double x, double psi) const { return theta(x) * up(x, psi) * ut(x, psi) + up(x, psi) * up(x, psi); }
};

// The flight states of the checks: hover, climb, descent, forward flight with rates and Glauert inflow.
std::vector<BladeFlow> flows()
{
    std::vector<BladeFlow> v;
    v.push_back({0.0, -0.06, 0.0, 0.30, -0.30, 0.0, 0.0});        // hover, twisted
    v.push_back({0.0, -0.09, 0.0, 0.33, -0.30, 0.0, 0.0});        // climb
    v.push_back({0.12, -0.035, 0.02, 0.25, -0.30, 0.004, -0.006}); // transition, rates
    v.push_back({0.30, -0.02, 0.015, 0.28, -0.30, -0.01, 0.008});  // cruise, rates
    v.push_back({0.38, 0.01, 0.008, 0.22, 0.0, 0.0, 0.0});        // fast, untwisted, up-flow
    return v;
}

Flapping some_flapping() { return {0.06, -0.03, 0.02}; }

constexpr double tip_loss = 0.97, kd = 0.009 / 5.73;

} // namespace

TEST_CASE("rotor closed forms equal a quadrature of the blade-element integrals", "[rotor][quadrature]")
{
    for (const BladeFlow& f : flows()) {
        const Integrand in{f, some_flapping()};
        const double t_q = integral(0.0, tip_loss, [&](double x, double psi) { return in.lift(x, psi); });
        CHECK(thrust_integral(f, tip_loss) == Approx(t_q).epsilon(1e-10));

        const double q_q = integral(0.0, 1.0, [&](double x, double psi) { return x * kd * std::pow(in.ut(x, psi), 2); }) -
                           integral(0.0, tip_loss, [&](double x, double psi) { return x * in.lift_phi(x, psi); });
        CHECK(torque_integral(f, in.b, tip_loss, kd) == Approx(q_q).epsilon(1e-10));

        const double x_q = integral(0.0, tip_loss, [&](double x, double psi) {
                               return in.beta(psi) * std::cos(psi) * in.lift(x, psi) + std::sin(psi) * in.lift_phi(x, psi);
                           }) -
                           integral(0.0, 1.0, [&](double x, double psi) { return kd * std::pow(in.ut(x, psi), 2) * std::sin(psi); });
        CHECK(longitudinal_force_integral(f, in.b, tip_loss, kd) == Approx(x_q).epsilon(1e-9).margin(1e-15));

        const double y_q = integral(0.0, tip_loss, [&](double x, double psi) {
            return -in.beta(psi) * std::sin(psi) * in.lift(x, psi) + std::cos(psi) * in.lift_phi(x, psi);
        });
        CHECK(lateral_force_integral(f, in.b, tip_loss) == Approx(y_q).epsilon(1e-9).margin(1e-15));
    }
}

TEST_CASE("rotor flapping equals the harmonic balance of the flapping equation, projected numerically", "[rotor][quadrature]")
{
    const BladeProperties blade{tip_loss, 8.12, 1.0715, 0.0025};
    for (const BladeFlow& f : flows()) {
        // r(Ψ; β) = β'' + ν²β − γ/2·∫₀ᴮ x·dL dx − 2(p̄ cosΨ − q̄ sinΨ) + G is affine in (β_0, β_1c, β_1s).
        auto projections = [&](const Flapping& b) {
            Eigen::Vector3d r = Eigen::Vector3d::Zero();
            const Integrand in{f, b};
            const Gauss g(10, 0.0, tip_loss);
            for (int k = 0; k < azimuths; ++k) {
                const double psi = 2.0 * pi * k / azimuths;
                double moment = 0.0;
                for (std::size_t i = 0; i < g.x.size(); ++i)
                    moment += g.w[i] * g.x[i] * in.lift(g.x[i], psi);
                const double beta = in.beta(psi);
                const double ddbeta = -(b.beta_1c * std::cos(psi) + b.beta_1s * std::sin(psi));
                const double res = ddbeta + blade.flap_frequency_squared * beta - 0.5 * blade.lock * moment -
                                   2.0 * (f.p * std::cos(psi) - f.q * std::sin(psi)) + blade.weight;
                r += Eigen::Vector3d(1.0, std::cos(psi), std::sin(psi)) * res / azimuths;
            }
            return r;
        };
        const Eigen::Vector3d r0 = projections({0.0, 0.0, 0.0});
        Eigen::Matrix3d a;
        a.col(0) = projections({1.0, 0.0, 0.0}) - r0;
        a.col(1) = projections({0.0, 1.0, 0.0}) - r0;
        a.col(2) = projections({0.0, 0.0, 1.0}) - r0;
        const Eigen::Vector3d b = a.fullPivLu().solve(-r0);
        const Flapping closed = solve_flapping(f, blade);
        CHECK(closed.beta_0 == Approx(b[0]).epsilon(1e-9));
        CHECK(closed.beta_1c == Approx(b[1]).epsilon(1e-9).margin(1e-13));
        CHECK(closed.beta_1s == Approx(b[2]).epsilon(1e-9).margin(1e-13));
    }
}

TEST_CASE("the printed thrust and torque (eq. 2.149, 2.161) differ from their integrals in forward flight", "[rotor][quadrature]")
{
    // With B = 1 and no twist, rates or λ_1c, the document's forms are exactly ours but for the terms
    // blade_element.h names; a forward-flight state with flapping shows the difference.
    const BladeFlow f{0.3, -0.02, 0.0, 0.2, 0.0, 0.0, 0.0};
    const Flapping b{0.06, -0.04, 0.02};
    const double printed_t = 0.5 * f.lambda + f.theta_0 / 3.0 * (1.0 + 1.5 * f.mu * f.mu) + b.beta_1c * f.mu / 4.0;
    const double ours_t = thrust_integral(f, 1.0);
    CHECK(std::abs(printed_t - ours_t) > 1e-3 * std::abs(ours_t));
    CHECK(ours_t - printed_t == Approx(-b.beta_1c * f.mu / 4.0).epsilon(1e-12));

    const double mu = f.mu, lam = f.lambda, th = f.theta_0;
    const double printed_q = kd / 4.0 * (1.0 + mu * mu) - lam * th / 3.0 - lam * lam / 2.0 +
                             (b.beta_1c * b.beta_1c + b.beta_1s * b.beta_1s) / 8.0 -
                             0.5 * mu * mu * (b.beta_0 * b.beta_0 / 2.0 - 3.0 / 8.0 * b.beta_1c * b.beta_1c - b.beta_1s * b.beta_1s / 8.0) +
                             0.5 * mu * lam * b.beta_1c - mu * b.beta_0 * b.beta_1s / 3.0;
    const double ours_q = torque_integral(f, b, 1.0, kd);
    CHECK(std::abs(printed_q - ours_q) > 1e-2 * std::abs(ours_q));
}

namespace {

RotorModel test_rotor(double direction)
{
    RotorModel m;
    m.direction = direction;
    m.blades = 4;
    m.radius = 8.18;
    m.chord = 0.53;
    m.hinge_offset = 0.38;
    m.blade_mass = 116.5;
    m.blade_first_moment = 385.66;
    m.blade_inertia = 2050.81;
    m.lift_slope = 5.73;
    m.tip_loss = 0.97;
    m.drag_0 = 0.009;
    m.twist = -0.30;
    m.twist_reference = 0.2;
    m.nominal_speed = 27.0;
    m.inflow = RotorModel::Inflow::quasi_steady;
    m.solidity = m.blades * m.chord / (pi * m.radius);
    m.disc_area = pi * m.radius * m.radius;
    m.hub_stiffness = 0.5 * m.blades * m.hinge_offset * m.blade_first_moment;
    m.flap_frequency_squared = 1.0 + m.hinge_offset * m.blade_first_moment / m.blade_inertia;
    m.lock_per_density = m.lift_slope * m.chord * std::pow(m.radius, 4) / m.blade_inertia;
    m.spin_bas = Vec3(0.0, 0.0, -direction);
    return m;
}

} // namespace

TEST_CASE("a rotor's force and torque equal the sum of its blade elements, turning either way", "[rotor][quadrature]")
{
    for (double direction : {1.0, -1.0}) {
        for (double speed : {0.0, 20.0, 60.0}) {
            const RotorModel m = test_rotor(direction);
            RotorInput in;
            in.speed = 27.0;
            in.density = 1.1;
            in.vel_hub_bas = Vec3(speed, 0.0, 1.5);
            in.omg_bas = Vec3(0.05, -0.03, 0.0);
            in.collective = 0.3;
            const RotorPoint r = evaluate_rotor(m, in);
            REQUIRE(r.inflow_converged);

            // The same rotor element by element, from vectors in the control axes (here the body axes).
            const double omega = in.speed, R = m.radius, d = direction;
            const double theta_0 = in.collective - m.twist * m.twist_reference;
            const Flapping& b = r.flapping;
            const double vi0 = r.lambda_i * omega * R, vi1c = r.lambda_1c * omega * R;
            Vec3 force = Vec3::Zero();
            double torque = 0.0;
            auto elements = [&](double a, double top, bool lift, bool drag) {
                const Gauss g(10, a, top);
                for (int k = 0; k < azimuths; ++k) {
                    const double psi = 2.0 * pi * k / azimuths, c = std::cos(psi), s = std::sin(psi);
                    const Vec3 e_r(-c, d * s, 0.0), e_t(s, d * c, 0.0), up(0.0, 0.0, -1.0);
                    const double beta = b.beta_0 + b.beta_1c * c + b.beta_1s * s;
                    const double dbeta = omega * (b.beta_1s * c - b.beta_1c * s);
                    for (std::size_t i = 0; i < g.x.size(); ++i) {
                        const double rr = g.x[i] * R;
                        const Vec3 v_elem = omega * rr * e_t + rr * dbeta * up + in.omg_bas.cross(rr * e_r);
                        const Vec3 air = -in.vel_hub_bas + Vec3(0.0, 0.0, vi0 + vi1c * g.x[i] * c);
                        const Vec3 w = air - v_elem;
                        const double u_t = -w.dot(e_t), u_p = w.dot(up) - beta * w.dot(e_r); // linearised
                        const double th = theta_0 + m.twist * g.x[i];
                        const double q = 0.5 * in.density * m.chord * g.w[i] * R * m.blades / azimuths;
                        const double dl = lift ? q * m.lift_slope * (th * u_t * u_t + u_p * u_t) : 0.0;
                        const double dd = drag ? q * m.drag_0 * u_t * u_t : 0.0;
                        const double f_t = dl * u_p / u_t - dd; // in-plane, along the blade's motion
                        force += dl * (up - beta * e_r) + f_t * e_t;
                        torque -= rr * f_t;
                    }
                }
            };
            elements(0.0, m.tip_loss, true, false);
            elements(0.0, 1.0, false, true);
            const double scale = r.thrust;
            CHECK((r.for_bas - force).norm() < 1e-8 * scale);
            CHECK(r.torque == Approx(torque).epsilon(1e-8));
            CHECK(-force.z() == Approx(r.thrust).epsilon(1e-8));
        }
    }
}

TEST_CASE("rotor inflow is continuous across the axial branches, and solves momentum theory", "[rotor][inflow]")
{
    const double lh = 0.05;
    // The jump across each joint vanishes with the distance from it (as √δ into the windmill branch,
    // whose slope is infinite there).
    for (double edge : {0.0, 1.5 * lh, 2.0 * lh}) {
        auto jump = [&](double delta) { return std::abs(axial_inflow(edge - delta, lh) - axial_inflow(edge + delta, lh)); };
        CHECK(jump(1e-14) < 1e-6);
        CHECK(jump(1e-14) < 1e-2 * jump(1e-8));
    }
    CHECK(axial_inflow(0.0, lh) == Approx(lh));
    CHECK(axial_inflow(1.5 * lh, lh) == Approx(2.5 * lh));
    CHECK(axial_inflow(2.0 * lh, lh) == Approx(lh));
    CHECK(axial_inflow(3.0 * lh, lh) == Approx(1.5 * lh - std::sqrt(2.25 * lh * lh - lh * lh))); // eq. 2.79, errata
    CHECK(axial_inflow(-0.04, lh) == Approx(-0.02 + std::sqrt(0.0004 + lh * lh)));             // eq. 2.78

    // A solved inflow satisfies eq. 2.90 with the thrust it gives; in hover λ = √(C_T/2).
    for (double mu : {0.0, 0.05, 0.2, 0.35}) {
        for (double mu_z : {-0.03, 0.0, 0.02}) {
            InflowProblem pb{mu, mu_z, 0.008, 0.022, 1e9};
            const InflowSolution s = solve_inflow(pb);
            REQUIRE(s.converged);
            if (descent_weight(mu, mu_z) == 0.0)
                CHECK(s.lambda_i * std::hypot(mu, mu_z - s.lambda_i) == Approx(0.5 * s.thrust).epsilon(1e-9));
        }
    }
    InflowProblem hover{0.0, 0.0, 0.008, 0.0, 1e9};
    CHECK(solve_inflow(hover).lambda_i == Approx(std::sqrt(0.004)).epsilon(1e-10));
    // Along the descent axis the solve follows the axial formulas, through the vortex-ring range.
    for (double mu_z : {0.01, 0.05, 0.08, 0.12}) {
        InflowProblem pb{0.0, mu_z, 0.006, 0.0, 1e9};
        const InflowSolution s = solve_inflow(pb);
        REQUIRE(s.converged);
        CHECK(s.lambda_i == Approx(axial_inflow(mu_z, std::sqrt(0.003))).epsilon(1e-9));
    }
}
