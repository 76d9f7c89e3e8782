// Test rig for <piston_engine> (propulsion_test.cpp): the C172 engine and propeller of c172-data.md as
// an aircraft file, the component evaluated alone on a hand-made FlightView (Stand), and the same
// aircraft flown by kestrel::Simulation at constant airspeed in a world without gravity (Flight).
#pragma once

#include <catch2/catch.hpp>

#include "components/propulsion/propulsion.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "sim/vehicle.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace kestrel::propulsion_test {

namespace fs = std::filesystem;

inline constexpr double kt = 1852.0 / 3600.0;
inline constexpr double ft = 0.3048;
inline constexpr double rpm = std::numbers::pi / 30.0; // rpm → rad/s
inline constexpr double rated_power = 134.2e3;
inline constexpr double sfc = 0.2534e-3 / 3600.0; // 253.4 g/(kW·h) in kg/J

inline Registry propulsion_registry()
{
    Registry r;
    register_builtin_components(r);
    if (!r.find("piston_engine")) // builtin.cpp registers it once the lead has added it
        register_propulsion(r);
    return r;
}

// The C172 engine and propeller of c172-data.md. `engine_extra` goes into <piston_engine>, `prop_extra`
// into <propeller>; `attrs` are the engine's attributes.
inline std::string c172_xml(const std::string& engine_extra = "", const std::string& prop_extra = "",
                     const std::string& attrs = R"(throttle="controls/throttle" mixture="controls/mixture")",
                     const std::string& after = "")
{
    return R"(<?xml version="1.0"?>
<aircraft name="engine test stand">
  <mass><total unit="kg">1e6</total>
    <inertia unit="kg*m2"><ixx>1e6</ixx><iyy>1e6</iyy><izz>1e6</izz></inertia></mass>
  <inputs>
    <signal name="controls/throttle" initial="1"/>
    <signal name="controls/mixture" initial="1"/>
    <signal name="controls/fuel-valve" initial="1"/>
  </inputs>
  <components>
    <piston_engine name="engine" )" + attrs + R"(>
      <max_power unit="W">134200</max_power>
      <max_rpm unit="rpm">2700</max_rpm>
      <sfc unit="g/W*h">0.2534</sfc>
      <inertia unit="kg*m2">2.0</inertia>
      <initial_rpm unit="rpm">2000</initial_rpm>
      <fuel_air_ratio><breakpoints of="mixture">0 1</breakpoints><values>0.04 0.08</values></fuel_air_ratio>
      <power_factor>
        <breakpoints of="fuel_air_ratio">0.05 0.06 0.07 0.08 0.09 0.10 0.11 0.12 0.13</breakpoints>
        <values>0 0.87 0.97 1.00 0.98 0.96 0.87 0.50 0</values>
      </power_factor>
)" + engine_extra + R"(
      <propeller rotation="clockwise">
        <diameter unit="m">1.93</diameter>
        <position unit="m">2.06 0 0</position>
        <inertia unit="kg*m2">0.8</inertia>
)" + prop_extra + R"(
        <thrust_coefficient factor="0.9">
          <breakpoints of="advance_ratio">0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1.0 1.1 1.2 1.3 1.4 1.5 1.6 1.7 1.8 1.9 2.0 2.5 3.0 3.5 4.0 4.5 5.0</breakpoints>
          <values>0.104 0.104 0.103 0.101 0.093 0.081 0.069 0.055 0.039 0.023 0.007 -0.008 -0.024 -0.040 -0.055 -0.070 -0.084 -0.098 -0.112 -0.126 -0.139 -0.210 -0.284 -0.366 -0.454 -0.564 -0.673</values>
        </thrust_coefficient>
        <power_coefficient>
          <breakpoints of="advance_ratio">0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1.0 1.1 1.2 1.3 1.4 1.5 1.6 1.7 1.8 1.9 2.0 2.5 3.0 3.5 4.0 4.5 5.0</breakpoints>
          <values>0.066 0.065 0.064 0.062 0.060 0.058 0.054 0.047 0.037 0.025 0.011 -0.005 -0.020 -0.033 -0.044 -0.054 -0.064 -0.074 -0.084 -0.095 -0.106 -0.165 -0.232 -0.307 -0.387 -0.481 -0.575</values>
        </power_coefficient>
      </propeller>
    </piston_engine>
)" + after + R"(
  </components>
</aircraft>
)";
}

// `text` with the first `from` replaced by `to` (which must be there).
inline std::string sub(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

inline const std::string fuel_valve_attrs =
    R"(throttle="controls/throttle" mixture="controls/mixture" fuel="controls/fuel-valve")";

// This run's folder under the system temp folder, removed with everything in it at exit.
inline const fs::path& temp_root()
{
    struct Root {
        fs::path path = fs::temp_directory_path() /
                        ("kestrel-propulsion-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
        Root() { fs::create_directories(path); }
        ~Root()
        {
            std::error_code ec;
            fs::remove_all(path, ec);
        }
    };
    static const Root root;
    return root.path;
}

// Writes an aircraft file into a folder of its own (a script may sit beside it).
inline fs::path write_temp(const std::string& text)
{
    static int counter = 0;
    const fs::path dir = temp_root() / std::to_string(counter++);
    fs::create_directories(dir);
    const fs::path path = dir / "aircraft.xml";
    std::ofstream(path) << text;
    return path;
}

inline std::shared_ptr<const Vehicle> load(const std::string& xml)
{
    return load_vehicle(write_temp(xml), propulsion_registry());
}

// The engine component evaluated directly, at a shaft speed and a flight condition of our choosing.
struct Stand {
    std::shared_ptr<const Vehicle> vehicle;
    const Component* engine = nullptr;
    std::vector<double> signals, x, xdot;
    std::vector<TableHint> hints;
    std::vector<double> held; // ComponentIo::held: every evaluation here is a step's first (written)
    StandardAtmosphere1976 atmosphere;

    explicit Stand(const std::string& xml = c172_xml()) : vehicle(load(xml))
    {
        engine = vehicle->components.front().get();
        signals.assign(vehicle->signals.size(), 0.0);
        for (SignalId i = 0; i < signals.size(); ++i)
            signals[i] = vehicle->signals.info(i).initial;
        x.assign(vehicle->component_states, 0.0);
        xdot.assign(vehicle->component_states, 0.0);
        hints.assign(vehicle->component_hints, 0);
        held.assign(vehicle->component_held, 0.0);
    }
    double& sig(const std::string& name) { return signals.at(*vehicle->signals.find(name)); }
    double out(const std::string& what) { return sig("propulsion/engine/" + what); }

    // Shaft speed [rpm], height [m], airspeed along body x [m/s], inertial body rate.
    ForceMoment run(double shaft_rpm, double height = 0.0, double airspeed = 0.0, const Vec3& omg = Vec3::Zero())
    {
        FlightView view;
        view.air = atmosphere.at_geometric_height(height);
        view.vel_bas = view.vel_air_bas = Vec3(airspeed, 0.0, 0.0);
        view.omg_bas = view.omg_rel_bas = omg;
        view.airspeed = airspeed;
        view.signals = signals.data();
        view.wanted = vehicle->every_signal.data();
        x[engine->state_offset] = shaft_rpm * rpm;
        ComponentIo io{x.data() + engine->state_offset, xdot.data() + engine->state_offset,
                       hints.data() + engine->hint_offset, nullptr, signals.data(),
                       held.data() + engine->held_offset};
        ForceMoment fm;
        engine->evaluate(view, io, fm);
        return fm;
    }
    double shaft_accel() const { return xdot[engine->state_offset]; }

    // The steady shaft speed [rpm]: where the shaft's acceleration changes sign, found by bisection.
    double steady_rpm(double height, double airspeed)
    {
        double lo = 400.0, hi = 4000.0;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            run(mid, height, airspeed);
            (shaft_accel() > 0.0 ? lo : hi) = mid;
        }
        run(lo, height, airspeed);
        return lo;
    }
};

// The test vehicle flown by kestrel::Simulation in a world without gravity: at 1e6 kg it keeps its
// airspeed and height while the shaft speed, an RK4 state like any other, settles.
struct Flight {
    Simulation sim;
    Flight(const std::string& xml, double height, double airspeed)
        : sim(load(xml), Environment{make_sphere(6371000.0, 0.0, 0.0, GravityModel::central)}, 0.01)
    {
        InitialConditions ic;
        ic.position.h = height;
        ic.velocity_kind = InitialConditions::VelocityKind::airspeed;
        ic.true_airspeed = airspeed;
        sim.reset(ic);
    }
    double get(const std::string& name) { return sim.signal(*sim.vehicle().signals.find(name)); }
    void set(const std::string& name, double v) { sim.set_input(*sim.vehicle().signals.find(name), v); }
    void fly(double seconds)
    {
        const auto n = static_cast<int>(std::lround(seconds / sim.step_size()));
        for (int i = 0; i < n; ++i)
            REQUIRE(sim.step());
    }
};

inline void require_load_error(const std::string& xml, const std::string& element, const std::string& message)
{
    try {
        load(xml);
        FAIL("loaded without error; expected: " << message);
    } catch (const LoadError& e) {
        INFO(e.what());
        CHECK(e.line() > 0);
        CHECK(e.element().find("<piston_engine name=\"engine\">") != std::string::npos);
        CHECK(e.element().find(element) != std::string::npos);
        CHECK(e.message().find(message) != std::string::npos);
    }
}

} // namespace kestrel::propulsion_test
