// The bundled Cessna 172S against its handbook (../shared/reference/aircraft/c172s-poh.md): stall speeds,
// climb, cruise, glide and takeoff, each measured the way the handbook's conditions define it.
#include "script/runner.h"
#include "trim/trim.h"
#include "reference_data.h"
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace kestrel;

namespace {

constexpr double kt = 1852.0 / 3600.0, ft = 0.3048, deg = std::numbers::pi / 180.0;
constexpr double fpm = ft / 60.0;

struct C172 {
    std::shared_ptr<const Vehicle> vehicle = load_vehicle(test::source_dir() / "aircraft/c172/c172.xml");
    Environment env;
    C172() { env.ground.elevation = -2000 * ft; } // sea-level air, the gear far from any ground

    SignalId id(const char* name) const { return *vehicle->signals.find(name); }

    // Trims at `height` and calibrated airspeed `cas` with the elevator (and `more` controls) free.
    TrimResult trim_at(TrimTarget::Mode mode, double height, double cas, std::vector<const char*> settings_names,
                       std::vector<double> settings_values, std::vector<const char*> more = {}) const
    {
        Simulation sim(vehicle, env, 0.01);
        InitialConditions ic;
        ic.position = {37.6 * deg, -122.4 * deg, height};
        ic.velocity_kind = InitialConditions::VelocityKind::airspeed;
        ic.true_airspeed = cas;
        ic.state_values.emplace_back(0, 2300 * 2 * std::numbers::pi / 60); // shaft speed, first guess
        TrimTarget t;
        t.mode = mode;
        t.airspeed_kind = TrimTarget::Airspeed::calibrated;
        t.airspeed = cas;
        t.height = height;
        t.controls.push_back({id("controls/elevator"), -1.0, 1.0, std::nullopt});
        for (const char* c : more)
            t.controls.push_back({id(c), std::string(c) == "controls/throttle" ? 0.0 : -1.0, 1.0, std::nullopt});
        for (std::size_t i = 0; i < settings_names.size(); ++i)
            t.settings.push_back({id(settings_names[i]), settings_values[i]});
        return trim(sim, ic, t);
    }

    // Straight and level at 100 KTAS, 3000 ft, heading 090, all four controls trimmed.
    TrimResult trim_level_100kt(Simulation& sim) const
    {
        InitialConditions ic;
        ic.position = {37.6 * deg, -122.4 * deg, 3000 * ft};
        ic.velocity_kind = InitialConditions::VelocityKind::airspeed;
        ic.true_airspeed = 100 * kt;
        ic.attitude.yaw = 90 * deg;
        ic.state_values.emplace_back(0, 2300 * 2 * std::numbers::pi / 60);
        TrimTarget t;
        t.airspeed = 100 * kt;
        t.height = 3000 * ft;
        t.heading = 90 * deg;
        for (const char* n : {"controls/elevator", "controls/throttle", "controls/aileron", "controls/rudder"})
            t.controls.push_back({id(n), std::string(n) == "controls/throttle" ? 0.0 : -1.0, 1.0, std::nullopt});
        return trim(sim, ic, t);
    }

    // The lowest calibrated airspeed of a steady idle-power glide on the front side of the lift curve
    // (wing angle of attack below the stall's): the stall speed as CL_max defines it.
    double stall_speed(double flaps) const
    {
        double lo = 35 * kt, hi = 75 * kt;
        for (int i = 0; i < 14; ++i) {
            const double mid = 0.5 * (lo + hi);
            const auto r = trim_at(TrimTarget::Mode::climb, 3000 * ft, mid, {"controls/throttle", "controls/flaps"},
                                   {0.0, flaps});
            (r.ok && r.alpha < 15.5 * deg ? hi : lo) = mid;
        }
        return hi;
    }
};

} // namespace

TEST_CASE("the C172S stalls within 3 kt of the handbook: 53 KCAS flaps up, 48 KCAS flaps full", "[c172][handbook]")
{
    const C172 c;
    const double up = c.stall_speed(0.0) / kt, full = c.stall_speed(1.0) / kt;
    INFO("stall flaps up " << up << " KCAS, flaps full " << full << " KCAS");
    CHECK(up == Approx(53.0).margin(3.0));
    CHECK(full == Approx(48.0).margin(3.0));
}

TEST_CASE("the C172S climbs at Vy (74 KIAS) at sea level within 10 % of the handbook's 730 ft/min", "[c172][handbook]")
{
    const C172 c;
    const auto r = c.trim_at(TrimTarget::Mode::climb, 0.0, 74 * kt, {"controls/throttle"}, {1.0});
    REQUIRE(r.ok);
    INFO("climb rate " << r.climb_rate / fpm << " ft/min");
    CHECK(r.climb_rate / fpm == Approx(730.0).epsilon(0.10));
}

TEST_CASE("the C172S glides at 68 KIAS, propeller windmilling, within 10 % of the handbook's L/D of 9.1", "[c172][handbook]")
{
    const C172 c;
    const auto r = c.trim_at(TrimTarget::Mode::climb, 3000 * ft, 68 * kt, {"controls/throttle", "controls/mixture"},
                             {0.0, 0.0});
    REQUIRE(r.ok);
    const double glide_ratio = -1.0 / std::tan(r.flight_path);
    INFO("L/D " << glide_ratio << ", sink " << -r.climb_rate / fpm << " ft/min");
    CHECK(glide_ratio == Approx(9.1).epsilon(0.10));
}

TEST_CASE("the C172S cruises at 8000 ft, full throttle and best-power mixture, within 4 kt of 124 KTAS", "[c172][handbook]")
{
    // The fastest level flight the engine holds (throttle at most full), found by bisection on the airspeed.
    C172 c;
    double lo = 100 * kt, hi = 140 * kt;
    double rpm = 0.0;
    for (int i = 0; i < 12; ++i) {
        const double mid = 0.5 * (lo + hi);
        Simulation sim(c.vehicle, c.env, 0.01);
        InitialConditions ic;
        ic.position = {37.6 * deg, -122.4 * deg, 8000 * ft};
        ic.velocity_kind = InitialConditions::VelocityKind::airspeed;
        ic.true_airspeed = mid;
        ic.state_values.emplace_back(0, 2600 * 2 * std::numbers::pi / 60);
        TrimTarget t;
        t.airspeed = mid;
        t.height = 8000 * ft;
        t.controls = {{c.id("controls/elevator"), -1, 1, std::nullopt}, {c.id("controls/throttle"), 0, 1, std::nullopt}};
        t.settings = {{c.id("controls/mixture"), 0.57}};
        const auto r = trim(sim, ic, t);
        if (r.ok) {
            lo = mid;
            rpm = sim.signal(c.id("propulsion/engine/rpm")) * 60 / (2 * std::numbers::pi);
        } else {
            hi = mid;
        }
    }
    INFO("fastest level flight " << lo / kt << " KTAS at " << rpm << " rpm");
    CHECK(lo / kt == Approx(124.0).margin(4.0));
    CHECK(rpm == Approx(2700.0).margin(50.0));
}

TEST_CASE("the C172S takeoff ground roll is within 10 % of the handbook's 960 ft", "[c172][handbook]")
{
    const Scenario s = load_scenario(test::source_dir() / "scripts/c172/takeoff.xml");
    test::TempDir dir("takeoff");
    Simulation sim(s.vehicle, s.environment, s.step);
    // Fly to lift-off and measure the distance along the ground from brake release.
    sim.reset(s.initial, s.start_time);
    REQUIRE(s.trim);
    const TrimResult t = trim(sim, s.initial, *s.trim, s.start_time);
    REQUIRE(t.ok);
    apply_trim(sim, t, s.start_time);
    const auto& v = *s.vehicle;
    auto set = [&](const char* n, double x) { sim.set_input(*v.signals.find(n), x); };
    set("controls/throttle", 1.0);
    set("autopilot/wing-leveler", 1.0);
    auto on_ground = [&] {
        for (const char* w : {"gear/nose/on-ground", "gear/left/on-ground", "gear/right/on-ground"})
            if (sim.signal(*v.signals.find(w)) > 0.5)
                return true;
        return false;
    };
    Vec3 release = Vec3::Zero();
    bool rotating = false;
    double rotate_start = 0.0;
    while (sim.time() < 60.0) {
        if (sim.time() >= 5.0 && release.isZero()) {
            set("controls/brake-left", 0.0);
            set("controls/brake-right", 0.0);
            release = Eigen::Map<const Vec3>(&sim.state()[rigid::pos]);
        }
        if (!rotating && sim.signal(v.core.calibrated_airspeed) >= 55 * kt) {
            rotating = true;
            rotate_start = sim.time();
        }
        if (rotating) // the script's rotation: elevator to -0.25 over 1.5 s
            set("controls/elevator", -0.25 * std::min(1.0, (sim.time() - rotate_start) / 1.5));
        if (!release.isZero() && !on_ground())
            break;
        REQUIRE(sim.step());
    }
    const Vec3 here = Eigen::Map<const Vec3>(&sim.state()[rigid::pos]);
    const double roll = (here - release).norm() / ft;
    INFO("ground roll " << roll << " ft, lift-off at " << sim.signal(v.core.calibrated_airspeed) / kt << " KCAS");
    CHECK(roll == Approx(960.0).epsilon(0.10));
}

TEST_CASE("a trimmed C172S with no input holds its height within 5 ft and heading within 1 deg for 60 s", "[c172]")
{
    C172 c;
    Simulation sim(c.vehicle, c.env, 0.01);
    REQUIRE(c.trim_level_100kt(sim).ok);
    double worst_h = 0.0, worst_psi = 0.0;
    for (int i = 0; i < 6000; ++i) {
        REQUIRE(sim.step());
        worst_h = std::max(worst_h, std::abs(sim.signal(c.vehicle->core.height) - 3000 * ft));
        worst_psi = std::max(worst_psi, std::abs(sim.signal(c.vehicle->core.yaw) - 90 * deg));
    }
    INFO("height within " << worst_h / ft << " ft, heading within " << worst_psi / deg << " deg");
    CHECK(worst_h < 5 * ft);
    CHECK(worst_psi < 1 * deg);
}

TEST_CASE("the C172S altitude hold recovers a 100 ft step within 30 s, overshooting less than 20 ft", "[c172][autopilot]")
{
    C172 c;
    Simulation sim(c.vehicle, c.env, 0.01);
    REQUIRE(c.trim_level_100kt(sim).ok);
    sim.set_input(c.id("autopilot/altitude"), 3100 * ft);
    sim.set_input(c.id("autopilot/altitude-hold"), 1.0);
    sim.set_input(c.id("autopilot/heading"), 90 * deg);
    sim.set_input(c.id("autopilot/heading-hold"), 1.0);
    sim.set_input(c.id("autopilot/airspeed"), 100 * kt);
    sim.set_input(c.id("autopilot/airspeed-hold-throttle"), 1.0);
    double highest = 0.0, off_at_30 = 0.0;
    for (int i = 0; i < 6000; ++i) {
        REQUIRE(sim.step());
        const double h = sim.signal(c.vehicle->core.height) / ft;
        highest = std::max(highest, h);
        if (i == 2999)
            off_at_30 = std::abs(h - 3100);
    }
    INFO("highest " << highest << " ft, " << off_at_30 << " ft off after 30 s");
    CHECK(highest - 3100 < 20.0);
    CHECK(off_at_30 < 10.0);
}
