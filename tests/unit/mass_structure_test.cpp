// Structure groups (section 2.7): closed-form inertia of simple shapes, moved to O by Steiner's theorem
// (eq. 2.210) and summed with the base body (eq. 2.211).
#include <catch2/catch.hpp>

#include "mass_test_support.h"
#include "components/mass/shape_inertia.h"
#include "sim/simulation.h"

using namespace kestrel;
using namespace kestrel::test;
using namespace kestrel::test::mass_items;

TEST_CASE("Steiner's theorem for a box: the closed form about its centre, moved to O, matches eq. 2.210",
          "[mass][structure]")
{
    // A 12 kg box 1 × 2 × 3 m: I_cm = m/12·(b²+c², a²+c², a²+b²) = (13, 10, 5) kg·m².
    const Mat3 i_cm = box_inertia(12.0, 1.0, 2.0, 3.0);
    CHECK(i_cm(0, 0) == Approx(13.0));
    CHECK(i_cm(1, 1) == Approx(10.0));
    CHECK(i_cm(2, 2) == Approx(5.0));
    const Mat3 i_o = steiner(i_cm, 12.0, Vec3(1.0, -2.0, 0.5));
    const Mat3 hand = i_cm + parallel_axis(12.0, 1.0, -2.0, 0.5);
    CHECK((i_o - hand).norm() < 1e-12);
    CHECK(i_o(0, 0) == Approx(13.0 + 12.0 * (4.0 + 0.25)));
    CHECK(i_o(0, 1) == Approx(-12.0 * 1.0 * -2.0));

    // The same box as a structure group adds exactly that to the body.
    const auto v = load_text(mass_aircraft("", "    <structure_group name=\"wing\"><mass unit=\"kg\">12</mass>"
                                               "<location unit=\"m\">1 -2 0.5</location><box unit=\"m\">1 2 3</box>"
                                               "</structure_group>\n"));
    Simulation sim(v, Environment{}, 0.01);
    sim.reset(high_up());
    const HandSum base = hand_sum({});
    CHECK(sim.mass_model().mass == Approx(712.0));
    CHECK((sim.mass_model().inertia_o - (base.inertia_o + hand)).norm() < 1e-9);
}

TEST_CASE("cylinders, tubes and spheres have their textbook inertia", "[mass][structure]")
{
    // Solid cylinder along x: m r²/2 about its axis, m(3r² + l²)/12 across.
    const Mat3 c = cylinder_inertia(6.0, 0.5, 0.0, 2.0, 0);
    CHECK(c(0, 0) == Approx(0.75));
    CHECK(c(1, 1) == Approx(6.0 * (0.75 + 4.0) / 12.0));
    CHECK(c(2, 2) == Approx(c(1, 1)));
    // A thin-walled tube along z tends to m r² about its axis.
    CHECK(cylinder_inertia(2.0, 1.0, 0.999999, 0.0, 2)(2, 2) == Approx(2.0).epsilon(1e-5));
    // Solid sphere 2/5 m r², thin shell 2/3 m r².
    CHECK(sphere_inertia(5.0, 2.0, 0.0)(1, 1) == Approx(8.0));
    CHECK(sphere_inertia(3.0, 1.0, 0.999999)(2, 2) == Approx(2.0).epsilon(1e-5));

    const auto v =
        load_text(mass_aircraft("", "    <structure_group name=\"fuselage\"><mass unit=\"kg\">6</mass>"
                                    "<location unit=\"m\">0 0 0</location><cylinder axis=\"x\" unit=\"m\">"
                                    "<radius>0.5</radius><length>2</length></cylinder></structure_group>\n"
                                    "    <structure_group name=\"ball\"><mass unit=\"kg\">5</mass>"
                                    "<location unit=\"m\">0 0 0</location><sphere><radius unit=\"m\">2</radius>"
                                    "</sphere></structure_group>\n"));
    Simulation sim(v, Environment{}, 0.01);
    sim.reset(high_up());
    CHECK((sim.mass_model().inertia_o - (hand_sum({}).inertia_o + c + sphere_inertia(5.0, 2.0, 0.0))).norm() < 1e-9);
}
