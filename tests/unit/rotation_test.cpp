// Rotations (section 1.1, 1.4.1): Euler angles, direction cosine matrices and the attitude quaternion
// of eq. 2.28, all passive (a matrix a2b turns components in axes a into components in axes b).
#include <catch2/catch.hpp>

#include "math/rotation.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace kestrel;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

// T(Φ) of eq. 1.1, T(Θ) of eq. 1.2, T(Ψ) of eq. 1.3.
Mat3 t_phi(double f)
{
    Mat3 m;
    m << 1, 0, 0, 0, std::cos(f), std::sin(f), 0, -std::sin(f), std::cos(f);
    return m;
}
Mat3 t_theta(double t)
{
    Mat3 m;
    m << std::cos(t), 0, -std::sin(t), 0, 1, 0, std::sin(t), 0, std::cos(t);
    return m;
}
Mat3 t_psi(double p)
{
    Mat3 m;
    m << std::cos(p), std::sin(p), 0, -std::sin(p), std::cos(p), 0, 0, 0, 1;
    return m;
}

// The passive rotation about unit axis n by angle a: axes turned by a about n.
Mat3 passive_axis_angle(const Vec3& n, double a)
{
    return std::cos(a) * Mat3::Identity() + (1.0 - std::cos(a)) * n * n.transpose() - std::sin(a) * skew(n);
}

Quat random_unit_quat(std::mt19937& rng)
{
    std::normal_distribution<double> g(0.0, 1.0);
    Quat q(g(rng), g(rng), g(rng), g(rng));
    return q / q.norm();
}

// Difference of two quaternions that describe the same rotation up to the sign of the whole.
double quat_distance(const Quat& a, const Quat& b) { return std::min((a - b).norm(), (a + b).norm()); }

// Classic RK4 on eq. 2.28 with constant body rates, no normalisation.
Quat integrate_quat(Quat q, const Vec3& omg, double dt, int steps)
{
    for (int i = 0; i < steps; ++i) {
        const Quat k1 = quat_rate(q, omg);
        const Quat k2 = quat_rate(q + 0.5 * dt * k1, omg);
        const Quat k3 = quat_rate(q + 0.5 * dt * k2, omg);
        const Quat k4 = quat_rate(q + dt * k3, omg);
        q += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return q;
}

} // namespace

TEST_CASE("euler_to_dcm equals T(Phi,Theta,Psi) of eq. 1.4 element by element and the product T(Phi)T(Theta)T(Psi)",
          "[rotation]")
{
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> any(-pi, pi), half(-pi / 2, pi / 2);
    for (int k = 0; k < 2000; ++k) {
        const double f = any(rng), t = half(rng), p = any(rng);
        const double sf = std::sin(f), cf = std::cos(f), st = std::sin(t), ct = std::cos(t), sp = std::sin(p),
                     cp = std::cos(p);
        Mat3 expected;
        // Eq. 1.4 as printed.
        expected << ct * cp, ct * sp, -st,                  //
            cp * sf * st - cf * sp, cf * cp + sf * st * sp, ct * sf, //
            sf * sp + cf * cp * st, cf * st * sp - cp * sf, cf * ct;
        const Mat3 m = euler_to_dcm({f, t, p});
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                REQUIRE(m(i, j) == Approx(expected(i, j)).margin(1e-15));
        REQUIRE((m - t_phi(f) * t_theta(t) * t_psi(p)).cwiseAbs().maxCoeff() < 1e-15);
        REQUIRE((m * m.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-15);
        REQUIRE(m.determinant() == Approx(1.0).margin(1e-14));
    }
}

TEST_CASE("euler_to_dcm is passive: pitched up 30 deg the local down axis has -sin 30 deg along body x, yawed 90 deg "
          "right east is body x",
          "[rotation]")
{
    // Pitched up by 30 deg, the local vertical (down, NED z) has a negative component along body x.
    const Mat3 ned2bas = euler_to_dcm({0.0, 30 * deg, 0.0});
    const Vec3 down_bas = ned2bas * Vec3(0, 0, 1);
    CHECK(down_bas.x() == Approx(-std::sin(30 * deg)));
    CHECK(down_bas.z() == Approx(std::cos(30 * deg)));
    // Yawed right by 90 deg, east is along body x.
    const Vec3 east_bas = euler_to_dcm({0.0, 0.0, 90 * deg}) * Vec3(0, 1, 0);
    CHECK((east_bas - Vec3(1, 0, 0)).norm() < 1e-15);
}

TEST_CASE("dcm_to_euler inverts eq. 1.4 for pitch within +-90 deg and roll, yaw within +-180 deg", "[rotation]")
{
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> any(-pi, pi), pitch(-89.9 * deg, 89.9 * deg);
    for (int k = 0; k < 5000; ++k) {
        const EulerAngles e{any(rng), pitch(rng), any(rng)};
        const EulerAngles back = dcm_to_euler(euler_to_dcm(e));
        REQUIRE(back.roll == Approx(e.roll).margin(1e-11));
        REQUIRE(back.pitch == Approx(e.pitch).margin(1e-11));
        REQUIRE(back.yaw == Approx(e.yaw).margin(1e-11));
    }
    // Angles outside the principal ranges come back as an equivalent set giving the same matrix.
    const EulerAngles wrapped{200 * deg, 100 * deg, -190 * deg};
    const EulerAngles back = dcm_to_euler(euler_to_dcm(wrapped));
    CHECK(std::abs(back.pitch) <= pi / 2);
    CHECK((euler_to_dcm(back) - euler_to_dcm(wrapped)).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("dcm_to_euler at pitch +-90 deg (gimbal lock) returns roll 0 and a yaw that rebuilds the same matrix",
          "[rotation]")
{
    for (const double t : {pi / 2, -pi / 2}) {
        for (const double f : {0.0, 0.3, -1.2}) {
            const Mat3 m = euler_to_dcm({f, t, 0.7});
            const EulerAngles back = dcm_to_euler(m);
            CHECK(back.roll == 0.0);
            CHECK(back.pitch == Approx(t).margin(1e-12));
            CHECK((euler_to_dcm(back) - m).cwiseAbs().maxCoeff() < 1e-12);
        }
    }
}

TEST_CASE("quat_to_dcm of [cos(a/2), n sin(a/2)] is the passive rotation about n by a, T(Phi) of eq. 1.1 about x",
          "[rotation]")
{
    for (const double a : {0.1, 1.0, -2.0, 3.0}) {
        const Quat qx(std::cos(a / 2), std::sin(a / 2), 0, 0), qy(std::cos(a / 2), 0, std::sin(a / 2), 0),
            qz(std::cos(a / 2), 0, 0, std::sin(a / 2));
        CHECK((quat_to_dcm(qx) - t_phi(a)).cwiseAbs().maxCoeff() < 1e-15);
        CHECK((quat_to_dcm(qy) - t_theta(a)).cwiseAbs().maxCoeff() < 1e-15);
        CHECK((quat_to_dcm(qz) - t_psi(a)).cwiseAbs().maxCoeff() < 1e-15);
        CHECK((rotation_z(a) - t_psi(a)).cwiseAbs().maxCoeff() < 1e-15);
    }
    // A quaternion that is not normalised gives the same matrix as its normalised self.
    const Quat q(0.3, -0.4, 0.5, 0.2);
    CHECK((quat_to_dcm(3.7 * q) - quat_to_dcm(q / q.norm())).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("dcm_to_quat and quat_to_dcm round trip for random rotations and rotations at and near 180 deg",
          "[rotation]")
{
    std::mt19937 rng(7);
    std::vector<Quat> cases;
    for (int k = 0; k < 5000; ++k)
        cases.push_back(random_unit_quat(rng));
    // At and near 180 deg: e0 = 0 or tiny, about the principal axes and random axes.
    for (const double e0 : {0.0, 1e-12, 1e-8, 1e-4, -1e-6}) {
        for (Vec3 n : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 0), Vec3(1, -2, 3), Vec3(-0.2, 0.1, 5)}) {
            n.normalize();
            const double s = std::sqrt(1.0 - e0 * e0);
            cases.emplace_back(e0, s * n.x(), s * n.y(), s * n.z());
        }
        for (int k = 0; k < 200; ++k) {
            Quat q = random_unit_quat(rng);
            q[0] = e0;
            q.tail<3>() *= std::sqrt(1.0 - e0 * e0) / q.tail<3>().norm();
            cases.push_back(q);
        }
    }
    cases.emplace_back(1, 0, 0, 0);
    double worst_q = 0.0, worst_m = 0.0;
    for (const Quat& q : cases) {
        const Mat3 m = quat_to_dcm(q);
        REQUIRE((m * m.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-14);
        REQUIRE(m.determinant() == Approx(1.0).margin(1e-14));
        const Quat back = dcm_to_quat(m);
        REQUIRE(back[0] >= 0.0);
        REQUIRE(back.norm() == Approx(1.0).margin(1e-15));
        worst_q = std::max(worst_q, quat_distance(back, q));
        worst_m = std::max(worst_m, (quat_to_dcm(back) - m).cwiseAbs().maxCoeff());
    }
    CHECK(worst_q < 1e-14);
    CHECK(worst_m < 1e-14);
}

TEST_CASE("the quaternion from dcm_to_quat of eq. 1.4 rebuilds the product T(Phi) T(Theta) T(Psi)", "[rotation]")
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> any(-pi, pi), half(-pi / 2, pi / 2);
    for (int k = 0; k < 500; ++k) {
        const double f = any(rng), t = half(rng), p = any(rng);
        const Quat q = dcm_to_quat(euler_to_dcm({f, t, p}));
        REQUIRE((quat_to_dcm(q) - t_phi(f) * t_theta(t) * t_psi(p)).cwiseAbs().maxCoeff() < 1e-14);
    }
}

TEST_CASE("quat_rate of eq. 2.28 is the time derivative of the attitude: dC/dt = -[omega x] C for a body turning at "
          "omega relative to the reference axes",
          "[rotation]")
{
    std::mt19937 rng(11);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        const Quat q = random_unit_quat(rng);
        const Vec3 w(g(rng), g(rng), g(rng));
        const Quat qd = quat_rate(q, w);
        // q·q̇ = 0: eq. 2.28 keeps the norm.
        REQUIRE(std::abs(q.dot(qd)) < 1e-15);
        const double h = 1e-6;
        const Mat3 dc = (quat_to_dcm(q + h * qd) - quat_to_dcm(q - h * qd)) / (2 * h);
        REQUIRE((dc + skew(w) * quat_to_dcm(q)).cwiseAbs().maxCoeff() < 1e-8);
    }
}

TEST_CASE("integrating eq. 2.28 at constant roll rate p from level gives T(Phi = p t) of eq. 1.1 (passive), with the "
          "quaternion norm kept",
          "[rotation]")
{
    const double p = 0.7; // rad/s
    const double dt = 1e-3;
    const int steps = 10000; // 10 s: 7 rad, more than a full turn
    const Quat q = integrate_quat(Quat(1, 0, 0, 0), Vec3(p, 0, 0), dt, steps);
    const double t = dt * steps;
    CHECK(std::abs(q.norm() - 1.0) < 1e-12);
    const Mat3 m = quat_to_dcm(q);
    CHECK((m - t_phi(p * t)).cwiseAbs().maxCoeff() < 1e-12);
    // The sign: after a quarter turn right (Φ = 90 deg) the reference z axis (down) lies along body +y,
    // as eq. 1.1 has it (T(Φ)(1,2) = sin Φ); an active convention would put it along -y.
    const Quat quarter = integrate_quat(Quat(1, 0, 0, 0), Vec3(p, 0, 0), (pi / 2) / p / 1000.0, 1000);
    const Vec3 down_bas = quat_to_dcm(quarter) * Vec3(0, 0, 1);
    CHECK(down_bas.y() == Approx(1.0).margin(1e-12));
    CHECK(std::abs(down_bas.z()) < 1e-12);
}

TEST_CASE("integrating eq. 2.28 at any constant body rate gives the passive rotation about omega/|omega| by |omega| t",
          "[rotation]")
{
    std::mt19937 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 0; k < 20; ++k) {
        const Quat q0 = random_unit_quat(rng);
        const Vec3 w = Vec3(g(rng), g(rng), g(rng)) * 0.5;
        const double dt = 1e-3;
        const int steps = 5000;
        const Quat q = integrate_quat(q0, w, dt, steps);
        const double t = dt * steps;
        REQUIRE(std::abs(q.norm() - 1.0) < 1e-12);
        const Mat3 expected = passive_axis_angle(w.normalized(), w.norm() * t) * quat_to_dcm(q0);
        REQUIRE((quat_to_dcm(q) - expected).cwiseAbs().maxCoeff() < 1e-11);
    }
}

namespace {

// Distance in units in the last place between two finite doubles of the same sign.
std::int64_t ulp_distance(double a, double b)
{
    std::int64_t ia = 0, ib = 0;
    std::memcpy(&ia, &a, sizeof a);
    std::memcpy(&ib, &b, sizeof b);
    return ia > ib ? ia - ib : ib - ia;
}

} // namespace

TEST_CASE("fast_atan2 is within 1 ulp of std::atan2 in every quadrant and exact at zeros and infinities", "[rotation]")
{
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    std::uniform_real_distribution<double> log_r(-30.0, 30.0);
    std::uniform_real_distribution<double> small(-0.5, 0.5);
    std::int64_t worst = 0;
    for (int n = 0; n < 200000; ++n) {
        double y = 0.0, x = 0.0;
        if (n % 2 == 0) {
            const double a = angle(rng), r = std::exp(log_r(rng));
            y = r * std::sin(a);
            x = r * std::cos(a);
        } else { // angles of attack and sideslip: near the x axis, either way round
            y = small(rng);
            x = (n % 4 == 1 ? 1.0 : -1.0) * (1.0 + small(rng));
        }
        const double fast = fast_atan2(y, x), libm = std::atan2(y, x);
        REQUIRE(std::signbit(fast) == std::signbit(libm));
        worst = std::max(worst, ulp_distance(fast, libm));
        REQUIRE(std::abs(fast) <= std::numbers::pi);
    }
    CHECK(worst <= 1);

    const double inf = std::numeric_limits<double>::infinity();
    for (double y : {0.0, -0.0, 1.0, -1.0, inf, -inf})
        for (double x : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
            INFO("y " << y << " x " << x);
            const double fast = fast_atan2(y, x), libm = std::atan2(y, x);
            CHECK(fast == libm);
            CHECK(std::signbit(fast) == std::signbit(libm));
        }
    CHECK(std::isnan(fast_atan2(std::numeric_limits<double>::quiet_NaN(), 1.0)));
    CHECK(std::isnan(fast_atan2(1.0, std::numeric_limits<double>::quiet_NaN())));
}
