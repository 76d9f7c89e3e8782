// RK4 stages 2-4 write only the signals some component reads (model/stage_plan.h); the step's first
// evaluation, the one outputs and events see, writes them all. These tests hold the two halves of that
// bargain: what is read is always there, and what a step leaves is what a full evaluation gives.
#include <catch2/catch.hpp>

#include "components/registry.h"
#include "script/scenario.h"
#include "reference_data.h"
#include "sim/simulation.h"
#include "test_kit.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace kestrel;

namespace {

// Reads the left half-wing's α and records how far it is from the α of the stage's own flow.
struct WantCounts {
    double worst_alpha_error = 0.0;
};

class WantProbe final : public Component {
public:
    // A force component (of zero force), so that every stage evaluates it.
    WantProbe(const XmlNode& node, BuildContext& ctx, WantCounts& counts)
        : Component("want_probe", "probe", Loads::other), counts_(counts)
    {
        read_ = ctx.read_signal(node, "aero/wing/left-alpha");
    }
    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        out = ForceMoment{};
        // The wing wrote its left α at this very stage (not one left from an earlier one).
        const Vec3 vel_bas = flight.vel_air_bas + flight.omg_rel_bas.cross(Vec3(0.0, -2.5, 0.0));
        const double error = std::abs(io.signals[read_] - std::atan2(vel_bas.z(), vel_bas.x()));
        counts_.worst_alpha_error = std::max(counts_.worst_alpha_error, error);
    }

private:
    WantCounts& counts_;
    SignalId read_ = 0;
};

// A half-wing model and the probe after it.
std::string wing_and_probe()
{
    return test::aircraft_xml({.name = "wing and probe",
                               .mass = R"(<total unit="kg">1000</total><center_of_mass unit="m">0.1 0 0</center_of_mass>
    <inertia unit="kg*m2"><ixx>1000</ixx><iyy>1500</iyy><izz>2000</izz></inertia>)",
                               .components = R"(    <tail_off name="wing">
      <area unit="m2">16</area><mac unit="m">1.5</mac><span unit="m">11</span>
      <left><aero_center unit="m">0 -2.5 0</aero_center></left>
      <right><aero_center unit="m">0 2.5 0</aero_center></right>
      <drag><constant>0.03</constant></drag>
      <lift><table><breakpoints of="alpha" unit="deg">-10 0 10</breakpoints><values>-0.6 0.2 1.0</values></table></lift>
      <pitch><constant>-0.05</constant></pitch>
    </tail_off>
    <want_probe/>)"});
}

// A control law with one output: counts its evaluations.
class CallProbe final : public Component {
public:
    CallProbe(const XmlNode& node, BuildContext& ctx, int& calls)
        : Component("call_probe", node.attribute("name").value_or("call"), Loads::none), calls_(calls)
    {
        in_ = ctx.read_signal(node, node.attribute("input").value_or("velocity/u"));
        out_ = ctx.add_output(node, "probe/" + name(), dim::none, "test output");
    }
    void evaluate(const FlightView&, const ComponentIo& io, ForceMoment&) const override
    {
        ++calls_;
        io.signals[out_] = io.signals[in_];
    }

private:
    int& calls_;
    SignalId in_ = 0, out_ = 0;
};

// The built-in components and a test probe <element>, made with a reference to what it counts.
template <class Probe, class Counts>
Registry registry_with(const char* element, Counts& counts)
{
    Registry registry = test::builtin_registry();
    registry.add(
        element,
        [&counts](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Probe>(node, ctx, counts);
        },
        "test probe");
    return registry;
}

// The evaluations of the probes in RK4 stages 2-4 over ten steps.
int later_calls(const char* components, int probes)
{
    int calls = 0;
    const Registry registry = registry_with<CallProbe>("call_probe", calls);
    const auto vehicle = test::load_text(test::aircraft_xml({.name = "calls", .components = components}), registry);
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position = {0.6, -1.2, 1500.0};
    ic.vel_ned = Vec3(55.0, 3.0, 1.0);
    sim.reset(ic);
    calls = 0;
    for (int i = 0; i < 10; ++i)
        if (!sim.step())
            return -1;
    return calls - 10 * probes; // less the evaluation that ends each step
}

} // namespace

TEST_CASE("RK4 stages 2-4 skip a control law whose output no component there reads", "[stages]")
{
    CHECK(later_calls(R"(<call_probe name="a"/>)", 1) == 0);
    // Read only by b, which nothing reads, a runs only at each step's end too.
    CHECK(later_calls(R"(<call_probe name="a"/><call_probe name="b" input="probe/a"/>)", 2) == 0);
    // Read by a force, a runs at every stage; b, unread, still only at each step's end.
    const char* force = R"(<aerodynamics axes="body"><reference_area unit="m2">1</reference_area>
        <x><derivative of="probe/a">1e-6</derivative></x></aerodynamics>)";
    CHECK(later_calls((std::string(R"(<call_probe name="a"/><call_probe name="b" input="probe/a"/>)") + force).c_str(),
                      2) == 30);
}

TEST_CASE("what a component reads in RK4 stages 2-4 is written at that very stage", "[stages]")
{
    WantCounts counts;
    const Registry registry = registry_with<WantProbe>("want_probe", counts);
    const auto vehicle = test::load_text(wing_and_probe(), registry);
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position = {0.6, -1.2, 1500.0};
    ic.vel_ned = Vec3(55.0, 3.0, 1.0);
    ic.rates_bas = Vec3(0.1, 0.05, -0.02);
    sim.reset(ic);
    for (int i = 0; i < 10; ++i)
        REQUIRE(sim.step());
    CHECK(counts.worst_alpha_error < 1e-12);
}

TEST_CASE("after a step every signal, read alone, is what a fresh full evaluation of the new state gives, bit for bit",
          "[stages]")
{
    // Reading an unkept signal evaluates the state again with every signal written, and that hides what
    // the step left for every later read. So each signal is read alone, first, from a simulation that
    // took the same step; the reference is a fresh evaluation of the state after it.
    for (const char* script : {"scripts/c172/cruise.xml", "scripts/nasa/atmos_06.xml"}) {
        INFO(script);
        const Scenario s = load_scenario(test::source_dir() / script);
        Simulation sim(s.vehicle, s.environment, s.step);
        sim.reset(s.initial, s.start_time);
        for (int i = 0; i < 199; ++i)
            REQUIRE(sim.step());
        const SimulationSnapshot before = sim.snapshot();
        REQUIRE(sim.step());
        const SimulationSnapshot after = sim.snapshot();

        // The reference: the state after the step, evaluated again from scratch; every signal is read
        // twice, so that the second pass sees the full evaluation the first unkept one asked for.
        Simulation fresh(s.vehicle, s.environment, s.step);
        fresh.restore(after);
        fresh.set_state(after.x);
        const std::size_t n = s.vehicle->signals.size();
        std::vector<double> reference(n);
        for (int pass = 0; pass < 2; ++pass)
            for (SignalId id = 0; id < n; ++id)
                reference[id] = fresh.signal(id);

        int differ = 0;
        Simulation one(s.vehicle, s.environment, s.step);
        for (SignalId id = 0; id < n; ++id) {
            one.restore(before);
            REQUIRE(one.step());
            REQUIRE(one.state() == after.x);
            const double v = one.signal(id);
            if (std::memcmp(&v, &reference[id], sizeof v) != 0) {
                UNSCOPED_INFO(s.vehicle->signals.info(id).name << ": " << v << " after the step, " << reference[id]
                                                               << " evaluated afresh");
                ++differ;
            }
        }
        CHECK(differ == 0);
    }
}
