// Save and restore: a run resumed from a checkpoint writes, byte for byte, the output of the run that
// was never interrupted; the embedding API's snapshots do the same for a bare simulation; and a
// checkpoint that is not this run's, or is damaged, is refused with its file, line and record.
#include <catch2/catch.hpp>

#include "io/record_io.h"
#include "script/checkpoint.h"
#include "script/runner.h"
#include "test_kit.h"
#include "xml/error.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace kestrel;
using kestrel::test::TempDir;
namespace fs = std::filesystem;

namespace {


// Flies `script` straight through and again saved at `t_save` and resumed; returns both outputs.
std::pair<std::string, std::string> straight_and_resumed(const fs::path& script, double t_save, const std::string& csv)
{
    TempDir dir("checkpoint");
    const Scenario s = load_scenario(script);
    const RunResult whole = run_scenario(s, dir.path / "whole", nullptr);
    REQUIRE(whole.ok);

    RunOptions save;
    save.save_at = t_save;
    save.save_file = dir.path / "save.kcp";
    const RunResult saving = run_scenario(s, dir.path / "saving", nullptr, save);
    REQUIRE(saving.ok);
    REQUIRE(saving.checkpoint == save.save_file);
    // Taking a checkpoint changes nothing in the run that takes it.
    CHECK(test::read_file(dir.path / "saving" / csv) == test::read_file(dir.path / "whole" / csv));

    const Scenario again = load_scenario(checkpoint_script(save.save_file));
    Simulation sim(again.vehicle, again.environment, again.step);
    const Checkpoint c = read_checkpoint(save.save_file, again, sim);
    CHECK(c.time == Approx(t_save).margin(again.step));
    RunOptions resume;
    resume.resume = &c;
    const RunResult resumed = run_scenario(again, sim, dir.path / "resumed", nullptr, resume);
    REQUIRE(resumed.ok);
    CHECK(resumed.steps == whole.steps);
    return {test::read_file(dir.path / "whole" / csv), test::read_file(dir.path / "resumed" / csv)};
}

const fs::path source = KESTREL_SOURCE_DIR;

} // namespace

TEST_CASE("a resumed C172 run is bit-identical to the uninterrupted one: gear, engine, fuel, autopilot", "[checkpoint]")
{
    struct Case {
        const char* script;
        double t_save;
    };
    // The takeoff saves mid-roll (tyre deflection states), the landing in the flare, the cruise on the
    // autopilot (discrete PID states), the stall with a ramp running.
    for (const Case c : {Case{"takeoff", 12.345}, Case{"landing", 30.0}, Case{"cruise", 61.0}, Case{"stall_flaps_up", 20.0}}) {
        INFO(c.script);
        const auto [whole, resumed] =
            straight_and_resumed(source / "scripts/c172" / (std::string(c.script) + ".xml"), c.t_save,
                                 "c172_" + std::string(c.script) + ".csv");
        CHECK(whole.size() > 100);
        CHECK(resumed == whole);
    }
}

TEST_CASE("a resumed NASA brick run is bit-identical to the uninterrupted one", "[checkpoint]")
{
    const auto [whole, resumed] = straight_and_resumed(source / "scripts/nasa/atmos_03.xml", 7.77, "atmos_03.csv");
    CHECK(resumed == whole);
}

TEST_CASE("a checkpoint holds the runner's progress: variables, pending delays, ramps, noise", "[checkpoint]")
{
    TempDir dir("checkpoint-progress");
    dir.write("aircraft.xml",
              test::aircraft_xml(
                  {.name = "noisy",
                   .inputs = R"(<signal name="test/u" unit=""/><signal name="test/v" unit=""/>)",
                   .components = R"(<sensor name="probe"><input>test/u</input><noise seed="3">0.1</noise></sensor>)"}));
    const auto script = dir.write("script.xml", R"x(<?xml version="1.0"?>
<script name="progress">
  <aircraft file="aircraft.xml"/>
  <planet model="sphere" gravity="central" rotating="false"><gravitational_parameter unit="m3/s2">0</gravitational_parameter></planet>
  <initial><height unit="m">1000</height></initial>
  <random seed="11"/>
  <variable name="phase" value="0"/>
  <run step="0.01 s" end="3 s"/>
  <event time="0.5 s"><ramp signal="test/u" to="2" duration="1.5 s"/><set signal="phase" value="1"/></event>
  <event when="fcs/probe > 0.3" delay="0.8 s"><approach signal="test/v" to="5" time_constant="0.4 s"/></event>
  <event when="phase > 0 and time > 2.2 s"><increment signal="test/u" by="0.25"/></event>
  <output file="out.csv">
    <column signal="time" header="t"/><column signal="fcs/probe" header="y"/>
    <column signal="test/u" header="u"/><column signal="test/v" header="v"/>
  </output>
</script>
)x");
    for (double t : {0.0, 0.9, 1.0, 1.234, 2.2, 3.0}) {
        INFO("saved at t = " << t);
        const auto [whole, resumed] = straight_and_resumed(script, t, "out.csv");
        CHECK(resumed == whole);
    }
}

TEST_CASE("a run resumed after a <trim> action, which restarts the simulation's clock, is bit-identical", "[checkpoint]")
{
    TempDir dir("checkpoint-trim");
    const auto script = dir.write("script.xml", R"x(<?xml version="1.0"?>
<script name="trim in flight">
  <aircraft file=")x" + (source / "aircraft/c172/c172.xml").string() + R"x("/>
  <initial>
    <height unit="ft">3000</height><true_airspeed unit="kt">100</true_airspeed>
    <state name="propulsion/crankshaft/speed" unit="rpm">2300</state>
  </initial>
  <run step="0.01 s" end="8 s"/>
  <event time="0 s"><set signal="controls/throttle" value="0.6"/></event>
  <event time="2 s">
    <trim mode="level" airspeed="100 kt">
      <control signal="controls/elevator" min="-1" max="1"/><control signal="controls/throttle" min="0" max="1"/>
    </trim>
  </event>
  <event time="3 s"><ramp signal="controls/elevator" to="-0.1" duration="2 s"/></event>
  <output file="out.csv" rate="10 Hz">
    <column signal="time" header="t"/><column signal="velocity/climb-rate" header="vs"/>
    <column signal="controls/elevator" header="de"/>
  </output>
</script>
)x");
    for (double t : {1.5, 2.0, 4.25}) {
        INFO("saved at t = " << t);
        const auto [whole, resumed] = straight_and_resumed(script, t, "out.csv");
        CHECK(resumed == whole);
    }
}

TEST_CASE("the embedding API restores a simulation's snapshot and repeats its steps bit for bit", "[checkpoint]")
{
    const Scenario s = load_scenario(source / "scripts/c172/takeoff.xml");
    Simulation sim(s.vehicle, s.environment, s.step);
    sim.reset(s.initial, s.start_time);
    sim.set_input(s.vehicle->signals.find("controls/throttle").value(), 1.0);
    for (int i = 0; i < 300; ++i)
        REQUIRE(sim.step());
    const SimulationSnapshot snap = sim.snapshot();
    for (int i = 0; i < 500; ++i)
        REQUIRE(sim.step());
    const std::vector<double> first = sim.state();

    // Through the text form as well: the records are exact.
    std::stringstream text;
    RecordWriter out(text);
    write_snapshot(out, snap);
    RecordReader in(text, "memory");
    Simulation other(s.vehicle, s.environment, s.step);
    other.restore(read_snapshot(in, other.snapshot()));
    for (int i = 0; i < 500; ++i)
        REQUIRE(other.step());
    CHECK(other.state() == first);
    CHECK(other.time() == sim.time());

    sim.restore(snap);
    for (int i = 0; i < 500; ++i)
        REQUIRE(sim.step());
    CHECK(sim.state() == first);

    Simulation sphere(load_scenario(source / "scripts/nasa/atmos_06.xml").vehicle, s.environment, s.step);
    CHECK_THROWS_WITH(sphere.restore(snap), Catch::Contains("restore: the snapshot has 22 states, this vehicle 13"));
}

TEST_CASE("a checkpoint of another script, or a damaged one, is refused with file, line and record", "[checkpoint]")
{
    TempDir dir("checkpoint-bad");
    const Scenario s = load_scenario(source / "scripts/nasa/atmos_01.xml");
    RunOptions save;
    save.save_at = 1.0;
    save.save_file = dir.path / "save.kcp";
    REQUIRE(run_scenario(s, dir.path / "out", nullptr, save).ok);
    const std::string good = test::read_file(save.save_file);

    const auto refused = [&](const std::string& text, const std::string& expected, const fs::path& script) {
        const auto file = dir.write("bad.kcp", text);
        const Scenario target = load_scenario(script);
        Simulation sim(target.vehicle, target.environment, target.step);
        try {
            read_checkpoint(file, target, sim);
            FAIL("accepted: " << expected);
        } catch (const LoadError& e) {
            CHECK_THAT(e.what(), Catch::StartsWith(file.string() + ":"));
            CHECK_THAT(e.what(), Catch::Contains(expected));
        }
    };
    const fs::path same = source / "scripts/nasa/atmos_01.xml";
    refused(good, "saved from a different script or aircraft", source / "scripts/nasa/atmos_02.xml");
    refused(good.substr(0, good.rfind('\n', good.size() / 2) + 1), "truncated checkpoint", same);
    refused("kestrel-checkpoint 1 7\n", "format version 7", same);
    refused("something else\n", "expected the record 'kestrel-checkpoint'", same);
    std::string corrupt = good;
    const auto at = corrupt.find("sim.x 13 ") + 9;
    corrupt.replace(at, 1, "z");
    refused(corrupt, "sim.x: the record's checksum does not match its content: the checkpoint is damaged", same);
    std::string wrong_size = good;
    wrong_size.replace(wrong_size.find("sim.x 13"), 8, "sim.x 12");
    refused(wrong_size, "sim.x: the record's checksum does not match its content", same);

    // Through the command line: exit 1 and the located message, no output written.
    const auto file = dir.write("bad.kcp", good.substr(0, 200));
    const std::string cmd = std::string("\"") + KESTREL_CLI + "\" run --resume \"" + file.string() + "\" --out \"" +
                            (dir.path / "cli").string() + "\" 2>\"" + (dir.path / "err.txt").string() + "\"";
    CHECK(WEXITSTATUS(std::system(cmd.c_str())) == 1);
    CHECK_THAT(test::read_file(dir.path / "err.txt"), Catch::Contains(file.string() + ":"));
    CHECK(!fs::exists(dir.path / "cli"));
}
