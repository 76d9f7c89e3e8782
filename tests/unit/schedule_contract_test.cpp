// The schedule is derived from what components declare, never promised by them: these tests hold it
// to that. Every bundled script flown with the derived schedule writes what it writes with every
// component evaluated at every stage and every step cache filled afresh (Schedule::unscheduled), byte
// for byte; and a component that needs the flight is never taken for constant over a step.
#include <catch2/catch.hpp>

#include "components/registry.h"
#include "model/vehicle.h"
#include "script/runner.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "test_kit.h"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace kestrel;
namespace fs = std::filesystem;

namespace {


// Each output file of `script` flown with `schedule`, by file name.
std::vector<std::pair<std::string, std::string>> fly(const fs::path& script, Schedule schedule, const fs::path& out)
{
    const Scenario scenario = load_scenario(script);
    Simulation sim(scenario.vehicle, scenario.environment, scenario.step, schedule);
    const RunResult result = run_scenario(scenario, sim, out, nullptr);
    REQUIRE(result.ok);
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto& f : result.outputs)
        files.emplace_back(f.filename().string(), test::read_file(f));
    return files;
}

// A signal map that echoes an input: constant over a step when what it reads is.
class Echo final : public SignalMap {
public:
    Echo(const XmlNode& node, BuildContext& ctx) : SignalMap("echo", node.attribute("name").value_or("echo"))
    {
        in_ = ctx.read_signal(node, node.required_attribute("of"));
        out_ = ctx.add_output(node, "test/" + name(), ctx.info(in_).dim, "the input, echoed");
    }
    void evaluate_signals(double* signals, const double*, TableHint*) const override { signals[out_] = signals[in_]; }

private:
    SignalId in_ = 0, out_ = 0;
};

// Needs the flight, but reads only an input: it is still evaluated at every stage.
class FlightReader final : public Component {
public:
    FlightReader(const XmlNode& node, BuildContext& ctx) : Component("flight_reader", "reader", Loads::none)
    {
        in_ = ctx.read_signal(node, "test/u");
        out_ = ctx.add_output(node, "test/reader", dim::velocity, "w plus the input");
    }
    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment&) const override
    {
        io.signals[out_] = flight.vel_bas.z() + io.signals[in_];
    }

private:
    SignalId in_ = 0, out_ = 0;
};

} // namespace

TEST_CASE("every bundled script writes the same bytes with the derived schedule as with none", "[schedule]")
{
    const fs::path root = KESTREL_SOURCE_DIR;
    for (const char* script : {"c172/takeoff", "c172/climb", "c172/cruise", "c172/stall_flaps_up", "c172/stall_flaps_full",
                               "c172/glide", "c172/landing", "nasa/atmos_01", "nasa/atmos_02", "nasa/atmos_03",
                               "nasa/atmos_04", "nasa/atmos_05", "nasa/atmos_06"}) {
        INFO(script);
        const test::TempDir dir("schedule");
        const fs::path path = root / "scripts" / (std::string(script) + ".xml");
        const auto derived = fly(path, Schedule::derived, dir.path / "derived");
        const auto unscheduled = fly(path, Schedule::unscheduled, dir.path / "unscheduled");
        REQUIRE(!derived.empty());
        REQUIRE(derived.size() == unscheduled.size());
        for (std::size_t i = 0; i < derived.size(); ++i) {
            INFO(derived[i].first);
            CHECK(derived[i].second == unscheduled[i].second);
        }
    }
}

TEST_CASE("a component that needs the flight is never constant over a step, whatever it reads", "[schedule]")
{
    Registry registry = test::builtin_registry();
    registry.add("echo", [](const XmlNode& n, BuildContext& c) -> std::unique_ptr<Component> {
        return std::make_unique<Echo>(n, c);
    }, "test");
    registry.add("flight_reader", [](const XmlNode& n, BuildContext& c) -> std::unique_ptr<Component> {
        return std::make_unique<FlightReader>(n, c);
    }, "test");
    const auto vehicle = test::load_text(test::aircraft_xml({.name = "needs",
                                                            .inputs = R"(<signal name="test/u" unit="m/s"/>)",
                                                            .components = R"(
    <echo name="of-input" of="test/u"/>
    <flight_reader/>
    <echo name="of-reader" of="test/reader"/>
    <echo name="of-w" of="velocity/w"/>
    <echo name="of-time" of="time"/>)"}),
                                         registry);
    REQUIRE(vehicle->layout.size() == 5);
    CHECK(vehicle->layout[0].step_constant);  // an input alone
    CHECK(!vehicle->layout[1].step_constant); // needs the flight
    CHECK(!vehicle->layout[2].step_constant); // fed by one that does
    CHECK(!vehicle->layout[3].step_constant); // a flight quantity, read as a signal
    CHECK(!vehicle->layout[4].step_constant); // the stage's time
}
