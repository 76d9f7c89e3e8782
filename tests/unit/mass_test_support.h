// Helpers for the tests of point masses, fuel tanks and structure groups: a 700 kg base body to add
// them to, and the hand sum of eq. 2.210-2.213 written out element by element.
#pragma once

#include "components/mass/mass_items.h"
#include "dynamics/mass_model.h"
#include "sim/initial_conditions.h"
#include "model/vehicle.h"
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

// Own namespace: the unit tests are one executable, and other helpers use names such as id().
namespace kestrel::test::mass_items {

// A 700 kg base body (centre of mass and inertia as the C172's empty airframe, rounded) with `inputs`
// and `components` added.
inline std::string mass_aircraft(const std::string& inputs, const std::string& components)
{
    return aircraft_xml(
        {.name = "mass test",
         .mass = "<total unit=\"kg\">700</total><center_of_mass unit=\"m\">-0.2 0 -0.06</center_of_mass>\n"
                 "    <inertia unit=\"kg*m2\"><ixx>2000</ixx><iyy>2300</iyy><izz>3800</izz><ixz>117</ixz></inertia>",
         .inputs = inputs,
         .components = components});
}

// Eq. 2.210 written out element by element: the tensor of a point mass m at (x, y, z) about O.
inline Mat3 parallel_axis(double m, double x, double y, double z)
{
    Mat3 i;
    i << m * (y * y + z * z), -m * x * y, -m * x * z, -m * x * y, m * (x * x + z * z), -m * y * z, -m * x * z,
        -m * y * z, m * (x * x + y * y);
    return i;
}

struct Part {
    double m, x, y, z;
};

// Mass, centre of mass and inertia about O of the base body plus `parts` (eq. 2.211-2.213).
struct HandSum {
    double mass = 0.0;
    Vec3 cm = Vec3::Zero();
    Mat3 inertia_o = Mat3::Zero();
};

inline HandSum hand_sum(const std::vector<Part>& parts)
{
    Mat3 base_cm;
    base_cm << 2000, 0, -117, 0, 2300, 0, -117, 0, 3800; // <ixz> is ∫xz dm: the tensor holds −117
    std::vector<Part> all = parts;
    all.push_back({700.0, -0.2, 0.0, -0.06});
    HandSum h;
    h.inertia_o = base_cm;
    Vec3 s = Vec3::Zero();
    for (const auto& p : all) {
        h.mass += p.m;
        s += p.m * Vec3(p.x, p.y, p.z);
        h.inertia_o += parallel_axis(p.m, p.x, p.y, p.z);
    }
    h.cm = s / h.mass;
    return h;
}

inline void check_mass(const MassModel& got, const HandSum& want)
{
    CHECK(got.mass == Approx(want.mass).epsilon(1e-12));
    for (int i = 0; i < 3; ++i)
        CHECK(got.cm_bas[i] == Approx(want.cm[i]).margin(1e-12));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            CHECK(got.inertia_o(r, c) == Approx(want.inertia_o(r, c)).margin(1e-9));
}

inline SignalId id(const Vehicle& v, const char* name)
{
    const auto s = v.signals.find(name);
    REQUIRE(s);
    return *s;
}

inline InitialConditions high_up()
{
    InitialConditions ic;
    ic.position.h = 10000.0; // falls freely meanwhile; the mass does not care
    return ic;
}

inline const std::string k_burn_inputs = "    <signal name=\"payload/pilot\" unit=\"kg\" initial=\"80\"/>\n"
                                  "    <signal name=\"propulsion/engine/fuel-flow\" unit=\"kg/s\" initial=\"1.5\"/>\n";

inline const std::string k_burn_components =
    "    <point_mass name=\"pilot\" mass=\"payload/pilot\"><location unit=\"m\">0.1 -0.3 0</location></point_mass>\n"
    "    <point_mass name=\"baggage\"><location unit=\"m\">-1.7 0 0.1</location><mass unit=\"kg\">20</mass></point_mass>\n"
    "    <fuel_tank name=\"wing\" flow=\"propulsion/engine/fuel-flow\">\n"
    "      <compartment name=\"left\"><location unit=\"m\">-0.2 -0.2 -0.7</location>"
    "<capacity unit=\"kg\">76.3</capacity><contents unit=\"kg\">60</contents></compartment>\n"
    "      <compartment name=\"right\"><location unit=\"m\">-0.2 0.2 -0.7</location>"
    "<capacity unit=\"kg\">76.3</capacity><contents unit=\"kg\">60</contents></compartment>\n"
    "    </fuel_tank>\n";

} // namespace kestrel::test::mass_items
