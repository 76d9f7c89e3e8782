// <main_rotor> and <tail_rotor> from XML: a small helicopter that loads and hovers on its rotor, and the
// located errors of bad rotor data (the issue's list: no blades, a negative radius, a hinge beyond the
// tip, a rotor speed of zero, a drivetrain with no engine).
#include <catch2/catch.hpp>

#include "model/vehicle.h"
#include "sim/simulation.h"
#include "test_kit.h"

#include <cmath>
#include <string>

using namespace kestrel;

namespace {

struct RotorParts {
    std::string blades = "4", radius = "8.18", hinge = "0.38", rpm = "258";
    bool engine = true;
};

std::string helicopter(const RotorParts& p = {})
{
    const std::string engine = p.engine ? R"(<governor name="governor" shaft="rotor">
      <reference_rpm>258</reference_rpm><proportional unit="s/rad">0.25</proportional><integral unit="1/rad">0.12</integral>
    </governor>
    <turboshaft name="engine" shaft="rotor" demand="propulsion/governor/demand"><rated_power unit="kW">2000</rated_power></turboshaft>)"
                                        : "";
    return test::aircraft_xml(
        {.mass = R"(<total unit="kg">7258</total>
      <inertia unit="kg*m2"><ixx>7406</ixx><iyy>53513</iyy><izz>50012</izz></inertia>)",
         .inputs = R"(<signal name="controls/collective" unit="deg" initial="18"/>
      <signal name="controls/b1" unit="deg"/><signal name="controls/a1" unit="deg"/>)",
         .components = R"(<shaft name="rotor" rotation="clockwise"><direction>0 0 -1</direction>
      <inertia unit="kg*m2">500</inertia><initial_rpm>258</initial_rpm></shaft>
    )" + engine + R"(
    <main_rotor name="main-rotor" shaft="rotor" rotation="counterclockwise" collective="controls/collective"
                cyclic_lateral="controls/a1" cyclic_longitudinal="controls/b1">
      <hub unit="m">0 0 -1.62</hub>
      <blades>)" + p.blades + R"(</blades>
      <radius unit="m">)" + p.radius + R"(</radius>
      <chord unit="m">0.53</chord>
      <hinge_offset unit="m">)" + p.hinge + R"(</hinge_offset>
      <blade_mass unit="kg">116.5</blade_mass>
      <lift_slope>5.73</lift_slope>
      <tip_loss>0.97</tip_loss>
      <profile_drag>0.01</profile_drag>
      <twist unit="deg">-14.6</twist>
      <twist_reference>0.12</twist_reference>
      <nominal_rpm>)" + p.rpm + R"(</nominal_rpm>
    </main_rotor>)"});
}

} // namespace

TEST_CASE("a main rotor from XML lifts its helicopter and writes its signals", "[rotor]")
{
    const auto vehicle = test::load_text(helicopter());
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position.h = 500.0;
    sim.reset(ic);
    const double thrust = sim.signal(*vehicle->signals.find("rotor/main-rotor/thrust"));
    CHECK(thrust > 0.5 * 7258 * 9.81);
    CHECK(thrust < 2.0 * 7258 * 9.81);
    CHECK(sim.signal(*vehicle->signals.find("rotor/main-rotor/coning")) > 0.0);
    CHECK(sim.signal(*vehicle->signals.find("rotor/main-rotor/rpm")) == Approx(258.0 * 2.0 * 3.141592653589793 / 60.0));
    // It pushes up (−z), and the air's torque on a counter-clockwise rotor yaws the airframe nose right.
    CHECK(sim.signal(*vehicle->signals.find("rotor/main-rotor/force-z")) < 0.0);
    CHECK(sim.signal(*vehicle->signals.find("rotor/main-rotor/moment-n")) > 0.0);
    for (int i = 0; i < 100; ++i)
        REQUIRE(sim.step());
    CHECK(std::isfinite(sim.signal(*vehicle->signals.find("rotor/main-rotor/induced-velocity"))));
}

TEST_CASE("bad rotor data fails at its element", "[rotor]")
{
    struct Case {
        RotorParts parts;
        const char* marker;
        const char* message;
    };
    const Case cases[] = {
        {{.blades = "0"}, "<blades", "<blades> must be a whole number of blades, 1 to 64"},
        {{.blades = "2.5"}, "<blades", "<blades> must be a whole number"},
        {{.radius = "-8"}, "<radius", "<radius> (the blade tip's distance from the shaft) must be positive"},
        {{.hinge = "9"}, "<hinge_offset", "<hinge_offset> must lie from 0 up to the radius"},
        {{.rpm = "0"}, "<nominal_rpm", "<nominal_rpm> (the rotor's speed at 100 %) must be positive"},
    };
    for (const Case& c : cases) {
        const std::string xml = helicopter(c.parts);
        test::require_load_error(xml, {"inline.xml:" + std::to_string(test::line_of(xml, c.marker)) + ": error: ",
                                       c.message});
    }
    const std::string no_engine = helicopter({.engine = false});
    test::require_load_error(no_engine, {"inline.xml:" + std::to_string(test::line_of(no_engine, "<shaft")) + ": error: ",
                                         "<main_rotor name=\"main-rotor\"> but no engine drives it"});
}
