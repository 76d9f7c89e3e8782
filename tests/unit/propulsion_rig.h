// Test rig for <shaft>, <piston_engine> and <propeller> (propulsion_test.cpp): the C172 engine and
// propeller of c172-data.md on one crankshaft as an aircraft file, flown by kestrel::Simulation in a
// world without gravity. A Stand puts the aircraft at a state of our choosing (shaft speed, height,
// airspeed, body rates) and reads what the components and the shaft write; a Flight flies it at
// constant airspeed (1e6 kg keeps its speed and height) while the shaft speed, a state like any other,
// settles.
#pragma once

#include <catch2/catch.hpp>

#include "dynamics/rigid_body.h"
#include "model/vehicle.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "test_kit.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace kestrel::propulsion_test {

inline constexpr double kt = 1852.0 / 3600.0;
inline constexpr double ft = 0.3048;
inline constexpr double rpm = std::numbers::pi / 30.0; // rpm → rad/s
inline constexpr double rated_power = 134.2e3;
inline constexpr double sfc = 0.2534e-3 / 3600.0; // 253.4 g/(kW·h) in kg/J
inline constexpr double engine_inertia = 2.0, propeller_inertia = 0.8; // [kg·m²], as in the file below

inline const std::string levers = R"(throttle="controls/throttle" mixture="controls/mixture")";
inline const std::string fuel_valve_levers =
    R"(throttle="controls/throttle" mixture="controls/mixture" fuel="controls/fuel-valve")";

// What goes into the test aircraft besides the C172 data: each `*_attrs` after the element's name and
// shaft attributes, each `*_extra` among its children, `before` above the shaft, `after` below the
// propeller.
struct Parts {
    std::string shaft_attrs = R"(rotation="clockwise")";
    std::string shaft_extra = "";
    std::string engine_attrs = levers;
    std::string engine_extra = "";
    std::string prop_attrs = R"(rotation="clockwise")";
    std::string prop_extra = "";
    std::string before = "";
    std::string after = "";
};

// The C172 engine and propeller of c172-data.md, on a crankshaft that starts at 2000 rpm.
inline std::string c172_xml(const Parts& p = {})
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
)" + p.before + R"(
    <shaft name="crankshaft" )" + p.shaft_attrs + R"(>
      <initial_rpm unit="rpm">2000</initial_rpm>
)" + p.shaft_extra + R"(
    </shaft>
    <piston_engine name="engine" shaft="crankshaft" )" + p.engine_attrs + R"(>
      <max_power unit="W">134200</max_power>
      <max_rpm unit="rpm">2700</max_rpm>
      <sfc unit="g/W*h">0.2534</sfc>
      <inertia unit="kg*m2">2.0</inertia>
      <fuel_air_ratio><breakpoints of="mixture">0 1</breakpoints><values>0.04 0.08</values></fuel_air_ratio>
      <power_factor>
        <breakpoints of="fuel_air_ratio">0.05 0.06 0.07 0.08 0.09 0.10 0.11 0.12 0.13</breakpoints>
        <values>0 0.87 0.97 1.00 0.98 0.96 0.87 0.50 0</values>
      </power_factor>
)" + p.engine_extra + R"(
    </piston_engine>
    <propeller name="propeller" shaft="crankshaft" )" + p.prop_attrs + R"(>
      <diameter unit="m">1.93</diameter>
      <position unit="m">2.06 0 0</position>
      <inertia unit="kg*m2">0.8</inertia>
)" + p.prop_extra + R"(
      <thrust_coefficient factor="0.9">
        <breakpoints of="advance_ratio">0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1.0 1.1 1.2 1.3 1.4 1.5 1.6 1.7 1.8 1.9 2.0 2.5 3.0 3.5 4.0 4.5 5.0</breakpoints>
        <values>0.104 0.104 0.103 0.101 0.093 0.081 0.069 0.055 0.039 0.023 0.007 -0.008 -0.024 -0.040 -0.055 -0.070 -0.084 -0.098 -0.112 -0.126 -0.139 -0.210 -0.284 -0.366 -0.454 -0.564 -0.673</values>
      </thrust_coefficient>
      <power_coefficient>
        <breakpoints of="advance_ratio">0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1.0 1.1 1.2 1.3 1.4 1.5 1.6 1.7 1.8 1.9 2.0 2.5 3.0 3.5 4.0 4.5 5.0</breakpoints>
        <values>0.066 0.065 0.064 0.062 0.060 0.058 0.054 0.047 0.037 0.025 0.011 -0.005 -0.020 -0.033 -0.044 -0.054 -0.064 -0.074 -0.084 -0.095 -0.106 -0.165 -0.232 -0.307 -0.387 -0.481 -0.575</values>
      </power_coefficient>
    </propeller>
)" + p.after + R"(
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

inline std::shared_ptr<const Vehicle> load(const std::string& xml) { return test::load_text(xml); }

// A world without gravity or Earth rotation: the inertial body rates are the Earth-relative ones.
inline Environment weightless() { return Environment{make_sphere(6371000.0, 0.0, 0.0, GravityModel::central)}; }

// The index in the simulation's state vector of the component state called `name`.
inline std::size_t state_index(const Vehicle& v, const std::string& name)
{
    const auto& states = v.component_state_info;
    for (std::size_t i = 0; i < states.size(); ++i)
        if (states[i].name == name)
            return rigid::count + i;
    FAIL("no component state " << name);
    return 0;
}

// Reading signals by name, for a Stand and a Flight alike.
struct Reader {
    Simulation sim;
    explicit Reader(std::shared_ptr<const Vehicle> v, double step = 0.01) : sim(std::move(v), weightless(), step) {}
    SignalId id(const std::string& name) const
    {
        const auto found = sim.vehicle().signals.find(name);
        REQUIRE(found.has_value());
        return *found;
    }
    double get(const std::string& name) { return sim.signal(id(name)); }
    double out(const std::string& what) { return get("propulsion/engine/" + what); }
    double prop(const std::string& what) { return get("propulsion/propeller/" + what); }
    double shaft(const std::string& what) { return get("propulsion/crankshaft/" + what); }
    Vec3 triple(const std::string& prefix, const char* axes)
    {
        return {get(prefix + axes[0]), get(prefix + axes[1]), get(prefix + axes[2])};
    }
    // The propeller's force, the only one (the engine and the shaft make none).
    Vec3 force() { return triple("propulsion/propeller/force-", "xyz"); }
    // The propeller's own moment (r × T − Q·s) and the shaft's reaction −(dh/dt + Ω × h).
    Vec3 prop_moment() { return triple("propulsion/propeller/moment-", "lmn"); }
    Vec3 shaft_moment() { return triple("propulsion/crankshaft/moment-", "lmn"); }
    // Everything the propulsion puts on the airframe about the body reference point.
    Vec3 moment() { return prop_moment() + shaft_moment(); }
    double shaft_accel() { return shaft("acceleration"); } // dω/dt [rad/s²]
    AirState air(double height) const { return sim.environment().atmosphere.at_geometric_height(height); }
};

// The aircraft put at a shaft speed and a flight condition of our choosing, evaluated there once: what a
// hand-made flight view gave the old engine component, through the simulation itself.
struct Stand : Reader {
    std::size_t shaft_state;
    std::vector<std::pair<SignalId, double>> inputs; // set by set(), kept through run()'s reset

    explicit Stand(const std::string& xml = c172_xml())
        : Reader(load(xml)), shaft_state(state_index(sim.vehicle(), "propulsion/crankshaft/speed"))
    {
        sim.reset(InitialConditions{});
    }
    void set(const std::string& name, double value)
    {
        inputs.emplace_back(id(name), value);
        sim.set_input(id(name), value);
    }

    // Shaft speed [rpm], height [m], true airspeed along body x [m/s], inertial body rates [rad/s].
    void run(double shaft_rpm, double height = 0.0, double airspeed = 0.0, const Vec3& omg = Vec3::Zero())
    {
        InitialConditions ic;
        ic.position.h = height;
        ic.velocity_kind = InitialConditions::VelocityKind::airspeed;
        ic.true_airspeed = airspeed;
        ic.rates_bas = omg;
        ic.rates_inertial = true;
        sim.reset(ic); // the inputs go back to their initial values
        for (const auto& [input, value] : inputs)
            sim.set_input(input, value);
        std::vector<double> x = sim.state();
        x[shaft_state] = shaft_rpm * rpm;
        sim.set_state(x);
    }

    // The steady shaft speed [rpm]: where the shaft's acceleration changes sign, found by bisection.
    double steady_rpm(double height, double airspeed)
    {
        double lo = 400.0, hi = 8000.0;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            run(mid, height, airspeed);
            (shaft_accel() > 0.0 ? lo : hi) = mid;
        }
        run(lo, height, airspeed);
        return lo;
    }
};

// The test vehicle flown at constant airspeed and height.
struct Flight : Reader {
    Flight(const std::string& xml, double height, double airspeed) : Reader(load(xml))
    {
        InitialConditions ic;
        ic.position.h = height;
        ic.velocity_kind = InitialConditions::VelocityKind::airspeed;
        ic.true_airspeed = airspeed;
        sim.reset(ic);
    }
    void set(const std::string& name, double v) { sim.set_input(id(name), v); }
    void fly(double seconds)
    {
        const auto n = static_cast<int>(std::lround(seconds / sim.step_size()));
        for (int i = 0; i < n; ++i)
            REQUIRE(sim.step());
    }
};

// Loading `xml` fails with a message containing `message`, at an element whose path contains
// `element` and `component` (the component the error belongs to).
inline void require_load_error(const std::string& xml, const std::string& element, const std::string& message,
                               const std::string& component = "<piston_engine name=\"engine\">",
                               const Registry& registry = test::builtin_registry())
{
    const LoadError e = test::require_load_error(xml, registry, {message});
    INFO(e.what());
    CHECK(e.element().find(component) != std::string::npos);
    CHECK(e.element().find(element) != std::string::npos);
    CHECK(e.message().find(message) != std::string::npos);
}

inline const std::string at_propeller = "<propeller name=\"propeller\">";
inline const std::string at_shaft = "<shaft name=\"crankshaft\">";

} // namespace kestrel::propulsion_test
