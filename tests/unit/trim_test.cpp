// The trim: steady level flight, climbs, coordinated turns and rest on the ground, each checked by the
// derivative at the trimmed state and by flying it with no input.
#include <catch2/catch.hpp>

#include "sim/simulation.h"
#include "trim/trim.h"
#include "trim_fixture.h"

#include <algorithm>
#include <cmath>

using namespace kestrel;
using namespace trim_test;

namespace {

SignalId id(const Vehicle& v, const char* name) { return *v.signals.find(name); }

InitialConditions base_ic()
{
    InitialConditions ic;
    ic.position = {40.0 * deg, -100.0 * deg, 3000.0 * ft};
    return ic;
}

TrimTarget level_target(const Vehicle& v, double airspeed, bool lateral = true)
{
    TrimTarget t;
    t.mode = TrimTarget::Mode::level;
    t.airspeed = airspeed;
    t.height = 3000.0 * ft;
    t.heading = 90.0 * deg;
    t.controls.push_back({id(v, "controls/elevator"), -1.0, 1.0, std::nullopt});
    t.controls.push_back({id(v, "controls/throttle"), 0.0, 1.0, std::nullopt});
    if (lateral) {
        t.controls.push_back({id(v, "controls/aileron"), -1.0, 1.0, std::nullopt});
        t.controls.push_back({id(v, "controls/rudder"), -1.0, 1.0, std::nullopt});
    }
    return t;
}

double max_acceleration(Simulation& sim)
{
    std::vector<double> xdot;
    sim.derivative(xdot);
    double m = 0.0;
    for (std::size_t i = rigid::vel; i < rigid::vel + 6; ++i)
        m = std::max(m, std::abs(xdot[i]));
    return m;
}

double angle_diff(double a, double b) { return std::remainder(a - b, 2.0 * std::numbers::pi); }

struct Excursion {
    double height = 0.0, heading = 0.0, roll = 0.0, airspeed = 0.0;
};

// Flies `seconds` with no input; the largest departures from the first values.
Excursion fly(Simulation& sim, double seconds)
{
    const CoreSignals& c = sim.vehicle().core;
    const double h0 = sim.signal(c.height), psi0 = sim.signal(c.yaw), phi0 = sim.signal(c.roll);
    const double v0 = sim.signal(c.true_airspeed);
    Excursion e;
    const auto steps = static_cast<int>(std::lround(seconds / sim.step_size()));
    for (int i = 0; i < steps; ++i) {
        REQUIRE(sim.step());
        e.height = std::max(e.height, std::abs(sim.signal(c.height) - h0));
        e.heading = std::max(e.heading, std::abs(angle_diff(sim.signal(c.yaw), psi0)));
        e.roll = std::max(e.roll, std::abs(sim.signal(c.roll) - phi0));
        e.airspeed = std::max(e.airspeed, std::abs(sim.signal(c.true_airspeed) - v0));
    }
    return e;
}

} // namespace

TEST_CASE("a level trim leaves all six accelerations below 1e-6", "[trim]")
{
    const auto v = load_airplane();
    Simulation sim(v, Environment{}, 0.01);
    const TrimResult r = trim(sim, base_ic(), level_target(*v, 100.0 * kt));
    INFO(r.message);
    REQUIRE(r.ok);
    CHECK(r.iterations < 20);
    CHECK(r.residual < 1e-8);
    CHECK(max_acceleration(sim) < 1e-6);
    const CoreSignals& c = v->core;
    CHECK(sim.signal(c.true_airspeed) == Approx(100.0 * kt).epsilon(1e-9));
    CHECK(sim.signal(c.height) == Approx(3000.0 * ft).margin(1e-6));
    CHECK(std::abs(sim.signal(c.climb_rate)) < 1e-9);
    // Wings level but for the Coriolis force of flying east at 40° N: φ ≈ 2 ω sin(lat) V / g ≈ 0.03°.
    CHECK(std::abs(sim.signal(c.roll)) < 0.1 * deg);
    CHECK(std::abs(sim.signal(c.beta)) < 1e-9);
    CHECK(sim.signal(c.alpha) == Approx(r.alpha).margin(1e-9));
    CHECK(sim.signal(id(*v, "controls/throttle")) == Approx(r.variables[1].value));
    // The trimmed controls are those of the hand balance: C_L = W/(q̄S) and C_D = 0.06·throttle.
    const double qs = sim.signal(c.dynamic_pressure) * 16.2;
    const double cl = 0.25 + 4.8 * r.alpha + 0.3 * r.variables[0].value;
    CHECK(cl * qs == Approx(1100.0 * sim.signal(c.gravity)).epsilon(1e-2));
    CHECK(r.variables[1].value == Approx((0.027 + 0.9 * r.alpha * r.alpha) / 0.06).epsilon(2e-2));
}

TEST_CASE("a trimmed aircraft with no input holds height within 5 ft and heading within 1 deg for 60 s", "[trim]")
{
    const auto v = load_airplane();
    Simulation sim(v, Environment{}, 0.01);
    const TrimResult r = trim(sim, base_ic(), level_target(*v, 100.0 * kt));
    REQUIRE(r.ok);
    const Excursion e = fly(sim, 60.0);
    CHECK(e.height < 5.0 * ft);
    CHECK(e.heading < 1.0 * deg);
    CHECK(e.airspeed < 0.1);
    WARN("60 s after a level trim: height within " << e.height << " m, heading within " << e.heading / deg << " deg");
}

TEST_CASE("with only elevator and throttle the trim balances the longitudinal axes, wings level", "[trim]")
{
    const auto v = load_airplane();
    Simulation sim(v, Environment{}, 0.01);
    const TrimResult r = trim(sim, base_ic(), level_target(*v, 120.0 * kt, false));
    INFO(r.message);
    REQUIRE(r.ok);
    CHECK(r.roll == 0.0);
    REQUIRE(r.residuals.size() == 4);
    CHECK(r.residuals[0].name == "velocity/u-dot");
    CHECK(r.residuals[1].name == "velocity/w-dot");
    CHECK(r.residuals[2].name == "rates/q-dot");
    CHECK(r.residuals[3].name == "velocity/climb-rate");
    // The lateral axes are left as they are: only the small Coriolis and transport-rate terms.
    CHECK(max_acceleration(sim) < 1e-2);
    const Excursion e = fly(sim, 60.0);
    CHECK(e.height < 5.0 * ft);
    CHECK(e.heading < 1.0 * deg);
}

TEST_CASE("a level trim in a crosswind holds height and heading for 60 s", "[trim]")
{
    const auto v = load_airplane();
    Environment env;
    env.wind = Wind::steady(Wind::from_direction(20.0 * kt, 0.0)); // from the north, across an eastbound track
    Simulation sim(v, env, 0.01);
    const TrimResult r = trim(sim, base_ic(), level_target(*v, 100.0 * kt));
    INFO(r.message);
    REQUIRE(r.ok);
    // Steady relative to the air: the body turns at the transport rate, so its Earth-relative velocity
    // in body axes changes by Ω × V_wind (about 1e-4 m/s²), which the residual takes out.
    CHECK(r.residual < 1e-8);
    CHECK(max_acceleration(sim) < 1e-3);
    CHECK(sim.signal(v->core.true_airspeed) == Approx(100.0 * kt).epsilon(1e-9));
    const Excursion e = fly(sim, 60.0);
    CHECK(e.height < 5.0 * ft);
    CHECK(e.heading < 1.0 * deg);
}

TEST_CASE("a climb trim at full throttle flies the commanded airspeed with a positive climb rate", "[trim]")
{
    const auto v = load_airplane();
    Simulation sim(v, Environment{}, 0.01);
    TrimTarget t = level_target(*v, 80.0 * kt);
    t.mode = TrimTarget::Mode::climb;
    t.controls.erase(t.controls.begin() + 1); // the throttle is set, not trimmed
    t.settings.push_back({id(*v, "controls/throttle"), 1.0});
    const TrimResult r = trim(sim, base_ic(), t);
    INFO(r.message);
    REQUIRE(r.ok);
    const CoreSignals& c = v->core;
    CHECK(sim.signal(c.true_airspeed) == Approx(80.0 * kt).epsilon(1e-9));
    CHECK(sim.signal(id(*v, "controls/throttle")) == 1.0);
    CHECK(r.climb_rate > 1.0);
    CHECK(sim.signal(c.climb_rate) == Approx(r.climb_rate).epsilon(1e-9));
    CHECK(r.flight_path == Approx(std::asin(r.climb_rate / (80.0 * kt))).epsilon(1e-9));
    CHECK(max_acceleration(sim) < 1e-6);
    const double h0 = sim.signal(c.height);
    const Excursion e = fly(sim, 30.0);
    CHECK(e.airspeed < 0.2); // the air thins as it climbs
    CHECK(sim.signal(c.height) - h0 == Approx(30.0 * r.climb_rate).epsilon(0.01));
    WARN("climb at 80 kt, full throttle: " << r.climb_rate / ft * 60.0 << " ft/min, pitch " << r.pitch / deg << " deg");
}

TEST_CASE("a coordinated turn trim holds its bank angle at zero sideslip", "[trim]")
{
    const auto v = load_airplane();
    Simulation sim(v, Environment{}, 0.01);
    TrimTarget t = level_target(*v, 100.0 * kt);
    t.mode = TrimTarget::Mode::turn;
    t.bank = 30.0 * deg;
    const TrimResult r = trim(sim, base_ic(), t);
    INFO(r.message);
    REQUIRE(r.ok);
    const CoreSignals& c = v->core;
    CHECK(r.residual < 1e-8);
    CHECK(sim.signal(c.roll) == Approx(30.0 * deg).margin(1e-9));
    CHECK(std::abs(sim.signal(c.beta)) < 1e-9);
    // A level coordinated turn: tan Φ = V ψ̇ / g, but for the rudder's side force and the Earth's rotation.
    CHECK(r.turn_rate == Approx(sim.signal(c.gravity) * std::tan(30.0 * deg) / (100.0 * kt)).epsilon(2e-2));
    const double psi0 = sim.signal(c.yaw);
    const Excursion e = fly(sim, 30.0);
    CHECK(e.roll < 0.5 * deg);
    CHECK(e.height < 5.0 * ft);
    CHECK(e.airspeed < 0.05);
    CHECK(angle_diff(sim.signal(c.yaw), psi0) == Approx(std::remainder(30.0 * r.turn_rate, 2 * std::numbers::pi)).margin(1.0 * deg));
    WARN("30 deg bank turn at 100 kt: " << r.turn_rate / deg << " deg/s; in 30 s roll within " << e.roll / deg
                                          << " deg, height within " << e.height << " m");
}

TEST_CASE("an airspeed the throttle cannot hold fails and names the throttle at its limit", "[trim]")
{
    const auto v = load_airplane();
    Simulation sim(v, Environment{}, 0.01);
    const TrimResult r = trim(sim, base_ic(), level_target(*v, 55.0 * kt));
    INFO(r.message);
    CHECK_FALSE(r.ok);
    CHECK(r.variables[1].name == "controls/throttle");
    CHECK(r.variables[1].at_limit == 1);
    CHECK(r.message.find("controls/throttle (at its maximum 1)") != std::string::npos);
    CHECK(r.message.find("no level trim") == 0);
    CHECK(r.residual > 1e-3);
}

TEST_CASE("an engine's shaft speed is trimmed to a steady state and a draining fuel mass is left out", "[trim]")
{
    const auto v = load_airplane(Thrust::spool);
    Simulation sim(v, Environment{}, 0.01);
    const TrimResult r = trim(sim, base_ic(), level_target(*v, 100.0 * kt));
    INFO(r.message);
    REQUIRE(r.ok);
    const auto shaft = std::find_if(r.variables.begin(), r.variables.end(),
                                    [](const TrimVariable& x) { return x.name == "propulsion/spool/shaft-speed"; });
    REQUIRE(shaft != r.variables.end());
    CHECK(std::none_of(r.variables.begin(), r.variables.end(),
                       [](const TrimVariable& x) { return x.name == "propulsion/spool/fuel"; }));
    const double throttle = sim.signal(id(*v, "controls/throttle"));
    CHECK(shaft->value == Approx(throttle * TestSpool::omega_max).epsilon(1e-9));
    std::vector<double> xdot;
    sim.derivative(xdot);
    CHECK(std::abs(xdot[rigid::count + 0]) < 1e-6); // dω/dt
    CHECK(xdot[rigid::count + 1] == -0.01);          // the fuel still drains
    CHECK(sim.state()[rigid::count + 1] == 50.0);
    CHECK(max_acceleration(sim) < 1e-6);
}

TEST_CASE("the piston engine's shaft speed settles in a level trim while the tank's fuel is left to drain", "[trim]")
{
    const auto v = load_airplane(Thrust::piston);
    Simulation sim(v, Environment{}, 0.01);
    const TrimResult r = trim(sim, base_ic(), level_target(*v, 100.0 * kt));
    INFO(r.message);
    REQUIRE(r.ok);
    CHECK(max_acceleration(sim) < 1e-6);
    const auto& states = v->component_state_info;
    std::vector<double> xdot;
    sim.derivative(xdot);
    bool shaft = false;
    for (std::size_t i = 0; i < states.size(); ++i) {
        const bool is_mass = states[i].dim == dim::mass;
        const bool trimmed = std::any_of(r.variables.begin(), r.variables.end(),
                                         [&](const TrimVariable& x) { return x.name == states[i].name; });
        INFO(states[i].name);
        CHECK(trimmed == !is_mass);
        if (!is_mass)
            CHECK(std::abs(xdot[rigid::count + i]) < 1e-6);
        if (states[i].name == "propulsion/crankshaft/speed") {
            shaft = true;
            const double rpm = sim.state()[rigid::count + i] * 30.0 / std::numbers::pi;
            CHECK(rpm > 1500.0);
            CHECK(rpm < 2700.0);
            WARN("piston engine at 100 kt level: " << rpm << " rpm, throttle " << r.variables[1].value);
        }
    }
    CHECK(shaft);
    const Excursion e = fly(sim, 60.0);
    CHECK(e.height < 5.0 * ft);
    CHECK(e.heading < 1.0 * deg);
}

TEST_CASE("a calibrated airspeed trims to the true airspeed of the same impact pressure", "[trim]")
{
    const auto v = load_airplane();
    Simulation sim(v, Environment{}, 0.01);
    TrimTarget t = level_target(*v, 100.0 * kt);
    t.airspeed_kind = TrimTarget::Airspeed::calibrated;
    t.height = 8000.0 * ft;
    const TrimResult r = trim(sim, base_ic(), t);
    REQUIRE(r.ok);
    sim.refresh_derived();
    CHECK(sim.signal(v->core.calibrated_airspeed) == Approx(100.0 * kt).epsilon(1e-9));
    CHECK(r.airspeed > 110.0 * kt); // about 2 % a thousand feet
}

TEST_CASE("on the ground the legs carry the weight: height, pitch and roll trimmed with the controls held", "[trim]")
{
    const auto v = load_airplane(Thrust::stand_in, "<test_legs/>");
    Environment env;
    env.ground.elevation = 500.0;
    Simulation sim(v, env, 0.005);
    InitialConditions base = base_ic();
    base.position.h = 503.0; // in the air: the trim finds the ground
    base.attitude.yaw = 30.0 * deg;
    TrimTarget t;
    t.mode = TrimTarget::Mode::ground;
    const TrimResult r = trim(sim, base, t);
    INFO(r.message);
    REQUIRE(r.ok);
    CHECK(max_acceleration(sim) < 1e-6);
    // Legs 1.1 m below O on k_n = 60 kN/m springs; the nose 1.6 m ahead of the centre of mass and the
    // mains 0.4 m behind carry 1/5 and 2/5 of the weight, so the mains squash twice as much: nose up by
    // atan((s_main − s_nose)/2 m), and O sits 1.1 m less the squash interpolated to x = 0.
    const double s_nose = 0.2 * 1100.0 * sim.signal(v->core.gravity) / TestLegs::k_n, s_main = 2.0 * s_nose;
    // (to 10 %: the legs reach 1.1 m below O, so pitch moves them fore and aft and the tyres' friction
    // along body x carries W·sin θ there)
    CHECK(r.pitch == Approx(std::atan((s_main - s_nose) / 2.0)).epsilon(0.1));
    CHECK(r.height - 500.0 == Approx(1.1 - (s_main + 0.2 * (s_nose - s_main))).epsilon(1e-3));
    CHECK(std::abs(r.roll) < 1e-6);
    CHECK(r.heading == Approx(30.0 * deg));
    const double h0 = sim.signal(v->core.height);
    for (int i = 0; i < 2000; ++i)
        REQUIRE(sim.step());
    CHECK(std::abs(sim.signal(v->core.height) - h0) < 1e-5);
    CHECK(std::hypot(sim.state()[rigid::vel], sim.state()[rigid::vel + 1]) < 1e-6);
}

TEST_CASE("on the library's wheels the aircraft rests level, and on a slope only with the brakes on", "[trim]")
{
    const auto v = load_airplane(Thrust::stand_in, wheels_xml());
    const SignalId brake = id(*v, "controls/brake");
    for (const double slope : {0.0, 0.05}) {
        for (const double braked : {0.0, 1.0}) {
            INFO("slope " << slope << " rad, brake " << braked);
            Environment env;
            env.ground.elevation = 300.0;
            env.ground.slope = slope;
            env.ground.downhill = 0.3;
            Simulation sim(v, env, 0.005);
            InitialConditions base = base_ic();
            base.position.h = 0.0; // underground: the trim walks up to the ground
            base.attitude.yaw = 1.0;
            TrimTarget t;
            t.mode = TrimTarget::Mode::ground;
            t.settings.push_back({brake, braked});
            const TrimResult r = trim(sim, base, t);
            INFO(r.message);
            if (slope > 0.0 && braked == 0.0) {
                // Free wheels roll downhill: there is no steady state, and the trim says which residual.
                CHECK_FALSE(r.ok);
                CHECK(r.message.find("velocity/u-dot") != std::string::npos);
                continue;
            }
            REQUIRE(r.ok);
            CHECK(r.height - 300.0 == Approx(1.12).margin(0.02));
            CHECK(max_acceleration(sim) < 1e-6);
            const double h0 = sim.signal(v->core.height);
            for (int i = 0; i < 2000; ++i)
                REQUIRE(sim.step());
            CHECK(std::abs(sim.signal(v->core.height) - h0) < 1e-5);
            CHECK(Eigen::Map<const Vec3>(&sim.state()[rigid::vel]).norm() < 1e-6);
        }
    }
}
