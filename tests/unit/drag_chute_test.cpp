// The component of engine/README.md's walkthrough, "Adding a component": the page shows this file.
#include <catch2/catch.hpp>

#include "model/vehicle.h"
#include "sim/simulation.h"
#include "test_kit.h"

using namespace kestrel;

namespace {

std::string chute_aircraft(const std::string& area)
{
    return test::aircraft_xml({.mass = R"(<total unit="kg">1000</total>
      <inertia unit="kg*m2"><ixx>1000</ixx><iyy>1000</iyy><izz>1000</izz></inertia>)",
                               .inputs = R"(<signal name="controls/chute"/>)",
                               .components = R"(<drag_chute deploy="controls/chute">
      <area unit="m2">)" + area + R"(</area>
      <drag_coefficient>0.8</drag_coefficient>
      <attachment unit="m">-4 0 0</attachment>
    </drag_chute>)"});
}

} // namespace

TEST_CASE("a drag chute pulls against the air at its attachment, only while deployed", "[walkthrough]")
{
    const auto vehicle = test::load_text(chute_aircraft("5"));
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position.h = 0.0;
    ic.vel_ned = Vec3(40.0, 0.0, 0.0);
    sim.reset(ic);
    const SignalId drag = *vehicle->signals.find("aero/chute/drag");
    const SignalId force_x = vehicle->core.aero_force[0];
    CHECK(sim.signal(drag) == 0.0);

    sim.set_input(*vehicle->signals.find("controls/chute"), 1.0);
    const double expected = 0.5 * 1.225 * 40.0 * 40.0 * 5.0 * 0.8; // sea level, 40 m/s
    CHECK(sim.signal(drag) == Approx(expected).epsilon(1e-4));
    CHECK(sim.signal(force_x) == Approx(-expected).epsilon(1e-4));
    REQUIRE(sim.step());
    CHECK(sim.signal(*vehicle->signals.find("velocity/u")) < 40.0); // it slows the aircraft
}

TEST_CASE("a drag chute with no area fails at its <area>", "[walkthrough]")
{
    const std::string xml = chute_aircraft("0");
    test::require_load_error(xml, {"inline.xml:" + std::to_string(test::line_of(xml, "<area")) + ": error: ",
                                   "<components>/<drag_chute>/<area>: <area> must be positive"});
}
