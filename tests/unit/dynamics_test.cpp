// The rigid-body equations of motion (eq. 2.19-2.28 with the frame terms of a rotating Earth) as the
// Simulation integrates them: invariants, frame independence, wind, drag, the NASA check-case figures
// and the handling of a state that goes non-finite.
#include <catch2/catch.hpp>

#include "earth/geodetic.h"
#include "earth/planet.h"
#include "math/rotation.h"
#include "reference_data.h"
#include "script/runner.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "model/vehicle.h"
#include "test_kit.h"

#include <Eigen/Dense>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <numbers>
#include <string>

using namespace kestrel;
using namespace kestrel::test;

namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double ft = 0.3048;

// The test body's <mass> (SI), its centre of mass at `cm` from the reference point.
std::string body_mass(const Vec3& cm)
{
    return "<total unit=\"kg\">50</total><center_of_mass unit=\"m\">" + std::to_string(cm.x()) + " " +
           std::to_string(cm.y()) + " " + std::to_string(cm.z()) +
           "</center_of_mass>\n"
           "    <inertia unit=\"kg*m2\"><ixx>4</ixx><iyy>6</iyy><izz>7</izz><ixy>0.5</ixy><ixz>-0.3</ixz>"
           "<iyz>0.2</iyz></inertia>";
}

// The inertia tensor about the centre of mass that body_mass describes (products carried positive).
Mat3 body_inertia()
{
    Mat3 i;
    i << 4, -0.5, 0.3, -0.5, 6, -0.2, 0.3, -0.2, 7;
    return i;
}

Vec3 state_vec(const Simulation& sim, std::size_t at) { return Eigen::Map<const Vec3>(&sim.state()[at]); }
Mat3 state_ecef2bas(const Simulation& sim) { return quat_to_dcm(Eigen::Map<const Quat>(&sim.state()[rigid::att])); }

} // namespace

TEST_CASE("a body with its centre of mass off the reference point moves its centre of mass exactly as the same body "
          "described about its centre of mass",
          "[dynamics][cm]")
{
    const Vec3 r_cm(0.3, -0.2, 0.1);
    const auto about_cm = load_text(aircraft_xml({.name = "test body", .mass = body_mass(Vec3::Zero())}));
    const auto offset = load_text(aircraft_xml({.name = "test body", .mass = body_mass(r_cm)}));

    Environment env; // WGS-84: J2 gravity, rotating Earth; no aerodynamics on the body
    const Planet& planet = env.planet;
    const double dt = 0.01;
    Simulation a(about_cm, env, dt), b(offset, env, dt);

    InitialConditions ic;
    ic.position = {30 * deg, 10 * deg, 3000.0};
    ic.vel_ned = Vec3(50, -20, 10);
    ic.attitude = {10 * deg, 20 * deg, 30 * deg};
    ic.rates_bas = Vec3(0.3, -0.5, 0.7);
    ic.rates_inertial = true;
    a.reset(ic);

    // The offset body's reference point O is at r_CM − T_bas→ecef·r_cm, moving at V_CM − Ω_rel × r_cm
    // relative to the Earth; its attitude from the local NED at O is the same ECEF→body rotation.
    const Mat3 c = state_ecef2bas(a);
    const Vec3 omg = state_vec(a, rigid::omg);
    const Vec3 omg_rel = omg - c.col(2) * planet.omega;
    const Vec3 r_o = state_vec(a, rigid::pos) - c.transpose() * r_cm;
    InitialConditions ic_b = ic;
    ic_b.position = ecef_to_geodetic(planet, r_o);
    const Mat3 ned2bas_o = c * ecef2ned(ic_b.position.lat, ic_b.position.lon).transpose();
    ic_b.attitude = dcm_to_euler(ned2bas_o);
    ic_b.vel_ned = ned2bas_o.transpose() * (state_vec(a, rigid::vel) - omg_rel.cross(r_cm));
    b.reset(ic_b);

    auto cm_of_b = [&] { return Vec3(state_vec(b, rigid::pos) + state_ecef2bas(b).transpose() * r_cm); };
    auto cm_vel_of_b = [&] {
        const Mat3 cb = state_ecef2bas(b);
        const Vec3 w_rel = state_vec(b, rigid::omg) - cb.col(2) * planet.omega;
        return Vec3(state_vec(b, rigid::vel) + w_rel.cross(r_cm));
    };
    const double start_pos_error = (cm_of_b() - state_vec(a, rigid::pos)).norm();
    INFO("initial CM mismatch " << start_pos_error << " m");
    REQUIRE(start_pos_error < 1e-8);
    REQUIRE((state_ecef2bas(b) - c).cwiseAbs().maxCoeff() < 1e-14);
    REQUIRE((cm_vel_of_b() - state_vec(a, rigid::vel)).norm() < 1e-12);

    double worst_pos = 0, worst_vel = 0, worst_att = 0, worst_rate = 0;
    for (int n = 1; n <= 3000; ++n) {
        REQUIRE(a.step());
        REQUIRE(b.step());
        if (n % 100)
            continue;
        worst_pos = std::max(worst_pos, (cm_of_b() - state_vec(a, rigid::pos)).norm());
        // Body-axis CM velocities relative to the Earth; both bodies share the body axes.
        worst_vel = std::max(worst_vel, (cm_vel_of_b() - state_vec(a, rigid::vel)).norm());
        worst_att = std::max(worst_att, (state_ecef2bas(b) - state_ecef2bas(a)).cwiseAbs().maxCoeff());
        worst_rate = std::max(worst_rate, (state_vec(b, rigid::omg) - state_vec(a, rigid::omg)).norm());
    }
    // The body really moved: it fell and tumbled.
    CHECK(a.signal(about_cm->core.height) < 0.8 * 3000.0);
    INFO("CM position " << worst_pos << " m");
    INFO("CM velocity " << worst_vel << " m/s");
    INFO("DCM elements " << worst_att << ", rates " << worst_rate << " rad/s");
    CHECK(worst_pos < 1e-6);
    CHECK(worst_vel < 1e-8);
    CHECK(worst_att < 1e-10);
    CHECK(worst_rate < 1e-10);
    // No aerodynamics: nothing but gravity acted on either body.
    CHECK(b.signal(offset->core.aero_force[0]) == 0.0);
}

TEST_CASE("a torque-free asymmetric body keeps its angular momentum and kinetic energy to 1e-9 relative over 30 s",
          "[dynamics][torque-free]")
{
    // A sphere planet with no gravity and no rotation: ECEF is inertial and nothing acts on the body.
    Environment env;
    env.planet = make_ellipsoid(6378137.0, 0.0, 0.0, 0.0, 0.0, GravityModel::central);
    const Mat3 inertia = body_inertia();

    const auto cm = GENERATE(as<Vec3>{}, Vec3(0, 0, 0), Vec3(0.3, -0.2, 0.1));
    const double dt = GENERATE(0.01, 0.005);
    const auto vehicle = load_text(aircraft_xml({.name = "test body", .mass = body_mass(cm)}));
    Simulation sim(vehicle, env, dt);
    InitialConditions ic;
    ic.position = {0.2, -0.4, 1000.0};
    ic.attitude = {0.1, -0.3, 2.0};
    ic.rates_bas = Vec3(0.3, -0.5, 0.7);
    ic.rates_inertial = true;
    // Keep the centre of mass at rest: O moves at −Ω × r_cm.
    ic.vel_ned = euler_to_dcm(ic.attitude).transpose() * Vec3(-ic.rates_bas.cross(cm));
    sim.reset(ic);

    auto momentum = [&] { return Vec3(state_ecef2bas(sim).transpose() * inertia * state_vec(sim, rigid::omg)); };
    auto energy = [&] {
        const Vec3 w = state_vec(sim, rigid::omg);
        return 0.5 * w.dot(inertia * w);
    };
    auto cm_ecef = [&] { return Vec3(state_vec(sim, rigid::pos) + state_ecef2bas(sim).transpose() * cm); };
    const Vec3 h0 = momentum();
    const double e0 = energy();
    const Vec3 cm0 = cm_ecef();
    double worst_h = 0, worst_e = 0, worst_norm = 0, worst_cm = 0;
    const int steps = static_cast<int>(std::lround(30.0 / dt));
    const int per_second = static_cast<int>(std::lround(1.0 / dt));
    for (int n = 1; n <= steps; ++n) {
        REQUIRE(sim.step());
        worst_norm = std::max(worst_norm, std::abs(Eigen::Map<const Quat>(&sim.state()[rigid::att]).norm() - 1.0));
        if (n % per_second)
            continue;
        worst_h = std::max(worst_h, (momentum() - h0).norm() / h0.norm());
        worst_e = std::max(worst_e, std::abs(energy() - e0) / e0);
        worst_cm = std::max(worst_cm, (cm_ecef() - cm0).norm());
    }
    INFO("dt " << dt << " s, r_cm (" << cm.transpose() << ")");
    INFO("|dH|/|H| " << worst_h << ", dE/E " << worst_e);
    INFO("|q|-1 " << worst_norm << ", CM drift " << worst_cm << " m");
    // The body does tumble: its rates are far from a steady spin about a principal axis.
    CHECK((state_vec(sim, rigid::omg) - ic.rates_bas).norm() > 0.1);
    CHECK(worst_h < 1e-9);
    CHECK(worst_e < 1e-9);
    CHECK(worst_norm < 1e-12);
    CHECK(worst_cm < 1e-6);
}

TEST_CASE("the attitude quaternion keeps unit norm to 1e-12 at every step of a tumbling fall over a rotating Earth",
          "[dynamics][quaternion]")
{
    const auto vehicle = load_text(aircraft_xml({.name = "test body", .mass = body_mass(Vec3(0.3, -0.2, 0.1))}));
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position = {-20 * deg, 100 * deg, 5000.0};
    ic.vel_ned = Vec3(30, 40, -5);
    ic.attitude = {170 * deg, -80 * deg, -120 * deg};
    ic.rates_bas = Vec3(1.5, -2.0, 3.0);
    sim.reset(ic);
    double worst = std::abs(Eigen::Map<const Quat>(&sim.state()[rigid::att]).norm() - 1.0);
    for (int n = 0; n < 3000; ++n) {
        REQUIRE(sim.step());
        worst = std::max(worst, std::abs(Eigen::Map<const Quat>(&sim.state()[rigid::att]).norm() - 1.0));
    }
    INFO("worst | |q| - 1 | " << worst);
    CHECK(worst < 1e-12);
}

TEST_CASE("steady wind: aerodynamics sees the air-relative velocity and drag points along it", "[dynamics][wind]")
{
    const auto vehicle = load_text(aircraft_xml(
        {.name = "test body",
         .mass = body_mass(Vec3::Zero()),
         .components = "<aerodynamics name=\"body\" axes=\"wind\"><reference_area unit=\"m2\">1</reference_area>"
                       "<drag><constant>0.5</constant></drag></aerodynamics>"}));
    const CoreSignals& cs = vehicle->core;
    Environment env;
    const Vec3 wind_ned(8.0, -6.0, 0.0); // 10 m/s toward the north-north-west
    env.wind = Wind::steady(wind_ned);
    Simulation sim(vehicle, env, 0.01);
    InitialConditions ic;
    ic.position = {45 * deg, 7 * deg, 1000.0};
    ic.attitude = {5 * deg, 10 * deg, 40 * deg};
    sim.reset(ic); // at rest relative to the Earth

    auto check_drag = [&](const char* when) {
        const Mat3 ned2bas = euler_to_dcm({sim.signal(cs.roll), sim.signal(cs.pitch), sim.signal(cs.yaw)});
        const Vec3 vel_ned(sim.signal(cs.vel_ned[0]), sim.signal(cs.vel_ned[1]), sim.signal(cs.vel_ned[2]));
        const Vec3 air_ned = vel_ned - wind_ned; // the body's velocity relative to the air
        const Vec3 f_bas(sim.signal(cs.aero_force[0]), sim.signal(cs.aero_force[1]), sim.signal(cs.aero_force[2]));
        const Vec3 f_ned = ned2bas.transpose() * f_bas;
        const double rho = sim.signal(cs.density);
        INFO(when << ": air velocity " << air_ned.transpose() << ", drag " << f_ned.transpose());
        CHECK(sim.signal(cs.true_airspeed) == Approx(air_ned.norm()).epsilon(1e-9));
        CHECK(sim.signal(cs.dynamic_pressure) == Approx(0.5 * rho * air_ned.squaredNorm()).epsilon(1e-9));
        CHECK(f_ned.norm() == Approx(0.5 * rho * air_ned.squaredNorm() * 1.0 * 0.5).epsilon(1e-9));
        CHECK((f_ned / f_ned.norm() + air_ned / air_ned.norm()).norm() < 1e-9);
        const Vec3 air_bas = ned2bas * air_ned;
        CHECK(sim.signal(cs.alpha) == Approx(std::atan2(air_bas.z(), air_bas.x())).margin(1e-9));
        CHECK(sim.signal(cs.beta) == Approx(std::asin(air_bas.y() / air_bas.norm())).margin(1e-9));
    };

    CHECK(sim.signal(cs.true_airspeed) == Approx(10.0).epsilon(1e-12));
    CHECK(sim.signal(cs.wind_ned[0]) == 8.0);
    CHECK(sim.signal(cs.wind_ned[1]) == -6.0);
    CHECK(sim.signal(cs.vel_ned[0]) == Approx(0.0).margin(1e-12));
    check_drag("t = 0, at rest relative to the Earth: drag along the wind");
    {
        const Mat3 ned2bas = euler_to_dcm(ic.attitude);
        const Vec3 f_bas(sim.signal(cs.aero_force[0]), sim.signal(cs.aero_force[1]), sim.signal(cs.aero_force[2]));
        CHECK((ned2bas.transpose() * f_bas).normalized().isApprox(wind_ned.normalized(), 1e-12));
    }
    for (int n = 0; n < 200; ++n)
        REQUIRE(sim.step());
    // Falling and blown along: drag opposes the velocity relative to the air, not to the Earth.
    check_drag("t = 2 s");
}

TEST_CASE("a sphere with drag reaches the terminal velocity sqrt(2 m g / (rho S C_D))", "[dynamics][terminal]")
{
    const auto vehicle = load_text(aircraft_xml(
        {.name = "ball",
         .mass =
             "<total unit=\"kg\">1</total><inertia unit=\"kg*m2\"><ixx>0.1</ixx><iyy>0.1</iyy><izz>0.1</izz></inertia>",
         .components = "<aerodynamics name=\"ball\"><reference_area unit=\"m2\">0.5</reference_area>"
                       "<drag><constant>0.5</constant></drag></aerodynamics>"}));
    const CoreSignals& cs = vehicle->core;
    Environment env; // non-rotating sphere: no centrifugal term, so g is the gravitation
    env.planet = make_sphere(6371007.1809, 0.0, 3.986004418e14, GravityModel::central);
    Simulation sim(vehicle, env, 0.01);
    InitialConditions ic;
    ic.position = {0.0, 0.0, 1000.0};
    sim.reset(ic);
    for (int n = 0; n < 3000; ++n)
        REQUIRE(sim.step());
    const double rho = sim.signal(cs.density), g = sim.signal(cs.gravity);
    const double v_terminal = std::sqrt(2.0 * 1.0 * g / (rho * 0.5 * 0.5));
    const double v = sim.signal(cs.vel_ned[2]);
    INFO("after 30 s at " << sim.signal(cs.height) << " m: " << v << " m/s down");
    INFO("formula " << v_terminal << " m/s, relative error " << (v / v_terminal - 1.0));
    CHECK(sim.signal(cs.height) > 500.0);
    CHECK(v == Approx(v_terminal).epsilon(0.005));
    CHECK(std::abs(sim.signal(cs.vel_ned[0])) < 1e-9);
    // Drag balances weight there.
    CHECK(-sim.signal(cs.aero_force[2]) == Approx(g).epsilon(0.005));
}

TEST_CASE("NASA check cases 4 and 5: case 4 ends at 16231.31 ft and Earth rotation alone moves case 5 by 45.1 ft",
          "[dynamics][nasa]")
{
    const TempDir dir("nasa"); // the runs write their outputs
    double end_height[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        const auto script = test::source_dir() / "scripts" / "nasa" / (k == 0 ? "atmos_04.xml" : "atmos_05.xml");
        const Scenario s = load_scenario(script);
        Simulation sim(s.vehicle, s.environment, s.step);
        const RunResult r = run_scenario(s, sim, dir.path / std::to_string(k), nullptr);
        REQUIRE(r.ok);
        REQUIRE(sim.time() == Approx(30.0).margin(1e-9));
        end_height[k] = sim.signal(s.vehicle->core.height) / ft;
    }
    INFO(std::setprecision(10) << "case 4 ends at " << end_height[0] << " ft");
    INFO(std::setprecision(10) << "case 5 ends at " << end_height[1] << " ft");
    CHECK(end_height[0] == Approx(16231.31).margin(0.05));
    CHECK(std::abs(end_height[0] - end_height[1]) == Approx(45.1).margin(0.1));
}

TEST_CASE("a state that goes non-finite stops the run with a message naming it, and the bad step is not applied",
          "[dynamics][non-finite]")
{
    const auto vehicle = load_text(aircraft_xml(
        {.name = "test body",
         .mass = body_mass(Vec3::Zero()),
         .inputs = "<signal name=\"test/x\" unit=\"\" initial=\"0\"/>",
         .components =
             "<aerodynamics name=\"body\"><reference_area unit=\"m2\">1</reference_area>"
             "<drag><constant>0.3</constant><derivative of=\"test/x\">1</derivative></drag></aerodynamics>"}));
    const auto x = vehicle->signals.find("test/x");
    REQUIRE(x);
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position = {0.1, 0.2, 2000.0};
    ic.vel_ned = Vec3(60, 0, 0);
    sim.reset(ic);
    for (int n = 0; n < 10; ++n)
        REQUIRE(sim.step());
    const std::vector<double> before = sim.state();
    const double t_before = sim.time();

    sim.set_input(*x, std::numeric_limits<double>::quiet_NaN());
    CHECK_FALSE(sim.step());
    CHECK(sim.status() == SimStatus::non_finite);
    bool names_a_state = false;
    for (std::size_t i = 0; i < sim.state().size(); ++i) {
        std::string quoted(1, '\'');
        quoted += sim.state_name(i);
        quoted += '\'';
        names_a_state = names_a_state || sim.failure().find(quoted) != std::string::npos;
    }
    INFO("failure: " << sim.failure());
    CHECK(names_a_state);
    CHECK(sim.failure().find("non-finite") != std::string::npos);
    CHECK(sim.failure().find("0.1") != std::string::npos); // the time of the step
    CHECK(sim.state() == before);
    CHECK(sim.time() == t_before);
    for (double v : sim.state())
        CHECK(std::isfinite(v));
    // It stays stopped.
    CHECK_FALSE(sim.step());
    CHECK(sim.state() == before);
}
