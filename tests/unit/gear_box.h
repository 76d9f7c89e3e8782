// A test vehicle for the landing gear: a 1000 kg box on three wheels laid out as the C172's
// (c172-data.md: nose (1.15, 0, 0)→(1.15, 0, 1.25), mains (−0.48, ±1.27, 0)→(…, 1.2)), with its
// centre of mass and inertia from the C172's empty values, as text for test::load_text, and helpers to
// fly it.
#pragma once

#include "components/gear/landing_gear.h"
#include "sim/simulation.h"
#include "model/vehicle.h"
#include "test_kit.h"

#include <numbers>
#include <string>

namespace kestrel::test {

inline constexpr double gear_deg = std::numbers::pi / 180.0;
inline constexpr double box_mass = 1000.0;

struct BoxOptions {
    std::string brake_initial = "0";
    std::string nose_extra = "<steering signal=\"controls/nose-wheel\" max=\"10 deg\"/>";
    std::string components_before; // e.g. an <aerodynamics> for a side force
    std::string every_wheel;       // added to all three wheels
};

inline std::string wheel_xml(const char* name, const char* attrs, const char* x, const char* y, const char* z_end,
                             const char* k, const char* c, const std::string& extra)
{
    return std::string("    <wheel name=\"") + name + "\"" + attrs + ">\n" +
           "      <attachment unit=\"m\">" + x + " " + y + " 0</attachment>\n" +
           "      <unloaded unit=\"m\">" + x + " " + y + " " + z_end + "</unloaded>\n" +
           "      <stiffness unit=\"N/m\">" + k + "</stiffness>\n" +
           "      <damping unit=\"N*s/m\">" + c + "</damping>\n" + (extra.empty() ? "" : "      " + extra + "\n") +
           "    </wheel>\n";
}

inline std::string box_xml(const BoxOptions& o = {})
{
    const std::string brake = "\" initial=\"" + o.brake_initial + "\"/>\n";
    return aircraft_xml(
        {.name = "gear-box",
         .mass = "<total unit=\"kg\">1000</total><center_of_mass unit=\"m\">-0.2 0 -0.06</center_of_mass>\n"
                 "    <inertia unit=\"kg*m2\"><ixx>2028.2</ixx><iyy>2270.8</iyy><izz>3857.1</izz><ixz>116.9</ixz></inertia>",
         .inputs = "    <signal name=\"controls/brake-left" + brake + "    <signal name=\"controls/brake-right" + brake +
                   "    <signal name=\"controls/nose-wheel\"/>\n"
                   "    <signal name=\"controls/nose-wheel-angle\" unit=\"deg\"/>",
         .components = o.components_before +
                       wheel_xml("nose", "", "1.15", "0", "1.25", "3.2e4", "7.0e3", o.nose_extra + o.every_wheel) +
                       wheel_xml("left", " brake=\"controls/brake-left\"", "-0.48", "-1.27", "1.2", "4.2e4", "1.0e4",
                                 o.every_wheel) +
                       wheel_xml("right", " brake=\"controls/brake-right\"", "-0.48", "1.27", "1.2", "4.2e4", "1.0e4",
                                 o.every_wheel)});
}

// Standing on the ground: the reference point 1.15 m up, level, heading north, at rest.
inline InitialConditions on_ground(double height = 1.15)
{
    InitialConditions ic;
    ic.position = {45.0 * gear_deg, 10.0 * gear_deg, height};
    return ic;
}

inline SignalId signal_id(const Vehicle& v, const char* name) { return *v.signals.find(name); }

inline Vec3 position_ecef(const Simulation& sim) { return Eigen::Map<const Vec3>(&sim.state()[rigid::pos]); }

} // namespace kestrel::test
