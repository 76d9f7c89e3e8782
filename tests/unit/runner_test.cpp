// The script runner: events fire at their times, ramps are linear and end on their target, outputs
// are written at their rates, and only a finished run leaves NAME.csv (a failed one NAME.partial.csv).
#include <catch2/catch.hpp>

#include "io/csv_read.h"
#include "script/runner.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "test_kit.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

using namespace kestrel;
namespace fs = std::filesystem;

namespace {

using kestrel::test::TempDir;

// A 10 kg ball with one input, test/x, which scales its drag coefficient.
const std::string ball_xml = test::aircraft_xml({.name = "runner test ball",
                                                 .inputs = R"(<signal name="test/x" unit="" initial="0"/>)",
                                                 .components = R"(    <aerodynamics name="ball">
      <reference_area unit="m2">0.1</reference_area>
      <drag><constant>0.2</constant><derivative of="test/x">10</derivative></drag>
    </aerodynamics>)"});

const char* const outputs_xml = R"(
  <output file="slow.csv" rate="10 Hz">
    <column signal="time" unit="s" header="t"/>
    <column signal="test/x" header="x"/>
  </output>
  <output file="fast.csv">
    <column signal="time" unit="s" header="t"/>
    <column signal="test/x" header="x"/>
    <column signal="position/height" unit="m" header="h"/>
  </output>
)";

std::string script_xml(const std::string& events, const std::string& end = "4 s")
{
    return std::string(R"(<?xml version="1.0"?>
<script name="runner test">
  <aircraft file="ball.xml"/>
  <initial><height unit="m">1000</height></initial>
  <run step="0.01 s" end=")") +
           end + "\"/>\n" + events + outputs_xml + "</script>\n";
}

// Events on test/x: a set at 1.23 s (off the 10 Hz grid), at 2 s a set to 0.5 and a ramp from there to 1
// over 1 s, at 3.5 s a ramp toward 0 over 2 s that a set to 0.7 at 3.8 s cuts short.
const char* const events_xml = R"(
  <event time="1.23 s" name="first"><set signal="test/x" value="0.25"/></event>
  <event time="2 s" name="ramp up"><set signal="test/x" value="0.5"/><ramp signal="test/x" to="1" duration="1 s"/></event>
  <event time="3.5 s" name="ramp down"><ramp signal="test/x" to="0" duration="2 s"/></event>
  <event time="3.8 s" name="override"><set signal="test/x" value="0.7"/></event>
)";

struct Run {
    RunResult result;
    fs::path out;
};

Run run_in(const TempDir& dir, const std::string& script_text, const std::string& out = "out")
{
    dir.write("ball.xml", ball_xml);
    const Scenario s = load_scenario(dir.write("script.xml", script_text));
    Simulation sim(s.vehicle, s.environment, s.step);
    return {run_scenario(s, sim, dir.path / out, nullptr), dir.path / out};
}

const std::vector<double>& column(const CsvTable& t, const char* name)
{
    const auto c = t.find(name);
    REQUIRE(c);
    return t.columns[*c];
}

} // namespace

TEST_CASE("a timed set takes effect in the output row of exactly its time and holds after it", "[runner][events]")
{
    TempDir dir("set");
    const Run run = run_in(dir, script_xml(events_xml));
    REQUIRE(run.result.ok);
    const CsvTable fast = read_csv((run.out / "fast.csv").string());
    const auto& t = column(fast, "t");
    const auto& x = column(fast, "x");
    REQUIRE(fast.rows() == 401); // 0, 0.01, ..., 4.00
    for (std::size_t i = 0; i < fast.rows(); ++i)
        REQUIRE(t[i] == Approx(0.01 * static_cast<double>(i)).margin(1e-12));
    for (std::size_t i = 0; i < 123; ++i)
        REQUIRE(x[i] == 0.0);
    for (std::size_t i = 123; i < 200; ++i)
        REQUIRE(x[i] == 0.25);
    // The set to 0.7 at 3.8 s replaces the ramp toward 0 still running, and the value holds to the end.
    CHECK(x[379] < x[350]);
    for (std::size_t i = 380; i < fast.rows(); ++i)
        REQUIRE(x[i] == 0.7);
}

TEST_CASE("a ramp starts from the value at its start, is linear in time and reaches its target at start + duration",
          "[runner][events]")
{
    TempDir dir("ramp");
    const Run run = run_in(dir, script_xml(events_xml));
    REQUIRE(run.result.ok);
    const CsvTable fast = read_csv((run.out / "fast.csv").string());
    const auto& t = column(fast, "t");
    const auto& x = column(fast, "x");
    // 2 s: the set to 0.5 comes first, so the ramp runs 0.5 -> 1 over 2..3 s.
    for (std::size_t i = 200; i <= 300; ++i)
        REQUIRE(x[i] == Approx(0.5 + 0.5 * (t[i] - 2.0)).margin(1e-12));
    CHECK(x[200] == Approx(0.5).margin(1e-15));
    CHECK(x[300] == Approx(1.0).margin(1e-12));
    for (std::size_t i = 301; i < 350; ++i)
        REQUIRE(x[i] == 1.0); // held at the target once the ramp is over
    // 3.5 s: from 1 toward 0 over 2 s, cut at 3.8 s.
    for (std::size_t i = 350; i < 380; ++i)
        REQUIRE(x[i] == Approx(1.0 - 0.5 * (t[i] - 3.5)).margin(1e-12));
    // The input drives the dynamics: with the drag coefficient 0.2 + 10 x raised, the ball falls less far.
    TempDir calm("no-events");
    const Run plain = run_in(calm, script_xml(""));
    REQUIRE(plain.result.ok);
    const double h_events = column(fast, "h").back();
    const double h_plain = column(read_csv((plain.out / "fast.csv").string()), "h").back();
    INFO("end height " << h_events << " m with the events, " << h_plain << " m without");
    CHECK(h_events > h_plain + 1.0);
}

TEST_CASE("an output at rate 10 Hz with a step of 0.01 s writes the rows 0, 0.1, ..., end, the same values as every "
          "step",
          "[runner][outputs]")
{
    TempDir dir("rate");
    const Run run = run_in(dir, script_xml(events_xml));
    REQUIRE(run.result.ok);
    const CsvTable slow = read_csv((run.out / "slow.csv").string());
    const CsvTable fast = read_csv((run.out / "fast.csv").string());
    CHECK(slow.header == std::vector<std::string>{"t", "x"});
    REQUIRE(slow.rows() == 41);
    const auto& ts = column(slow, "t");
    const auto& xs = column(slow, "x");
    const auto& tf = column(fast, "t");
    const auto& xf = column(fast, "x");
    for (std::size_t i = 0; i < slow.rows(); ++i) {
        REQUIRE(ts[i] == Approx(0.1 * static_cast<double>(i)).margin(1e-12));
        REQUIRE(ts[i] == tf[10 * i]);
        REQUIRE(xs[i] == xf[10 * i]);
    }
    // The last row is the end time even when it is off the output grid.
    TempDir odd("odd-end");
    const Run run2 = run_in(odd, script_xml(events_xml, "4.05 s"));
    REQUIRE(run2.result.ok);
    const CsvTable slow2 = read_csv((run2.out / "slow.csv").string());
    REQUIRE(slow2.rows() == 42);
    CHECK(column(slow2, "t").back() == Approx(4.05).margin(1e-12));
    CHECK(column(slow2, "t")[40] == Approx(4.0).margin(1e-12));
}

TEST_CASE("a finished run leaves NAME.csv and no NAME.partial.csv", "[runner][outputs]")
{
    TempDir dir("files");
    const Run run = run_in(dir, script_xml(events_xml));
    REQUIRE(run.result.ok);
    CHECK(run.result.failure.empty());
    CHECK(run.result.steps == 400);
    CHECK(run.result.simulated_time == Approx(4.0).margin(1e-12));
    for (const char* name : {"slow", "fast"}) {
        CHECK(fs::exists(run.out / (std::string(name) + ".csv")));
        CHECK_FALSE(fs::exists(run.out / (std::string(name) + ".partial.csv")));
    }
    REQUIRE(run.result.outputs.size() == 2);
    CHECK(run.result.outputs[0] == run.out / "slow.csv");
    CHECK(run.result.outputs[1] == run.out / "fast.csv");
}

TEST_CASE("a run that goes non-finite stops at that step, keeps only NAME.partial.csv and removes an older NAME.csv",
          "[runner][outputs]")
{
    TempDir dir("fail");
    // A finished run first, so that complete files exist in the output folder.
    REQUIRE(run_in(dir, script_xml(events_xml)).result.ok);
    REQUIRE(fs::exists(dir.path / "out" / "fast.csv"));

    // x = 1e308 makes the drag coefficient infinite at 0.5 s.
    const Run run = run_in(dir, script_xml(R"(
  <event time="0.5 s" name="blow up"><set signal="test/x" value="1e308"/></event>
)"));
    CHECK_FALSE(run.result.ok);
    INFO("failure: " << run.result.failure);
    CHECK(run.result.failure.find("non-finite") != std::string::npos);
    CHECK(run.result.steps == 50);
    CHECK(run.result.simulated_time == Approx(0.5).margin(1e-12));
    for (const char* name : {"slow", "fast"}) {
        CHECK_FALSE(fs::exists(run.out / (std::string(name) + ".csv")));
        CHECK(fs::exists(run.out / (std::string(name) + ".partial.csv")));
    }
    REQUIRE(run.result.outputs.size() == 2);
    CHECK(run.result.outputs[1] == run.out / "fast.partial.csv");
    // The partial file holds every row up to the last good state, t = 0.5 s.
    const CsvTable partial = read_csv((run.out / "fast.partial.csv").string());
    REQUIRE(partial.rows() == 51);
    CHECK(column(partial, "t").back() == Approx(0.5).margin(1e-12));
    CHECK(column(partial, "x").back() == 1e308);
    CHECK(std::isfinite(column(partial, "h").back()));
}
