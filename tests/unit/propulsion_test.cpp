// <piston_engine> and <propeller> (section 2.8, eq. 2.214-2.222 with the errata) on the C172 data of
// c172-data.md: the engine's power, manifold pressure and fuel flow, the propeller's thrust and torque,
// windmilling, the step cache of the levers, and bad inputs. The shaft they turn: shaft_test.cpp.
#include <catch2/catch.hpp>

#include "components/propulsion/piston_engine_model.h"
#include "propulsion_rig.h"

#include <cmath>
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
    s.set("controls/throttle", 0.0);
    s.run(2700.0);
    CHECK(s.out("power") < 0.0); // at the idle floor, friction outweighs combustion at 2700 rpm
    // Closed, static, at sea level: the idle floor k_idle = 0.22 idles the C172 data at about 684 rpm.
    CHECK(s.steady_rpm(0.0, 0.0) == Approx(684.0).margin(5.0));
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
    const double p8000 = s.air(8000.0 * ft).pressure;
    s.set("controls/throttle", 0.0);
    s.run(2000.0, 8000.0 * ft);
    CHECK(s.get("atmosphere/pressure") == Approx(p8000).epsilon(1e-12));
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
    Stand cut(c172_xml({.engine_attrs = fuel_valve_levers}));
    cut.set("controls/fuel-valve", 0.0);
    cut.run(2400.0);
    CHECK(cut.out("fuel-flow") == 0.0);
    CHECK(cut.out("power") < 0.0);
    CHECK(cut.shaft_accel() < 0.0); // friction and the propeller both brake the shaft
}

TEST_CASE("thin air enriches the metered mixture and leaning restores full power (eq. 2.215 erratum)",
          "[propulsion]")
{
    Stand s;
    const AirState air = s.air(8000.0 * ft);
    s.run(2700.0, 8000.0 * ft);
    CHECK(s.out("fuel-air-ratio") == Approx(0.08 * 1.225 / air.density));
    const double rich = s.out("power");
    CHECK(s.out("power-factor") < 0.96);
    s.set("controls/mixture", 0.57); // FAR0 = 0.0628, × ρ0/ρ = 0.080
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
    const double n = f.out("rpm") / rpm, thrust = f.prop("thrust");
    INFO("static: " << n << " rpm, " << thrust << " N, " << f.out("power") / 1e3 << " kW");
    CHECK(n == Approx(2314.0).margin(5.0));
    CHECK(thrust > 2000.0);
    CHECK(thrust < 2600.0);
    CHECK(f.prop("advance-ratio") == Approx(0.0).margin(0.002)); // 1e6 kg creeps a little
    // One shaft, no gears: shaft, engine and propeller turn together.
    CHECK(f.shaft("rpm") == f.out("rpm"));
    CHECK(f.prop("rpm") == f.out("rpm"));
    CHECK(f.sim.state()[state_index(f.sim.vehicle(), "propulsion/crankshaft/speed")] == Approx(f.shaft("rpm")));
    // Torque balance: the shaft has settled, the propeller absorbs the engine's torque and power.
    CHECK(f.prop("torque") == Approx(f.out("engine-torque")).epsilon(1e-4));
    CHECK(f.prop("power") == Approx(f.out("power")).epsilon(1e-4));
    CHECK(std::abs(f.shaft_accel()) < 1e-3);
    // T = ρ n² D⁴ C_T with C_T(0) = 0.9 × 0.104.
    const double rps = n / 60.0;
    CHECK(thrust == Approx(1.225 * rps * rps * std::pow(1.93, 4) * 0.9 * 0.104).epsilon(1e-3));
}

TEST_CASE("the torque balance settles the C172 at 2400-2700 rpm and 60-75 % power at 120 kt", "[propulsion]")
{
    Flight f(c172_xml(), 0.0, 120.0 * kt);
    f.set("controls/throttle", 0.955);
    f.fly(40.0);
    const double n1 = f.out("rpm") / rpm;
    f.fly(10.0);
    const double n2 = f.out("rpm") / rpm, power = f.out("power");
    INFO("120 kt SL throttle 0.955: " << n2 << " rpm, " << 100.0 * power / rated_power << " %, thrust "
                                      << f.prop("thrust") << " N, efficiency " << f.prop("efficiency"));
    CHECK(std::abs(n2 - n1) < 0.5);
    CHECK(n2 > 2400.0);
    CHECK(n2 < 2700.0);
    CHECK(power / rated_power > 0.60);
    CHECK(power / rated_power < 0.75);
    CHECK(f.prop("efficiency") == Approx(0.75).margin(0.03));
    // The same balance from the aircraft put at chosen shaft speeds (bisection on dω/dt).
    Stand s;
    s.set("controls/throttle", 0.955);
    CHECK(s.steady_rpm(0.0, 120.0 * kt) == Approx(n2).margin(1.0));
}

TEST_CASE("C172 cruise at 8000 ft, full throttle, leaned, 124 kt: the printed model and a calibration",
          "[propulsion]")
{
    Stand s;
    s.set("controls/mixture", 0.57);
    s.run(2700.0, 8000.0 * ft, 124.0 * kt);
    const double p2700 = s.out("power"), ff2700 = s.out("fuel-flow");
    const double n = s.steady_rpm(8000.0 * ft, 124.0 * kt);
    INFO("eq. 2.216-2.218 as printed: " << 100.0 * p2700 / rated_power << " % at 2700 rpm (" << ff2700 * 3600.0
                                        << " kg/h); at 124 kt the shaft settles at " << n << " rpm, "
                                        << 100.0 * s.out("power") / rated_power << " %");
    CHECK(p2700 / rated_power == Approx(0.538).margin(0.005)); // the POH says 77 %
    CHECK(n == Approx(2515.0).margin(10.0));
    // Without friction and with the charge density MAP/T, the same propeller turns 2700 rpm at 77 %.
    Stand c(c172_xml({.engine_extra = "<friction_coefficient>0</friction_coefficient>"
                                      "<temperature_exponent>1</temperature_exponent>"}));
    c.set("controls/mixture", 0.57);
    const double nc = c.steady_rpm(8000.0 * ft, 124.0 * kt);
    INFO("calibrated: " << nc << " rpm, " << 100.0 * c.out("power") / rated_power << " %");
    CHECK(nc == Approx(2705.0).margin(10.0));
    CHECK(c.out("power") / rated_power == Approx(0.77).margin(0.01));
    c.set("controls/mixture", 1.0);
    c.run(2700.0); // the rated point keeps its power (k_s of eq. 2.216)
    CHECK(c.out("power") == Approx(133.8e3).epsilon(0.002));
}

TEST_CASE("a windmilling propeller at closed throttle and high airspeed makes drag", "[propulsion]")
{
    Flight f(c172_xml(), 0.0, 140.0 * kt);
    f.set("controls/throttle", 0.0);
    f.fly(30.0);
    INFO("140 kt idle: " << f.out("rpm") / rpm << " rpm, J " << f.prop("advance-ratio"));
    CHECK(f.prop("thrust") < -100.0);
    CHECK(f.prop("torque") < 0.0); // the air drives the shaft
    CHECK(f.prop("power") < 0.0);
    CHECK(f.out("power") < 0.0);   // ... against the engine's friction
    CHECK(f.prop("efficiency") == 0.0);
    CHECK(f.prop("force-x") == Approx(f.prop("thrust")));
    CHECK(f.out("fuel-flow") == 0.0);
}

TEST_CASE("the thrust acts along the thrust axis at the hub", "[propulsion]")
{
    const std::string axis = "<direction>1 0 0.1</direction>";
    Stand s(sub(c172_xml({.shaft_extra = axis, .prop_extra = axis}), "2.06 0 0", "2.06 0.3 -0.5"));
    s.run(2300.0);
    const Vec3 n = Vec3(1.0, 0.0, 0.1).normalized(), r(2.06, 0.3, -0.5);
    const Vec3 f = s.force();
    CHECK((f - s.prop("thrust") * n).norm() < 1e-9);
    // The propeller's own moment: r × T and the air's torque on the disc, −Q·s.
    CHECK((s.prop_moment() - r.cross(f) + s.prop("torque") * n).norm() < 1e-9);
    // With the shaft's reaction, −Q_e about the axis (g = 1, all turning the same way).
    CHECK((s.moment() - r.cross(f) + s.out("engine-torque") * n).norm() < 1e-6);
    CHECK(s.prop("moment-m") == Approx(s.prop_moment().y()));
}

TEST_CASE("a 2-D coefficient table is read at the blade pitch", "[propulsion]")
{
    std::string xml = c172_xml({.prop_extra = "<pitch unit=\"deg\">20</pitch>"});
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
    const double rho = s.air(0.0).density;
    CHECK(s.prop("thrust") == Approx(rho * rps * rps * std::pow(1.93, 4) * 0.9 * 0.10).epsilon(1e-9));
    require_load_error(sub(c172_xml(), from, "<breakpoints of=\"pitch\" unit=\"deg\">20</breakpoints>" + from),
                       "<thrust_coefficient>", "must be of=\"advance_ratio\"", at_propeller);
    require_load_error(sub(xml, "<pitch unit=\"deg\">20</pitch>", ""), at_propeller,
                       "missing required element <pitch>", at_propeller);
}

TEST_CASE("a component declared after the engine reads its fuel flow by name", "[propulsion]")
{
    // A stand-in for a fuel tank: it only asks for the signal at load, as a tank would.
    struct Probe final : Component {
        Probe() : Component("fuel_probe", "probe", Loads::other) {}
        void evaluate(const FlightView&, const ComponentIo&, ForceMoment&) const override {}
    };
    Registry r = test::builtin_registry();
    r.add("fuel_probe", [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
        ctx.read_signal(node, node.required_attribute("reads"));
        return std::make_unique<Probe>();
    }, "test");
    const auto probe = [](const std::string& signal) {
        return c172_xml({.after = R"(<fuel_probe name="probe" reads=")" + signal + R"("/>)"});
    };
    CHECK_NOTHROW(test::load_text(probe("propulsion/engine/fuel-flow"), r));
    CHECK_NOTHROW(test::load_text(probe("propulsion/crankshaft/rpm"), r));
    CHECK_NOTHROW(test::load_text(probe("propulsion/propeller/thrust"), r));
    // The shaft's acceleration and moments are found after every component's loads, as the load totals:
    // no component may read them.
    for (const char* late : {"propulsion/crankshaft/acceleration", "propulsion/crankshaft/moment-n"})
        require_load_error(probe(late), "<fuel_probe", "is computed from what the components return",
                           "<fuel_probe name=\"probe\">", r);
}

TEST_CASE("bad <piston_engine> inputs are located errors", "[propulsion][bad-input]")
{
    require_load_error(c172_xml({.engine_attrs = R"(throttle="controls/throttel" mixture="controls/mixture")"}),
                       "<piston_engine", "unknown signal 'controls/throttel'");
    require_load_error(c172_xml({.engine_attrs = R"(throttle="controls/throttle")"}), "<piston_engine",
                       "missing required attribute 'mixture'");
    require_load_error(sub(c172_xml(), "<piston_engine name=\"engine\" shaft=\"crankshaft\"", "<piston_engine name=\"engine\""),
                       "<piston_engine", "missing required attribute 'shaft'");
    require_load_error(sub(c172_xml(), "2.0</inertia>", "-2.0</inertia>"), "<piston_engine name=\"engine\">/<inertia>",
                       "not negative");
    require_load_error(c172_xml({.engine_extra = "<gear_ratio>0</gear_ratio>"}), "<gear_ratio>", "must be positive");
    require_load_error(c172_xml({.engine_extra = "<idle_map_ratio>1.5</idle_map_ratio>"}), "<idle_map_ratio>",
                       "between 0 and 1");
    require_load_error(sub(c172_xml(), "g/W*h", "g/W"), "<sfc>", "expected a unit of");
    // The parts that moved out of <piston_engine> are unknown there now.
    require_load_error(c172_xml({.engine_extra = "<gearbox_inertia unit=\"kg*m2\">1</gearbox_inertia>"}),
                       "<piston_engine", "unknown element <gearbox_inertia>");
    require_load_error(c172_xml({.engine_extra = "<initial_rpm unit=\"rpm\">2000</initial_rpm>"}), "<piston_engine",
                       "unknown element <initial_rpm>");
}

TEST_CASE("bad <propeller> inputs are located errors", "[propulsion][bad-input]")
{
    require_load_error(sub(c172_xml(), "<diameter unit=\"m\">1.93</diameter>", ""), at_propeller,
                       "missing required element <diameter>", at_propeller);

    std::string empty_ct = c172_xml();
    const auto a = empty_ct.find("<values>0.104"), b = empty_ct.find("</values>", a);
    empty_ct.replace(a, b - a, "<values>");
    require_load_error(empty_ct, "<thrust_coefficient>/<values>", "empty table", at_propeller);

    std::string no_cp = c172_xml();
    const auto c = no_cp.find("<power_coefficient>"), d = no_cp.find("</power_coefficient>") + 20;
    no_cp.erase(c, d - c);
    require_load_error(no_cp, at_propeller, "missing required element <power_coefficient>", at_propeller);

    require_load_error(sub(c172_xml(), "0.8</inertia>", "-0.8</inertia>"), at_propeller + "/<inertia>",
                       "must not be negative", at_propeller);
    require_load_error(c172_xml({.prop_extra = "<direction>0 0 0</direction>"}), "<direction>", "zero vector",
                       at_propeller);
    require_load_error(c172_xml({.prop_extra = "<gear_ratio>0</gear_ratio>"}), at_propeller + "/<gear_ratio>",
                       "must be positive", at_propeller);
    require_load_error(c172_xml({.prop_extra = "<gear_ratio>-2</gear_ratio>"}), at_propeller + "/<gear_ratio>",
                       "must be positive", at_propeller);
    require_load_error(c172_xml({.prop_attrs = R"(rotation="left")"}), at_propeller, "rotation", at_propeller);
    require_load_error(sub(c172_xml(), "shaft=\"crankshaft\" rotation", "rotation"), at_propeller,
                       "missing required attribute 'shaft'", at_propeller);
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

TEST_CASE("the lever settings are held in the step cache when both levers are constant over a step, and fly the same",
          "[propulsion]")
{
    // A rate limiter reads the stage's time, so a throttle through it is not constant over a step; with
    // a rate no lever movement reaches, its output is its input, and the two engines must agree.
    const std::string limiter = R"(<rate_limiter name="lever"><input>controls/throttle</input>)"
                                R"(<rising unit="1/s">1e6</rising><falling unit="1/s">1e6</falling></rate_limiter>)";
    const auto held = load(c172_xml());
    const auto followed =
        load(c172_xml({.engine_attrs = R"(throttle="fcs/lever" mixture="controls/mixture")", .before = limiter}));
    const auto engine_layout = [](const Vehicle& v) -> const ComponentLayout& {
        for (std::size_t i = 0; i < v.components.size(); ++i)
            if (v.components[i]->name() == "engine")
                return v.layout[i];
        FAIL("no engine");
        return v.layout.front();
    };
    REQUIRE(engine_layout(*held).cache_count == 3);
    REQUIRE(engine_layout(*followed).cache_count == 0);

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
