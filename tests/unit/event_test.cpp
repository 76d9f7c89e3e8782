// The script language: conditions with units, once and repeating events, delays, approach,
// increment, notify and <end when>.
#include "io/csv_read.h"
#include "script/event_reader.h"
#include "script/runner.h"
#include "reference_data.h"
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace kestrel;
using kestrel::test::TempDir;

namespace {

const std::string body_xml =
    test::aircraft_xml({.name = "event test body", .inputs = R"(    <signal name="test/u" unit=""/>
    <signal name="test/count" unit=""/>
    <signal name="test/speed" unit="m/s"/>)"});

// A script around `body` (events and the like), writing test/u, test/count and test/speed every step.
std::string script(const std::string& body, const std::string& end = "3 s")
{
    return R"x(<?xml version="1.0"?>
<script name="event test">
  <aircraft file="aircraft.xml"/>
  <planet model="sphere" gravity="central" rotating="false"><gravitational_parameter unit="m3/s2">0</gravitational_parameter></planet>
  <initial><height unit="m">1000</height></initial>
  <run step="0.01 s" end=")x" + end + R"x("/>
)x" + body + R"x(
  <output file="out.csv">
    <column signal="time" header="t"/>
    <column signal="test/u" header="u"/>
    <column signal="test/count" header="count"/>
    <column signal="test/speed" unit="kt" header="speed_kt"/>
  </output>
</script>
)x";
}

struct Flown {
    CsvTable table;
    std::string log;
    RunResult result;
    double at(const char* column, double t) const
    {
        const auto& time = table.columns[0];
        const auto& col = table.columns[*table.find(column)];
        for (std::size_t i = 0; i < time.size(); ++i)
            if (std::abs(time[i] - t) < 1e-9)
                return col[i];
        FAIL("no row at t = " << t);
        return 0.0;
    }
};

Flown fly(const std::string& body, const std::string& end = "3 s")
{
    TempDir dir("events");
    dir.write("aircraft.xml", body_xml);
    const auto path = dir.write("script.xml", script(body, end));
    const Scenario s = load_scenario(path);
    std::ostringstream log;
    Flown f;
    f.result = run_scenario(s, dir.path / "out", &log);
    f.log = log.str();
    f.table = read_csv(dir.path / "out" / "out.csv");
    return f;
}

std::string load_error(const std::string& body)
{
    TempDir dir("events-bad");
    dir.write("aircraft.xml", body_xml);
    const auto path = dir.write("script.xml", script(body));
    try {
        load_scenario(path);
    } catch (const LoadError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("a once-only event fires the first time its condition holds, a repeating one at every rise", "[events]")
{
    const auto f = fly(R"x(
  <event time="0.5 s"><set signal="test/u" value="1"/></event>
  <event time="1.0 s"><set signal="test/u" value="0"/></event>
  <event time="1.5 s"><set signal="test/u" value="1"/></event>
  <event name="each rise" when="test/u > 0.5" repeat="true"><increment signal="test/count" by="1"/></event>
  <event name="first rise" when="test/u > 0.5"><increment signal="test/count" by="100"/></event>)x");
    REQUIRE(f.result.ok);
    CHECK(f.at("count", 0.49) == 0.0);
    CHECK(f.at("count", 0.5) == 101.0);
    CHECK(f.at("count", 1.2) == 101.0);
    CHECK(f.at("count", 1.5) == 102.0);
    CHECK(f.at("count", 3.0) == 102.0);
    CHECK(f.log.find("event 'each rise' (test/u > 0.5)") != std::string::npos);
}

TEST_CASE("conditions join comparisons with and, or, not and parentheses, with units", "[events]")
{
    const auto f = fly(R"x(
  <event time="0 s"><ramp signal="test/speed" to="100 kt" duration="2 s"/></event>
  <event when="test/speed >= 50 kt and not (time &lt; 1.5 s or test/u > 0)"><set signal="test/u" value="7"/></event>)x");
    REQUIRE(f.result.ok);
    // The speed passes 50 kt at 1 s, but the time clause holds the event until 1.5 s.
    CHECK(f.at("u", 1.49) == 0.0);
    CHECK(f.at("u", 1.5) == 7.0);
    CHECK(f.at("speed_kt", 1.0) == Approx(50.0).epsilon(1e-12));
}

TEST_CASE("a delay holds an event's actions for the stated time after the trigger", "[events]")
{
    const auto f = fly(R"x(<event when="time >= 1 s" delay="0.5 s"><set signal="test/u" value="3"/></event>)x");
    CHECK(f.at("u", 1.49) == 0.0);
    CHECK(f.at("u", 1.5) == 3.0);
}

TEST_CASE("an approach closes the gap by e^(-t/tau), an increment adds, a set replaces a running approach", "[events]")
{
    const auto f = fly(R"x(
  <event time="0 s"><approach signal="test/u" to="2" time_constant="0.5 s"/></event>
  <event time="2 s"><set signal="test/u" value="-1"/></event>
  <event time="2.5 s"><increment signal="test/u" by="0.25"/></event>)x");
    for (double t : {0.1, 0.5, 1.0, 1.99})
        CHECK(f.at("u", t) == Approx(2.0 * (1.0 - std::exp(-t / 0.5))).epsilon(1e-12));
    CHECK(f.at("u", 2.2) == -1.0);
    CHECK(f.at("u", 3.0) == -0.75);
}

TEST_CASE("end when stops the run successfully, with the last row at that time", "[events]")
{
    const auto f = fly(R"x(
  <variable name="phase" value="0"/>
  <event time="1 s"><set signal="phase" value="2"/><notify message="phase two"><signal name="test/u"/></notify></event>
  <end when="phase >= 2 and time >= 1.25 s"/>)x");
    REQUIRE(f.result.ok);
    CHECK(f.table.columns[0].back() == Approx(1.25).epsilon(1e-12));
    CHECK(f.log.find("phase two  test/u = 0") != std::string::npos);
    CHECK(f.log.find("end (phase >= 2 and time >= 1.25 s)") != std::string::npos);
}

TEST_CASE("bad conditions and actions are located load errors", "[events]")
{
    CHECK_THAT(load_error(R"x(<event when="test/speed > 3 ft"><set signal="test/u" value="1"/></event>)x"),
               Catch::Contains("cannot compare velocity with length"));
    CHECK_THAT(load_error(R"x(<event when="test/speed > 3"><set signal="test/u" value="1"/></event>)x"),
               Catch::Contains("write the constant with a unit"));
    CHECK_THAT(load_error(R"x(<event when="test/sped > 3 kt"><set signal="test/u" value="1"/></event>)x"),
               Catch::Contains("unknown signal 'test/sped'"));
    CHECK_THAT(load_error(R"x(<event when="(test/u > 1"><set signal="test/u" value="1"/></event>)x"),
               Catch::Contains("missing ')'"));
    CHECK_THAT(load_error(R"x(<event when="test/u"><set signal="test/u" value="1"/></event>)x"),
               Catch::Contains("expected a comparison"));
    CHECK_THAT(load_error(R"x(<event time="1 s" when="test/u > 1"><set signal="test/u" value="1"/></event>)x"),
               Catch::Contains("either time"));
    CHECK_THAT(load_error(R"x(<event when="test/u > 1"><set signal="nosuch" value="1"/></event>)x"),
               Catch::Contains("neither a signal"));
    CHECK_THAT(load_error(R"x(<event when="test/u > 1"><approach signal="test/u" to="1" time_constant="0 s"/></event>)x"),
               Catch::Contains("time_constant must be positive"));
    CHECK_THAT(load_error(R"x(<variable name="a/b"/>)x"), Catch::Contains("may not contain '/'"));
    CHECK_THAT(load_error(R"x(<event when="test/u > 1"><set signal="position/height" value="1 m"/></event>)x"),
               Catch::Contains("cannot be set"));
}

TEST_CASE("a <trim> action trims from where the aircraft is and the run goes on from the trimmed state", "[events]")
{
    TempDir dir("events-trim");
    const auto path = dir.write("script.xml", std::string(R"x(<?xml version="1.0"?>
<script name="trim in flight">
  <aircraft file=")x") + (test::source_dir() / "aircraft/c172/c172.xml").string() +
                                                  R"x("/>
  <initial>
    <height unit="ft">3000</height><true_airspeed unit="kt">100</true_airspeed>
    <attitude unit="deg"><yaw>90</yaw></attitude>
    <state name="propulsion/crankshaft/speed" unit="rpm">2300</state>
  </initial>
  <run step="0.01 s" end="20 s"/>
  <event time="0 s"><set signal="controls/throttle" value="0.6"/><set signal="autopilot/wing-leveler" value="1"/></event>
  <event time="5 s">
    <trim mode="level" airspeed="100 kt">
      <control signal="controls/elevator" min="-1" max="1"/><control signal="controls/throttle" min="0" max="1"/>
    </trim>
  </event>
  <output file="out.csv" rate="10 Hz">
    <column signal="time" header="t"/><column signal="velocity/climb-rate" unit="ft/min" header="vs"/>
    <column signal="velocity/true-airspeed" unit="kt" header="tas"/><column signal="autopilot/wing-leveler" header="wl"/>
  </output>
</script>
)x");
    const Scenario s = load_scenario(path);
    std::ostringstream log;
    const RunResult r = run_scenario(s, dir.path / "out", &log);
    REQUIRE(r.ok);
    const CsvTable table = read_csv(dir.path / "out" / "out.csv");
    Flown f{table, log.str(), r};
    CHECK(f.log.find("t = 5 s: trim (level): converged") != std::string::npos);
    // Untrimmed before, trimmed after: level at 100 kt, with the wing leveler still engaged.
    CHECK(std::abs(f.at("vs", 4.0)) > 50.0);
    CHECK(std::abs(f.at("vs", 5.0)) < 1.0);
    CHECK(f.at("tas", 5.0) == Approx(100.0).margin(0.01));
    CHECK(f.at("wl", 10.0) == 1.0);
    CHECK(std::abs(f.at("vs", 20.0)) < 30.0);
}

TEST_CASE("the script's random seed sets every noise source: the same seed repeats a run bit for bit", "[events]")
{
    TempDir dir("events-seed");
    dir.write("aircraft.xml",
              test::aircraft_xml(
                  {.name = "noisy",
                   .inputs = R"(<signal name="test/u" unit=""/>)",
                   .components = R"(<sensor name="probe"><input>test/u</input><noise seed="3">0.1</noise></sensor>)"}));
    auto run = [&](const char* seed) {
        const auto path = dir.write("script.xml", std::string(R"x(<?xml version="1.0"?>
<script name="seeded">
  <aircraft file="aircraft.xml"/>
  <planet model="sphere" gravity="central" rotating="false"><gravitational_parameter unit="m3/s2">0</gravitational_parameter></planet>
  <initial><height unit="m">1000</height></initial>
  <random seed=")x") + seed + R"x("/>
  <run step="0.01 s" end="1 s"/>
  <output file="out.csv"><column signal="time" header="t"/><column signal="fcs/probe" header="y"/></output>
</script>
)x");
        const RunResult r = run_scenario(load_scenario(path), dir.path / "out", nullptr);
        REQUIRE(r.ok);
        return read_csv(dir.path / "out" / "out.csv").columns[1];
    };
    const auto a = run("42"), b = run("42"), c = run("43");
    CHECK(a == b);
    CHECK(a != c);
    CHECK(a.back() != 0.0);
}

TEST_CASE("a set from a signal or variable copies its value when the event fires", "[events]")
{
    const auto f = fly(R"x(
  <event time="0.5 s"><increment signal="test/count" by="3"/></event>
  <event time="1.0 s"><set signal="test/u" from="test/count"/></event>
  <event time="1.5 s"><increment signal="test/count" by="4"/></event>)x");
    REQUIRE(f.result.ok);
    CHECK(f.at("u", 0.99) == 0.0);
    CHECK(f.at("u", 1.0) == 3.0);
    CHECK(f.at("u", 2.0) == 3.0); // a copy, not a link
    CHECK(f.at("count", 2.0) == 7.0);
    CHECK_THAT(load_error(R"x(<event time="1 s"><set signal="test/u" from="time"/></event>)x"),
               Catch::Contains("from=\"time\" is time") && Catch::Contains("but 'test/u' is"));
    CHECK_THAT(load_error(R"x(<event time="1 s"><set signal="test/u" from="test/count" value="1"/></event>)x"),
               Catch::Contains("a <set> takes a value or a signal to copy (from), not both"));
    CHECK_THAT(load_error(R"x(<event time="1 s"><set signal="test/u" from="test/cont"/></event>)x"),
               Catch::Contains("test/cont"));
}
