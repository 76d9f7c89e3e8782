// Test vehicles for the trim: a light airplane made of <aerodynamics> only (an aerodynamic body-x force
// proportional to controls/throttle stands in for thrust), and two test-only components: a spool
// engine with a shaft-speed state and a draining fuel-mass state, and spring legs with friction
// deflection states, to trim on the ground before the library has landing gear.
#pragma once

#include "components/registry.h"
#include "model/vehicle.h"
#include "test_kit.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

namespace trim_test {

using namespace kestrel;

constexpr double deg = std::numbers::pi / 180.0;
constexpr double ft = 0.3048;
constexpr double kt = 1852.0 / 3600.0;

// "-10 -9 … 20" and the values of f there, one line, for a <table> of alpha in degrees.
template <class F>
std::string alpha_table(F f)
{
    std::ostringstream bp, val;
    bp.precision(10);
    val.precision(10);
    for (int a = -10; a <= 20; ++a) {
        bp << a << ' ';
        val << f(a * deg) << ' ';
    }
    return "<table><breakpoints of=\"alpha\" unit=\"deg\">" + bp.str() + "</breakpoints><values>" + val.str() +
           "</values></table>";
}

// How the test airplane makes thrust: an aerodynamic body-x force q̄·S·0.06·throttle, the test spool,
// or the library's piston engine and propeller (schemas/piston_engine.md) fed by a fuel tank.
enum class Thrust { stand_in, spool, piston };

inline std::string piston_xml()
{
    return R"(<shaft name="crankshaft"><initial_rpm unit="rpm">2400</initial_rpm></shaft>
    <piston_engine name="engine" shaft="crankshaft" throttle="controls/throttle" mixture="controls/mixture">
      <max_power unit="W">134200</max_power>
      <max_rpm unit="rpm">2700</max_rpm>
      <sfc unit="g/W*h">0.2534</sfc>
      <inertia unit="kg*m2">2.0</inertia>
      <fuel_air_ratio><breakpoints of="mixture">0 1</breakpoints><values>0.04 0.08</values></fuel_air_ratio>
      <power_factor>
        <breakpoints of="fuel_air_ratio">0.05 0.06 0.07 0.08 0.09 0.10 0.11 0.12 0.13</breakpoints>
        <values>0 0.87 0.97 1.00 0.98 0.96 0.87 0.50 0</values>
      </power_factor>
    </piston_engine>
    <propeller name="propeller" shaft="crankshaft" rotation="clockwise">
      <diameter unit="m">1.93</diameter>
      <position unit="m">2.06 0 0</position>
      <inertia unit="kg*m2">0.8</inertia>
      <thrust_coefficient factor="0.9">
        <breakpoints of="advance_ratio">0 0.2 0.4 0.6 0.8 1.0 1.2 1.6 2.0 3.0 5.0</breakpoints>
        <values>0.104 0.103 0.093 0.069 0.039 0.007 -0.024 -0.084 -0.139 -0.284 -0.673</values>
      </thrust_coefficient>
      <power_coefficient>
        <breakpoints of="advance_ratio">0 0.2 0.4 0.6 0.8 1.0 1.2 1.6 2.0 3.0 5.0</breakpoints>
        <values>0.066 0.064 0.060 0.054 0.037 0.011 -0.020 -0.064 -0.106 -0.232 -0.575</values>
      </power_coefficient>
    </propeller>
    <fuel_tank name="wing" flow="propulsion/engine/fuel-flow">
      <compartment name="left">
        <location unit="m">-0.2 -0.2 -0.7</location>
        <capacity unit="kg">76.3</capacity>
        <contents unit="kg">60</contents>
      </compartment>
    </fuel_tank>)";
}

// The library's landing gear (schemas/wheel.md) with the C172's geometry, stiffness and damping.
inline std::string wheels_xml()
{
    return R"(
    <wheel name="nose"><attachment unit="m">1.15 0 0</attachment><unloaded unit="m">1.15 0 1.25</unloaded>
      <stiffness unit="N/m">3.2e4</stiffness><damping unit="N*s/m">7.0e3</damping></wheel>
    <wheel name="left" brake="controls/brake"><attachment unit="m">-0.48 -1.27 0</attachment>
      <unloaded unit="m">-0.48 -1.27 1.2</unloaded>
      <stiffness unit="N/m">4.2e4</stiffness><damping unit="N*s/m">1.0e4</damping></wheel>
    <wheel name="right" brake="controls/brake"><attachment unit="m">-0.48 1.27 0</attachment>
      <unloaded unit="m">-0.48 1.27 1.2</unloaded>
      <stiffness unit="N/m">4.2e4</stiffness><damping unit="N*s/m">1.0e4</damping></wheel>)";
}

// The airplane: 1100 kg, 16.2 m², lift slope 4.8/rad to a stall near 16°, statically stable in pitch,
// yaw and roll. `extra` adds components.
inline std::string airplane_xml(Thrust thrust_kind = Thrust::stand_in, const std::string& extra = "")
{
    const std::string lift = alpha_table([](double a) { return 0.25 + 4.8 * std::min(a, 16.0 * deg); });
    const std::string drag = alpha_table([](double a) { return 0.027 + 0.9 * a * a; });
    const std::string pitch = alpha_table([](double a) { return 0.04 - 0.9 * a; });
    const std::string thrust = thrust_kind == Thrust::spool    ? std::string(R"(<test_spool name="spool"/>)")
                               : thrust_kind == Thrust::piston ? piston_xml()
                                                               : std::string(R"(<aerodynamics name="thrust" axes="body">
      <reference_area unit="m2">16.2</reference_area>
      <x><derivative of="controls/throttle">0.06</derivative></x>
    </aerodynamics>)");
    return test::aircraft_xml({.name = "trim test airplane",
                               .mass = R"(
    <total unit="kg">1100</total>
    <inertia unit="kg*m2"><ixx>1300</ixx><iyy>1800</iyy><izz>2700</izz><ixz>-60</ixz></inertia>
  )",
                               .inputs = R"(    <signal name="controls/elevator" description="+1 trailing edge down"/>
    <signal name="controls/aileron" description="+1 rolls right"/>
    <signal name="controls/rudder" description="+1 yaws left"/>
    <signal name="controls/throttle" initial="0.5"/>
    <signal name="controls/mixture" initial="1"/>
    <signal name="controls/brake" description="both main wheels"/>)",
                               .components = R"(    <aerodynamics name="airframe" axes="wind">
      <reference_area unit="m2">16.2</reference_area>
      <span unit="m">11</span>
      <chord unit="m">1.5</chord>
      <drag>)" + drag + R"(</drag>
      <side><derivative of="beta">-0.4</derivative><derivative of="controls/rudder">0.12</derivative></side>
      <lift>)" + lift + R"(<derivative of="controls/elevator">0.3</derivative></lift>
      <roll>
        <derivative of="beta">-0.09</derivative>
        <derivative of="controls/aileron">0.18</derivative>
        <derivative of="controls/rudder">0.01</derivative>
        <damping rate="p">-0.45</damping>
        <damping rate="r">0.1</damping>
      </roll>
      <pitch>)" + pitch + R"(<derivative of="controls/elevator">-1.1</derivative><damping rate="q">-12</damping></pitch>
      <yaw>
        <derivative of="beta">0.07</derivative>
        <derivative of="controls/rudder">-0.08</derivative>
        <derivative of="controls/aileron">-0.01</derivative>
        <damping rate="p">-0.03</damping>
        <damping rate="r">-0.1</damping>
      </yaw>
    </aerodynamics>
    )" + thrust + extra});
}

// A spool engine: dω/dt = (throttle·ω_max − ω)/τ, thrust k·ω² along body x, fuel drains at a constant rate.
class TestSpool final : public Component {
public:
    TestSpool(const XmlNode& node, BuildContext& ctx) : Component("test_spool", "spool", Loads::other)
    {
        throttle_ = ctx.read_signal(node, "controls/throttle");
        ctx.add_states({{"propulsion/spool/shaft-speed", dim::angular_velocity}, {"propulsion/spool/fuel", dim::mass}});
    }
    void initial_state(double* x) const override
    {
        x[0] = 100.0;
        x[1] = 50.0;
    }
    void evaluate(const FlightView&, const ComponentIo& io, ForceMoment& out) const override
    {
        const double omega = io.x[0];
        io.xdot[0] = (io.signals[throttle_] * omega_max - omega) / tau;
        io.xdot[1] = -0.01;
        out.for_bas = Vec3(k * omega * omega, 0.0, 0.0);
    }
    static constexpr double omega_max = 300.0, tau = 1.5, k = 3000.0 / (300.0 * 300.0);

private:
    SignalId throttle_ = 0;
};

// Three spring-damper legs (nose and two mains) with sticking friction: each leg's tyre deflection in
// body x and y is a state that follows the contact point's velocity and pulls back with a spring.
class TestLegs final : public Component {
public:
    TestLegs(const XmlNode&, BuildContext& ctx) : Component("test_legs", "legs", Loads::other)
    {
        ctx.require_local_frame();
        ctx.add_states({{"gear/nose/deflection-x", dim::length}, {"gear/nose/deflection-y", dim::length},
                        {"gear/left/deflection-x", dim::length}, {"gear/left/deflection-y", dim::length},
                        {"gear/right/deflection-x", dim::length}, {"gear/right/deflection-y", dim::length}});
    }
    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        const Vec3 legs[3] = {Vec3(1.6, 0.0, 1.1), Vec3(-0.4, -1.3, 1.1), Vec3(-0.4, 1.3, 1.1)};
        const Vec3& up = flight.ground_up_bas;
        for (int i = 0; i < 3; ++i) {
            const double depth = -(flight.ground_distance + up.dot(legs[i]));
            const Vec3 vel_p = flight.vel_bas + flight.omg_rel_bas.cross(legs[i]);
            double* d = io.xdot + 2 * i;
            const double* x = io.x + 2 * i;
            if (depth <= 0.0) {
                d[0] = -x[0] / 0.05;
                d[1] = -x[1] / 0.05;
                continue;
            }
            const double f_n = std::max(0.0, k_n * depth - c_n * up.dot(vel_p)); // eq. 2.208 (erratum)
            d[0] = vel_p.x();
            d[1] = vel_p.y();
            const Vec3 f = f_n * up + Vec3(-k_t * x[0] - c_t * vel_p.x(), -k_t * x[1] - c_t * vel_p.y(), 0.0);
            out.for_bas += f;
            out.mom_bas += legs[i].cross(f);
        }
    }
    static constexpr double k_n = 60000.0, c_n = 4000.0, k_t = 80000.0, c_t = 3000.0;
};

inline void register_test_components(Registry& registry)
{
    registry.add(
        "test_spool",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<TestSpool>(node, ctx);
        },
        "trim test spool engine");
    registry.add(
        "test_legs",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<TestLegs>(node, ctx);
        },
        "trim test spring legs");
}

// The built-in components and the two above.
inline Registry trim_registry()
{
    Registry registry = test::builtin_registry();
    register_test_components(registry);
    return registry;
}

inline std::shared_ptr<const Vehicle> load_airplane(Thrust thrust = Thrust::stand_in, const std::string& extra = "")
{
    return test::load_text(airplane_xml(thrust, extra), trim_registry());
}

} // namespace trim_test
