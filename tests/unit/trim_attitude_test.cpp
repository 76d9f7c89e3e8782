// The trim's attitude unknowns (pitch, roll, the air-relative track; no α): a quadrotor's hover, held
// for 10 s with no input; the same trim as the air-angle unknowns on the bundled C172 cruise; climb-rate
// and sideslip targets met; and the errors of a target that cannot be flown.
#include <catch2/catch.hpp>

#include "reference_data.h"
#include "script/scenario.h"
#include "script/trim_reader.h"
#include "sim/simulation.h"
#include "trim/trim.h"
#include "trim_fixture.h"
#include "trim_quad.h"
#include "xml/error.h"

#include <algorithm>
#include <cmath>

using namespace kestrel;
using trim_test::deg;
using trim_test::ft;
using trim_test::kt;

namespace {

using Unknowns = TrimTarget::Unknowns;

SignalId id(const Vehicle& v, const char* name) { return *v.signals.find(name); }

std::shared_ptr<const Vehicle> quad() { return test::load_text(trim_quad::quad_xml()); }

InitialConditions base_ic()
{
    InitialConditions ic;
    ic.position = {40.0 * deg, -100.0 * deg, 500.0};
    return ic;
}

TrimTarget quad_target(const Vehicle& v, double airspeed)
{
    TrimTarget t;
    t.airspeed = airspeed;
    t.heading = 30.0 * deg;
    for (const char* c : {"controls/collective", "controls/roll", "controls/pitch", "controls/yaw"})
        t.controls.push_back({id(v, c), std::string(c) == "controls/collective" ? 0.0 : -1.0, 1.0, std::nullopt});
    return t;
}

double max_acceleration(Simulation& sim)
{
    std::vector<double> xdot;
    sim.derivative(xdot);
    double m = 0.0;
    for (std::size_t i = rigid::vel; i < rigid::vel + 6; ++i)
        m = std::max(m, std::abs(xdot[i]));
    return m;
}

const TrimVariable& variable(const TrimResult& r, const std::string& name)
{
    const auto it = std::find_if(r.variables.begin(), r.variables.end(), [&](const TrimVariable& v) { return v.name == name; });
    INFO(name);
    REQUIRE(it != r.variables.end());
    return *it;
}

bool has_variable(const TrimResult& r, const std::string& name)
{
    return std::any_of(r.variables.begin(), r.variables.end(), [&](const TrimVariable& v) { return v.name == name; });
}

// Reads `trim_xml` (line 3 of a script) for the quadrotor, as the script loader would.
TrimTarget read(const std::string& trim_xml)
{
    const auto v = quad();
    XmlDocument doc = XmlDocument::from_text(
        "<?xml version=\"1.0\"?>\n<script name=\"trim\">\n" + trim_xml + "\n</script>\n", "script.xml");
    const TrimTarget t = read_trim(doc.root("script").required_child("trim"), *v);
    doc.check_all_used();
    return t;
}

} // namespace

TEST_CASE("a hover trims four commands, pitch, roll and the shaft speeds, with no alpha and no track", "[trim]")
{
    const auto v = quad();
    Simulation sim(v, Environment{}, 0.01);
    const TrimResult r = trim(sim, base_ic(), quad_target(*v, 0.0));
    INFO(r.message);
    REQUIRE(r.ok);
    CHECK(r.unknowns == Unknowns::attitude);
    CHECK(r.residual < 1e-8);
    // Square: 4 controls, pitch, roll and 4 shaft speeds against 6 accelerations and 4 shaft rates.
    CHECK(r.variables.size() == 10);
    CHECK(r.residuals.size() == 10);
    CHECK_FALSE(has_variable(r, "aero/alpha"));
    CHECK_FALSE(has_variable(r, "velocity/air-track"));
    CHECK(max_acceleration(sim) < 1e-6);
    CHECK(r.alpha == 0.0);
    CHECK(r.beta == 0.0);
    CHECK(r.airspeed == 0.0);
    // The weight shared by four rotors on a level body; the mixer's trims are only what the Earth's
    // rotation and the rotors' gyroscopic coupling ask.
    CHECK(variable(r, "controls/collective").value == Approx(0.5).margin(0.2));
    CHECK(std::abs(variable(r, "controls/roll").value) < 1e-3);
    CHECK(std::abs(variable(r, "controls/pitch").value) < 1e-3);
    CHECK(std::abs(r.pitch) < 0.01 * deg);
    CHECK(std::abs(r.roll) < 0.01 * deg);
    CHECK(r.heading == Approx(30.0 * deg));
    const double thrust = sim.signal(id(*v, "propulsion/prop-fl/thrust")) + sim.signal(id(*v, "propulsion/prop-fr/thrust")) +
                          sim.signal(id(*v, "propulsion/prop-rl/thrust")) + sim.signal(id(*v, "propulsion/prop-rr/thrust"));
    // (the weight less the centrifugal force of the Earth's rotation, 0.2 % at 40°)
    CHECK(thrust == Approx(60.0 * sim.signal(v->core.gravity)).epsilon(3e-3));
    CHECK(thrust < 60.0 * sim.signal(v->core.gravity));
}

TEST_CASE("a trimmed hover flown for 10 s with no input stays put", "[trim]")
{
    const auto v = quad();
    Simulation sim(v, Environment{}, 0.01);
    REQUIRE(trim(sim, base_ic(), quad_target(*v, 0.0)).ok);
    const CoreSignals& c = v->core;
    const Vec3 start = Eigen::Map<const Vec3>(&sim.state()[rigid::pos]);
    const double h0 = sim.signal(c.height), phi0 = sim.signal(c.roll), theta0 = sim.signal(c.pitch);
    const double psi0 = sim.signal(c.yaw);
    double drift = 0.0, dh = 0.0, attitude = 0.0;
    for (int i = 0; i < 1000; ++i) {
        REQUIRE(sim.step());
        drift = std::max(drift, (Eigen::Map<const Vec3>(&sim.state()[rigid::pos]) - start).norm());
        dh = std::max(dh, std::abs(sim.signal(c.height) - h0));
        attitude = std::max({attitude, std::abs(sim.signal(c.roll) - phi0), std::abs(sim.signal(c.pitch) - theta0),
                             std::abs(std::remainder(sim.signal(c.yaw) - psi0, 2.0 * std::numbers::pi))});
    }
    INFO("in 10 s: moved " << drift << " m, height " << dh << " m, attitude " << attitude / deg << " deg");
    CHECK(drift < 0.01);
    CHECK(dh < 0.01);
    CHECK(attitude < 0.01 * deg);
}

TEST_CASE("at cruise the attitude unknowns give the C172's air-angle trim, and auto keeps the air angles", "[trim][c172]")
{
    const Scenario s = load_scenario(test::source_dir() / "scripts/c172/cruise.xml");
    REQUIRE(s.trim);
    REQUIRE(s.trim->unknowns == Unknowns::automatic);
    Simulation sim(s.vehicle, s.environment, s.step);
    TrimTarget air = *s.trim, att = *s.trim;
    air.unknowns = Unknowns::air_angles;
    att.unknowns = Unknowns::attitude;
    const TrimResult automatic = trim(sim, s.initial, *s.trim, s.start_time);
    const TrimResult a = trim(sim, s.initial, air, s.start_time);
    const TrimResult b = trim(sim, s.initial, att, s.start_time);
    INFO(a.message << "\n" << b.message);
    REQUIRE(a.ok);
    REQUIRE(b.ok);
    // auto at 120 kt is the air angles, to the bit: every existing script trims as it did.
    CHECK(automatic.unknowns == Unknowns::air_angles);
    REQUIRE(automatic.variables.size() == a.variables.size());
    for (std::size_t i = 0; i < a.variables.size(); ++i)
        CHECK(automatic.variables[i].value == a.variables[i].value);
    CHECK(b.unknowns == Unknowns::attitude);
    CHECK(has_variable(a, "aero/alpha"));
    CHECK_FALSE(has_variable(b, "aero/alpha"));
    CHECK(has_variable(b, "velocity/air-track"));
    for (const char* c : {"controls/elevator", "controls/throttle", "controls/aileron", "controls/rudder"}) {
        INFO(c);
        CHECK(variable(b, c).value == Approx(variable(a, c).value).margin(1e-7));
    }
    const double rpm_a = variable(a, "propulsion/crankshaft/speed").value;
    CHECK(variable(b, "propulsion/crankshaft/speed").value == Approx(rpm_a).epsilon(1e-8));
    CHECK(b.pitch == Approx(a.pitch).margin(1e-9));
    CHECK(b.roll == Approx(a.roll).margin(1e-9));
    CHECK(b.alpha == Approx(a.alpha).margin(1e-9));
    CHECK(b.beta == Approx(a.beta).margin(1e-9));
    CHECK(b.track == Approx(a.track).margin(1e-9));
    CHECK(std::abs(b.climb_rate) < 1e-9);
    CHECK(b.airspeed == a.airspeed);
    // The trimmed state flies as the script's does.
    CHECK(max_acceleration(sim) < 1e-6);
    CHECK(sim.signal(s.vehicle->core.true_airspeed) == Approx(120.0 * kt).epsilon(1e-12));
}

TEST_CASE("a climb-rate target is met with either set of unknowns", "[trim][c172]")
{
    const Scenario s = load_scenario(test::source_dir() / "scripts/c172/cruise.xml");
    Simulation sim(s.vehicle, s.environment, s.step);
    TrimTarget t = *s.trim;
    t.airspeed = 90.0 * kt;
    t.climb_rate = 300.0 * ft / 60.0;
    std::vector<TrimResult> results;
    for (const Unknowns u : {Unknowns::air_angles, Unknowns::attitude}) {
        t.unknowns = u;
        results.push_back(trim(sim, s.initial, t, s.start_time));
        const TrimResult& r = results.back();
        INFO(trim_unknowns_name(u) << ": " << r.message);
        REQUIRE(r.ok);
        CHECK(r.unknowns == u);
        CHECK(sim.signal(s.vehicle->core.climb_rate) == Approx(t.climb_rate).epsilon(1e-9));
        CHECK(r.climb_rate == Approx(t.climb_rate).epsilon(1e-9));
        CHECK(r.flight_path == Approx(std::asin(t.climb_rate / (90.0 * kt))).epsilon(1e-6));
        CHECK(max_acceleration(sim) < 1e-6);
    }
    CHECK(results[1].variables[1].value == Approx(results[0].variables[1].value).margin(1e-7)); // throttle
    CHECK(results[1].pitch == Approx(results[0].pitch).margin(1e-9));

    // The quadrotor climbs at 2 m/s while flying 10 m/s, and descends at 1 m/s flying 3 m/s.
    const auto v = quad();
    Simulation q(v, Environment{}, 0.01);
    TrimTarget climb = quad_target(*v, 10.0);
    climb.unknowns = Unknowns::attitude;
    climb.climb_rate = 2.0;
    const TrimResult r = trim(q, base_ic(), climb);
    INFO(r.message);
    REQUIRE(r.ok);
    CHECK(q.signal(v->core.climb_rate) == Approx(2.0).epsilon(1e-9));
    CHECK(q.signal(v->core.true_airspeed) == Approx(10.0).epsilon(1e-12));
    CHECK(std::abs(q.signal(v->core.beta)) < 1e-9);
    // Straight up the air velocity has no horizontal direction: no track, as in a hover.
    TrimTarget up = quad_target(*v, 2.0);
    up.unknowns = Unknowns::attitude;
    up.climb_rate = 2.0;
    const TrimResult u = trim(q, base_ic(), up);
    INFO(u.message);
    REQUIRE(u.ok);
    CHECK_FALSE(has_variable(u, "velocity/air-track"));
    CHECK(u.flight_path == Approx(90.0 * deg).epsilon(1e-9));
    CHECK(q.signal(v->core.climb_rate) == Approx(2.0).epsilon(1e-9));
    up.sideslip = 5.0 * deg;
    CHECK_THROWS_WITH(trim(q, base_ic(), up), Catch::Contains("sideslip has no meaning in a hover or a vertical climb"));
    TrimTarget down = quad_target(*v, 3.0);
    down.climb_rate = -1.0;
    const TrimResult d = trim(q, base_ic(), down);
    INFO(d.message);
    REQUIRE(d.ok);
    CHECK(d.unknowns == Unknowns::air_angles); // auto, in flight
    CHECK(q.signal(v->core.climb_rate) == Approx(-1.0).epsilon(1e-9));
}

TEST_CASE("a sideslip target is met by the track while the heading is held", "[trim]")
{
    const auto v = quad();
    Simulation sim(v, Environment{}, 0.01);
    TrimTarget t = quad_target(*v, 8.0);
    t.unknowns = Unknowns::attitude;
    t.sideslip = 20.0 * deg;
    const TrimResult r = trim(sim, base_ic(), t);
    INFO(r.message);
    REQUIRE(r.ok);
    REQUIRE(r.residuals.back().name == "aero/beta-error");
    CHECK(std::abs(r.residuals.back().value) < 1e-8);
    const CoreSignals& c = v->core;
    CHECK(sim.signal(c.beta) == Approx(20.0 * deg).epsilon(1e-9));
    CHECK(sim.signal(c.yaw) == Approx(30.0 * deg).epsilon(1e-12));
    CHECK(sim.signal(c.true_airspeed) == Approx(8.0).epsilon(1e-12));
    CHECK(std::abs(sim.signal(c.climb_rate)) < 1e-9);
    // Nearly level, the body flies 20° off its track: χ ≈ β.
    CHECK(variable(r, "velocity/air-track").value == Approx(20.0 * deg).margin(0.5 * deg));
    CHECK(r.track == variable(r, "velocity/air-track").value);
    CHECK(max_acceleration(sim) < 1e-6);
}

TEST_CASE("a coordinated turn with the attitude unknowns is the air-angle one", "[trim]")
{
    const auto v = trim_test::load_airplane();
    Simulation sim(v, Environment{}, 0.01);
    TrimTarget t;
    t.mode = TrimTarget::Mode::turn;
    t.airspeed = 100.0 * kt;
    t.height = 3000.0 * ft;
    t.bank = 30.0 * deg;
    for (const char* c : {"controls/elevator", "controls/throttle", "controls/aileron", "controls/rudder"})
        t.controls.push_back({id(*v, c), std::string(c) == "controls/throttle" ? 0.0 : -1.0, 1.0, std::nullopt});
    InitialConditions ic;
    ic.position = {40.0 * deg, -100.0 * deg, 3000.0 * ft};
    const TrimResult a = trim(sim, ic, t);
    t.unknowns = Unknowns::attitude;
    const TrimResult b = trim(sim, ic, t);
    INFO(a.message << "\n" << b.message);
    REQUIRE(a.ok);
    REQUIRE(b.ok);
    CHECK(b.turn_rate == Approx(a.turn_rate).epsilon(1e-8));
    CHECK(b.alpha == Approx(a.alpha).margin(1e-9));
    CHECK(std::abs(sim.signal(v->core.beta)) < 1e-9);
    CHECK(sim.signal(v->core.roll) == Approx(30.0 * deg).margin(1e-12));
}

TEST_CASE("a target that cannot be flown is refused: a climb rate above the airspeed, alpha in a hover", "[trim]")
{
    const auto v = quad();
    Simulation sim(v, Environment{}, 0.01);
    TrimTarget t = quad_target(*v, 5.0);
    t.climb_rate = 6.0;
    CHECK_THROWS_WITH(trim(sim, base_ic(), t), Catch::Contains("exceeds the airspeed"));
    t.airspeed = 0.0;
    t.climb_rate = 0.5;
    CHECK_THROWS_WITH(trim(sim, base_ic(), t), Catch::Contains("a hover has none"));
    t.climb_rate = 0.0;
    t.unknowns = Unknowns::air_angles;
    CHECK_THROWS_WITH(trim(sim, base_ic(), t), Catch::Contains("alpha is not defined at zero airspeed"));
    t.unknowns = Unknowns::automatic;
    t.mode = TrimTarget::Mode::turn;
    t.bank = 10.0 * deg;
    CHECK_THROWS_WITH(trim(sim, base_ic(), t), Catch::Contains("only a level trim may hover"));
    t.mode = TrimTarget::Mode::climb;
    t.airspeed = 10.0;
    t.unknowns = Unknowns::attitude;
    CHECK_THROWS_WITH(trim(sim, base_ic(), t), Catch::Contains("use mode=\"level\" with climb_rate"));
    // A calibrated airspeed is checked once it is a true one.
    t = quad_target(*v, 5.0);
    t.airspeed_kind = TrimTarget::Airspeed::calibrated;
    t.height = 1000.0; // 5 m/s calibrated is 5.25 m/s true there
    t.climb_rate = 5.2;
    CHECK_NOTHROW(trim(sim, base_ic(), t));
    t.climb_rate = 5.3;
    CHECK_THROWS_WITH(trim(sim, base_ic(), t), Catch::Contains("exceeds the true airspeed"));
}

TEST_CASE("<trim unknowns climb_rate> are read in SI, and a bad one is a located error", "[trim][xml]")
{
    const TrimTarget h = read(R"(<trim mode="level" airspeed="0 kt"/>)");
    CHECK(h.airspeed == 0.0);
    CHECK(h.unknowns == Unknowns::automatic);
    const TrimTarget c = read(R"(<trim mode="level" airspeed="60 kt" climb_rate="500 ft/min" unknowns="attitude"/>)");
    CHECK(c.unknowns == Unknowns::attitude);
    CHECK(c.climb_rate == Approx(500.0 * ft / 60.0));
    CHECK(read(R"(<trim mode="turn" airspeed="60 kt" bank="20 deg" unknowns="air_angles"/>)").unknowns ==
          Unknowns::air_angles);

    const std::pair<const char*, const char*> bad[] = {
        {R"(<trim mode="level" airspeed="5 m/s" climb_rate="6 m/s"/>)", "climb_rate (6 m/s) must not exceed the airspeed (5 m/s)"},
        {R"(<trim mode="level" airspeed="0 kt" climb_rate="1 m/s"/>)", "a hover has none"},
        {R"(<trim mode="level" airspeed="0 kt" unknowns="air_angles"/>)", "alpha is not defined at zero airspeed"},
        {R"(<trim mode="level" airspeed="0 kt" sideslip="5 deg"/>)", "sideslip has no meaning in a hover"},
        {R"(<trim mode="level" airspeed="10 kt" unknowns="angles"/>)", "attribute 'unknowns' is 'angles'"},
        {R"(<trim mode="climb" airspeed="70 kt" unknowns="attitude"/>)", "a climb trim solves for alpha"},
        {R"(<trim mode="climb" airspeed="70 kt" climb_rate="1 m/s"/>)", "attribute 'climb_rate' is for mode=\"level\""},
        {R"(<trim mode="turn" airspeed="0 kt" bank="10 deg"/>)", "only a level trim may hover"},
        {R"(<trim mode="ground" unknowns="attitude"/>)", "attribute 'unknowns' has no meaning on the ground"},
        {R"(<trim mode="level" airspeed="10 kt" climb_rate="1"/>)", "needs a unit of velocity"},
        {R"(<trim mode="level" airspeed="50 kt" unknowns="attitude" axes="longitudinal" sideslip="2 deg"/>)",
         "holds the wings level at zero sideslip"},
    };
    for (const auto& [xml, message] : bad) {
        INFO(xml);
        try {
            read(xml);
            FAIL("no error");
        } catch (const LoadError& e) {
            INFO(e.what());
            CHECK(e.line() == 3);
            CHECK(e.message().find(message) != std::string::npos);
        }
    }
}
