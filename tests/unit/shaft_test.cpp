// <shaft> (engine/sim/shafts.h) with the C172's <piston_engine> and <propeller> on it: the speed
// integrated from the torques on it (gear ratios, its own inertia), never backwards, the torque reaction
// and gyroscopic moments on the airframe, its initial speed, bad shafts and links, and the derived
// schedule checked against none.
#include <catch2/catch.hpp>

#include "propulsion_rig.h"

#include <cmath>
#include <string>

using namespace kestrel;
using namespace kestrel::propulsion_test;

namespace {

// The test aircraft with the propeller geared to `g` times the shaft's speed and a shaft inertia of
// its own of `shaft_inertia` kg·m².
std::string geared_xml(double g, double shaft_inertia, Parts p = {})
{
    p.prop_extra += "<gear_ratio>" + std::to_string(g) + "</gear_ratio>";
    if (shaft_inertia > 0.0)
        p.shaft_extra += "<inertia unit=\"kg*m2\">" + std::to_string(shaft_inertia) + "</inertia>";
    return c172_xml(p);
}

} // namespace

TEST_CASE("the shaft never turns backwards and a stopped propeller is finite", "[propulsion]")
{
    Stand s;
    s.set("controls/throttle", 0.0);
    s.run(0.0, 0.0, 60.0); // stopped, in a 60 m/s airflow: J uses the floored n
    CHECK(std::isfinite(s.prop("advance-ratio")));
    CHECK(s.force().allFinite());
    CHECK(s.moment().allFinite());
    CHECK(s.shaft_accel() >= 0.0);
    s.run(-5.0); // a state an RK4 stage pushed below zero reads as stopped and does not fall further
    CHECK(s.shaft("rpm") == 0.0);
    CHECK(s.out("rpm") == 0.0);
    CHECK(s.prop("rpm") == 0.0);
    CHECK(s.shaft_accel() >= 0.0);
    CHECK(s.shaft_moment().norm() == 0.0); // nothing spins: no angular momentum to react to
    // No fuel, no air: friction brings the shaft to rest, never past it.
    Flight f(c172_xml({.engine_attrs = fuel_valve_levers}), 0.0, 0.0);
    f.set("controls/fuel-valve", 0.0);
    for (int i = 0; i < 60; ++i) {
        f.fly(1.0);
        REQUIRE(f.shaft("rpm") >= 0.0);
        REQUIRE(f.sim.state()[state_index(f.sim.vehicle(), "propulsion/crankshaft/speed")] >= -1e-9);
    }
    CHECK(f.out("rpm") / rpm < 200.0);
}

TEST_CASE("the shaft's acceleration is the net torque over the inertia referred to the shaft", "[propulsion]")
{
    // I·dω/dt = Σ g_i·Q_i with I = I_shaft + Σ g_i²·I_i: the engine drives at g = 1, the propeller
    // resists at g (its hub turns at g·ω, so its torque counts g times on the shaft and its inertia g²).
    const double i_shaft = 0.5;
    for (double g : {1.0, 0.5}) {
        Stand s(geared_xml(g, i_shaft));
        for (double speed : {800.0, 2000.0, 2700.0, 3500.0}) {
            s.run(speed, 0.0, 30.0);
            INFO("g = " << g << ", " << speed << " rpm");
            CHECK(s.shaft("rpm") == Approx(speed * rpm));
            CHECK(s.out("rpm") == Approx(speed * rpm));     // the engine at gear 1
            CHECK(s.prop("rpm") == Approx(g * speed * rpm)); // the propeller at gear g
            const double q_e = s.out("engine-torque"), q_p = s.prop("torque");
            const double inertia = i_shaft + engine_inertia + g * g * propeller_inertia;
            CHECK(s.shaft_accel() == Approx((q_e - g * q_p) / inertia).epsilon(1e-12));
        }
    }
    // The propeller at half speed absorbs a quarter of the torque: the same engine runs much faster.
    Stand direct(geared_xml(1.0, i_shaft)), reduced(geared_xml(0.5, i_shaft));
    const double n1 = direct.steady_rpm(0.0, 0.0), n2 = reduced.steady_rpm(0.0, 0.0);
    INFO("static: " << n1 << " rpm direct, " << n2 << " rpm through a 0.5 gear");
    CHECK(n2 > n1 + 300.0);
    CHECK(reduced.prop("torque") * 0.5 == Approx(reduced.out("engine-torque")).epsilon(1e-3));
}

TEST_CASE("a reduction gear flies the same wherever the shaft is taken", "[propulsion]")
{
    // The engine on the crankshaft with the propeller at half its speed, or on a propeller shaft turning
    // at half the crankshaft's speed with the engine geared up 2:1: one machine, two descriptions.
    Flight crank(geared_xml(0.5, 0.0), 0.0, 0.0);
    Flight prop(sub(c172_xml({.engine_extra = "<gear_ratio>2</gear_ratio>"}), "2000</initial_rpm>", "1000</initial_rpm>"),
                0.0, 0.0);
    for (int i = 0; i < 5; ++i) {
        crank.fly(2.0);
        prop.fly(2.0);
        CHECK(prop.out("rpm") == Approx(crank.out("rpm")).epsilon(1e-11));
        CHECK(prop.prop("rpm") == Approx(crank.prop("rpm")).epsilon(1e-11));
        CHECK(prop.prop("thrust") == Approx(crank.prop("thrust")).epsilon(1e-11));
        CHECK(prop.shaft("rpm") == Approx(0.5 * crank.shaft("rpm")).epsilon(1e-11));
        CHECK(prop.shaft_accel() == Approx(0.5 * crank.shaft_accel()).epsilon(1e-9).margin(1e-9));
        // With no inertia on the shafts themselves, the angular momentum is the same too.
        CHECK((prop.shaft_moment() - crank.shaft_moment()).norm() < 1e-9 * (1.0 + crank.shaft_moment().norm()));
    }
    // Settled: no power is lost in the gear.
    crank.fly(20.0);
    CHECK(crank.prop("power") == Approx(crank.out("power")).epsilon(1e-4));
    CHECK(crank.prop("torque") == Approx(2.0 * crank.out("engine-torque")).epsilon(1e-4));
}

TEST_CASE("the torque reaction rolls the airframe against a clockwise propeller", "[propulsion]")
{
    // Angular momentum of airframe + rotor: the only outside torque about the spin axis is the air's on
    // the propeller, so the airframe takes −(Q_p + dh/dt). With every part at g = 1, the propeller's −Q_p
    // plus the shaft's −dh/dt = −(Q_e − Q_p) is −Q_e at any shaft speed, steady or not, whatever the
    // shaft's own inertia.
    for (double i_shaft : {0.0, 1.5}) {
        Stand s(geared_xml(1.0, i_shaft));
        for (double speed : {1200.0, 2314.0, 2700.0}) {
            s.run(speed);
            const Vec3 m = s.moment();
            INFO("I_shaft " << i_shaft << ", " << speed << " rpm");
            CHECK(s.prop_moment().x() == Approx(-s.prop("torque")).epsilon(1e-12));
            CHECK(m.x() == Approx(-s.out("engine-torque")).epsilon(1e-9));
            CHECK(m.x() < 0.0);                    // clockwise seen from behind: the airframe rolls left
            CHECK(m.y() == Approx(0.0).margin(1e-9)); // thrust on the axis: no pitching arm
            CHECK(m.z() == Approx(0.0).margin(1e-9));
        }
    }
    // In steady running (here static, full throttle, flown until settled) the total is −Q_e.
    Flight f(c172_xml(), 0.0, 0.0);
    f.fly(30.0);
    CHECK(std::abs(f.shaft_accel()) < 1e-3);
    CHECK(f.moment().x() == Approx(-f.out("engine-torque")).epsilon(1e-6));
    CHECK(f.shaft_moment().norm() < 1e-2); // the shaft's reaction has died away with dω/dt
    // Both counterclockwise: the airframe rolls right.
    const std::string ccw = "rotation=\"counterclockwise\"";
    Stand c(c172_xml({.shaft_attrs = ccw, .prop_attrs = ccw}));
    c.run(2314.0);
    CHECK(c.moment().x() == Approx(c.out("engine-torque")).epsilon(1e-9));
    CHECK(c.moment().x() > 0.0);
    // Through a gear the airframe takes the propeller's torque, Q_e/g when steady: the gear case carries
    // the difference. At any speed: −(Q_p + dω/dt·(I_shaft + I_e + g·I_p)).
    const double g = 0.5, i_shaft = 0.5;
    Stand r(geared_xml(g, i_shaft));
    for (double speed : {1500.0, 2600.0}) {
        r.run(speed);
        const double h_per_omega = i_shaft + engine_inertia + g * propeller_inertia;
        CHECK(r.moment().x() == Approx(-(r.prop("torque") + r.shaft_accel() * h_per_omega)).epsilon(1e-9));
    }
    r.steady_rpm(0.0, 0.0);
    CHECK(r.moment().x() == Approx(-r.out("engine-torque") / g).epsilon(1e-3));
}

TEST_CASE("a clockwise propeller pitched up yaws the nose right (gyroscopic moment −Ω × h)", "[propulsion]")
{
    // Derivation: h = I_h·ω·x̂ turns with the body; keeping it so takes dh/dt = Ω × h from the airframe.
    // With Ω = q·ŷ, q > 0 (nose up): Ω × h = q·I_h·ω·(ŷ × x̂) = −q·I_h·ω·ẑ, so the airframe feels
    // −Ω × h = +q·I_h·ω·ẑ: a positive yawing moment, nose right. I_h = I_shaft + I_e + g·I_p: each part's
    // inertia times its speed over the shaft's.
    const double q = 0.2, speed = 2400.0;
    for (const auto& [g, i_shaft] : {std::pair{1.0, 0.0}, std::pair{1.0, 0.5}, std::pair{0.5, 0.5}}) {
        INFO("g = " << g << ", I_shaft = " << i_shaft);
        const double i_h = i_shaft + engine_inertia + g * propeller_inertia;
        Stand s(geared_xml(g, i_shaft));
        s.run(speed);
        const Vec3 still = s.moment(), still_prop = s.prop_moment();
        const double accel = s.shaft_accel();
        s.run(speed, 0.0, 0.0, Vec3(0.0, q, 0.0));
        CHECK(s.shaft_accel() == accel);                      // the rate changes no torque ...
        CHECK((s.prop_moment() - still_prop).norm() < 1e-9); // ... nor the propeller's loads: all is the shaft's
        const Vec3 gyro = s.moment() - still;
        const Vec3 expected = -Vec3(0.0, q, 0.0).cross(i_h * speed * rpm * Vec3::UnitX());
        CHECK((gyro - expected).norm() < 1e-9 * expected.norm());
        CHECK(gyro.z() == Approx(q * i_h * speed * rpm).epsilon(1e-9));
        CHECK(gyro.z() > 0.0);
        // Yawing right (r > 0) pitches the nose down; rolling about the spin axis does nothing.
        s.run(speed, 0.0, 0.0, Vec3(0.0, 0.0, q));
        CHECK((s.moment() - still).y() == Approx(-q * i_h * speed * rpm).epsilon(1e-9));
        s.run(speed, 0.0, 0.0, Vec3(q, 0.0, 0.0));
        CHECK((s.moment() - still).norm() == Approx(0.0).margin(1e-9));
    }
}

TEST_CASE("the shaft speed starts from <initial_rpm> or a script's <initial><state>", "[propulsion]")
{
    Flight f(c172_xml(), 0.0, 0.0);
    CHECK(f.shaft("rpm") == Approx(2000.0 * rpm));
    CHECK(f.out("rpm") == Approx(2000.0 * rpm));
    const auto& states = f.sim.vehicle().component_state_info;
    REQUIRE(states.size() == 1); // the shaft's: neither the engine nor the propeller has a state
    CHECK(states[0].name == "propulsion/crankshaft/speed");
    CHECK(states[0].dim == dim::angular_velocity);
    // Without <initial_rpm> the shaft starts at rest.
    Flight rest(sub(c172_xml(), "<initial_rpm unit=\"rpm\">2000</initial_rpm>", ""), 0.0, 0.0);
    CHECK(rest.shaft("rpm") == 0.0);

    const test::TempDir dir("propulsion");
    dir.write("aircraft.xml", geared_xml(0.5, 0.0));
    const auto script = dir.write("script.xml", R"(<?xml version="1.0"?>
<script name="engine start">
  <aircraft file="aircraft.xml"/>
  <initial><state name="propulsion/crankshaft/speed" unit="rpm">2450</state></initial>
  <run step="0.01 s" end="1 s"/>
</script>
)");
    const Scenario sc = load_scenario(script, test::builtin_registry());
    Simulation sim(sc.vehicle, sc.environment, sc.step);
    sim.reset(sc.initial);
    CHECK(sim.signal(*sc.vehicle->signals.find("propulsion/engine/rpm")) == Approx(2450.0 * rpm));
    CHECK(sim.signal(*sc.vehicle->signals.find("propulsion/propeller/rpm")) == Approx(0.5 * 2450.0 * rpm));
}

TEST_CASE("bad <shaft> inputs and links are located errors", "[propulsion][bad-input]")
{
    // A component on a shaft that is not there: named at that component, with the shaft's name.
    require_load_error(sub(c172_xml(), "shaft=\"crankshaft\" throttle", "shaft=\"nope\" throttle"), "<piston_engine",
                       "no shaft named 'nope'");
    require_load_error(sub(c172_xml(), "shaft=\"crankshaft\" rotation", "shaft=\"nope\" rotation"), at_propeller,
                       "no shaft named 'nope'", at_propeller);
    require_load_error(sub(c172_xml(), "shaft=\"crankshaft\" rotation", "shaft=\"nope\" rotation"), at_propeller,
                       "shafts: crankshaft", at_propeller);
    // A shaft declared below the engine is not there yet when the engine is built.
    {
        std::string xml = c172_xml();
        const auto from = xml.find("    <shaft name=\"crankshaft\""), to = xml.find("</shaft>") + 9;
        const std::string shaft = xml.substr(from, to - from);
        xml.erase(from, to - from);
        require_load_error(sub(xml, "  </components>", shaft + "  </components>"), "<piston_engine",
                           "no shaft named 'crankshaft'");
    }
    // A shaft that turns nothing fails at that shaft.
    require_load_error(c172_xml({.before = R"(<shaft name="spare"><inertia unit="kg*m2">1</inertia></shaft>)"}),
                       "<shaft name=\"spare\">", "turns nothing", "<shaft name=\"spare\">");
    // Neither the shaft nor anything on it has inertia: dω/dt would be infinite.
    require_load_error(sub(sub(c172_xml(), "<inertia unit=\"kg*m2\">2.0</inertia>", ""),
                           "<inertia unit=\"kg*m2\">0.8</inertia>", ""),
                       at_shaft, "has no inertia", at_shaft);
    // ... but any one of them is enough.
    CHECK_NOTHROW(load(sub(sub(geared_xml(1.0, 0.3), "<inertia unit=\"kg*m2\">2.0</inertia>", ""),
                           "<inertia unit=\"kg*m2\">0.8</inertia>", "")));
    require_load_error(c172_xml({.shaft_extra = "<inertia unit=\"kg*m2\">-1</inertia>"}), at_shaft + "/<inertia>",
                       "not negative", at_shaft);
    require_load_error(c172_xml({.shaft_extra = "<direction>0 0 0</direction>"}), at_shaft + "/<direction>",
                       "zero vector", at_shaft);
    require_load_error(sub(c172_xml(), "2000</initial_rpm>", "-100</initial_rpm>"), at_shaft + "/<initial_rpm>",
                       "not negative", at_shaft);
    require_load_error(c172_xml({.shaft_attrs = R"(rotation="widdershins")"}), at_shaft, "rotation", at_shaft);
    require_load_error(c172_xml({.shaft_extra = "<gear_ratio>2</gear_ratio>"}), at_shaft,
                       "unknown element <gear_ratio>", at_shaft);
    // Two components may not share a name, shafts included.
    require_load_error(sub(c172_xml(), "<shaft name=\"crankshaft\"", "<shaft name=\"engine\""), "<piston_engine",
                       "already exists");
}

TEST_CASE("the derived schedule and the step cache change nothing: geared shaft flown unscheduled, to the bit",
          "[propulsion]")
{
    // Gears, a shaft inertia, a body rate (gyroscopic moments) and lever movements between steps.
    const auto vehicle = load(geared_xml(0.5, 0.4, {.engine_attrs = fuel_valve_levers}));
    InitialConditions ic;
    ic.position.h = 1000.0;
    ic.velocity_kind = InitialConditions::VelocityKind::airspeed;
    ic.true_airspeed = 50.0;
    ic.rates_bas = Vec3(0.05, 0.1, -0.08);
    Simulation a(vehicle, weightless(), 0.01), b(vehicle, weightless(), 0.01, Schedule::unscheduled);
    a.reset(ic);
    b.reset(ic);
    const auto id = [&](const char* name) { return *vehicle->signals.find(name); };
    const SignalId throttle = id("controls/throttle"), mixture = id("controls/mixture");
    const SignalId outputs[] = {id("propulsion/engine/rpm"),          id("propulsion/engine/power"),
                                id("propulsion/propeller/thrust"),    id("propulsion/propeller/torque"),
                                id("propulsion/crankshaft/rpm"),      id("propulsion/crankshaft/acceleration"),
                                id("propulsion/crankshaft/moment-l"), id("propulsion/crankshaft/moment-n"),
                                id("propulsion/propeller/moment-m")};
    for (int i = 0; i < 200; ++i) {
        const double t = i < 60 ? 1.0 : i < 120 ? 0.3 : 0.8, m = i < 150 ? 1.0 : 0.6;
        for (Simulation* s : {&a, &b}) {
            s->set_input(throttle, t);
            s->set_input(mixture, m);
            REQUIRE(s->step());
        }
        REQUIRE(a.state() == b.state());
    }
    for (SignalId o : outputs)
        CHECK(a.signal(o) == b.signal(o));
}
