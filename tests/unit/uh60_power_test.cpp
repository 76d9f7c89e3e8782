// The UH-60A's drivetrain in flight (aircraft/uh60/uh60.xml: two turboshafts with freewheels on one
// governor): a single-engine failure in cruise (scripts/uh60/engine_failure.xml), the entry into
// autorotation after both engines fail (scripts/uh60/autorotation.xml), and a lift-off from the ground
// into the 10 ft hover (scripts/uh60/liftoff.xml). Each script is flown in-process; its 10 Hz CSV output
// is read back for the criteria that hold over a part of the run (after the failure, the last 10 s, the
// hover window), and a RunWatch gives the extremes over the whole run. Each script's header states what
// it flies and its criteria; the figures measured are printed with -s.
#include <catch2/catch.hpp>

#include "io/csv_read.h"
#include "reference_data.h"
#include "script/runner.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "test_kit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

using namespace kestrel;

namespace {

constexpr double rpm_nominal = 258.0;

SignalId id(const Vehicle& v, const char* name)
{
    const auto found = v.signals.find(name);
    REQUIRE(found);
    return *found;
}

// A CSV output: one vector per column, by header.
struct Table {
    std::map<std::string, std::vector<double>> columns;
    const std::vector<double>& operator[](const std::string& name) const
    {
        const auto it = columns.find(name);
        INFO("column " << name);
        REQUIRE(it != columns.end());
        return it->second;
    }
    std::size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
};

// The script's CSV output by column name (io/csv_read.h reads it).
Table read_table(const std::filesystem::path& path)
{
    const CsvTable csv = read_csv(path.string());
    Table t;
    for (std::size_t c = 0; c < csv.header.size(); ++c)
        t.columns[csv.header[c]] = csv.columns[c];
    return t;
}

// Minimum and maximum of column `name` over the rows whose time lies in [from, to].
struct Range {
    double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
    double at_min = 0.0;
};
Range range(const Table& t, const std::string& name, double from, double to = 1e9)
{
    const auto& time = t["t"];
    const auto& x = t[name];
    Range r;
    for (std::size_t i = 0; i < time.size(); ++i) {
        if (time[i] < from - 1e-9 || time[i] > to + 1e-9)
            continue;
        if (x[i] < r.min) {
            r.min = x[i];
            r.at_min = time[i];
        }
        r.max = std::max(r.max, x[i]);
    }
    return r;
}

struct Flown {
    RunResult result;
    Table table;
    double limits_exceeded = 0.0; // max of limits/exceeded over the run
};

Flown fly(const char* script, const char* tag)
{
    const Scenario s = load_scenario(test::source_dir() / "scripts/uh60" / script);
    RunWatch watch;
    watch.signals.push_back(id(*s.vehicle, "limits/exceeded"));
    RunOptions options;
    options.watch = &watch;
    test::TempDir dir(tag);
    Flown f;
    f.result = run_scenario(s, dir.path / "out", nullptr, options);
    INFO(f.result.failure);
    REQUIRE(f.result.ok);
    REQUIRE(f.result.outputs.size() == 1);
    f.table = read_table(f.result.outputs.front());
    f.limits_exceeded = watch.max[0];
    return f;
}

} // namespace

TEST_CASE("the UH-60A flies on one engine after engine 1 fails at 100 kt", "[uh60]")
{
    const Flown f = fly("engine_failure.xml", "uh60-engine-failure");
    const Table& t = f.table;
    CHECK(f.result.simulated_time == Approx(35.0));
    INFO("limit: " << f.result.limit);
    CHECK(f.result.limit.empty());
    CHECK(f.limits_exceeded == 0.0);

    // Rotor speed: within 95 ... 101 % throughout; the minimum is the droop after the failure.
    const Range rpm = range(t, "rpm", 0.0);
    const double p1_trim = t["p1_kW"].front(), p2_trim = t["p2_kW"].front();
    const Range p1_after = range(t, "p1_kW", 10.0), p2_after = range(t, "p2_kW", 10.0),
                p2_end = range(t, "p2_kW", 30.0);
    const Range kt = range(t, "ktas", 0.0), h = range(t, "h_ft", 0.0);
    WARN("engine failure: rpm min " << rpm.min / rpm_nominal * 100 << " % at t = " << rpm.at_min << " s, max "
                                    << rpm.max / rpm_nominal * 100 << " %; engine 2 " << p2_trim << " kW trimmed, "
                                    << p2_after.max << " kW peak, " << p2_end.min << " ... " << p2_end.max
                                    << " kW over the last 5 s; engine 1 at most " << p1_after.max
                                    << " kW from 10 s; airspeed " << kt.min << " ... " << kt.max << " kt; height "
                                    << h.min << " ... " << h.max << " ft");
    CHECK(rpm.min >= 0.95 * rpm_nominal);
    CHECK(rpm.max <= 1.01 * rpm_nominal);
    CHECK(rpm.at_min > 5.0); // the droop follows the failure
    // Engine 2 carries the load: both engines shared it at the trim; after, it delivers nearly all of it.
    CHECK(p1_trim == Approx(p2_trim));
    CHECK(p2_end.min >= 1.8 * p2_trim);
    CHECK(p1_after.max < 1.0);
    // The flight goes on: airspeed and height held.
    CHECK(kt.min >= 98.0);
    CHECK(kt.max <= 102.0);
    CHECK(h.min >= 5250.0 - 20.0);
    CHECK(h.max <= 5250.0 + 20.0);
}

TEST_CASE("the UH-60A enters a steady autorotation after both engines fail at 100 kt", "[uh60]")
{
    const Flown f = fly("autorotation.xml", "uh60-autorotation");
    const Table& t = f.table;
    CHECK(f.result.simulated_time == Approx(45.0));
    INFO("limit: " << f.result.limit);
    CHECK(f.result.limit.empty());
    CHECK(f.limits_exceeded == 0.0);

    // Failure at 5 s. Rotor speed from 5 s after it to the end within the power-off 90 ... 110 %.
    const Range rpm_all = range(t, "rpm", 0.0), rpm = range(t, "rpm", 10.0);
    const Range climb = range(t, "climb_fpm", 35.0); // the last 10 s
    const Range agl = range(t, "agl_ft", 0.0);
    const Range p1 = range(t, "p1_kW", 10.0), p2 = range(t, "p2_kW", 10.0);
    const Range kt = range(t, "ktas", 35.0);
    WARN("autorotation: rpm min " << rpm_all.min / rpm_nominal * 100 << " % at t = " << rpm_all.at_min
                                  << " s; from 10 s " << rpm.min / rpm_nominal * 100 << " ... "
                                  << rpm.max / rpm_nominal * 100 << " %; descent over the last 10 s "
                                  << -climb.max << " ... " << -climb.min << " ft/min; airspeed " << kt.min
                                  << " ... " << kt.max << " kt; lowest height above ground " << agl.min << " ft");
    CHECK(rpm.min >= 0.90 * rpm_nominal);
    CHECK(rpm.max <= 1.10 * rpm_nominal);
    CHECK(rpm_all.at_min > 5.0); // the decay follows the failure
    // A steady descent: within 1500 ... 3500 ft/min and varying by less than 300 ft/min.
    CHECK(-climb.max >= 1500.0);
    CHECK(-climb.min <= 3500.0);
    CHECK(climb.max - climb.min < 300.0);
    // The engines give nothing once spooled down; the freewheels let the rotor turn.
    CHECK(p1.max < 1.0);
    CHECK(p2.max < 1.0);
    // Airspeed near the 80 kt target; well clear of the ground.
    CHECK(kt.min >= 75.0);
    CHECK(kt.max <= 85.0);
    CHECK(agl.min > 2500.0);
}

TEST_CASE("the UH-60A lifts off from the ground into a 10 ft hover held for 60 s", "[uh60]")
{
    const Flown f = fly("liftoff.xml", "uh60-liftoff");
    const Table& t = f.table;
    CHECK(f.result.simulated_time == Approx(90.0));
    INFO("limit: " << f.result.limit);
    CHECK(f.result.limit.empty());
    CHECK(f.limits_exceeded == 0.0);
    CHECK(range(t, "contact", 0.0).max == 0.0);

    const auto& time = t["t"];
    const auto& agl = t["agl_m"];
    const auto& east = t["east_m"];
    const auto& north = t["north_m"];
    // At rest on the ground at the start, on compressed tyres (the unloaded wheels reach 1.76 m below O).
    CHECK(agl.front() < 1.76);
    CHECK(agl.front() > 1.5);
    double liftoff = -1.0, distance = 0.0, distance_all = 0.0, distance_all_at = 0.0;
    for (std::size_t i = 0; i < t.rows(); ++i) {
        if (liftoff < 0.0 && agl[i] > 1.75)
            liftoff = time[i];
        const double d = std::hypot(east[i] - east.front(), north[i] - north.front());
        if (d > distance_all) {
            distance_all = d;
            distance_all_at = time[i];
        }
        if (time[i] >= 30.0 - 1e-9)
            distance = std::max(distance, d);
    }
    const Range hover = range(t, "agl_m", 30.0);
    WARN("lift-off: O above 1.75 m at t = " << liftoff << " s; over t = 30 ... 90 s at most " << distance
                                            << " m from the spot, height " << hover.min << " ... " << hover.max
                                            << " m (4.81 m held); over the whole run at most " << distance_all
                                            << " m from the spot, at t = " << distance_all_at << " s");
    CHECK(liftoff > 2.0);
    CHECK(liftoff < 8.0);
    CHECK(distance < 1.0);
    CHECK(hover.min > 4.81 - 0.5);
    CHECK(hover.max < 4.81 + 0.5);
}
