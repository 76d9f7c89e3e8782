// Control channels: a normalized pilot input mapped to a deflection through a 1-D table, clamped at its
// ends, seen by the aerodynamics declared after it; and every bad channel is a located error.
#include <catch2/catch.hpp>

#include "components/controls/control_channel.h"
#include "sim/simulation.h"
#include "model/vehicle.h"
#include "test_kit.h"

#include <numbers>
#include <string>

using namespace kestrel;
using namespace kestrel::test;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

std::string channel_aircraft(const std::string& components)
{
    return aircraft_xml({.name = "channel test",
                         .mass = "<total unit=\"kg\">10</total><inertia unit=\"kg*m2\"><ixx>1</ixx><iyy>2</iyy>"
                                 "<izz>2.5</izz></inertia>",
                         .inputs = "    <signal name=\"controls/elevator\" initial=\"0\"/>\n"
                                   "    <signal name=\"controls/flaps\" initial=\"0\"/>",
                         .components = components});
}

const std::string k_elevator =
    "    <control_channel name=\"elevator\" input=\"controls/elevator\" output=\"surfaces/elevator\" unit=\"deg\">\n"
    "      <table><breakpoints of=\"input\">-1 0 1</breakpoints><values>-28 0 23</values></table>\n"
    "    </control_channel>\n"
    "    <control_channel name=\"flaps\" input=\"controls/flaps\" output=\"surfaces/flaps\" unit=\"deg\">\n"
    "      <table><breakpoints of=\"controls/flaps\">0 1</breakpoints><values>0 30</values></table>\n"
    "    </control_channel>\n";

// A body-axis C_Z that is only the elevator term: C_Z = -0.5/rad · δe, declared below the channel.
const std::string k_tail = "    <aerodynamics name=\"tail\" axes=\"body\"><reference_area unit=\"m2\">2</reference_area>"
                           "<z><derivative of=\"surfaces/elevator\" unit=\"1/rad\">-0.5</derivative></z></aerodynamics>\n";

SignalId id(const Vehicle& v, const char* name)
{
    const auto s = v.signals.find(name);
    REQUIRE(s);
    return *s;
}

} // namespace

TEST_CASE("a control channel maps the stick through its table and clamps beyond the ends", "[controls]")
{
    const auto v = load_text(channel_aircraft(k_elevator));
    Simulation sim(v, Environment{}, 0.01);
    InitialConditions ic;
    ic.position.h = 1000.0;
    sim.reset(ic);
    const SignalId stick = id(*v, "controls/elevator"), flaps = id(*v, "controls/flaps");
    const SignalId elevator = id(*v, "surfaces/elevator"), flap = id(*v, "surfaces/flaps");
    CHECK(v->signals.info(elevator).dim == dim::angle);

    const struct {
        double in, out_deg;
    } cases[] = {{-1.0, -28.0}, {-0.5, -14.0}, {0.0, 0.0}, {0.5, 11.5}, {1.0, 23.0}, {1.7, 23.0}, {-3.0, -28.0}};
    for (const auto& c : cases) {
        sim.set_input(stick, c.in);
        INFO("stick " << c.in);
        CHECK(sim.signal(elevator) == Approx(c.out_deg * deg).margin(1e-15));
    }
    sim.set_input(flaps, 0.5);
    CHECK(sim.signal(flap) == Approx(15.0 * deg));
    sim.set_input(flaps, 2.0);
    CHECK(sim.signal(flap) == Approx(30.0 * deg));
}

TEST_CASE("an aerodynamic derivative of the deflection, declared after the channel, sees it in the same evaluation",
          "[controls][aero]")
{
    const auto v = load_text(channel_aircraft(k_elevator + k_tail));
    Simulation sim(v, Environment{}, 0.01);
    InitialConditions ic;
    ic.position.h = 1000.0;
    ic.vel_ned = Vec3(60.0, 0.0, 0.0); // level, heading north: 60 m/s along body x, α = 0
    sim.reset(ic);
    const SignalId force_z = id(*v, "aero/tail/force-z");
    CHECK(sim.signal(force_z) == Approx(0.0).margin(1e-9));

    sim.set_input(id(*v, "controls/elevator"), 1.0); // 23° trailing edge down
    const double qbar = sim.signal(v->core.dynamic_pressure);
    const double expected = qbar * 2.0 * (-0.5 * 23.0 * deg);
    INFO("q = " << qbar << " Pa, F_z = " << sim.signal(force_z) << " N, expected " << expected << " N");
    CHECK(qbar > 1000.0);
    CHECK(sim.signal(force_z) == Approx(expected).epsilon(1e-12));
}

TEST_CASE("bad control channels are located errors that name the element", "[controls][bad-input]")
{
    const auto channel = [](const std::string& attrs, const std::string& of = "input") {
        return "    <control_channel name=\"elevator\" " + attrs + ">\n      <table><breakpoints of=\"" + of +
               "\">-1 1</breakpoints><values>-20 20</values></table>\n    </control_channel>\n";
    };
    SECTION("unknown input signal")
    {
        require_load_error(
            channel_aircraft(channel("input=\"controls/elevatr\" output=\"surfaces/elevator\" unit=\"deg\"")),
            {"<control_channel name=\"elevator\">", "unknown signal 'controls/elevatr'", "controls/elevator"});
    }
    SECTION("an output that clashes with an input, a core signal or another channel")
    {
        require_load_error(channel_aircraft(channel("input=\"controls/elevator\" output=\"controls/flaps\"")),
                           {"<control_channel name=\"elevator\">", "output 'controls/flaps' clashes", "input"});
        require_load_error(channel_aircraft(channel("input=\"controls/elevator\" output=\"mass/total\"")),
                           {"output 'mass/total' clashes"});
        require_load_error(channel_aircraft(k_elevator +
                                            "    <control_channel name=\"again\" input=\"controls/flaps\" "
                                            "output=\"surfaces/elevator\"><table><breakpoints of=\"input\">"
                                            "0 1</breakpoints><values>0 1</values></table>"
                                            "</control_channel>\n"),
                           {"<control_channel name=\"again\">", "output 'surfaces/elevator' clashes"});
    }
    SECTION("a table with an unknown axis, or more than one")
    {
        require_load_error(
            channel_aircraft(channel("input=\"controls/elevator\" output=\"surfaces/elevator\" unit=\"deg\"", "alpha")),
            {"<breakpoints>", "unknown table axis 'alpha'"});
        require_load_error(channel_aircraft("    <control_channel name=\"elevator\" input=\"controls/elevator\" "
                                            "output=\"surfaces/elevator\"><table><breakpoints of=\"input\">0 1"
                                            "</breakpoints><breakpoints of=\"input\">0 1</breakpoints><values>0 1\n"
                                            "0 1</values></table></control_channel>\n"),
                           {"<table>", "exactly one"});
    }
    SECTION("values in a unit of the wrong dimension")
    {
        require_load_error(channel_aircraft("    <control_channel name=\"elevator\" input=\"controls/elevator\" "
                                            "output=\"surfaces/elevator\" unit=\"deg\"><table><breakpoints "
                                            "of=\"input\">0 1</breakpoints><values unit=\"m\">0 1</values>"
                                            "</table></control_channel>\n"),
                           {"<values>", "expected a unit of angle"});
    }
    SECTION("an aerodynamic term that reads the deflection above its channel")
    {
        require_load_error(channel_aircraft(k_tail + k_elevator), {"unknown signal 'surfaces/elevator'"});
    }
}
