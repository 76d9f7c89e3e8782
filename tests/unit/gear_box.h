// A test vehicle for the landing gear: a 1000 kg box on three wheels laid out as the C172's
// (c172-data.md: nose (1.15, 0, 0)→(1.15, 0, 1.25), mains (−0.48, ±1.27, 0)→(…, 1.2)), with its
// centre of mass and inertia from the C172's empty values, and helpers to fly it.
#pragma once

#include "components/gear/landing_gear.h"
#include "sim/simulation.h"
#include "sim/vehicle.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace kestrel::test {

inline constexpr double gear_deg = std::numbers::pi / 180.0;
inline constexpr double box_mass = 1000.0;

// A folder of its own under the system temp folder, removed with everything in it at the end.
struct GearTempDir {
    std::filesystem::path path;
    GearTempDir()
    {
        static std::atomic<int> counter{0};
        const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
        path = std::filesystem::temp_directory_path() /
               ("kestrel-gear-" + std::to_string(stamp) + "-" + std::to_string(counter++));
        std::filesystem::create_directories(path);
    }
    ~GearTempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

// The built-in components and <wheel> (registered only once, whether or not builtin.cpp has it yet).
inline const Registry& gear_registry()
{
    static const Registry registry = [] {
        Registry r;
        register_builtin_components(r);
        if (!r.find("wheel"))
            register_landing_gear(r);
        return r;
    }();
    return registry;
}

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
    return "<?xml version=\"1.0\"?>\n<aircraft name=\"gear-box\">\n  <mass>\n"
           "    <total unit=\"kg\">1000</total>\n    <center_of_mass unit=\"m\">-0.2 0 -0.06</center_of_mass>\n"
           "    <inertia unit=\"kg*m2\"><ixx>2028.2</ixx><iyy>2270.8</iyy><izz>3857.1</izz><ixz>116.9</ixz></inertia>\n"
           "  </mass>\n  <inputs>\n"
           "    <signal name=\"controls/brake-left\" initial=\"" + o.brake_initial + "\"/>\n"
           "    <signal name=\"controls/brake-right\" initial=\"" + o.brake_initial + "\"/>\n"
           "    <signal name=\"controls/nose-wheel\"/>\n"
           "    <signal name=\"controls/nose-wheel-angle\" unit=\"deg\"/>\n"
           "  </inputs>\n  <components>\n" +
           o.components_before + wheel_xml("nose", "", "1.15", "0", "1.25", "3.2e4", "7.0e3", o.nose_extra + o.every_wheel) +
           wheel_xml("left", " brake=\"controls/brake-left\"", "-0.48", "-1.27", "1.2", "4.2e4", "1.0e4", o.every_wheel) +
           wheel_xml("right", " brake=\"controls/brake-right\"", "-0.48", "1.27", "1.2", "4.2e4", "1.0e4", o.every_wheel) +
           "  </components>\n</aircraft>\n";
}

inline std::shared_ptr<const Vehicle> load_box(const GearTempDir& dir, const std::string& xml,
                                               const char* file = "box.xml")
{
    const auto path = dir.path / file;
    std::ofstream(path, std::ios::binary) << xml;
    return load_vehicle(path, gear_registry());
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
