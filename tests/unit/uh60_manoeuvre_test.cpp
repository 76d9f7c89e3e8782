// UH-60A manoeuvres flown on the SAS and hold loops (aircraft/uh60/uh60.xml) with events on the loops'
// references, each script's pass criteria asserted here (each script's header states them):
//   scripts/uh60/accel_decel.xml: hover at 500 ft -> 100 kt -> hover; peak airspeed 100 +- 3 kt, back
//     below 5 kt (the last 30 s), height within +-50 ft throughout, no limit exceeded;
//   scripts/uh60/turn.xml: 25 deg left-bank level turn at 60 kt with turn coordination; sideslip within 2 deg
//     once established (10 ... 40 s), airspeed within 5 kt and height within 50 ft throughout, heading
//     changed by at least 90 deg;
//   scripts/uh60/climb.xml: 1000 ft/min at 70 kt on the vertical-speed hold; climb rate within
//     100 ft/min of 1000 over 25 ... 55 s, airspeed within 5 kt throughout.
// Extremes over the whole run come from a RunWatch (every step); windowed criteria from the script's
// own 10 Hz CSV output (in the script's units: kt, ft, deg, ft/min). All three fly in-process in well
// under a second.
#include <catch2/catch.hpp>

#include "io/csv_read.h"
#include "reference_data.h"
#include "script/runner.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "test_kit.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace kestrel;

namespace {

constexpr double kt = 1852.0 / 3600.0;
constexpr double ft = 0.3048;

SignalId id(const Vehicle& v, const char* name)
{
    const auto found = v.signals.find(name);
    REQUIRE(found);
    return *found;
}

// A flown script: its result, the watched extremes and its (single) CSV output.
struct Flight {
    RunResult result;
    RunWatch watch;
    CsvTable csv;
    double end_time = 0.0;

    const std::vector<double>& column(const char* name) const
    {
        const auto c = csv.find(name);
        REQUIRE(c);
        return csv.columns[*c];
    }
    // min and max of column `name` over rows with t0 <= t <= t1.
    std::pair<double, double> range(const char* name, double t0, double t1) const
    {
        const auto& t = column("t");
        const auto& x = column(name);
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= t0 - 1e-9 && t[i] <= t1 + 1e-9) {
                lo = std::min(lo, x[i]);
                hi = std::max(hi, x[i]);
            }
        REQUIRE(lo <= hi); // the window held rows
        return {lo, hi};
    }
};

Flight fly(const char* script, std::initializer_list<const char*> watched, const char* tmp)
{
    const Scenario s = load_scenario(test::source_dir() / script);
    const Vehicle& v = *s.vehicle;
    Flight f;
    f.end_time = s.end_time();
    for (const char* name : watched)
        f.watch.signals.push_back(id(v, name));
    RunOptions options;
    options.watch = &f.watch;
    test::TempDir dir(tmp);
    f.result = run_scenario(s, dir.path / "out", nullptr, options);
    INFO(f.result.failure);
    REQUIRE(f.result.ok);
    REQUIRE(f.result.outputs.size() == 1);
    f.csv = read_csv(f.result.outputs[0].string());
    return f;
}

} // namespace

TEST_CASE("the UH-60A accelerates from the hover to 100 kt and back on its hold loops", "[uh60]")
{
    // watch: 0 true airspeed, 1 height
    const Flight f = fly("scripts/uh60/accel_decel.xml", {"velocity/true-airspeed", "position/height"}, "uh60-accel");
    INFO("limit: " << f.result.limit);
    CHECK(f.result.limit.empty());
    CHECK(f.result.simulated_time == Approx(170.0));

    INFO("peak airspeed " << f.watch.max[0] / kt << " kt");
    CHECK(f.watch.max[0] >= 97.0 * kt);
    CHECK(f.watch.max[0] <= 103.0 * kt);
    // Back in the hover: below 5 kt over the last 30 s.
    const auto [v_lo, v_hi] = f.range("ktas", 140.0, 170.0);
    INFO("airspeed over 140 ... 170 s " << v_lo << " ... " << v_hi << " kt");
    CHECK(v_hi < 5.0);
    INFO("height " << f.watch.min[1] / ft << " ... " << f.watch.max[1] / ft << " ft");
    CHECK(f.watch.min[1] >= 450.0 * ft);
    CHECK(f.watch.max[1] <= 550.0 * ft);
}

TEST_CASE("the UH-60A flies a coordinated 25 deg left turn at 60 kt on its hold loops", "[uh60]")
{
    // watch: 0 true airspeed, 1 height
    const Flight f = fly("scripts/uh60/turn.xml", {"velocity/true-airspeed", "position/height"}, "uh60-turn");
    INFO("limit: " << f.result.limit);
    CHECK(f.result.limit.empty());
    CHECK(f.result.simulated_time == Approx(50.0));

    const auto [b_lo, b_hi] = f.range("beta", 10.0, 40.0);
    INFO("sideslip over 10 ... 40 s " << b_lo << " ... " << b_hi << " deg");
    CHECK(b_lo >= -2.0);
    CHECK(b_hi <= 2.0);
    const auto [r_lo, r_hi] = f.range("roll", 10.0, 40.0);
    INFO("bank over 10 ... 40 s " << r_lo << " ... " << r_hi << " deg");
    CHECK(r_lo >= -30.0);
    CHECK(r_hi <= -20.0);
    INFO("airspeed " << f.watch.min[0] / kt << " ... " << f.watch.max[0] / kt << " kt");
    CHECK(f.watch.min[0] >= 55.0 * kt);
    CHECK(f.watch.max[0] <= 65.0 * kt);
    INFO("height " << f.watch.min[1] / ft << " ... " << f.watch.max[1] / ft << " ft");
    CHECK(f.watch.min[1] >= 950.0 * ft);
    CHECK(f.watch.max[1] <= 1050.0 * ft);

    // The heading change, the yaw unwrapped through +-180 deg (10 Hz rows: under 1 deg apart).
    const auto& yaw = f.column("yaw");
    double turned = 0.0, most = 0.0;
    for (std::size_t i = 1; i < yaw.size(); ++i) {
        double d = yaw[i] - yaw[i - 1];
        d -= 360.0 * std::round(d / 360.0);
        turned += d;
        most = std::max(most, std::abs(turned));
    }
    INFO("heading changed by up to " << most << " deg");
    CHECK(most >= 90.0);
}

TEST_CASE("the UH-60A climbs at 1000 ft/min and 70 kt on its vertical-speed and airspeed holds", "[uh60]")
{
    // watch: 0 true airspeed
    const Flight f = fly("scripts/uh60/climb.xml", {"velocity/true-airspeed"}, "uh60-climb");
    INFO("limit: " << f.result.limit);
    CHECK(f.result.limit.empty());
    CHECK(f.result.simulated_time == Approx(60.0));

    const auto [c_lo, c_hi] = f.range("climb_fpm", 25.0, 55.0);
    INFO("climb rate over 25 ... 55 s " << c_lo << " ... " << c_hi << " ft/min");
    CHECK(c_lo >= 900.0);
    CHECK(c_hi <= 1100.0);
    INFO("airspeed " << f.watch.min[0] / kt << " ... " << f.watch.max[0] / kt << " kt");
    CHECK(f.watch.min[0] >= 65.0 * kt);
    CHECK(f.watch.max[0] <= 75.0 * kt);
}
