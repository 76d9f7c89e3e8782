// The aircraft's <limits> as crash detection: structure points touching the ground, overspeed and
// over-g, reported as signals and acted on by the runner as the script's <limits action> says; and the
// load factor they are checked against.
#include <catch2/catch.hpp>

#include "script/runner.h"
#include "model/limits.h"
#include "test_kit.h"
#include "xml/error.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

using namespace kestrel;
using kestrel::test::TempDir;
namespace fs = std::filesystem;

namespace {

const fs::path c172 = fs::path(KESTREL_SOURCE_DIR) / "aircraft/c172/c172.xml";
constexpr double deg = std::numbers::pi / 180.0;

// A C172 script: `initial` and `rest` go inside <script>; one output of time and the limit signals.
std::string c172_script(const std::string& initial, const std::string& rest, const std::string& run = "2 s")
{
    return R"x(<?xml version="1.0"?>
<script name="limits">
  <aircraft file=")x" + c172.string() + R"x("/>
  <ground elevation="0 ft"/>
  <initial>
    <latitude unit="deg">37.6</latitude><longitude unit="deg">-122.4</longitude>
)x" + initial + R"x(
  </initial>
  <run step="0.01 s" end=")x" + run + R"x("/>
)x" + rest + R"x(
  <output file="out.csv"><column signal="time" header="t"/><column signal="limits/exceeded" header="x"/></output>
</script>
)x";
}

// Height above the ground (flat, at elevation 0) of a structure point, from the attitude signals.
double clearance(Simulation& sim, const Vec3& r_bas)
{
    const auto& c = sim.vehicle().core;
    const Mat3 ned2bas = euler_to_dcm({sim.signal(c.roll), sim.signal(c.pitch), sim.signal(c.yaw)});
    return sim.signal(c.height_agl) - (ned2bas.transpose() * r_bas).z();
}

struct CliRun {
    int status;
    std::string err;
};

CliRun cli(const fs::path& script, const fs::path& out)
{
    const auto err = out.parent_path() / "err.txt";
    const std::string cmd = std::string("\"") + KESTREL_CLI + "\" run \"" + script.string() + "\" --out \"" +
                            out.string() + "\" >/dev/null 2>\"" + err.string() + "\"";
    const int rc = std::system(cmd.c_str());
    std::ifstream in(err);
    std::ostringstream text;
    text << in.rdbuf();
    return {WEXITSTATUS(rc), text.str()};
}

} // namespace

TEST_CASE("the C172 parked on its wheels clears the ground at every structure point, by its three-view", "[limits]")
{
    TempDir dir("limits-parked");
    const auto path = dir.write(
        "s.xml", c172_script("<height unit=\"m\">1.2</height>",
                             "<trim mode=\"ground\"><set signal=\"controls/brake-left\" value=\"1\"/></trim>"));
    const Scenario s = load_scenario(path);
    Simulation sim(s.vehicle, s.environment, s.step);
    REQUIRE(run_scenario(s, sim, dir.path / "out", nullptr).ok);
    CHECK(sim.signal(s.vehicle->core.limit_any) == 0.0);
    CHECK(sim.limit_check().contact_point == -1);
    const auto& points = s.vehicle->limits.points;
    REQUIRE(points.size() == 9);
    double reach = 0.0; // what read_limits must find: the farthest point from the reference point
    for (const auto& p : points)
        reach = std::max(reach, p.r_bas.norm());
    CHECK(s.vehicle->limits.reach == reach);
    CHECK(reach > 5.0); // a wingtip
    INFO("pitch " << sim.signal(s.vehicle->core.pitch) / deg << " deg, height " << sim.signal(s.vehicle->core.height_agl));
    for (const auto& p : points) {
        INFO(p.name << " clears the ground by " << clearance(sim, p.r_bas) << " m");
        CHECK(clearance(sim, p.r_bas) > 0.2);
        if (p.name == "propeller tip") // the handbook's 11 in
            CHECK(clearance(sim, p.r_bas) == Approx(0.28).margin(0.06));
        if (p.name == "fin top") // the overall height, 2.72 m
            CHECK(clearance(sim, p.r_bas) == Approx(2.72).margin(0.08));
    }
}

TEST_CASE("a C172 set down tail first strikes its tail: the flight ends there, outputs complete, exit 4", "[limits]")
{
    TempDir dir("limits-tail");
    const std::string initial = "<height unit=\"m\">1.3</height><attitude unit=\"deg\"><pitch>16</pitch></attitude>";
    const auto end = dir.write("end.xml", c172_script(initial, ""));
    const Scenario s = load_scenario(end);
    std::ostringstream log;
    const RunResult r = run_scenario(s, dir.path / "api", &log);
    CHECK(r.ok);
    CHECK(r.limit.find("structure point 'tail' touches the ground") != std::string::npos);
    CHECK(log.str().find("t = 0 s: limit exceeded: structure point 'tail'") != std::string::npos);
    CHECK(r.steps == 0);
    CHECK(fs::exists(dir.path / "api/out.csv"));

    const CliRun ended = cli(end, dir.path / "end");
    CHECK(ended.status == 4);
    CHECK(fs::exists(dir.path / "end/out.csv"));

    const auto fail = dir.write("fail.xml", c172_script(initial, "<limits action=\"fail\"/>"));
    const CliRun failed = cli(fail, dir.path / "fail");
    CHECK(failed.status == 3);
    CHECK(failed.err.find("limit exceeded: structure point 'tail' touches the ground") != std::string::npos);
    CHECK(fs::exists(dir.path / "fail/out.partial.csv"));
    CHECK(!fs::exists(dir.path / "fail/out.csv"));

    const auto go_on = dir.write("go.xml", c172_script(initial, "<limits action=\"continue\"/>"));
    const RunResult flown = run_scenario(load_scenario(go_on), dir.path / "go", nullptr);
    CHECK(flown.ok);
    CHECK(flown.steps == 200);
    CHECK(!flown.limit.empty());
}

TEST_CASE("a C172 above its never-exceed speed is stopped by the overspeed limit", "[limits]")
{
    TempDir dir("limits-vne");
    const auto fast = dir.write(
        "s.xml", c172_script("<height unit=\"ft\">3000</height><true_airspeed unit=\"kt\">175</true_airspeed>", ""));
    const RunResult r = run_scenario(load_scenario(fast), dir.path / "out", nullptr);
    CHECK(r.limit.find("calibrated airspeed") != std::string::npos);
    CHECK(r.limit.find("above the limit of 163.0 kt") != std::string::npos);
    CHECK(r.steps == 0);

    const auto slow = dir.write(
        "t.xml", c172_script("<height unit=\"ft\">3000</height><true_airspeed unit=\"kt\">150</true_airspeed>", ""));
    CHECK(run_scenario(load_scenario(slow), dir.path / "out", nullptr).limit.empty());
}

TEST_CASE("the load factor is about 1 g in trimmed level flight and 1/cos(bank) times that in a trimmed turn", "[limits]")
{
    TempDir dir("limits-n");
    double level = 0.0;
    for (double bank : {0.0, 30.0, 45.0}) {
        const std::string trim = "<trim mode=\"" + std::string(bank == 0.0 ? "level" : "turn") +
                                 "\" airspeed=\"100 kt\"" + (bank == 0.0 ? "" : " bank=\"" + std::to_string(bank) + " deg\"") +
                                 R"x(><control signal="controls/elevator" min="-1" max="1"/>
    <control signal="controls/throttle" min="0" max="1"/><control signal="controls/aileron" min="-1" max="1"/>
    <control signal="controls/rudder" min="-1" max="1"/></trim>)x";
        const auto path = dir.write(
            "s.xml", c172_script("<height unit=\"ft\">3000</height><true_airspeed unit=\"kt\">100</true_airspeed>"
                                 "<state name=\"propulsion/crankshaft/speed\" unit=\"rpm\">2400</state>",
                                 trim, "0.01 s"));
        const Scenario s = load_scenario(path);
        Simulation sim(s.vehicle, s.environment, s.step);
        const RunResult r = run_scenario(s, sim, dir.path / "out", nullptr);
        INFO("bank " << bank << " deg: " << r.failure);
        REQUIRE(r.ok);
        const auto& c = s.vehicle->core;
        const Vec3 n(sim.signal(c.load_factor[0]), sim.signal(c.load_factor[1]), -sim.signal(c.load_factor[2]));
        CHECK(std::abs(n.y()) < 3e-3); // coordinated
        if (bank == 0.0) {
            // Level: the specific force balances apparent gravity (gravitation less the centrifugal
            // term of the rotating Earth, 0.2 % below g0 here), whatever the pitch.
            CHECK(n.norm() == Approx(0.998).epsilon(2e-3));
            CHECK(-n.z() == Approx(n.norm() * std::cos(sim.signal(c.pitch))).epsilon(1e-3));
            level = -n.z();
        } else {
            CHECK(-n.z() / level == Approx(1.0 / std::cos(bank * deg)).epsilon(6e-3));
        }
    }
}

TEST_CASE("check_limits names the deepest point and the limits broken, and nothing else", "[limits]")
{
    Limits limits;
    limits.points = {{"nose", Vec3(2.0, 0.0, 0.5)}, {"tail", Vec3(-4.0, 0.0, 0.2)}};
    limits.max_calibrated_airspeed = 80.0;
    limits.min_load_factor = -1.5;
    limits.max_load_factor = 3.8;
    const Vec3 up_bas(0.0, 0.0, -1.0); // level
    CHECK(!check_limits(limits, up_bas, 1.0, 79.0, 3.7).any());
    const LimitCheck low = check_limits(limits, up_bas, 0.3, 79.0, 1.0);
    CHECK(low.contact_point == 0);
    CHECK(low.contact_depth == Approx(0.2));
    CHECK(describe(limits, low) == "structure point 'nose' touches the ground (0.200 m below)");
    const LimitCheck all = check_limits(limits, up_bas, 0.1, 81.0, -2.0);
    CHECK(all.contact_point == 0);
    CHECK(all.overspeed);
    CHECK(all.over_g);
    CHECK(describe(limits, all).find("; normal load factor -2.00 g outside -1.50 to 3.80 g") != std::string::npos);
    // With the reach read_limits finds (the tail's 4.005 m), a ground farther than it skips the points,
    // and one just within it still finds the tail at -4.0 m, pitched 90 degrees nose up.
    limits.reach = Vec3(-4.0, 0.0, 0.2).norm();
    const Vec3 nose_up_bas(1.0, 0.0, 0.0); // the ground's normal along body x: the tail points down
    CHECK(check_limits(limits, nose_up_bas, 3.9, 79.0, 1.0).contact_point == 1);
    CHECK(check_limits(limits, nose_up_bas, 4.01, 79.0, 1.0).contact_point == -1);
}

TEST_CASE("a bad <limits> is refused with its file, line and element", "[limits]")
{
    const auto expect = [](const std::string& limits, const std::string& message) {
        const std::string xml = test::aircraft_xml({.extra = "  " + limits});
        test::require_load_error(
            xml, {"inline.xml:" + std::to_string(test::line_of(xml, "<limits")) + ": error: ", message});
    };
    expect("<limits/>", "expected <structure_point>, <max_calibrated_airspeed> or <load_factor>");
    expect("<limits><load_factor min=\"2\" max=\"1.5\"/></limits>", "min must be below max");
    expect("<limits><load_factor max=\"0.9\"/></limits>", "max must be above 1 g");
    expect("<limits><load_factor/></limits>", "give min=");
    expect("<limits><max_calibrated_airspeed unit=\"kt\">-3</max_calibrated_airspeed></limits>", "must be positive");
    expect("<limits><max_calibrated_airspeed unit=\"m\">3</max_calibrated_airspeed></limits>", "velocity");
    expect("<limits><structure_point name=\"a\">1 2</structure_point></limits>", "<structure_point");
    expect("<limits><structure_point name=\"a\" unit=\"m\">1 2 3</structure_point><structure_point name=\"a\" "
           "unit=\"m\">1 2 3</structure_point></limits>",
           "already exists");
    expect("<limits><load_factor max=\"3\"/><wingtip/></limits>", "<wingtip>");
}
