// <piston_engine> with its <propeller> (section 2.8, eq. 2.214-2.222 with the errata), on the C172 data of
// c172-data.md: the engine's power, manifold pressure and fuel flow, the propeller's thrust and torque,
// the shaft-speed state flown by kestrel::Simulation, the moments on the airframe, and bad inputs.
#include <catch2/catch.hpp>

#include "components/propulsion/piston_engine_model.h"
#include "propulsion_rig.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

using namespace kestrel;
using namespace kestrel::propulsion_test;

TEST_CASE("full throttle at sea level and 2700 rpm gives the rated power (eq. 2.216-2.218)", "[propulsion]")
{
    Stand s;
    s.run(2700.0);
    INFO("P = " << s.out("power") / 1e3 << " kW");
    CHECK(s.out("power") == Approx(rated_power).epsilon(0.01));
    CHECK(s.out("power-factor") == Approx(1.0)); // full rich meters FAR 0.08 at sea level
    CHECK(s.out("engine-torque") == Approx(s.out("power") / (2700.0 * rpm)));
    // Less speed, less power; closing the throttle takes most of it away.
    s.run(2300.0);
    CHECK(s.out("power") < 0.95 * rated_power);
    s.sig("controls/throttle") = 0.0;
    s.run(2700.0);
    CHECK(s.out("power") < 0.0); // at the idle floor, friction outweighs combustion at 2700 rpm
}

TEST_CASE("manifold pressure stays between an idle floor and the ambient pressure (eq. 2.214 erratum)",
          "[propulsion]")
{
    const double p0 = 101325.0, k_idle = 0.22;
    // As printed, eq. 2.214 with the throttle closed goes negative at idle speed.
    CHECK(p0 - 158.8034 * 700.0 < 0.0);
    for (double speed : {700.0, 1500.0, 2700.0})
        CHECK(manifold_pressure(0.0, speed, p0, k_idle) == Approx(k_idle * p0)); // closed: the floor
    // Full throttle: ambient less the printed 1.86 Pa/rpm, 95 % of it at 2700 rpm (as c172-data's map_rpm).
    CHECK(manifold_pressure(1.0, 2700.0, p0, k_idle) == Approx(p0 - 1.8623 * 2700.0).epsilon(1e-4));
    CHECK(manifold_pressure(1.0, 2700.0, p0, k_idle) / p0 == Approx(0.95).margin(0.005));
    CHECK(manifold_pressure(1.0, 0.0, p0, k_idle) == Approx(p0)); // stopped: ambient
    CHECK(manifold_pressure(1.2, 2700.0, p0, k_idle) <= p0);       // never above ambient
    double last = 0.0;
    for (double t = 0.0; t <= 1.0; t += 0.05) {
        const double map = manifold_pressure(t, 2400.0, p0, k_idle);
        CHECK(map >= last);
        CHECK(map >= k_idle * p0);
        CHECK(map <= p0);
        last = map;
    }
    // The component's signal follows the ambient pressure aloft.
    Stand s;
    const double p8000 = s.atmosphere.at_geometric_height(8000.0 * ft).pressure;
    s.sig("controls/throttle") = 0.0;
    s.run(2000.0, 8000.0 * ft);
    CHECK(s.out("manifold-pressure") == Approx(k_idle * p8000));
}

TEST_CASE("fuel flow is the specific fuel consumption times the shaft power", "[propulsion]")
{
    Stand s;
    for (double speed : {1500.0, 2300.0, 2700.0}) {
        s.run(speed);
        CHECK(s.out("fuel-flow") == Approx(sfc * s.out("power")));
    }
    s.run(2700.0);
    INFO("fuel flow at rated power: " << s.out("fuel-flow") * 3600.0 << " kg/h");
    CHECK(s.out("fuel-flow") * 3600.0 == Approx(33.9).margin(0.2));
    // No fuel (a valve signal at 0): no combustion, no flow, only friction.
    Stand cut(c172_xml("", "", fuel_valve_attrs));
    cut.sig("controls/fuel-valve") = 0.0;
    cut.run(2400.0);
    CHECK(cut.out("fuel-flow") == 0.0);
    CHECK(cut.out("power") < 0.0);
}

TEST_CASE("thin air enriches the metered mixture and leaning restores full power (eq. 2.215 erratum)",
          "[propulsion]")
{
    Stand s;
    const AirState air = s.atmosphere.at_geometric_height(8000.0 * ft);
    s.run(2700.0, 8000.0 * ft);
    CHECK(s.out("fuel-air-ratio") == Approx(0.08 * 1.225 / air.density));
    const double rich = s.out("power");
    CHECK(s.out("power-factor") < 0.96);
    s.sig("controls/mixture") = 0.57; // FAR0 = 0.0628, × ρ0/ρ = 0.080
    s.run(2700.0, 8000.0 * ft);
    CHECK(s.out("power-factor") == Approx(1.0).margin(0.002));
    CHECK(s.out("power") > rich);
    // As printed, FAR = 0.1·(2 − δ²)·ρ0/ρ ≥ 0.1·ρ0/ρ = 0.127 here: past the table's 0.12, no usable mixture.
    CHECK(0.1 * 1.225 / air.density > 0.12);
}

TEST_CASE("C172 static thrust at full throttle is about 2.4 kN at about 2300 rpm (eq. 2.219-2.222)", "[propulsion]")
{
    Flight f(c172_xml(), 0.0, 0.0);
    f.fly(30.0);
    const double n = f.get("propulsion/engine/rpm") / rpm, thrust = f.get("propulsion/engine/thrust");
    INFO("static: " << n << " rpm, " << thrust << " N, " << f.get("propulsion/engine/power") / 1e3 << " kW");
    CHECK(n == Approx(2314.0).margin(5.0));
    CHECK(thrust > 2000.0);
    CHECK(thrust < 2600.0);
    CHECK(f.get("propulsion/engine/advance-ratio") == Approx(0.0).margin(0.002)); // 1e6 kg creeps a little
    // Torque balance: the shaft has settled, the propeller absorbs the engine's torque.
    CHECK(f.get("propulsion/engine/propeller-torque") == Approx(f.get("propulsion/engine/engine-torque")).epsilon(1e-4));
    // T = ρ n² D⁴ C_T with C_T(0) = 0.9 × 0.104.
    const double rps = n / 60.0;
    CHECK(thrust == Approx(1.225 * rps * rps * std::pow(1.93, 4) * 0.9 * 0.104).epsilon(1e-3));
}

TEST_CASE("the torque balance settles the C172 at 2400-2700 rpm and 60-75 % power at 120 kt", "[propulsion]")
{
    Flight f(c172_xml(), 0.0, 120.0 * kt);
    f.set("controls/throttle", 0.955);
    f.fly(40.0);
    const double n1 = f.get("propulsion/engine/rpm") / rpm;
    f.fly(10.0);
    const double n2 = f.get("propulsion/engine/rpm") / rpm, power = f.get("propulsion/engine/power");
    INFO("120 kt SL throttle 0.955: " << n2 << " rpm, " << 100.0 * power / rated_power << " %, thrust "
                                      << f.get("propulsion/engine/thrust") << " N, efficiency "
                                      << f.get("propulsion/engine/efficiency"));
    CHECK(std::abs(n2 - n1) < 0.5);
    CHECK(n2 > 2400.0);
    CHECK(n2 < 2700.0);
    CHECK(power / rated_power > 0.60);
    CHECK(power / rated_power < 0.75);
    CHECK(f.get("propulsion/engine/efficiency") == Approx(0.75).margin(0.03));
    // The same balance from the component alone (hand-made flight view, bisection on dω/dt).
    Stand s;
    s.sig("controls/throttle") = 0.955;
    CHECK(s.steady_rpm(0.0, 120.0 * kt) == Approx(n2).margin(1.0));
}

TEST_CASE("C172 cruise at 8000 ft, full throttle, leaned, 124 kt: the printed model and a calibration",
          "[propulsion]")
{
    Stand s;
    s.sig("controls/mixture") = 0.57;
    s.run(2700.0, 8000.0 * ft, 124.0 * kt);
    const double p2700 = s.out("power"), ff2700 = s.out("fuel-flow");
    const double n = s.steady_rpm(8000.0 * ft, 124.0 * kt);
    INFO("eq. 2.216-2.218 as printed: " << 100.0 * p2700 / rated_power << " % at 2700 rpm (" << ff2700 * 3600.0
                                        << " kg/h); at 124 kt the shaft settles at " << n << " rpm, "
                                        << 100.0 * s.out("power") / rated_power << " %");
    CHECK(p2700 / rated_power == Approx(0.538).margin(0.005)); // the POH says 77 %
    CHECK(n == Approx(2515.0).margin(10.0));
    // Without friction and with the charge density MAP/T, the same propeller turns 2700 rpm at 77 %.
    Stand c(c172_xml("<friction_coefficient>0</friction_coefficient><temperature_exponent>1</temperature_exponent>"));
    c.sig("controls/mixture") = 0.57;
    const double nc = c.steady_rpm(8000.0 * ft, 124.0 * kt);
    INFO("calibrated: " << nc << " rpm, " << 100.0 * c.out("power") / rated_power << " %");
    CHECK(nc == Approx(2705.0).margin(10.0));
    CHECK(c.out("power") / rated_power == Approx(0.77).margin(0.01));
    c.sig("controls/mixture") = 1.0;
    c.run(2700.0); // the rated point keeps its power (k_s of eq. 2.216)
    CHECK(c.out("power") == Approx(133.8e3).epsilon(0.002));
}

TEST_CASE("a windmilling propeller at closed throttle and high airspeed makes drag", "[propulsion]")
{
    Flight f(c172_xml(), 0.0, 140.0 * kt);
    f.set("controls/throttle", 0.0);
    f.fly(30.0);
    INFO("140 kt idle: " << f.get("propulsion/engine/rpm") / rpm << " rpm, J " << f.get("propulsion/engine/advance-ratio"));
    CHECK(f.get("propulsion/engine/thrust") < -100.0);
    CHECK(f.get("propulsion/engine/propeller-torque") < 0.0); // the air drives the shaft
    CHECK(f.get("propulsion/engine/efficiency") == 0.0);
    CHECK(f.get("propulsion/engine/force-x") == Approx(f.get("propulsion/engine/thrust")));
}

TEST_CASE("the shaft never turns backwards and a stopped propeller is finite", "[propulsion]")
{
    Stand s;
    s.sig("controls/throttle") = 0.0;
    const ForceMoment fm = s.run(0.0, 0.0, 60.0); // stopped, in a 60 m/s airflow: J uses the floored n
    CHECK(std::isfinite(s.out("advance-ratio")));
    CHECK(fm.for_bas.allFinite());
    CHECK(fm.mom_bas.allFinite());
    CHECK(s.shaft_accel() >= 0.0);
    s.run(-5.0); // a state an RK4 stage pushed below zero reads as stopped and does not fall further
    CHECK(s.out("rpm") == 0.0);
    CHECK(s.shaft_accel() >= 0.0);
    // No fuel, no air: friction brings the shaft to rest, never past it.
    Flight f(c172_xml("", "", fuel_valve_attrs), 0.0, 0.0);
    f.set("controls/fuel-valve", 0.0);
    for (int i = 0; i < 60; ++i) {
        f.fly(1.0);
        REQUIRE(f.get("propulsion/engine/rpm") >= 0.0);
    }
    CHECK(f.get("propulsion/engine/rpm") / rpm < 200.0);
}

TEST_CASE("the torque reaction rolls the airframe against a clockwise propeller", "[propulsion]")
{
    // Angular momentum of airframe + rotor: the airframe takes −(Q_prop + dh/dt) about the spin axis,
    // which with g = 1 is −Q_engine at any shaft speed, steady or not.
    Stand s;
    for (double speed : {1200.0, 2314.0, 2700.0}) {
        const ForceMoment fm = s.run(speed);
        CHECK(fm.mom_bas.x() == Approx(-s.out("engine-torque")).epsilon(1e-9));
        CHECK(fm.mom_bas.x() < 0.0); // clockwise seen from behind: the airframe rolls left
        CHECK(fm.mom_bas.y() == Approx(0.0).margin(1e-9)); // thrust on the axis: no pitching arm
    }
    Stand ccw(sub(c172_xml(), "rotation=\"clockwise\"", "rotation=\"counterclockwise\""));
    const double roll = ccw.run(2314.0).mom_bas.x();
    CHECK(roll == Approx(ccw.out("engine-torque")).epsilon(1e-9));
    CHECK(roll > 0.0);
}

TEST_CASE("a clockwise propeller pitched up yaws the nose right (gyroscopic moment −Ω × h)", "[propulsion]")
{
    // Derivation: h = I_h·ω·x̂ turns with the body; keeping it so takes dh/dt = Ω × h from the airframe.
    // With Ω = q·ŷ, q > 0 (nose up): Ω × h = q·I_h·ω·(ŷ × x̂) = −q·I_h·ω·ẑ, so the airframe feels
    // −Ω × h = +q·I_h·ω·ẑ: a positive yawing moment, nose right. I_h = 2.0 + 0.8 kg·m² (engine + propeller).
    Stand s;
    const double q = 0.2, speed = 2400.0;
    const Vec3 still = s.run(speed).mom_bas;
    const Vec3 gyro = s.run(speed, 0.0, 0.0, Vec3(0.0, q, 0.0)).mom_bas - still;
    CHECK(gyro.z() == Approx(q * 2.8 * speed * rpm).epsilon(1e-9));
    CHECK(gyro.z() > 0.0);
    CHECK(gyro.x() == Approx(0.0).margin(1e-9));
    CHECK(gyro.y() == Approx(0.0).margin(1e-9));
    // Yawing right (r > 0) pitches the nose down; rolling about the spin axis does nothing.
    CHECK((s.run(speed, 0.0, 0.0, Vec3(0.0, 0.0, q)).mom_bas - still).y() == Approx(-q * 2.8 * speed * rpm));
    CHECK((s.run(speed, 0.0, 0.0, Vec3(q, 0.0, 0.0)).mom_bas - still).norm() == Approx(0.0).margin(1e-9));
}

TEST_CASE("the thrust acts along the thrust axis at the hub", "[propulsion]")
{
    Stand s(sub(c172_xml("", "<direction>1 0 0.1</direction>"), "2.06 0 0", "2.06 0.3 -0.5"));
    const ForceMoment fm = s.run(2300.0);
    const Vec3 axis = Vec3(1.0, 0.0, 0.1).normalized(), r(2.06, 0.3, -0.5);
    CHECK((fm.for_bas - s.out("thrust") * axis).norm() < 1e-9);
    const Vec3 reaction = -s.out("engine-torque") * axis; // clockwise about the axis
    CHECK((fm.mom_bas - r.cross(fm.for_bas) - reaction).norm() < 1e-6);
    CHECK(s.out("moment-m") == Approx(fm.mom_bas.y()));
}

TEST_CASE("a 2-D coefficient table is read at the blade pitch", "[propulsion]")
{
    std::string xml = c172_xml("", "<pitch unit=\"deg\">20</pitch>");
    const std::string from = "<breakpoints of=\"advance_ratio\">0 0.1";
    const auto at = xml.find(from);
    const auto end = xml.find("</thrust_coefficient>", at);
    xml.replace(at, end - at, R"(<breakpoints of="advance_ratio">0 2</breakpoints>
          <breakpoints of="pitch" unit="deg">15 25</breakpoints>
          <values>
            0.08 0.12
            -0.1 -0.2
          </values>
        )");
    Stand s(xml);
    s.run(2000.0);
    const double rps = 2000.0 / 60.0;
    const double rho = s.atmosphere.at_geometric_height(0.0).density;
    CHECK(s.out("thrust") == Approx(rho * rps * rps * std::pow(1.93, 4) * 0.9 * 0.10).epsilon(1e-9));
    require_load_error(sub(c172_xml(), from, "<breakpoints of=\"pitch\" unit=\"deg\">20</breakpoints>" + from),
                       "<thrust_coefficient>", "must be of=\"advance_ratio\"");
    require_load_error(sub(xml, "<pitch unit=\"deg\">20</pitch>", ""), "<propeller>",
                       "missing required element <pitch>");
}

TEST_CASE("the shaft speed starts from <initial_rpm> or a script's <initial><state>", "[propulsion]")
{
    Flight f(c172_xml(), 0.0, 0.0);
    CHECK(f.get("propulsion/engine/rpm") == Approx(2000.0 * rpm));
    const auto& states = f.sim.vehicle().component_state_info;
    REQUIRE(states.size() == 1);
    CHECK(states[0].name == "propulsion/engine/shaft-speed");
    CHECK(states[0].dim == dim::angular_velocity);

    const fs::path aircraft = write_temp(c172_xml());
    const fs::path script = aircraft.parent_path() / "script.xml";
    std::ofstream(script) << R"(<?xml version="1.0"?>
<script name="engine start">
  <aircraft file="aircraft.xml"/>
  <initial><state name="propulsion/engine/shaft-speed" unit="rpm">2450</state></initial>
  <run step="0.01 s" end="1 s"/>
</script>
)";
    const Scenario sc = load_scenario(script, propulsion_registry());
    Simulation sim(sc.vehicle, sc.environment, sc.step);
    sim.reset(sc.initial);
    CHECK(sim.signal(*sc.vehicle->signals.find("propulsion/engine/rpm")) == Approx(2450.0 * rpm));
}

TEST_CASE("a component declared after the engine reads its fuel flow by name", "[propulsion]")
{
    // A stand-in for a fuel tank: it only asks for the signal at load, as a tank would.
    struct Probe final : Component {
        Probe() : Component("fuel_probe", "probe", ForceGroup::other) {}
        void evaluate(const FlightView&, const ComponentIo&, ForceMoment&) const override {}
    };
    Registry r = propulsion_registry();
    r.add("fuel_probe", [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
        ctx.read_signal(node, node.required_attribute("reads"));
        return std::make_unique<Probe>();
    }, "test");
    const std::string probe = R"(<fuel_probe name="probe" reads="propulsion/engine/fuel-flow"/>)";
    CHECK_NOTHROW(load_vehicle(write_temp(c172_xml("", "", R"(throttle="controls/throttle" mixture="controls/mixture")", probe)), r));
}

TEST_CASE("bad <piston_engine> inputs are located errors", "[propulsion][bad-input]")
{
    require_load_error(sub(c172_xml(), "<diameter unit=\"m\">1.93</diameter>", ""), "<propeller>",
                       "missing required element <diameter>");

    std::string empty_ct = c172_xml();
    const auto a = empty_ct.find("<values>0.104"), b = empty_ct.find("</values>", a);
    empty_ct.replace(a, b - a, "<values>");
    require_load_error(empty_ct, "<thrust_coefficient>/<values>", "empty table");

    std::string no_cp = c172_xml();
    const auto c = no_cp.find("<power_coefficient>"), d = no_cp.find("</power_coefficient>") + 20;
    no_cp.erase(c, d - c);
    require_load_error(no_cp, "<propeller>", "missing required element <power_coefficient>");

    require_load_error(sub(c172_xml(), "2.0</inertia>", "-2.0</inertia>"), "<inertia>", "must not be negative");
    require_load_error(sub(c172_xml(), "0.8</inertia>", "-0.8</inertia>"), "<propeller>/<inertia>",
                       "must not be negative");
    require_load_error(c172_xml("", "", R"(throttle="controls/throttel" mixture="controls/mixture")"),
                       "<piston_engine", "unknown signal 'controls/throttel'");
    require_load_error(c172_xml("", "<direction>0 0 0</direction>"), "<direction>", "zero vector");
    require_load_error(c172_xml("<gear_ratio>0</gear_ratio>"), "<gear_ratio>", "must be positive");
    require_load_error(c172_xml("<idle_map_ratio>1.5</idle_map_ratio>"), "<idle_map_ratio>", "between 0 and 1");
    require_load_error(c172_xml("", "", R"(throttle="controls/throttle")"), "<piston_engine",
                       "missing required attribute 'mixture'");
    require_load_error(sub(c172_xml(), "g/W*h", "g/W"), "<sfc>", "expected a unit of");
}

TEST_CASE("a throttle map sets the manifold pressure in proportion, with the printed full-throttle drop", "[propulsion]")
{
    const double p0 = 101325.0, k_idle = 0.22;
    // Full throttle equals eq. 2.214 at δ = 1; part throttle follows the map, never below the idle floor.
    CHECK(mapped_manifold_pressure(1.0, 2700.0, p0, k_idle) == Approx(manifold_pressure(1.0, 2700.0, p0, k_idle)));
    CHECK(mapped_manifold_pressure(0.65, 2300.0, p0, k_idle) == Approx(0.65 * p0 - 1.8623 * 2300.0).epsilon(1e-4));
    CHECK(mapped_manifold_pressure(0.1, 2300.0, p0, k_idle) == Approx(k_idle * p0));
    CHECK(mapped_manifold_pressure(1.0, 0.0, p0, k_idle) == Approx(p0));
}

TEST_CASE("the lever settings are held through a step when both levers are constant over it, and fly the same",
          "[propulsion]")
{
    // A rate limiter reads the stage's time, so a throttle through it is not constant over a step; with
    // a rate no lever movement reaches, its output is its input, and the two engines must agree.
    const std::string limiter = R"(<rate_limiter name="lever"><input>controls/throttle</input>)"
                                R"(<rising unit="1/s">1e6</rising><falling unit="1/s">1e6</falling></rate_limiter>)";
    const auto held = load(c172_xml());
    const auto followed = load(sub(c172_xml("", "", R"(throttle="fcs/lever" mixture="controls/mixture")"),
                                   "<piston_engine", limiter + "\n    <piston_engine"));
    const auto engine_of = [](const Vehicle& v) -> const Component& {
        for (const auto& c : v.components)
            if (c->name() == "engine")
                return *c;
        FAIL("no engine");
        return *v.components.front();
    };
    REQUIRE(engine_of(*held).held_count == 3);
    REQUIRE(engine_of(*followed).held_count == 0);

    InitialConditions ic;
    ic.position.h = 500.0;
    ic.vel_ned = Vec3(50.0, 0.0, 0.0);
    Simulation a(held, Environment{}, 0.01), b(followed, Environment{}, 0.01);
    a.reset(ic);
    b.reset(ic);
    const SignalId throttle_a = *held->signals.find("controls/throttle");
    const SignalId throttle_b = *followed->signals.find("controls/throttle");
    const SignalId rpm_a = *held->signals.find("propulsion/engine/rpm");
    const SignalId rpm_b = *followed->signals.find("propulsion/engine/rpm");
    for (int i = 0; i < 300; ++i) {
        const double throttle = i < 100 ? 0.4 : i < 200 ? 1.0 : 0.2; // moved between steps
        a.set_input(throttle_a, throttle);
        b.set_input(throttle_b, throttle);
        REQUIRE(a.step());
        REQUIRE(b.step());
        REQUIRE(a.signal(rpm_a) == Approx(b.signal(rpm_b)).epsilon(1e-13));
    }
    CHECK(a.signal(rpm_a) < 2000.0 * rpm); // the closed throttle slowed the shaft from its initial 2000 rpm
}
