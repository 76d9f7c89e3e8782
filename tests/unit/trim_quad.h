// A vehicle that hovers, made of the engine's own components: a 60 kg quadrotor, four upward propellers
// each on its own shaft with a small piston engine, and a control-system mixer that turns four pilot
// inputs (collective, roll, pitch, yaw) into the four throttles. Roll and pitch come from differential
// thrust, yaw from the differential torque of the two clockwise and the two counterclockwise rotors; a
// bluff body gives it drag. The trims of trim_attitude_test.cpp and trim_sweep_test.cpp fly it.
#pragma once

#include "test_kit.h"

#include <string>

namespace trim_quad {

struct Rotor {
    const char* name;
    double x, y;          // hub position [m], 0.3 m above the body reference point
    bool clockwise;       // seen from below, looking up along the thrust
    int roll, pitch, yaw; // the mixer's signs: which way each command moves this rotor's throttle
};

// Roll right: more thrust on the left; pitch up: more in front; yaw right: more on the clockwise
// rotors, whose air torque yaws the body right.
inline constexpr Rotor rotors[4] = {
    {"fl", 0.8, -0.8, true, +1, +1, +1},
    {"fr", 0.8, 0.8, false, -1, +1, -1},
    {"rl", -0.8, -0.8, false, +1, -1, -1},
    {"rr", -0.8, 0.8, true, -1, -1, +1},
};

inline std::string rotor_xml(const Rotor& r)
{
    const std::string n = r.name, sense = r.clockwise ? "clockwise" : "counterclockwise";
    const auto num = [](double v) { return std::to_string(v); };
    const auto sign = [](int s) { return std::to_string(0.2 * s); };
    return "<sum name=\"throttle-" + n + "\"><input>controls/collective</input>"
           "<input weight=\"" + sign(r.roll) + "\">controls/roll</input>"
           "<input weight=\"" + sign(r.pitch) + "\">controls/pitch</input>"
           "<input weight=\"" + sign(r.yaw) + "\">controls/yaw</input></sum>\n"
           "<shaft name=\"" + n + "\" rotation=\"" + sense + "\"><direction>0 0 -1</direction>"
           "<initial_rpm unit=\"rpm\">2000</initial_rpm></shaft>\n"
           "<piston_engine name=\"engine-" + n + "\" shaft=\"" + n + "\" throttle=\"fcs/throttle-" + n +
           "\" mixture=\"controls/mixture\">"
           "<max_power unit=\"kW\">8</max_power><max_rpm unit=\"rpm\">2700</max_rpm><sfc unit=\"g/W*h\">0.25</sfc>"
           "<inertia unit=\"kg*m2\">0.05</inertia>"
           "<throttle_map><breakpoints of=\"throttle\">0 1</breakpoints><values>0.3 1</values></throttle_map>"
           "<friction_coefficient>0</friction_coefficient>"
           "<fuel_air_ratio><breakpoints of=\"mixture\">0 1</breakpoints><values>0.04 0.08</values></fuel_air_ratio>"
           "<power_factor><breakpoints of=\"fuel_air_ratio\">0.05 0.08 0.13</breakpoints><values>0 1 0</values>"
           "</power_factor></piston_engine>\n"
           "<propeller name=\"prop-" + n + "\" shaft=\"" + n + "\" rotation=\"" + sense + "\">"
           "<diameter unit=\"m\">1</diameter><position unit=\"m\">" + num(r.x) + " " + num(r.y) + " -0.3</position>"
           "<direction>0 0 -1</direction><inertia unit=\"kg*m2\">0.1</inertia>"
           "<thrust_coefficient><breakpoints of=\"advance_ratio\">0 0.2 0.4 0.6 0.8 1.0 1.2 1.6 2.0</breakpoints>"
           "<values>0.104 0.103 0.093 0.069 0.039 0.007 -0.024 -0.084 -0.139</values></thrust_coefficient>"
           "<power_coefficient><breakpoints of=\"advance_ratio\">0 0.2 0.4 0.6 0.8 1.0 1.2 1.6 2.0</breakpoints>"
           "<values>0.066 0.064 0.060 0.054 0.037 0.011 -0.020 -0.064 -0.106</values></power_coefficient>"
           "</propeller>\n";
}

inline std::string quad_xml()
{
    std::string components = R"(<aerodynamics name="body" axes="wind">
      <reference_area unit="m2">0.6</reference_area><drag><constant>1.0</constant></drag>
    </aerodynamics>
)";
    for (const Rotor& r : rotors)
        components += rotor_xml(r);
    return kestrel::test::aircraft_xml({.name = "test quadrotor",
                                        .mass = R"(<total unit="kg">60</total>
    <inertia unit="kg*m2"><ixx>6</ixx><iyy>6</iyy><izz>10</izz></inertia>)",
                                        .inputs = R"(<signal name="controls/collective" initial="0.5"/>
    <signal name="controls/roll"/><signal name="controls/pitch"/><signal name="controls/yaw"/>
    <signal name="controls/mixture" initial="1"/>)",
                                        .components = components});
}

// The <control> elements of a trim of the four commands.
inline const char* quad_controls = R"(<control signal="controls/collective" min="0" max="1"/>
    <control signal="controls/roll" min="-1" max="1"/>
    <control signal="controls/pitch" min="-1" max="1"/>
    <control signal="controls/yaw" min="-1" max="1"/>)";

} // namespace trim_quad
