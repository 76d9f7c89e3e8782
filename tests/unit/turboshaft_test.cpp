// A helicopter's drivetrain: <turboshaft> (its power lapse, its first-order lag, failure, the freewheel),
// <governor> (the rotor speed held at its reference, anti-windup both ways, its initial integral) and
// <shaft_load> (−P/ω and a constant torque), on one rotor shaft of UH-60 size with the T700's data of
// uh60-data.md, flown by kestrel::Simulation in a world without gravity; and bad inputs.
#include <catch2/catch.hpp>

#include "components/propulsion/power_torque.h"
#include "propulsion_rig.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace kestrel;
using kestrel::propulsion_test::rpm;
using kestrel::propulsion_test::state_index;
using kestrel::propulsion_test::sub;

namespace {

constexpr double rated = 1163e3;                       // T700-GE-700 [W]
constexpr double sfc = 294.41e-3 / (1000.0 * 3600.0);  // 294.41 g/(kW·h) in kg/J
constexpr double p0 = 101325.0, t0 = 288.15;
constexpr double reference = 258.0 * rpm;              // the UH-60's 100 % rotor speed [rad/s]
constexpr double rotor_inertia = 10000.0;              // [kg·m²]

// A T700 on the rotor shaft: `attrs` after its name and shaft, `extra` among its children.
std::string turboshaft(const std::string& name, const std::string& attrs, const std::string& extra = "")
{
    return "<turboshaft name=\"" + name + "\" shaft=\"rotor\" " + attrs + R"(>
      <rated_power unit="kW">1163</rated_power>
      <specific_fuel_consumption unit="g/kW*h">294.41</specific_fuel_consumption>
)" + extra + "    </turboshaft>\n";
}

std::string governor(const std::string& extra = "")
{
    return R"(<governor name="governor" shaft="rotor">
      <reference_rpm>258</reference_rpm>
      <proportional unit="s/rad">0.25</proportional>
      <integral unit="1/rad">0.12</integral>
)" + extra + "    </governor>\n";
}

std::string load(double kilowatts)
{
    return "<shaft_load name=\"load\" shaft=\"rotor\"><power unit=\"kW\">" + std::to_string(kilowatts) +
           "</power></shaft_load>\n";
}

const std::string governed = R"(demand="propulsion/governor/demand")";
const std::string governed_failing = R"(demand="propulsion/governor/demand" failed="controls/failed-2")";

// The rotor shaft at 258 rpm with `components` below it, on a heavy airframe that stays where it is.
std::string drivetrain_xml(const std::string& components)
{
    return test::aircraft_xml({.mass = R"(<total unit="kg">1e6</total>
      <inertia unit="kg*m2"><ixx>1e6</ixx><iyy>1e6</iyy><izz>1e6</izz></inertia>)",
                               .inputs = R"(<signal name="controls/demand" initial="1"/>
    <signal name="controls/failed-1"/>
    <signal name="controls/failed-2"/>)",
                               .components = R"(<shaft name="rotor">
      <inertia unit="kg*m2">10000</inertia>
      <initial_rpm>258</initial_rpm>
    </shaft>
    )" + components});
}

// The drivetrain flown or put at a state of our choosing, in a world without gravity (optionally a hot day).
struct Drive {
    Simulation sim;
    explicit Drive(const std::string& xml, double height = 0.0, double hotter = 0.0,
                   Schedule schedule = Schedule::derived)
        : sim(test::load_text(xml), world(hotter), 0.01, schedule)
    {
        InitialConditions ic;
        ic.position.h = height;
        sim.reset(ic);
    }
    static Environment world(double hotter)
    {
        Environment env = propulsion_test::weightless();
        env.atmosphere = StandardAtmosphere1976(hotter);
        return env;
    }
    SignalId id(const std::string& name) const
    {
        const auto found = sim.vehicle().signals.find(name);
        REQUIRE(found.has_value());
        return *found;
    }
    double get(const std::string& name) { return sim.signal(id(name)); }
    double of(const std::string& component, const std::string& what)
    {
        return get("propulsion/" + component + "/" + what);
    }
    double speed() { return state("propulsion/rotor/speed"); }
    double state(const std::string& name) { return sim.state()[state_index(sim.vehicle(), name)]; }
    void set_state(const std::string& name, double value)
    {
        std::vector<double> x = sim.state();
        x[state_index(sim.vehicle(), name)] = value;
        sim.set_state(x);
    }
    double rate(const std::string& name)
    {
        std::vector<double> xdot;
        sim.derivative(xdot);
        return xdot[state_index(sim.vehicle(), name)];
    }
    void set(const std::string& input, double value) { sim.set_input(id(input), value); }
    void fly(double seconds)
    {
        const auto n = static_cast<int>(std::lround(seconds / sim.step_size()));
        for (int i = 0; i < n; ++i)
            REQUIRE(sim.step());
    }
};

// Loading `xml` fails at the line of `marker`, at `element`, saying `message`.
void require_error(const std::string& xml, const std::string& marker, const std::string& element,
                   const std::string& message)
{
    test::require_load_error(xml, {"inline.xml:" + std::to_string(test::line_of(xml, marker)) + ": error: ",
                                   element + ": " + message});
}

} // namespace

TEST_CASE("a turboshaft's power available lapses as P_rated·(p/p0)·(T0/T)^n", "[turboshaft]")
{
    for (const std::string exponent : {"", "<temperature_exponent>1.2</temperature_exponent>"}) {
        const double n = exponent.empty() ? 0.5 : 1.2;
        const std::string xml =
            drivetrain_xml(turboshaft("engine", R"(demand="controls/demand")", exponent) + load(500));
        for (double hotter : {0.0, 25.0, -15.0}) {
            for (double height : {0.0, 1500.0, 4000.0}) {
                Drive d(xml, height, hotter);
                const double p = d.get("atmosphere/pressure"), t = d.get("atmosphere/temperature");
                const AirState air = d.sim.environment().atmosphere.at_geometric_height(height);
                INFO("n = " << n << ", " << height << " m, ISA" << std::showpos << hotter << " K");
                CHECK(p == Approx(air.pressure).epsilon(1e-9));
                CHECK(t == Approx(air.temperature).epsilon(1e-9));
                CHECK(d.of("engine", "power-available") ==
                      Approx(rated * (p / p0) * std::pow(t0 / t, n)).epsilon(1e-12));
            }
        }
    }
    // Sea level on a standard day: the rated power itself. Higher or hotter: less.
    const std::string xml = drivetrain_xml(turboshaft("engine", R"(demand="controls/demand")") + load(500));
    CHECK(Drive(xml).of("engine", "power-available") == Approx(rated).epsilon(1e-12));
    CHECK(Drive(xml, 0.0, 20.0).of("engine", "power-available") == Approx(rated * std::sqrt(288.15 / 308.15)));
    // 4000 m: p/p0 = 0.6085, T = 262.15 K, so 0.638 of the rated power.
    CHECK(Drive(xml, 4000.0).of("engine", "power-available") / rated ==
          Approx(0.6085 * std::sqrt(288.15 / 262.15)).epsilon(1e-3));
}

TEST_CASE("a turboshaft's power follows its command with its time constant: 63 % after one", "[turboshaft]")
{
    for (double tau : {0.5, 2.0}) {
        const std::string extra = tau == 0.5 ? "" : "<time_constant unit=\"s\">2</time_constant>";
        Drive d(drivetrain_xml(turboshaft("engine", R"(demand="controls/demand")", extra) + load(500)));
        d.set("controls/demand", 0.8);
        const double commanded = 0.8 * rated;
        CHECK(d.state("propulsion/engine/power") == 0.0); // a run starts with the engine at no power
        CHECK(d.rate("propulsion/engine/power") == Approx(commanded / tau));
        d.fly(tau);
        INFO("τ = " << tau << " s");
        CHECK(d.of("engine", "power") / commanded == Approx(1.0 - std::exp(-1.0)).epsilon(1e-6));
        d.fly(3.0 * tau);
        CHECK(d.of("engine", "power") / commanded == Approx(1.0 - std::exp(-4.0)).epsilon(1e-6));
        // Fuel flow is the specific fuel consumption times the delivered power.
        CHECK(d.of("engine", "fuel-flow") == Approx(sfc * d.of("engine", "power")).epsilon(1e-12));
        // Steady at the command, the state's derivative (a trim residual) is zero.
        d.set_state("propulsion/engine/power", commanded);
        CHECK(d.rate("propulsion/engine/power") == 0.0);
        CHECK(d.of("engine", "fuel-flow") * 3600.0 == Approx(0.8 * 1163.0 * 0.29441)); // kg/h
        // The demand is clamped to [0, 1].
        d.set("controls/demand", 1.7);
        CHECK(d.rate("propulsion/engine/power") == Approx((rated - commanded) / tau));
        d.set("controls/demand", -0.5);
        CHECK(d.rate("propulsion/engine/power") == Approx(-commanded / tau));
    }
}

TEST_CASE("a failed turboshaft spools down to no power with its time constant", "[turboshaft]")
{
    Drive d(drivetrain_xml(turboshaft("engine", R"(demand="controls/demand" failed="controls/failed-1")") + load(50)));
    d.set_state("propulsion/engine/power", rated);
    CHECK(d.rate("propulsion/engine/power") == 0.0);
    CHECK(d.of("engine", "failed") == 0.0);
    d.set("controls/failed-1", 1.0);
    CHECK(d.of("engine", "failed") == 1.0);
    CHECK(d.rate("propulsion/engine/power") == Approx(-rated / 0.5));
    d.fly(0.5);
    CHECK(d.of("engine", "power") / rated == Approx(std::exp(-1.0)).epsilon(1e-6));
    for (int i = 0; i < 150; ++i) {
        d.fly(0.1);
        REQUIRE(d.of("engine", "power") >= 0.0);
        REQUIRE(d.of("engine", "torque") >= 0.0);
    }
    CHECK(d.of("engine", "power") < 1e-12 * rated); // e^−32 after 16 s
    CHECK(d.of("engine", "fuel-flow") < 1e-12 * sfc * rated);
    // The demand is still 1, the engine gives nothing; restored, it spools up again.
    d.set("controls/failed-1", 0.0);
    CHECK(d.of("engine", "failed") == 0.0);
    d.fly(0.5);
    CHECK(d.of("engine", "power") / rated == Approx(1.0 - std::exp(-1.0)).epsilon(1e-4));
}

TEST_CASE("a turboshaft drives its axle with P/ω through a freewheel: never a negative torque", "[turboshaft]")
{
    // A power turbine geared to 81 times the rotor's speed, with an inertia of its own.
    const double g = 81.0, turbine_inertia = 0.1, torque_loss = 300.0;
    const std::string xml = drivetrain_xml(
        turboshaft("engine", R"(demand="controls/demand")",
                   "<gear_ratio>81</gear_ratio><inertia unit=\"kg*m2\">0.1</inertia>") +
        R"(<shaft_load name="load" shaft="rotor">
      <power unit="kW">500</power><torque unit="N*m">300</torque>
    </shaft_load>)");
    Drive d(xml);
    const double total_inertia = rotor_inertia + g * g * turbine_inertia;
    for (double speed_rpm : {100.0, 258.0, 400.0}) {
        const double w = speed_rpm * rpm;
        d.set_state("propulsion/rotor/speed", w);
        d.set_state("propulsion/engine/power", 900e3);
        INFO(speed_rpm << " rpm");
        CHECK(d.of("engine", "power") == 900e3);
        CHECK(d.of("engine", "torque") == Approx(900e3 / (g * w)).epsilon(1e-14));
        CHECK(d.of("load", "torque") == Approx(-500e3 / w - torque_loss).epsilon(1e-14));
        CHECK(d.of("rotor", "acceleration") ==
              Approx((g * d.of("engine", "torque") + d.of("load", "torque")) / total_inertia).epsilon(1e-12));
        // The shaft gets the engine's power, whatever the gear.
        CHECK(g * d.of("engine", "torque") * w == Approx(900e3).epsilon(1e-14));
    }
    // No power, or a state set below zero: no torque at all, however fast the rotor turns.
    d.set_state("propulsion/rotor/speed", 400.0 * rpm);
    d.set_state("propulsion/engine/power", 0.0);
    CHECK(d.of("engine", "torque") == 0.0);
    d.set_state("propulsion/engine/power", -2e5);
    CHECK(d.of("engine", "torque") == 0.0);
    CHECK(d.of("engine", "power") == 0.0);
    CHECK(d.of("engine", "fuel-flow") == 0.0);
    CHECK(d.of("rotor", "acceleration") == Approx(d.of("load", "torque") / total_inertia).epsilon(1e-12));
}

TEST_CASE("below <min_speed> the torque of a power joins P/ω smoothly and stays finite at rest", "[turboshaft]")
{
    const double p = 1e5, w_min = 2.0;
    CHECK(torque_of_power(p, 2.0 * w_min, w_min) == p / (2.0 * w_min)); // exact above the floor
    CHECK(torque_of_power(p, w_min, w_min) == p / w_min);
    CHECK(torque_of_power(p, 0.0, w_min) == Approx(1.5 * p / w_min));  // at rest: a stopped shaft starts
    // Value and slope match at the floor; below it the torque only grows toward rest, and never beyond 1.5·P/ω_min.
    const double h = 1e-6;
    const double below = torque_of_power(p, w_min - h, w_min), above = torque_of_power(p, w_min + h, w_min);
    CHECK((above - below) / (2.0 * h) == Approx(-p / (w_min * w_min)).epsilon(1e-6));
    double last = torque_of_power(p, 0.0, w_min);
    for (double w = 0.05; w < 1.5 * w_min; w += 0.05) {
        const double q = torque_of_power(p, w, w_min);
        CHECK(q <= last);
        CHECK(q > 0.0);
        last = q;
    }
    // The components use it, with the default floor of 10 rpm: a stopped rotor given power starts turning.
    Drive d(drivetrain_xml(turboshaft("engine", R"(demand="controls/demand")") + load(500)));
    d.set_state("propulsion/rotor/speed", 0.0);
    d.set_state("propulsion/engine/power", 900e3);
    CHECK(d.of("engine", "torque") == Approx(1.5 * 900e3 / (10.0 * rpm)));
    CHECK(d.of("load", "torque") == Approx(-1.5 * 500e3 / (10.0 * rpm)));
    CHECK(d.of("rotor", "acceleration") > 0.0);
    d.set_state("propulsion/rotor/speed", 5.0 * rpm);
    CHECK(std::isfinite(d.of("engine", "torque")));
    CHECK(d.of("engine", "torque") < 1.5 * 900e3 / (10.0 * rpm));
    CHECK(d.of("engine", "torque") > 900e3 / (10.0 * rpm));
}

TEST_CASE("a shaft load brakes with −P/ω and its constant torque", "[turboshaft]")
{
    const double p = 66.0 * 745.69987158227022; // the UH-60's accessories, 66 hp
    Drive d(drivetrain_xml(R"(<shaft_load name="accessories" shaft="rotor"><power unit="hp">66</power></shaft_load>
    <shaft_load name="friction" shaft="rotor"><torque unit="N*m">250</torque><gear_ratio>4</gear_ratio></shaft_load>
    <shaft_load name="both" shaft="rotor"><power unit="W">1000</power><torque unit="N*m">10</torque></shaft_load>)"));
    for (double speed_rpm : {50.0, 258.0, 300.0}) {
        const double w = speed_rpm * rpm;
        d.set_state("propulsion/rotor/speed", w);
        INFO(speed_rpm << " rpm");
        CHECK(d.of("accessories", "torque") == Approx(-p / w).epsilon(1e-14));
        CHECK(d.of("accessories", "power") == Approx(p).epsilon(1e-14));
        CHECK(d.of("friction", "torque") == -250.0);
        CHECK(d.of("friction", "power") == Approx(250.0 * 4.0 * w).epsilon(1e-14));
        CHECK(d.of("both", "torque") == Approx(-1000.0 / w - 10.0).epsilon(1e-14));
        const double net = d.of("accessories", "torque") + 4.0 * d.of("friction", "torque") + d.of("both", "torque");
        CHECK(d.of("rotor", "acceleration") == Approx(net / rotor_inertia).epsilon(1e-12));
    }
    // A stopped shaft stays stopped: the loads do not turn it backwards.
    d.set_state("propulsion/rotor/speed", 0.0);
    CHECK(d.of("accessories", "torque") == Approx(-1.5 * p / (10.0 * rpm)));
    CHECK(d.of("rotor", "acceleration") == 0.0);
    d.fly(1.0);
    CHECK(d.speed() == 0.0);
}

TEST_CASE("a governor holds a loaded shaft at its reference speed: demand·P_av is the load's power", "[turboshaft]")
{
    const std::string xml = drivetrain_xml(governor() + turboshaft("engine", governed) + load(500));
    for (double height : {0.0, 3000.0}) {
        Drive d(xml, height);
        // It starts at the reference speed with the demand at <initial_demand> (0.5 by default).
        CHECK(d.of("governor", "demand") == 0.5);
        CHECK(d.state("propulsion/governor/integral") == Approx(0.5 / 0.12));
        double lowest = d.speed();
        for (int i = 0; i < 600; ++i) {
            d.fly(0.1);
            lowest = std::min(lowest, d.speed());
        }
        INFO(height << " m: " << d.speed() / rpm << " rpm, demand " << d.of("governor", "demand") << ", lowest "
                    << lowest / rpm << " rpm");
        CHECK(std::abs(d.speed() - reference) < 1e-3 * reference);
        CHECK(std::abs(d.of("rotor", "rpm") - reference) < 1e-3 * reference);
        CHECK(lowest > 0.95 * reference); // the engine spooled up from nothing in time
        CHECK(d.of("governor", "demand") * d.of("engine", "power-available") == Approx(500e3).epsilon(1e-6));
        CHECK(d.of("engine", "power") == Approx(500e3).epsilon(1e-6));
        CHECK(d.of("load", "power") == Approx(500e3).epsilon(1e-6));
        // Every state of the drivetrain is steady: what a trim would find.
        CHECK(std::abs(d.rate("propulsion/rotor/speed")) < 1e-6);          // rad/s²
        CHECK(std::abs(d.rate("propulsion/governor/integral")) < 1e-6);    // rad/s
        CHECK(std::abs(d.rate("propulsion/engine/power")) < 1e-6 * 500e3); // W/s
        if (height > 0.0)
            CHECK(d.of("governor", "demand") > 500e3 / rated); // thinner air: more demand for the same power
    }
}

TEST_CASE("a governor's initial integral puts the demand at <initial_demand> at the reference speed", "[turboshaft]")
{
    Drive d(drivetrain_xml(governor("<initial_demand>0.3</initial_demand><bias>0.1</bias>") +
                           turboshaft("engine", governed) + load(500)));
    CHECK(d.speed() == Approx(reference).epsilon(1e-12));
    CHECK(d.of("governor", "demand") == Approx(0.3).epsilon(1e-12));
    CHECK(d.state("propulsion/governor/integral") == Approx((0.3 - 0.1) / 0.12));
    CHECK(d.rate("propulsion/governor/integral") == Approx(0.0).margin(1e-9)); // no error, nothing to integrate
    // Below the reference the error raises the demand by Kp·e and the integral grows by e.
    d.set_state("propulsion/rotor/speed", reference - 1.0);
    CHECK(d.of("governor", "demand") == Approx(0.3 + 0.25 * 1.0).epsilon(1e-9));
    CHECK(d.rate("propulsion/governor/integral") == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("two engines on one governor's demand carry equal power", "[turboshaft]")
{
    // Different gears and lags; the same demand and air give the same power once steady.
    Drive d(drivetrain_xml(governor() + turboshaft("engine1", governed) +
                           turboshaft("engine2", governed,
                                      "<gear_ratio>81</gear_ratio><inertia unit=\"kg*m2\">0.1</inertia>"
                                      "<time_constant unit=\"s\">1</time_constant>") +
                           load(800)));
    d.fly(60.0);
    const double p1 = d.of("engine1", "power"), p2 = d.of("engine2", "power");
    INFO(p1 / 1e3 << " kW and " << p2 / 1e3 << " kW");
    CHECK(p1 == Approx(400e3).epsilon(1e-6));
    CHECK(p2 == Approx(p1).epsilon(1e-9));
    CHECK(81.0 * d.of("engine2", "torque") == Approx(d.of("engine1", "torque")).epsilon(1e-9));
    CHECK(std::abs(d.speed() - reference) < 1e-3 * reference);
}

TEST_CASE("a saturated governor stops integrating and recovers with little overshoot (anti-windup)", "[turboshaft]")
{
    const std::string path = "propulsion/governor/integral";
    SECTION("high: one engine fails and the other cannot carry the load")
    {
        Drive d(drivetrain_xml(governor() + turboshaft("engine1", governed, "") +
                               turboshaft("engine2", governed_failing) +
                               load(1200)));
        d.fly(60.0);
        REQUIRE(std::abs(d.speed() - reference) < 1e-4 * reference);
        d.set("controls/failed-2", 1.0);
        while (d.of("governor", "demand") < 1.0)
            d.fly(0.01);
        d.fly(0.5);
        const double frozen = d.state(path);
        double error_integral = 0.0;
        for (int i = 0; i < 1500; ++i) { // 15 s at full demand, the rotor drooping
            d.fly(0.01);
            REQUIRE(d.of("governor", "demand") == 1.0);
            REQUIRE(d.state(path) == frozen);
            error_integral += (reference - d.speed()) * 0.01;
        }
        INFO("drooped to " << d.speed() / rpm << " rpm; ∫e dt = " << error_integral << " rad");
        CHECK(d.speed() < 0.9 * reference);
        CHECK(error_integral > 10.0); // what a governor without anti-windup would have wound up
        // The engine is back: the speed returns to the reference with little overshoot, the integral
        // taking up again where it stopped.
        d.set("controls/failed-2", 0.0);
        double highest = 0.0;
        for (int i = 0; i < 600; ++i) {
            d.fly(0.1);
            highest = std::max(highest, d.speed());
        }
        INFO("highest " << highest / rpm << " rpm");
        CHECK(highest < 1.06 * reference); // 268 rpm; wound up by ∫e dt, the integral would take it past 380
        CHECK(std::abs(d.speed() - reference) < 1e-3 * reference);
        CHECK(d.state(path) != frozen);
    }
    SECTION("low: another engine drives the shaft above the reference")
    {
        // engine1 is governed; engine2 follows the pilot's demand, at first idle.
        Drive d(drivetrain_xml(governor() + turboshaft("engine1", governed) +
                               turboshaft("engine2", R"(demand="controls/demand")") + load(500)));
        d.set("controls/demand", 0.0);
        d.fly(60.0);
        REQUIRE(std::abs(d.speed() - reference) < 1e-4 * reference);
        d.set("controls/demand", 1.0); // 1163 kW against 500 kW: the rotor runs away
        while (d.of("governor", "demand") > 0.0)
            d.fly(0.01);
        d.fly(0.5);
        const double frozen = d.state(path);
        double error_integral = 0.0;
        for (int i = 0; i < 1000; ++i) {
            d.fly(0.01);
            REQUIRE(d.of("governor", "demand") == 0.0);
            REQUIRE(d.state(path) == frozen);
            // The freewheel: the governed engine idles down and never brakes the overrunning rotor.
            REQUIRE(d.of("engine1", "torque") >= 0.0);
            error_integral += (reference - d.speed()) * 0.01;
        }
        INFO("ran up to " << d.speed() / rpm << " rpm; ∫e dt = " << error_integral << " rad");
        CHECK(d.speed() > 1.1 * reference);
        CHECK(error_integral < -10.0);
        CHECK(d.of("engine1", "torque") < 1e-6 * rated / reference);
        d.set("controls/demand", 0.0);
        double lowest = 2.0 * reference;
        for (int i = 0; i < 600; ++i) {
            d.fly(0.1);
            lowest = std::min(lowest, d.speed());
        }
        INFO("lowest " << lowest / rpm << " rpm");
        CHECK(lowest > 0.95 * reference); // 252 rpm; wound up, the integral would stop the rotor
        CHECK(std::abs(d.speed() - reference) < 1e-3 * reference);
        CHECK(d.of("engine1", "power") == Approx(500e3).epsilon(1e-4));
    }
}

TEST_CASE("the derived schedule changes nothing: a governed drivetrain flown unscheduled, to the bit", "[turboshaft]")
{
    const std::string xml = drivetrain_xml(
        governor() + turboshaft("engine1", R"(demand="propulsion/governor/demand" failed="controls/failed-1")") +
        turboshaft("engine2", R"(demand="propulsion/governor/demand" failed="controls/failed-2")",
                   "<gear_ratio>81</gear_ratio><inertia unit=\"kg*m2\">0.1</inertia>") +
        load(900));
    Drive a(xml), b(xml, 0.0, 0.0, Schedule::unscheduled);
    for (int i = 0; i < 1500; ++i) {
        for (Drive* d : {&a, &b}) {
            d->set("controls/failed-1", i >= 500 && i < 900 ? 1.0 : 0.0);
            d->set("controls/failed-2", i >= 1200 ? 1.0 : 0.0);
            REQUIRE(d->sim.step());
        }
        REQUIRE(a.sim.state() == b.sim.state());
    }
    for (const char* s : {"propulsion/governor/demand", "propulsion/engine1/power", "propulsion/engine2/torque",
                          "propulsion/engine2/fuel-flow", "propulsion/load/torque", "propulsion/rotor/acceleration"})
        CHECK(a.get(s) == b.get(s));
}

TEST_CASE("the UH-60 drivetrain of schemas/turboshaft.md loads, governs, and flies on one engine",
          "[turboshaft][schema]")
{
    const std::string page = test::read_file(std::filesystem::path(KESTREL_SOURCE_DIR) / "schemas" / "turboshaft.md");
    const auto from = page.find("```xml\n<inputs>");
    REQUIRE(from != std::string::npos);
    const auto start = from + 7, end = page.find("```", start);
    const std::string xml = R"(<?xml version="1.0"?>
<aircraft name="uh60 drivetrain">
  <mass><total unit="kg">1e6</total><inertia unit="kg*m2"><ixx>1e6</ixx><iyy>1e6</iyy><izz>1e6</izz></inertia></mass>
)" + page.substr(start, end - start) + "</aircraft>\n";
    Drive d(xml);
    const double accessories = 66.0 * 745.69987158227022;
    d.fly(60.0);
    CHECK(std::abs(d.speed() - reference) < 1e-3 * reference);
    CHECK(d.of("engine1", "power") == Approx(accessories / 2.0).epsilon(1e-6));
    CHECK(d.of("engine2", "power") == Approx(d.of("engine1", "power")).epsilon(1e-9));
    CHECK(d.of("engine1", "fuel-flow") == Approx(sfc * accessories / 2.0).epsilon(1e-6));
    d.set("controls/engine2-failed", 1.0);
    d.fly(60.0);
    CHECK(std::abs(d.speed() - reference) < 1e-3 * reference);
    CHECK(d.of("engine1", "power") == Approx(accessories).epsilon(1e-6));
    CHECK(d.of("engine2", "power") < 1e-9 * accessories);
    CHECK(d.of("engine2", "failed") == 1.0);
}

TEST_CASE("bad turboshaft inputs are located errors", "[turboshaft][bad-input]")
{
    const std::string at = "<components>/<turboshaft name=\"engine\">";
    const std::string good = drivetrain_xml(turboshaft("engine", R"(demand="controls/demand")") + load(500));
    CHECK_NOTHROW(test::load_text(good));
    const auto with = [&](const std::string& child) { return sub(good, "</turboshaft>", child + "</turboshaft>"); };
    const auto demand = [&](const std::string& attrs) { return sub(good, "demand=\"controls/demand\"", attrs); };

    for (const std::string power : {"0", "-5"})
        require_error(sub(good, ">1163<", ">" + power + "<"), "<rated_power", at + "/<rated_power>",
                      "<rated_power> (sea level, standard day) must be positive");
    require_error(sub(good, "<rated_power unit=\"kW\">1163</rated_power>", ""), "<turboshaft", at,
                  "missing required element <rated_power>");
    for (const std::string tau : {"0", "-0.5"})
        require_error(with("<time_constant unit=\"s\">" + tau + "</time_constant>"), "<time_constant",
                      at + "/<time_constant>",
                      "<time_constant> (the lag of the delivered power behind the command) must be positive");
    require_error(with("<temperature_exponent>3</temperature_exponent>"), "<temperature_exponent",
                  at + "/<temperature_exponent>", "<temperature_exponent> (n in (T0/T)^n) must be between 0 and 2");
    require_error(with("<min_speed>0</min_speed>"), "<min_speed", at + "/<min_speed>",
                  "<min_speed> (below it the torque P/ω is rounded off to stay finite) must be positive and finite");
    require_error(with("<gear_ratio>0</gear_ratio>"), "<gear_ratio", at + "/<gear_ratio>",
                  "<gear_ratio> (this axle's speed over the shaft's) must be positive and finite");
    require_error(with("<inertia unit=\"kg*m2\">-1</inertia>"), "<inertia unit=\"kg*m2\">-1", at + "/<inertia>",
                  "<inertia> must be finite and not negative");
    require_error(sub(good, ">294.41<", ">-294.41<"), "<specific_fuel_consumption", at + "/<specific_fuel_consumption>",
                  "<specific_fuel_consumption> must not be negative");

    // The demand: a signal that does not exist, one declared below, one with a unit, or none.
    require_error(demand("demand=\"fcs/nothing\""), "<turboshaft", at, "unknown signal 'fcs/nothing'");
    require_error(drivetrain_xml(turboshaft("engine", governed) + governor() + load(500)), "<turboshaft", at,
                  "unknown signal 'propulsion/governor/demand'");
    require_error(demand("demand=\"velocity/u\""), "<turboshaft", at,
                  "demand signal 'velocity/u' must be dimensionless (0 idle … 1 all the power available); it is "
                  "velocity");
    require_error(demand(""), "<turboshaft", at, "missing required attribute 'demand'");
    require_error(demand(R"(demand="controls/demand" failed="controls/nope")"), "<turboshaft", at,
                  "unknown signal 'controls/nope'");

    // A shaft that is not there, or not yet: attach_shaft's error, at the engine.
    require_error(sub(good, "name=\"engine\" shaft=\"rotor\"", "name=\"engine\" shaft=\"nope\""), "<turboshaft", at,
                  "no shaft named 'nope' is declared above this component; shafts: rotor");
    const std::string shaft_below = test::aircraft_xml(
        {.inputs = R"(<signal name="controls/demand"/>)",
         .components = turboshaft("engine", R"(demand="controls/demand")") +
                       R"(<shaft name="rotor"><inertia unit="kg*m2">1</inertia></shaft>)"});
    require_error(shaft_below, "<turboshaft", at,
                  "no shaft named 'rotor' is declared above this component; declare it with <shaft name=\"rotor\">");
}

TEST_CASE("bad governor inputs are located errors", "[turboshaft][bad-input]")
{
    const std::string at = "<components>/<governor name=\"governor\">";
    const std::string good = drivetrain_xml(governor() + turboshaft("engine", governed) + load(500));
    CHECK_NOTHROW(test::load_text(good));
    require_error(sub(good, "<reference_rpm>258</reference_rpm>", ""), "<governor", at,
                  "missing required element <reference_rpm>");
    require_error(sub(good, "<reference_rpm>258<", "<reference_rpm>-258<"), "<reference_rpm", at + "/<reference_rpm>",
                  "<reference_rpm> (the shaft speed the governor holds) must be positive and finite");
    require_error(sub(good, "<reference_rpm>258<", "<reference_rpm unit=\"m\">258<"), "<reference_rpm",
                  at + "/<reference_rpm>", "unit 'm' is a unit of length; expected a unit of angular velocity");
    require_error(sub(good, "0.12</integral>", "0</integral>"), "<integral", at + "/<integral>",
                  "<integral> (demand per rad of integrated speed error) must be positive: without it the governor "
                  "does not hold its reference speed");
    require_error(sub(good, "<integral unit=\"1/rad\">0.12</integral>", ""), "<governor", at,
                  "missing required element <integral>");
    require_error(sub(good, "0.25</proportional>", "-0.25</proportional>"), "<proportional", at + "/<proportional>",
                  "<proportional> (demand per rad/s of speed error) must not be negative");
    require_error(sub(good, "</governor>", "<initial_demand>1.5</initial_demand></governor>"), "<initial_demand",
                  at + "/<initial_demand>", "<initial_demand> must be between 0 and 1");
    require_error(sub(good, "name=\"governor\" shaft=\"rotor\"", "name=\"governor\" shaft=\"main\""), "<governor", at,
                  "no shaft named 'main' is declared above this component");
}

TEST_CASE("bad shaft load inputs are located errors", "[turboshaft][bad-input]")
{
    const std::string at = "<components>/<shaft_load name=\"load\">";
    const std::string good = drivetrain_xml(load(500));
    CHECK_NOTHROW(test::load_text(good));
    const std::string power = "<power unit=\"kW\">500.000000</power>";
    require_error(sub(good, power, ""), "<shaft_load", at,
                  "a <shaft_load> draws a <power>, a <torque> or both: give at least one");
    require_error(sub(good, power, "<power unit=\"kW\">-5</power>"), "<shaft_load", at + "/<power>",
                  "<power> must be finite and not negative");
    require_error(sub(good, power, "<torque unit=\"kW\">5</torque>"), "<shaft_load", at + "/<torque>",
                  "unit 'kW' is a unit of power; expected a unit of");
    require_error(sub(good, power, power + "<min_speed>-1</min_speed>"), "<shaft_load", at + "/<min_speed>",
                  "<min_speed> (below it the torque P/ω is rounded off to stay finite) must be positive and finite");
}
