// Point masses and fuel tanks (section 2.7, eq. 2.210-2.213): the mass, centre of mass and inertia follow
// the fuel burnt and the payload, a tank stops at empty, compartments share a flow, a script sets contents.
#include <catch2/catch.hpp>

#include "mass_test_support.h"
#include "script/scenario.h"
#include "sim/simulation.h"

#include <algorithm>

using namespace kestrel;
using namespace kestrel::test;
using namespace kestrel::test::mass_items;

TEST_CASE("mass, centre of mass and inertia follow the fuel burnt: m(t) = m0 - flow*t, parallel axes at 0 and T",
          "[mass][fuel]")
{
    const auto v = load_text(mass_aircraft(k_burn_inputs, k_burn_components));
    REQUIRE(v->variable_mass);
    const double dt = 0.01, flow = 1.5, t_end = 20.0;
    Simulation sim(v, Environment{}, dt);
    sim.reset(high_up());

    const auto at = [&](double t) {
        const double each = 60.0 - 0.5 * flow * t; // split equally between the two compartments
        return hand_sum({{80.0, 0.1, -0.3, 0.0}, {20.0, -1.7, 0.0, 0.1}, {each, -0.2, -0.2, -0.7}, {each, -0.2, 0.2, -0.7}});
    };
    const HandSum start = at(0.0);
    INFO("t = 0: m " << sim.mass_model().mass << " kg, cg " << sim.mass_model().cm_bas.transpose() << " m, Ixx_O "
                     << sim.mass_model().inertia_o(0, 0) << " kg*m2");
    check_mass(sim.mass_model(), start);
    CHECK(start.mass == Approx(920.0));

    while (sim.time() < t_end - 0.5 * dt)
        REQUIRE(sim.step());
    const HandSum end = at(t_end);
    INFO("t = T: m " << sim.mass_model().mass << " kg, cg " << sim.mass_model().cm_bas.transpose() << " m, Ixx_O "
                     << sim.mass_model().inertia_o(0, 0) << " kg*m2");
    check_mass(sim.mass_model(), end);
    CHECK(sim.mass_model().mass == Approx(920.0 - flow * t_end).epsilon(1e-12));
    // The burn raises the centre of mass (the tanks sit 0.7 m above O).
    CHECK(end.cm.z() > start.cm.z());
    CHECK(sim.signal(v->core.mass) == Approx(end.mass).epsilon(1e-12));
    CHECK(sim.signal(v->core.cg[2]) == Approx(end.cm.z()).margin(1e-12));
    CHECK(sim.signal(id(*v, "fuel/left/contents")) == Approx(45.0).epsilon(1e-12));
    CHECK(sim.signal(id(*v, "fuel/right/flow")) == Approx(0.75).epsilon(1e-12));
    CHECK(sim.signal(id(*v, "fuel/wing/total")) == Approx(90.0).epsilon(1e-12));
    CHECK(sim.signal(id(*v, "fuel/supplied/propulsion/engine/fuel-flow")) == Approx(flow));
    CHECK(sim.signal(id(*v, "mass/pilot/mass")) == Approx(80.0));
}

TEST_CASE("a point mass set by an input signal moves the centre of mass from the next step on", "[mass][point]")
{
    const auto v = load_text(mass_aircraft(k_burn_inputs, k_burn_components));
    Simulation sim(v, Environment{}, 0.01);
    sim.reset(high_up());
    sim.set_input(id(*v, "payload/pilot"), 120.0);
    sim.set_input(id(*v, "propulsion/engine/fuel-flow"), 0.0);
    CHECK(sim.mass_model().mass == Approx(920.0)); // read once a step, at its start
    REQUIRE(sim.step());
    check_mass(sim.mass_model(),
               hand_sum({{120.0, 0.1, -0.3, 0.0}, {20.0, -1.7, 0.0, 0.1}, {60.0, -0.2, -0.2, -0.7}, {60.0, -0.2, 0.2, -0.7}}));
    // A negative payload counts as none rather than breaking the mass matrix.
    sim.set_input(id(*v, "payload/pilot"), -50.0);
    REQUIRE(sim.step());
    CHECK(sim.mass_model().mass == Approx(840.0));
    CHECK(sim.signal(id(*v, "mass/pilot/mass")) == 0.0);
}

TEST_CASE("a fuel tank empties, stops at zero and says so, and its mass leaves the aircraft entirely", "[mass][fuel]")
{
    const auto v =
        load_text(mass_aircraft("    <signal name=\"propulsion/engine/fuel-flow\" unit=\"kg/s\" initial=\"0.3\"/>\n",
                                "    <fuel_tank name=\"main\" flow=\"propulsion/engine/fuel-flow\">"
                                "<location unit=\"m\">0 0 -1</location><capacity unit=\"kg\">2</capacity>"
                                "<contents unit=\"kg\">1</contents></fuel_tank>\n"));
    const double h = 0.1; // a coarse step, so that the last step overshoots empty
    Simulation sim(v, Environment{}, h);
    sim.reset(high_up());
    const SignalId contents = id(*v, "fuel/main/contents"), empty = id(*v, "fuel/main/empty");
    const SignalId supplied = id(*v, "fuel/supplied/propulsion/engine/fuel-flow");
    for (int i = 0; i < 20; ++i)
        REQUIRE(sim.step());
    CHECK(sim.signal(contents) == Approx(1.0 - 0.3 * 2.0).epsilon(1e-12));
    CHECK(sim.signal(empty) == 0.0);
    CHECK(sim.signal(supplied) == Approx(0.3));
    double lowest_state = 1.0;
    for (int i = 0; i < 100; ++i) {
        REQUIRE(sim.step());
        lowest_state = std::min(lowest_state, sim.state()[rigid::count]);
        CHECK(sim.signal(contents) >= 0.0);
    }
    INFO("lowest raw state " << lowest_state << " kg");
    CHECK(sim.signal(contents) == 0.0);
    CHECK(sim.signal(empty) == 1.0);
    CHECK(sim.signal(supplied) == 0.0);
    CHECK(sim.signal(id(*v, "fuel/main/flow")) == 0.0);
    // The derivative is clamped at empty, so the state stops within one step's flow of zero.
    CHECK(lowest_state <= 0.0);
    CHECK(lowest_state >= -0.3 * h);
    check_mass(sim.mass_model(), hand_sum({}));
}

TEST_CASE("compartments that feed one flow share it equally, and when one runs dry the other takes all of it",
          "[mass][fuel]")
{
    const auto v =
        load_text(mass_aircraft("    <signal name=\"propulsion/engine/fuel-flow\" unit=\"kg/s\" initial=\"1\"/>\n",
                                "    <fuel_tank name=\"wing\" flow=\"propulsion/engine/fuel-flow\">\n"
                                "      <compartment name=\"left\"><location unit=\"m\">0 -1 0</location>"
                                "<capacity unit=\"kg\">50</capacity><contents unit=\"kg\">10</contents></compartment>\n"
                                "      <compartment name=\"right\"><location unit=\"m\">0 1 0</location>"
                                "<capacity unit=\"kg\">50</capacity><contents unit=\"kg\">30</contents></compartment>\n"
                                "    </fuel_tank>\n"));
    const double h = 0.01;
    Simulation sim(v, Environment{}, h);
    sim.reset(high_up());
    const SignalId left = id(*v, "fuel/left/contents"), right = id(*v, "fuel/right/contents");
    for (int i = 0; i < 1000; ++i)
        REQUIRE(sim.step());
    CHECK(sim.signal(left) == Approx(5.0).epsilon(1e-12));
    CHECK(sim.signal(right) == Approx(25.0).epsilon(1e-12));
    for (int i = 0; i < 2000; ++i)
        REQUIRE(sim.step());
    INFO("t = 30 s: left " << sim.signal(left) << " kg, right " << sim.signal(right) << " kg");
    CHECK(sim.signal(left) == 0.0);
    CHECK(sim.signal(id(*v, "fuel/left/empty")) == 1.0);
    CHECK(sim.signal(id(*v, "fuel/right/flow")) == Approx(1.0));
    CHECK(sim.signal(right) == Approx(10.0).margin(1.0 * h));
    CHECK(sim.signal(id(*v, "fuel/supplied/propulsion/engine/fuel-flow")) == Approx(1.0));
    // The right compartment alone is left: the centre of mass has moved to the right.
    CHECK(sim.mass_model().cm_bas.y() == Approx(sim.signal(right) / sim.mass_model().mass).epsilon(1e-9));
}

TEST_CASE("a script's <initial><state> sets a tank's contents by name", "[mass][fuel][script]")
{
    const TempDir dir("mass-script"); // a script names its aircraft by file
    dir.write("a.xml",
              mass_aircraft("    <signal name=\"propulsion/engine/fuel-flow\" unit=\"kg/s\" initial=\"0\"/>\n",
                            "    <fuel_tank name=\"main\" flow=\"propulsion/engine/fuel-flow\">"
                            "<location unit=\"m\">1 0 0</location><capacity unit=\"lb\">100</capacity></fuel_tank>\n"));
    const auto script = dir.write("s.xml", "<?xml version=\"1.0\"?>\n<script>\n  <aircraft file=\"a.xml\"/>\n"
                                           "  <initial><height unit=\"m\">1000</height><state name=\"fuel/main/mass\" "
                                           "unit=\"lb\">30</state></initial>\n"
                                           "  <run step=\"0.01 s\" end=\"1 s\"/>\n</script>\n");
    const Scenario s = load_scenario(script);
    Simulation sim(s.vehicle, s.environment, s.step);
    sim.reset(s.initial, s.start_time);
    CHECK(sim.signal(id(*s.vehicle, "fuel/main/contents")) == Approx(30.0 * 0.45359237).epsilon(1e-12));
    CHECK(sim.mass_model().mass == Approx(700.0 + 30.0 * 0.45359237).epsilon(1e-12));
    // Without the script the tank starts full.
    sim.reset(InitialConditions{});
    CHECK(sim.signal(id(*s.vehicle, "fuel/main/contents")) == Approx(100.0 * 0.45359237).epsilon(1e-12));
}
