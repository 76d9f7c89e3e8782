// The test box on its three <wheel>s, flown by kestrel::Simulation: parked quietly on a slope or in a
// crosswind, rolling down a slope against rolling friction, braking to a stop, steering round a turn,
// touching down at 3 m/s, and the step size its modes allow. Set KESTREL_GEAR_REPORT=1 to print figures.
#include "earth/planet.h"
#include "gear_box.h"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace kestrel;
using namespace kestrel::test;

namespace {

constexpr double g0 = 9.80665;
constexpr double knot = 1852.0 / 3600.0;

void report(const char* what, double value, const char* unit)
{
    if (std::getenv("KESTREL_GEAR_REPORT"))
        std::printf("gear: %-58s %12.6g %s\n", what, value, unit);
}

void run_until(Simulation& sim, double t_end)
{
    while (sim.time() < t_end - 1e-9)
        REQUIRE(sim.step());
}

struct Quietness {
    double creep = 0.0; // end-to-end displacement over the span [m]
    double shake = 0.0; // largest departure from the straight line between the ends [m]
};

Quietness quietness(const std::vector<Vec3>& p)
{
    Quietness q;
    q.creep = (p.back() - p.front()).norm();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double f = static_cast<double>(i) / static_cast<double>(p.size() - 1);
        q.shake = std::max(q.shake, (p[i] - (p.front() + f * (p.back() - p.front()))).norm());
    }
    return q;
}

// Settles for `settle` seconds, then watches the reference point for `span` seconds. The ECEF position
// itself resolves only about 1e-9 m at the Earth's radius, so the figures come from the velocity summed
// over the steps as well; both must pass.
Quietness watch_parked(Simulation& sim, double settle, double span)
{
    run_until(sim, settle);
    std::vector<Vec3> p{position_ecef(sim)}, d{Vec3::Zero()};
    const double t0 = sim.time();
    while (sim.time() < t0 + span - 1e-9) {
        REQUIRE(sim.step());
        const Mat3 ecef2bas = quat_to_dcm(Eigen::Map<const Quat>(&sim.state()[rigid::att]));
        const Vec3 vel_ecef = ecef2bas.transpose() * Eigen::Map<const Vec3>(&sim.state()[rigid::vel]);
        d.push_back(d.back() + vel_ecef * sim.step_size());
        p.push_back(position_ecef(sim));
    }
    const Quietness by_position = quietness(p), by_velocity = quietness(d);
    CHECK(by_position.creep < 0.01);
    CHECK(by_position.shake < 0.001);
    return by_velocity;
}

Environment sloped(double downhill_deg)
{
    Environment env;
    env.ground.slope = 2.0 * gear_deg;
    env.ground.downhill = downhill_deg * gear_deg;
    return env;
}

} // namespace

TEST_CASE("parked with brakes on a 2 deg slope the aircraft creeps < 1 cm/min and shakes < 1 mm", "[gear][rest]")
{
    BoxOptions braked;
    braked.brake_initial = "1";
    const auto v = load_text(box_xml(braked));
    for (const double downhill : {0.0, 90.0, 225.0}) { // nose downhill, right wing downhill, tail-left downhill
        for (const double dt : {0.01, 0.005}) {
            INFO("downhill " << downhill << " deg, step " << dt << " s");
            Simulation sim(v, sloped(downhill), dt);
            sim.reset(on_ground());
            const Quietness q = watch_parked(sim, 20.0, 60.0);
            CHECK(q.creep < 0.01);
            CHECK(q.shake < 0.001);
            if (dt == 0.01) {
                report(downhill == 0.0 ? "2 deg slope nose downhill, braked: creep in 60 s"
                                       : "2 deg slope across/oblique, braked: creep in 60 s",
                       q.creep, "m");
                report("  ... shake", q.shake, "m");
            }
        }
    }
}

TEST_CASE("parked in a 15 kt crosswind that pushes it sideways the aircraft creeps < 1 cm/min", "[gear][rest]")
{
    BoxOptions opts;
    opts.brake_initial = "1";
    // A constant side-force coefficient on a 10 m² side: q·S·C_Y ≈ 360 N toward the left in 15 kt,
    // applied high (z = −0.8 m), so it also rolls the aircraft.
    opts.components_before = "    <aerodynamics name=\"side\" axes=\"body\"><reference_area unit=\"m2\">10</reference_area>"
                             "<reference_point unit=\"m\">-0.5 0 -0.8</reference_point><y><constant>-1.0</constant></y>"
                             "</aerodynamics>\n";
    const auto v = load_text(box_xml(opts));
    Environment env = sloped(0.0);
    env.wind = Wind::steady(Wind::from_direction(15.0 * knot, 90.0 * gear_deg)); // from the right
    Simulation sim(v, env, 0.01);
    sim.reset(on_ground());
    const Quietness q = watch_parked(sim, 20.0, 60.0);
    const double side = sim.signal(signal_id(*v, "aero/side/force-y"));
    CHECK(side < -300.0);
    CHECK(q.creep < 0.01);
    CHECK(q.shake < 0.001);
    report("15 kt crosswind (side force), braked, on 2 deg slope: side force", side, "N");
    report("  ... creep in 60 s", q.creep, "m");
    report("  ... shake", q.shake, "m");
}

TEST_CASE("unbraked on level ground it stands still, and on a 2 deg slope it rolls at g·(sin θ − μ_roll·cos θ)",
          "[gear][rest]")
{
    const auto v = load_text(box_xml());
    {
        Simulation sim(v, Environment{}, 0.01);
        sim.reset(on_ground());
        const Quietness q = watch_parked(sim, 20.0, 60.0);
        CHECK(q.creep < 0.01);
        CHECK(q.shake < 0.001);
        report("level, brakes off: creep in 60 s", q.creep, "m");
    }
    Environment env = sloped(0.0);
    Simulation sim(v, env, 0.01);
    sim.reset(on_ground());
    run_until(sim, 10.0);
    const double u10 = sim.signal(v->core.u);
    run_until(sim, 20.0);
    const double u20 = sim.signal(v->core.u);
    const double mu_roll = env.ground.surface.mu_rolling;
    const double expected = g0 * (std::sin(2.0 * gear_deg) - mu_roll * std::cos(2.0 * gear_deg));
    CHECK((u20 - u10) / 10.0 == Approx(expected).epsilon(0.05));
    report("free roll down 2 deg: acceleration", (u20 - u10) / 10.0, "m/s2");
    report("  ... expected g(sin - mu_roll cos)", expected, "m/s2");

    // <rolling_factor> scales the surface's rolling coefficient.
    BoxOptions doubled;
    doubled.every_wheel = "<rolling_factor>2</rolling_factor>";
    const auto v2 = load_text(box_xml(doubled));
    Simulation sim2(v2, env, 0.01);
    sim2.reset(on_ground());
    run_until(sim2, 10.0);
    const double u2_10 = sim2.signal(v2->core.u);
    run_until(sim2, 20.0);
    const double expected2 = g0 * (std::sin(2.0 * gear_deg) - 2.0 * mu_roll * std::cos(2.0 * gear_deg));
    CHECK((sim2.signal(v2->core.u) - u2_10) / 10.0 == Approx(expected2).epsilon(0.05));
}

TEST_CASE("on ice a braked aircraft holds on a 2 deg slope but slides down a 10 deg one", "[gear][rest]")
{
    BoxOptions braked;
    braked.brake_initial = "1";
    const auto v = load_text(box_xml(braked));
    Environment env = sloped(0.0);
    env.ground.surface = *find_surface("ice"); // μ_s 0.10: tan 2° = 0.035 holds, tan 10° = 0.176 does not
    Simulation held(v, env, 0.01);
    held.reset(on_ground());
    const Quietness q = watch_parked(held, 20.0, 60.0);
    CHECK(q.creep < 0.01);
    env.ground.slope = 10.0 * gear_deg;
    Simulation sliding(v, env, 0.01);
    sliding.reset(on_ground());
    run_until(sliding, 10.0);
    CHECK(sliding.signal(v->core.u) > 1.0);
    CHECK(sliding.signal(signal_id(*v, "gear/left/slip-speed")) > 1.0);
}

TEST_CASE("braking from 10 m/s stops within the distances friction allows, and it then stays put", "[gear]")
{
    BoxOptions braked;
    braked.brake_initial = "1";
    const auto v = load_text(box_xml(braked));
    Environment env;
    Simulation sim(v, env, 0.01);
    auto ic = on_ground();
    ic.vel_ned = Vec3(10.0, 0.0, 0.0);
    sim.reset(ic);
    const Vec3 start = position_ecef(sim);
    while (sim.signal(v->core.u) > 1e-3 && sim.time() < 10.0)
        REQUIRE(sim.step());
    run_until(sim, sim.time() + 5.0);
    const double distance = (position_ecef(sim) - start).norm();
    // Only the mains brake, and braking moves load onto the nose: with the centre of mass 0.28 m ahead of
    // the mains (1.35 m behind the nose), 1.63 m of wheelbase and about 1.17 m above the ground,
    // a = μ_k·g·(1.35/1.63)/(1 + μ_k·1.17/1.63).
    const double mu = env.ground.surface.mu_kinetic, wheelbase = 1.63;
    const double decel = mu * g0 * (1.35 / wheelbase) / (1.0 + mu * 1.17 / wheelbase);
    CHECK(distance == Approx(100.0 / (2.0 * decel)).epsilon(0.1));
    report("braking stop from 10 m/s: distance", distance, "m");
    const Quietness q = watch_parked(sim, sim.time(), 30.0);
    CHECK(q.creep < 0.005);
    CHECK(q.shake < 0.001);
}

TEST_CASE("a steered nose wheel turns the aircraft at the kinematic yaw rate V·tan(δ)/wheelbase", "[gear]")
{
    const auto v = load_text(box_xml());
    Simulation sim(v, Environment{}, 0.01);
    auto ic = on_ground();
    ic.vel_ned = Vec3(5.0, 0.0, 0.0);
    sim.reset(ic);
    sim.set_input(signal_id(*v, "controls/nose-wheel"), 1.0); // full right, 10 deg
    run_until(sim, 4.0);
    const double r = sim.signal(v->core.r), u = sim.signal(v->core.u);
    const double expected = u * std::tan(10.0 * gear_deg) / (1.15 + 0.48);
    CHECK(r == Approx(expected).epsilon(0.03));
    report("steering 10 deg at 5 m/s: yaw rate", r, "rad/s");
    report("  ... kinematic V tan(d)/wheelbase", expected, "rad/s");
}

TEST_CASE("a 3 m/s sink-rate touchdown gives bounded forces and no non-finite value", "[gear]")
{
    const auto v = load_text(box_xml());
    double peaks[2] = {0.0, 0.0}, deepest[2] = {0.0, 0.0};
    int i = 0;
    for (const double dt : {0.01, 0.005}) {
        Simulation sim(v, Environment{}, dt);
        auto ic = on_ground(1.29); // nose 5 deg up: mains 5 cm above the ground
        ic.attitude.pitch = 5.0 * gear_deg;
        ic.vel_ned = Vec3(25.0, 0.0, 3.0);
        sim.reset(ic);
        double peak = 0.0, peak_wheel = 0.0, compression = 0.0;
        const SignalId left_x = signal_id(*v, "gear/left/compression");
        const SignalId fn[3] = {signal_id(*v, "gear/nose/normal-force"), signal_id(*v, "gear/left/normal-force"),
                                signal_id(*v, "gear/right/normal-force")};
        while (sim.time() < 8.0 - 1e-9) {
            REQUIRE(sim.step());
            double total = 0.0;
            for (SignalId id : fn) {
                const double f = sim.signal(id);
                REQUIRE(std::isfinite(f));
                peak_wheel = std::max(peak_wheel, f);
                total += f;
            }
            peak = std::max(peak, total);
            compression = std::max(compression, sim.signal(left_x));
        }
        for (double x : sim.state())
            REQUIRE(std::isfinite(x));
        // c172-data.md's gear limit is 13 g; the dampers alone give c·3 m/s on first contact.
        CHECK(peak < 13.0 * box_mass * g0);
        CHECK(peak > 2.0 * 1.0e4 * 3.0 * 0.9);
        CHECK(std::abs(sim.signal(v->core.vel_ned[2])) < 0.01); // it rolls on, no longer bouncing
        peaks[i] = peak;
        deepest[i++] = compression;
        if (dt == 0.01) {
            report("3 m/s touchdown: peak total normal force", peak, "N");
            report("  ... in g of the 1000 kg box", peak / (box_mass * g0), "g");
            report("  ... peak on one wheel", peak_wheel, "N");
            report("  ... deepest main strut compression", compression, "m");
        }
    }
    // 0.01 s resolves the impact: the deepest compression and the peak force agree with 0.005 s to the
    // few per cent that the jump of c·ẋ at first contact, falling somewhere inside a step, leaves.
    CHECK(deepest[0] == Approx(deepest[1]).epsilon(0.05));
    CHECK(peaks[0] == Approx(peaks[1]).epsilon(0.1));
}

TEST_CASE("the parked aircraft's modes lie inside RK4's stability region at steps up to 0.01 s and beyond",
          "[gear][stability]")
{
    const auto v = load_text(box_xml());
    Environment env;
    Simulation sim(v, env, 0.01);
    sim.reset(on_ground());
    run_until(sim, 20.0);
    const std::vector<double> x0 = sim.state();
    const Mat3 a0 = quat_to_dcm(Eigen::Map<const Quat>(&x0[rigid::att]));
    const int nc = static_cast<int>(x0.size() - rigid::count);
    const int n = 12 + nc;
    // The rate of the state in tangent coordinates: position, attitude as a small body-axis rotation,
    // velocity, rates and the gear's deflections.
    auto rate = [&](const Eigen::VectorXd& y) {
        std::vector<double> x = x0, xdot;
        const Vec3 th = y.segment<3>(3);
        const Mat3 turn = th.norm() > 0.0 ? Mat3(Eigen::AngleAxisd(th.norm(), th.normalized()).toRotationMatrix().transpose())
                                          : Mat3::Identity();
        const Mat3 a = turn * a0;
        const Quat q = dcm_to_quat(a);
        for (int i = 0; i < 3; ++i) {
            x[rigid::pos + i] += y[i];
            x[rigid::vel + i] += y[6 + i];
            x[rigid::omg + i] += y[9 + i];
        }
        for (int i = 0; i < 4; ++i)
            x[rigid::att + i] = q[i];
        for (int i = 0; i < nc; ++i)
            x[rigid::count + i] += y[12 + i];
        sim.set_state(x);
        sim.derivative(xdot);
        Eigen::VectorXd out(n);
        const Vec3 omg = Eigen::Map<const Vec3>(&x[rigid::omg]);
        out.segment<3>(3) = omg - a.col(2) * env.planet.omega;
        for (int i = 0; i < 3; ++i) {
            out[i] = xdot[rigid::pos + i];
            out[6 + i] = xdot[rigid::vel + i];
            out[9 + i] = xdot[rigid::omg + i];
        }
        for (int i = 0; i < nc; ++i)
            out[12 + i] = xdot[rigid::count + i];
        return out;
    };
    Eigen::MatrixXd jac(n, n);
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
        e[j] = 1e-7;
        jac.col(j) = (rate(e) - rate(-e)) / 2e-7;
    }
    const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(jac).eigenvalues();
    double fastest = 0.0;
    for (const auto& l : eig) {
        CHECK(l.real() < 1e-3); // at rest nothing grows
        fastest = std::max(fastest, std::abs(l));
    }
    // RK4's amplification of one mode, and the longest step at which every mode is stable.
    auto amplification = [](std::complex<double> z) { return std::abs(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0); };
    double longest = 0.0;
    for (double dt = 1e-4; dt < 0.5; dt += 1e-4) {
        bool stable = true;
        for (const auto& l : eig)
            stable = stable && (std::abs(l) < 1e-3 || amplification(l * dt) <= 1.0 + 1e-12);
        if (!stable)
            break;
        longest = dt;
    }
    CHECK(longest > 0.01);
    report("fastest mode parked |lambda|", fastest, "1/s");
    report("longest RK4-stable step (linearised, parked)", longest, "s");
}
