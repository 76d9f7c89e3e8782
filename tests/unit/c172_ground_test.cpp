// The C172S at rest on its gear: parked with the brakes on, on a 2 deg slope and in a 15 kt crosswind,
// it creeps less than 1 cm a minute and shakes less than 1 mm.
#include "reference_data.h"
#include "sim/simulation.h"
#include "trim/trim.h"

#include <catch2/catch.hpp>

#include <numbers>

using namespace kestrel;

TEST_CASE("the C172S parked with brakes on a 2 deg slope in a 15 kt crosswind creeps < 1 cm/min and shakes < 1 mm", "[c172][gear]")
{
    constexpr double deg = std::numbers::pi / 180.0, kt = 1852.0 / 3600.0;
    auto vehicle = load_vehicle(test::source_dir() / "aircraft/c172/c172.xml");
    Environment env;
    env.ground.slope = 2 * deg;
    env.ground.downhill = 0.0;                              // nose downhill
    env.wind = Wind::steady(Wind::from_direction(15 * kt, 90 * deg)); // from the right
    Simulation sim(vehicle, env, 0.01);
    InitialConditions ic;
    ic.position = {37.6 * deg, -122.4 * deg, 1.2};
    TrimTarget t;
    t.mode = TrimTarget::Mode::ground;
    t.settings = {{*vehicle->signals.find("controls/brake-left"), 1.0}, {*vehicle->signals.find("controls/brake-right"), 1.0}};
    const auto r = trim(sim, ic, t);
    INFO(r.message);
    REQUIRE(r.ok);
    for (int i = 0; i < 1000; ++i) // let the tyres take up the wind's side force
        REQUIRE(sim.step());
    const Vec3 start = Eigen::Map<const Vec3>(&sim.state()[rigid::pos]);
    double shake = 0.0;
    for (int i = 0; i < 6000; ++i) {
        REQUIRE(sim.step());
        const Vec3 now = Eigen::Map<const Vec3>(&sim.state()[rigid::pos]);
        shake = std::max(shake, (now - start).norm());
    }
    const double creep = (Eigen::Map<const Vec3>(&sim.state()[rigid::pos]) - start).norm();
    INFO("creep " << creep * 1000 << " mm in 60 s, largest excursion " << shake * 1000 << " mm");
    CHECK(creep < 0.01);
    CHECK(shake < 0.001);
}
