// The UH-60A's stability augmentation and hold loops (aircraft/uh60/uh60.xml): trimmed at 100 kt and
// 5250 ft, the loops add nothing to the pilot's controls at the trim, and 30 s flown untouched with the
// SAS and every forward-flight hold engaged (attitude, heading, sideslip, airspeed, height) keep the
// airspeed within 2 kt, the height within 20 ft and heading, pitch and roll within 2 deg
// (scripts/uh60/cruise_hold.xml); and the 10 ft hover held for 60 s within 1 m and 0.5 m of the spot
// after a cyclic pulse (scripts/uh60/hover.xml).
#include <catch2/catch.hpp>

#include "reference_data.h"
#include "script/runner.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "test_kit.h"
#include "trim/trim.h"

#include <cmath>

using namespace kestrel;

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;
constexpr double kt = 1852.0 / 3600.0;
constexpr double ft = 0.3048;

SignalId id(const Vehicle& v, const char* name)
{
    const auto found = v.signals.find(name);
    REQUIRE(found);
    return *found;
}

} // namespace

TEST_CASE("the trimmed UH-60A holds 100 kt for 30 s on its SAS and hold loops", "[uh60]")
{
    const Scenario s = load_scenario(test::source_dir() / "scripts/uh60/cruise_hold.xml");
    REQUIRE(s.trim);
    const Vehicle& v = *s.vehicle;

    // The script's hold references take the trimmed attitude (<set from="attitude/pitch">).
    Simulation sim(s.vehicle, s.environment, s.step);
    const TrimResult t = trim(sim, s.initial, *s.trim, s.start_time);
    INFO(t.message);
    REQUIRE(t.ok);
    // At the trim (zero rates, loops off) the commands the rigging reads are the pilot's controls.
    for (const char* axis : {"collective", "longitudinal", "lateral", "pedal"}) {
        INFO(axis);
        const std::string control = std::string("controls/") + axis, command = std::string("fcs/") + axis + "-command";
        CHECK(sim.signal(id(v, command.c_str())) == sim.signal(id(v, control.c_str())));
    }

    RunWatch watch;
    for (const char* name : {"velocity/true-airspeed", "position/height", "attitude/yaw", "attitude/pitch",
                             "attitude/roll", "aero/beta"})
        watch.signals.push_back(id(v, name));
    RunOptions options;
    options.watch = &watch;
    test::TempDir dir("uh60-hold");
    const RunResult r = run_scenario(s, dir.path / "out", nullptr, options);
    INFO(r.failure);
    REQUIRE(r.ok);
    CHECK(r.simulated_time == Approx(30.0));
    auto within = [&](std::size_t i, double centre, double tolerance) {
        INFO(i << ": " << watch.min[i] << " ... " << watch.max[i] << " about " << centre);
        CHECK(watch.min[i] >= centre - tolerance);
        CHECK(watch.max[i] <= centre + tolerance);
    };
    within(0, 100.0 * kt, 2.0 * kt);
    within(1, 5250.0 * ft, 20.0 * ft);
    within(2, 0.0, 2.0 * deg);
    within(3, t.pitch, 2.0 * deg);
    within(4, t.roll, 2.0 * deg);
    within(5, 0.0, 2.0 * deg);
}

TEST_CASE("the UH-60A hovers at 10 ft for 60 s on its hold loops, within 1 m and 0.5 m of the spot", "[uh60]")
{
    // scripts/uh60/hover.xml: trimmed in the hover, the holds engaged at the trimmed attitude, and a
    // 1 s pulse of 5 % of the cyclic's travel (0.1 aft and 0.1 right) at 5 s as a disturbance.
    const Scenario s = load_scenario(test::source_dir() / "scripts/uh60/hover.xml");
    const Vehicle& v = *s.vehicle;
    RunWatch watch;
    for (const char* name : {"fcs/ap-hover-x", "fcs/ap-hover-y", "position/height-agl"})
        watch.signals.push_back(id(v, name));
    RunOptions options;
    options.watch = &watch;
    test::TempDir dir("uh60-hover");
    const RunResult r = run_scenario(s, dir.path / "out", nullptr, options);
    INFO(r.failure);
    REQUIRE(r.ok);
    CHECK(r.simulated_time == Approx(60.0));
    // The displacement from the spot, in body axes (the heading is held): each axis within 1 m / sqrt 2
    // bounds the horizontal distance by 1 m.
    for (std::size_t i : {0u, 1u}) {
        INFO(i << ": " << watch.min[i] << " ... " << watch.max[i]);
        CHECK(std::max(-watch.min[i], watch.max[i]) < 1.0 / std::sqrt(2.0));
    }
    INFO("height " << watch.min[2] << " ... " << watch.max[2]);
    CHECK(watch.min[2] > 4.81 - 0.5);
    CHECK(watch.max[2] < 4.81 + 0.5);
}
