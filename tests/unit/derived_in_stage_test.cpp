// A component may read derived signals (attitude, climb rate, calibrated airspeed): the simulation then
// computes them at every evaluation, so the component never sees a stale value.
#include "sim/simulation.h"
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace kestrel;

TEST_CASE("a component reading the pitch attitude sees it fresh at every evaluation", "[derived]")
{
    // A drag-free body whose x force is 1000 N per radian of pitch attitude.
    auto vehicle = test::load_text(test::aircraft_xml(
        {.name = "pitch reader",
         .mass =
             R"(<total unit="kg">100</total><inertia unit="kg*m2"><ixx>10</ixx><iyy>10</iyy><izz>10</izz></inertia>)",
         .components = R"(    <aerodynamics name="probe" axes="body">
      <reference_area unit="m2">1</reference_area>
      <x><derivative of="attitude/pitch" unit="1/rad">1</derivative></x>
    </aerodynamics>)"}));
    REQUIRE(vehicle->derived_in_stage);
    Environment env;
    Simulation sim(vehicle, env, 0.01);
    InitialConditions ic;
    ic.position.h = 1000.0;
    ic.vel_ned = Vec3(50.0, 0.0, 0.0);
    ic.rates_bas = Vec3(0.0, 0.2, 0.0); // pitching up relative to the Earth
    sim.reset(ic);
    const auto& c = vehicle->core;
    for (int i = 0; i < 100; ++i) {
        REQUIRE(sim.step());
        // force = q̄·S·C_X with C_X = θ: the force the component computed uses this very state's pitch.
        const double expected = sim.signal(c.dynamic_pressure) * sim.signal(c.pitch);
        CHECK(sim.signal(c.aero_force[0]) == Approx(expected).epsilon(1e-12));
    }
    CHECK(sim.signal(c.pitch) > 0.15);
}
