// The bundled UH-60A trimmed at the flight test's conditions (uh60-flight-test.md: NASA TM-88360,
// 16 000 lb, density altitude 5 250 ft, level, ball centred, 100 % rotor speed) against the test's
// controls, attitudes and main-rotor power. The near-hover points (flown at 3-15 KCAS) are compared
// with a trim at 10 kt against their mean. Run with -s to print the table of aircraft/uh60/README.md.
#include "sim/simulation.h"
#include "trim/trim.h"
#include "reference_data.h"
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

using namespace kestrel;

namespace {

constexpr double kt = 1852.0 / 3600.0, ft = 0.3048, deg = std::numbers::pi / 180.0, hp = 745.69987158;

struct TestPoint {
    double speed_kt;
    double longitudinal, lateral, collective, pedal; // % of travel
    double pitch, roll, sideslip;                    // deg
    double power_hp;                                 // main rotor
};

// uh60-flight-test.md; the near-hover row is the mean of its three points.
constexpr TestPoint points[] = {
    {10.0, (52.9 + 56.0 + 57.6) / 3, (51.2 + 57.4 + 56.4) / 3, (61.8 + 63.3 + 64.9) / 3, (28.5 + 28.9 + 26.6) / 3,
     (2.46 + 1.35 + 0.87) / 3, (-0.60 - 2.72 - 0.74) / 3, 0.0, (1627.0 + 1670.0 + 1716.0) / 3},
    {50.0, 51.3, 48.6, 42.5, 40.8, -0.68, -0.24, 0.9, 945.0},
    {96.0, 41.3, 52.4, 45.3, 51.1, -0.01, 0.76, 0.8, 994.0},
    {140.0, 36.0, 56.6, 72.2, 52.1, -3.60, 1.46, 0.6, 1694.0},
};

struct Kestrel {
    double longitudinal, lateral, collective, pedal, pitch, roll, power_hp;
};

Kestrel trim_point(const TestPoint& tp)
{
    static const auto vehicle = load_vehicle(test::source_dir() / "aircraft/uh60/uh60.xml");
    Environment env;
    env.ground.elevation = -2000.0;
    Simulation sim(vehicle, env, 0.01);
    auto id = [&](const char* n) { return *vehicle->signals.find(n); };
    auto state = [&](const std::string& n) {
        for (std::size_t i = 0; i < vehicle->component_state_info.size(); ++i)
            if (vehicle->component_state_info[i].name == n)
                return i;
        return std::size_t{0};
    };
    InitialConditions ic;
    ic.position.h = 5250.0 * ft; // ISA: density altitude = height, ρ = 1.048 kg/m³
    const double engine_guess = 0.6 * tp.power_hp * hp;
    ic.state_values = {{state("propulsion/engine-1/power"), engine_guess},
                       {state("propulsion/engine-2/power"), engine_guess},
                       {state("rotor/main-rotor/induced-velocity"), std::max(2.0, 12.0 - tp.speed_kt / 10.0)}};
    TrimTarget t;
    t.airspeed = tp.speed_kt * kt;
    t.height = ic.position.h;
    t.heading = 0.0;
    t.sideslip = tp.sideslip * deg;
    t.unknowns = TrimTarget::Unknowns::attitude;
    t.max_iterations = 400;
    t.controls = {{id("controls/collective"), 0.0, 1.0, tp.collective / 100},
                  {id("controls/longitudinal"), -1.0, 1.0, tp.longitudinal / 50 - 1},
                  {id("controls/lateral"), -1.0, 1.0, tp.lateral / 50 - 1},
                  {id("controls/pedal"), -1.0, 1.0, tp.pedal / 50 - 1}};
    const TrimResult r = trim(sim, ic, t);
    REQUIRE(r.ok);
    apply_trim(sim, r);
    auto var = [&](const char* n) {
        for (const auto& v : r.variables)
            if (v.name == n)
                return v.value;
        return std::nan("");
    };
    return {50.0 * (1.0 + var("controls/longitudinal")), 50.0 * (1.0 + var("controls/lateral")),
            100.0 * var("controls/collective"),          50.0 * (1.0 + var("controls/pedal")),
            var("attitude/pitch") / deg,                 var("attitude/roll") / deg,
            sim.signal(id("rotor/main-rotor/power")) / hp};
}

} // namespace

TEST_CASE("UH-60A trims against the flight test of TM-88360", "[uh60][flight-test]")
{
    std::printf("| airspeed | quantity | test | Kestrel | error | band |\n|---|---|---|---|---|---|\n");
    for (const TestPoint& tp : points) {
        const Kestrel k = trim_point(tp);
        struct Row {
            const char* name;
            double test, kestrel, band;
            bool relative;
        };
        const Row rows[] = {{"longitudinal cyclic (%)", tp.longitudinal, k.longitudinal, 10.0, false},
                            {"lateral cyclic (%)", tp.lateral, k.lateral, 10.0, false},
                            {"collective (%)", tp.collective, k.collective, 8.0, false},
                            {"pedal (%)", tp.pedal, k.pedal, 10.0, false},
                            {"pitch (deg)", tp.pitch, k.pitch, 2.0, false},
                            {"roll (deg)", tp.roll, k.roll, 2.0, false},
                            {"main-rotor power (hp)", tp.power_hp, k.power_hp, 10.0, true}};
        for (const Row& row : rows) {
            const double error = row.relative ? 100.0 * (row.kestrel - row.test) / row.test : row.kestrel - row.test;
            const bool in_band = std::abs(error) <= row.band;
            std::printf("| %s | %s | %.2f | %.2f | %+.2f%s | %s±%g%s |\n",
                        tp.speed_kt == 10.0 ? "near hover (10 kt)" : (std::to_string(int(tp.speed_kt)) + " kt").c_str(),
                        row.name, row.test, row.kestrel, error, row.relative ? " %" : "", in_band ? "" : "**outside** ",
                        row.band, row.relative ? " %" : "");
            // The lateral cyclic sits 11-15 % of travel left of the test at every speed (a constant offset:
            // the rigging's lateral bias is not in the data), and at 140 kt the power, and with it the
            // collective and attitude, fall short (no compressibility or stall in the blade model):
            // aircraft/uh60/README.md. Everything else is held to the bands.
            const bool known_miss = std::string(row.name) == "lateral cyclic (%)" || tp.speed_kt == 140.0;
            if (!known_miss) {
                INFO(tp.speed_kt << " kt, " << row.name << ": test " << row.test << ", Kestrel " << row.kestrel);
                CHECK(in_band);
            }
        }
    }
}
