// A trim swept over one attribute (trim/trim_sweep.h, kestrel trim --sweep): the grammar of a sweep and
// its errors, continuation from each converged point to the next, the failure of a point the vehicle
// cannot fly, and the command line: the CSV, its exit codes, and kestrel plot drawing it.
#include <catch2/catch.hpp>

#include "io/csv_read.h"
#include "sim/simulation.h"
#include "test_kit.h"
#include "trim/trim_sweep.h"
#include "trim_quad.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

using namespace kestrel;
using kestrel::test::TempDir;
namespace fs = std::filesystem;

namespace {

constexpr double kt = 1852.0 / 3600.0, deg = std::numbers::pi / 180.0;

SignalId id(const Vehicle& v, const char* name) { return *v.signals.find(name); }

InitialConditions base_ic()
{
    InitialConditions ic;
    ic.position = {40.0 * deg, -100.0 * deg, 500.0};
    return ic;
}

TrimTarget quad_target(const Vehicle& v)
{
    TrimTarget t;
    t.heading = 30.0 * deg;
    for (const char* c : {"controls/collective", "controls/roll", "controls/pitch", "controls/yaw"})
        t.controls.push_back({id(v, c), std::string(c) == "controls/collective" ? 0.0 : -1.0, 1.0, std::nullopt});
    return t;
}

std::string sweep_error_of(const std::string& text)
{
    try {
        parse_trim_sweep(text);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

// Runs `kestrel ARGS` in `cwd`; its standard output goes to cwd/out.txt and its standard error to
// cwd/err.txt. Returns the exit status.
int kestrel_in(const fs::path& cwd, const std::string& args)
{
    const std::string cmd = "cd \"" + cwd.string() + "\" && \"" + KESTREL_CLI + "\" " + args + " >out.txt 2>err.txt";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The quadrotor and a hover script for it in `dir`; `name` is the script's file name.
fs::path quad_script(const TempDir& dir, const std::string& name = "hover.xml")
{
    dir.write("quad.xml", trim_quad::quad_xml());
    return dir.write(name, std::string(R"(<?xml version="1.0"?>
<script name="quadrotor hover">
  <aircraft file="quad.xml"/>
  <initial><latitude unit="deg">40</latitude><longitude unit="deg">-100</longitude><height unit="m">500</height></initial>
  <trim mode="level" airspeed="0 kt" heading="30 deg">
    )") + trim_quad::quad_controls + R"(
  </trim>
  <run step="0.01 s" end="1 s"/>
  <output file="quad.csv">
    <column signal="propulsion/engine-fl/power" unit="kW"/>
    <column signal="propulsion/fl/rpm" unit="rpm" header="rpm fl"/>
    <column signal="controls/collective"/>
  </output>
</script>
)");
}

} // namespace

TEST_CASE("a sweep is NAME=FROM:TO:STEP with FROM and TO taking STEP's unit when they have none", "[trim]")
{
    const TrimSweep a = parse_trim_sweep("airspeed=0:150:10kt");
    CHECK(a.quantity == TrimSweep::Quantity::airspeed);
    CHECK(a.name == "airspeed");
    CHECK(a.unit == "kt");
    REQUIRE(a.values.size() == 16);
    CHECK(a.values.front() == 0.0);
    CHECK(a.values.back() == 150.0);
    CHECK(a.si(15) == Approx(150.0 * kt).epsilon(1e-15));

    const TrimSweep h = parse_trim_sweep("height=0ft:1000ft:250 ft");
    CHECK(h.quantity == TrimSweep::Quantity::height);
    CHECK(h.values == std::vector<double>{0, 250, 500, 750, 1000});
    CHECK(parse_trim_sweep("airspeed=100:0:25kt").values == std::vector<double>{100, 75, 50, 25, 0});
    // TO is reached only by whole steps; a last point within rounding of TO is TO.
    CHECK(parse_trim_sweep("climb_rate=0:1:0.3m/s").values.size() == 4);
    CHECK(parse_trim_sweep("height=0:0.9:0.3km").values.size() == 4);
    // FROM and TO in other units are written in STEP's.
    const TrimSweep m = parse_trim_sweep("calibrated_airspeed=0:50m/s:10kt");
    CHECK(m.quantity == TrimSweep::Quantity::calibrated_airspeed);
    CHECK(m.values.size() == 10); // 50 m/s is 97.2 kt
    CHECK(parse_trim_sweep("airspeed=1m/s:1m/s:1kt").values.size() == 1);
}

TEST_CASE("a malformed sweep is refused with what is wrong and the grammar", "[trim]")
{
    CHECK_THAT(sweep_error_of("airspeed=0:150:0kt"), Catch::Contains("STEP must be positive"));
    CHECK_THAT(sweep_error_of("airspeed=0:150:-10kt"), Catch::Contains("STEP must be positive"));
    CHECK_THAT(sweep_error_of("speed=0:150:10kt"),
               Catch::Contains("cannot sweep 'speed'; NAME is one of airspeed, calibrated_airspeed, height, climb_rate"));
    CHECK_THAT(sweep_error_of("airspeed"), Catch::Contains("has no '='"));
    CHECK_THAT(sweep_error_of("airspeed=0:150"), Catch::Contains("is not FROM:TO:STEP"));
    CHECK_THAT(sweep_error_of("airspeed=0:150:10:5kt"), Catch::Contains("is not FROM:TO:STEP"));
    CHECK_THAT(sweep_error_of("airspeed=0:150:10"), Catch::Contains("STEP needs a unit of velocity"));
    CHECK_THAT(sweep_error_of("airspeed=0:150:10ft"), Catch::Contains("STEP's unit 'ft' is not a unit of velocity"));
    CHECK_THAT(sweep_error_of("airspeed=0:150:10knots"), Catch::Contains("STEP: "));
    CHECK_THAT(sweep_error_of("airspeed=a:150:10kt"), Catch::Contains("FROM 'a' is not a number"));
    CHECK_THAT(sweep_error_of("airspeed=0:150ft:10kt"), Catch::Contains("TO's unit 'ft' is not a unit of velocity"));
    CHECK_THAT(sweep_error_of("airspeed=0:1e9:1kt"), Catch::Contains("more than 10000 points"));
    CHECK_THAT(sweep_error_of("airspeed=0:150:0kt"), Catch::Contains("expected NAME=FROM:TO:STEP, e.g. airspeed=0:150:10kt"));
}

TEST_CASE("a sweep's impossible points are named before any is trimmed", "[trim]")
{
    const auto v = test::load_text(trim_quad::quad_xml());
    TrimTarget t = quad_target(*v);
    t.airspeed = 5.0;
    CHECK_THAT(sweep_error(t, parse_trim_sweep("climb_rate=0:10:2m/s")),
               Catch::Contains("climb_rate = 6 m/s: the climb rate (6.000000 m/s) exceeds the airspeed"));
    CHECK_THAT(sweep_error(t, parse_trim_sweep("airspeed=10:-10:5kt")),
               Catch::Contains("airspeed = -5 kt: the airspeed must be positive, or 0 for a hover"));
    CHECK_THAT(sweep_error(t, parse_trim_sweep("height=0:2000:500km")), Catch::Contains("height = 1500 km"));
    CHECK(sweep_error(t, parse_trim_sweep("airspeed=0:10:5kt")).empty());
    t.unknowns = TrimTarget::Unknowns::air_angles;
    CHECK_THAT(sweep_error(t, parse_trim_sweep("airspeed=0:10:5kt")), Catch::Contains("airspeed = 0 kt: alpha is not defined"));
    t.mode = TrimTarget::Mode::ground;
    CHECK_THAT(sweep_error(t, parse_trim_sweep("airspeed=0:10:5kt")), Catch::Contains("a ground trim has no airspeed"));
}

TEST_CASE("a trim started from its own solution converges at once", "[trim]")
{
    const auto v = test::load_text(trim_quad::quad_xml());
    Simulation sim(v, Environment{}, 0.01);
    TrimTarget t = quad_target(*v);
    t.airspeed = 6.0;
    const TrimResult first = trim(sim, base_ic(), t);
    REQUIRE(first.ok);
    REQUIRE(first.iterations > 2);
    const TrimResult again = trim(sim, base_ic(), t, 0.0, first.variables);
    REQUIRE(again.ok);
    CHECK(again.iterations <= 1);
    for (std::size_t i = 0; i < first.variables.size(); ++i)
        CHECK(again.variables[i].value == Approx(first.variables[i].value).margin(1e-9));
}

TEST_CASE("a sweep trims each point from the last one's solution, from a hover up", "[trim]")
{
    const auto v = test::load_text(trim_quad::quad_xml());
    Simulation sim(v, Environment{}, 0.01);
    TrimTarget t = quad_target(*v);
    const TrimSweep sweep = parse_trim_sweep("airspeed=0:30:10kt");
    const SignalId thrust = id(*v, "propulsion/prop-fl/thrust");
    int called = 0;
    const auto points = trim_sweep(sim, base_ic(), t, sweep, {thrust}, 0.0, [&](const TrimSweepPoint&) { ++called; });
    REQUIRE(points.size() == 4);
    CHECK(called == 4);
    CHECK(sweep_unknowns(t, sweep) == TrimTarget::Unknowns::attitude);
    TrimTarget fixed = t;
    fixed.unknowns = TrimTarget::Unknowns::attitude;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const TrimResult& r = points[k].result;
        INFO("point " << k << ": " << r.message);
        REQUIRE(r.ok);
        CHECK(points[k].value == 10.0 * static_cast<double>(k));
        CHECK(r.airspeed == Approx(sweep.si(k)).epsilon(1e-15));
        // Every point shares the attitude unknowns; only the hover has no track.
        CHECK(r.unknowns == TrimTarget::Unknowns::attitude);
        CHECK(r.variables.size() == (k == 0 ? 10u : 11u));
        // Each is the trim of its own target started from the point before (the first from scratch).
        Simulation alone(v, Environment{}, 0.01);
        const TrimResult same = trim(alone, base_ic(), swept_target(fixed, sweep.quantity, sweep.si(k)), 0.0,
                                     k == 0 ? std::span<const TrimVariable>{} : points[k - 1].result.variables);
        CHECK(same.iterations == r.iterations);
        for (std::size_t i = 0; i < r.variables.size(); ++i)
            CHECK(same.variables[i].value == r.variables[i].value);
        REQUIRE(points[k].signals.size() == 1);
        CHECK(points[k].signals[0] == alone.signal(thrust));
    }
    // Faster, the rotors tilt the thrust forward against the body's drag.
    CHECK(points[3].result.pitch < points[1].result.pitch);
    CHECK(points[3].result.pitch < -1.0 * deg);
}

TEST_CASE("a sweep point the vehicle cannot fly fails, and the sweep goes on from the last good point", "[trim]")
{
    const auto v = test::load_text(trim_quad::quad_xml());
    Simulation sim(v, Environment{}, 0.01);
    const TrimTarget t = quad_target(*v);
    const auto points = trim_sweep(sim, base_ic(), t, parse_trim_sweep("airspeed=0:150:50kt"), {});
    REQUIRE(points.size() == 4);
    CHECK(points[0].result.ok);
    CHECK_FALSE(points[3].result.ok);
    CHECK_THAT(points[3].result.message, Catch::StartsWith("no level trim"));
    // The failed point does not seed the next: a point that converged before still converges after.
    const auto again = trim_sweep(sim, base_ic(), t, parse_trim_sweep("airspeed=0:150:150kt"), {});
    CHECK(again[0].result.ok);
    CHECK_FALSE(again[1].result.ok);
}

TEST_CASE("kestrel trim --sweep writes one CSV row per point, which kestrel plot draws", "[trim][cli]")
{
    TempDir dir("trim-sweep");
    quad_script(dir);
    const int rc = kestrel_in(dir.path, "trim hover.xml --sweep airspeed=0:20:5kt -o sweep.csv");
    INFO(test::read_file(dir.path / "out.txt") << test::read_file(dir.path / "err.txt"));
    REQUIRE(rc == 0);
    CHECK_THAT(test::read_file(dir.path / "err.txt"),
               Catch::Contains("the output column 'controls/collective' is already a column of the sweep; written once"));
    CHECK_THAT(test::read_file(dir.path / "out.txt"), Catch::Contains("unknowns attitude"));
    const CsvTable csv = read_csv((dir.path / "sweep.csv").string());
    const std::vector<std::string> header = {
        "airspeed [kt]", "ok", "iterations", "residual", "controls/collective", "controls/roll", "controls/pitch",
        "controls/yaw", "attitude/pitch [deg]", "attitude/roll [deg]", "velocity/air-track [deg]",
        "propulsion/fl/speed [rpm]", "propulsion/fr/speed [rpm]", "propulsion/rl/speed [rpm]",
        "propulsion/rr/speed [rpm]", "true airspeed [m/s]", "alpha [deg]", "beta [deg]", "flight path [deg]",
        "climb rate [m/s]", "propulsion/engine-fl/power [kW]", "rpm fl"};
    CHECK(csv.header == header);
    REQUIRE(csv.rows() == 5);
    for (std::size_t i = 0; i < 5; ++i) {
        INFO("row " << i);
        CHECK(csv.columns[0][i] == 5.0 * static_cast<double>(i));
        CHECK(csv.columns[1][i] == 1.0);
        CHECK(csv.columns[3][i] < 1e-8);
        CHECK(csv.columns[15][i] == Approx(5.0 * kt * static_cast<double>(i)).margin(1e-12));
        CHECK(std::abs(csv.columns[17][i]) < 1e-6); // β = 0
        // The rpm signal of the output is the shaft speed of the trim, both in rpm.
        CHECK(csv.columns[21][i] == Approx(csv.columns[11][i]).epsilon(1e-12));
        CHECK(csv.columns[20][i] > 1.0); // kW
        CHECK(csv.columns[20][i] < 5.0);
    }
    CHECK(std::isnan(csv.columns[10][0]));  // a hover has no track
    CHECK(csv.columns[8][4] < -0.1);        // nose down at 20 kt
    CHECK_FALSE(fs::exists(dir.path / "sweep.csv.partial"));

    REQUIRE(kestrel_in(dir.path, "plot sweep.csv --x \"airspeed [kt]\" --y controls/collective,\"attitude/pitch\" -o sweep.svg") == 0);
    CHECK_THAT(test::read_file(dir.path / "sweep.svg"), Catch::Contains("<svg"));

    // The single trim prints as before; -o is for a sweep.
    CHECK(kestrel_in(dir.path, "trim hover.xml") == 0);
    CHECK_THAT(test::read_file(dir.path / "out.txt"), Catch::Contains("trim       level, attitude unknowns"));
}

TEST_CASE("kestrel trim --sweep writes every point, marks the failed ones and exits 3", "[trim][cli]")
{
    TempDir dir("trim-sweep-fail");
    quad_script(dir);
    REQUIRE(kestrel_in(dir.path, "trim hover.xml --sweep=airspeed=0:150:75kt -o sweep.csv") == 3);
    const std::string err = test::read_file(dir.path / "err.txt");
    CHECK_THAT(err, Catch::Contains("1 of 3 sweep points did not trim:") || Catch::Contains("2 of 3 sweep points did not trim:"));
    CHECK_THAT(err, Catch::Contains("  airspeed = 150 kt: no level trim"));
    const CsvTable csv = read_csv((dir.path / "sweep.csv").string());
    REQUIRE(csv.rows() == 3);
    CHECK(csv.columns[1][0] == 1.0);
    CHECK(csv.columns[1][2] == 0.0);
    CHECK(csv.columns[2][2] > 0.0);        // its iterations
    CHECK(csv.columns[3][2] > 1e-8);       // its largest residual
    CHECK(std::isnan(csv.columns[4][2]));  // no trim: no controls
}

TEST_CASE("kestrel trim refuses a bad sweep, --sweep with --fly, and an -o that is an input, with exit 2", "[trim][cli]")
{
    TempDir dir("trim-sweep-usage");
    quad_script(dir);
    const auto usage = [&](const std::string& args, const std::string& message) {
        INFO(args);
        CHECK(kestrel_in(dir.path, args) == 2);
        CHECK_THAT(test::read_file(dir.path / "err.txt"), Catch::Contains(message));
    };
    usage("trim hover.xml --sweep airspeed=0:20:0kt -o s.csv", "kestrel trim: --sweep: STEP must be positive");
    usage("trim hover.xml --sweep speed=0:20:5kt -o s.csv", "cannot sweep 'speed'");
    usage("trim hover.xml --sweep airspeed=0-20-5kt -o s.csv", "is not FROM:TO:STEP");
    usage("trim hover.xml --sweep airspeed=0:20:5kt --fly 10 -o s.csv", "--sweep and --fly do not go together");
    usage("trim hover.xml --sweep airspeed=0:20:5kt", "--sweep needs -o FILE.csv");
    usage("trim hover.xml -o s.csv", "-o is for the CSV of a --sweep");
    usage("trim hover.xml --sweep airspeed=0:20:5kt -o s.txt", "must end in .csv");
    usage("trim hover.xml --sweep climb_rate=0:2:1m/s -o s.csv",
          "--sweep: climb_rate = 1 m/s: the climb rate (1.000000 m/s) exceeds the airspeed (0.000000 m/s)");
    usage("trim hover.xml --sweep airspeed=-10:20:5kt -o s.csv", "airspeed = -10 kt: the airspeed must be positive");
    // An output that is the script or the aircraft, however it is reached, is refused before any trim.
    quad_script(dir, "hover.csv");
    usage("trim hover.csv --sweep airspeed=0:20:5kt -o hover.csv", "-o hover.csv would overwrite the input");
    fs::create_symlink(dir.path / "quad.xml", dir.path / "aircraft.csv");
    usage("trim hover.xml --sweep airspeed=0:20:5kt -o aircraft.csv", "-o aircraft.csv would overwrite the input");
    CHECK_THAT(test::read_file(dir.path / "err.txt"), Catch::EndsWith("quad.xml\n"));
    CHECK(test::read_file(dir.path / "quad.xml") == trim_quad::quad_xml());
    CHECK_FALSE(fs::exists(dir.path / "s.csv"));
}
