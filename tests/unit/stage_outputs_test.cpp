// RK4 stages 2-4 write only the signals some component reads (FlightView::wanted); the step's first
// evaluation, the one outputs and events see, writes them all. These tests hold the two halves of that
// bargain: what is read is always there, and what a step leaves is what a full evaluation gives.
#include <catch2/catch.hpp>

#include "components/registry.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "temp_files.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

using namespace kestrel;

namespace {

// Reads one signal and counts the evaluations that did not want it, and those that wanted a signal
// nobody reads (the wing's left sideslip), by stage kind.
struct WantCounts {
    int read_unwanted = 0;
    int unread_wanted = 0, unread_unwanted = 0;
    double worst_alpha_error = 0.0; // of the left half-wing's α as read, against the stage's own flow
};

class WantProbe final : public Component {
public:
    // A force component (of zero force), so that every stage evaluates it.
    WantProbe(const XmlNode& node, BuildContext& ctx, WantCounts& counts)
        : Component("want_probe", "probe", ForceGroup::other), counts_(counts)
    {
        read_ = ctx.read_signal(node, "aero/wing/left-alpha");
        unread_ = *ctx.signals().find("aero/wing/left-beta");
    }
    void evaluate(const FlightView& flight, const ComponentIo&, ForceMoment& out) const override
    {
        out = ForceMoment{};
        counts_.read_unwanted += flight.want(read_) ? 0 : 1;
        // The wing wrote its left α at this very stage (not one left from an earlier one).
        const Vec3 vel_bas = flight.vel_air_bas + flight.omg_rel_bas.cross(Vec3(0.0, -2.5, 0.0));
        const double error = std::abs(flight.signals[read_] - std::atan2(vel_bas.z(), vel_bas.x()));
        counts_.worst_alpha_error = std::max(counts_.worst_alpha_error, error);
        (flight.want(unread_) ? counts_.unread_wanted : counts_.unread_unwanted) += 1;
    }

private:
    WantCounts& counts_;
    SignalId read_ = 0, unread_ = 0;
};

const char* aircraft = R"x(<?xml version="1.0"?>
<aircraft name="wing and probe">
  <mass><total unit="kg">1000</total><center_of_mass unit="m">0.1 0 0</center_of_mass>
    <inertia unit="kg*m2"><ixx>1000</ixx><iyy>1500</iyy><izz>2000</izz></inertia></mass>
  <components>
    <tail_off name="wing">
      <area unit="m2">16</area><mac unit="m">1.5</mac><span unit="m">11</span>
      <left><aero_center unit="m">0 -2.5 0</aero_center></left>
      <right><aero_center unit="m">0 2.5 0</aero_center></right>
      <drag><constant>0.03</constant></drag>
      <lift><table><breakpoints of="alpha" unit="deg">-10 0 10</breakpoints><values>-0.6 0.2 1.0</values></table></lift>
      <pitch><constant>-0.05</constant></pitch>
    </tail_off>
    <want_probe/>
  </components>
</aircraft>
)x";

// A control law with one output: counts its evaluations.
class CallProbe final : public Component {
public:
    CallProbe(const XmlNode& node, BuildContext& ctx, int& calls)
        : Component("call_probe", node.attribute("name").value_or("call"), ForceGroup::none), calls_(calls)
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
    Registry registry;
    register_builtin_components(registry);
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
    const test::TempDir dir("stage-calls");
    int calls = 0;
    const Registry registry = registry_with<CallProbe>("call_probe", calls);
    const std::string xml = std::string(R"(<?xml version="1.0"?><aircraft name="calls"><mass><total unit="kg">10</total>
      <inertia unit="kg*m2"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia></mass><components>)") +
                            components + "</components></aircraft>";
    const auto vehicle = load_vehicle(test::write_file(dir.path / "calls.xml", xml), registry);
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

TEST_CASE("RK4 stages 2-4 want what a component reads and leave the rest", "[stages]")
{
    const test::TempDir dir("stage-outputs");
    WantCounts counts;
    const Registry registry = registry_with<WantProbe>("want_probe", counts);
    const auto vehicle = load_vehicle(test::write_file(dir.path / "probe.xml", aircraft), registry);
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position = {0.6, -1.2, 1500.0};
    ic.vel_ned = Vec3(55.0, 3.0, 1.0);
    ic.rates_bas = Vec3(0.1, 0.05, -0.02);
    sim.reset(ic);
    counts = {};
    for (int i = 0; i < 10; ++i)
        REQUIRE(sim.step());
    CHECK(counts.read_unwanted == 0);
    CHECK(counts.unread_wanted == 0); // not even by the evaluation that ends each step
    CHECK(counts.unread_unwanted == 40);
    CHECK(counts.worst_alpha_error < 1e-12);

    // Reading it evaluates the state again, wanting everything, once.
    const SignalId unread = *vehicle->signals.find("aero/wing/left-beta");
    const double beta = sim.signal(unread);
    CHECK(counts.unread_wanted == 1);
    CHECK(sim.signal(unread) == beta);
    CHECK(counts.unread_wanted == 1);

    // Watched, it is wanted by the evaluation that ends each step, and then reading it costs nothing.
    sim.watch(unread);
    counts = {};
    for (int i = 0; i < 10; ++i) {
        REQUIRE(sim.step());
        sim.signal(unread);
    }
    CHECK(counts.read_unwanted == 0);
    CHECK(counts.unread_wanted == 10);
    CHECK(counts.unread_unwanted == 30); // the three later stages
}

TEST_CASE("after a step every signal is what a full evaluation of the new state gives, bit for bit", "[stages]")
{
    for (const char* script : {"scripts/c172/cruise.xml", "scripts/nasa/atmos_06.xml"}) {
        INFO(script);
        const Scenario s = load_scenario(std::filesystem::path(KESTREL_SOURCE_DIR) / script);
        Simulation sim(s.vehicle, s.environment, s.step);
        sim.reset(s.initial, s.start_time);
        for (int i = 0; i < 200; ++i)
            REQUIRE(sim.step());
        std::vector<double> stepped;
        for (SignalId id = 0; id < s.vehicle->signals.size(); ++id)
            stepped.push_back(sim.signal(id));

        Simulation fresh(s.vehicle, s.environment, s.step);
        fresh.restore(sim.snapshot());
        fresh.set_state(sim.state()); // evaluates the state again from scratch
        int differ = 0;
        for (SignalId id = 0; id < s.vehicle->signals.size(); ++id) {
            const double v = fresh.signal(id);
            if (std::memcmp(&v, &stepped[id], sizeof v) != 0) {
                UNSCOPED_INFO(s.vehicle->signals.info(id).name << ": " << stepped[id] << " after the step, " << v
                                                               << " evaluated afresh");
                ++differ;
            }
        }
        CHECK(differ == 0);
    }
}
