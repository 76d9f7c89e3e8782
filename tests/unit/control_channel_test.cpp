// Control channels: a normalized pilot input mapped to a deflection through a 1-D table, clamped at its
// ends, seen by the aerodynamics declared after it; and every bad channel is a located error.
#include <catch2/catch.hpp>

#include "components/controls/control_channel.h"
#include "sim/simulation.h"
#include "sim/vehicle.h"
#include "temp_files.h"

#include <numbers>
#include <string>

using namespace kestrel;
using kestrel::test::TempDir;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

std::string aircraft_xml(const std::string& components)
{
    return "<?xml version=\"1.0\"?>\n<aircraft name=\"channel test\">\n"
           "  <mass><total unit=\"kg\">10</total><inertia unit=\"kg*m2\"><ixx>1</ixx><iyy>2</iyy><izz>2.5</izz>"
           "</inertia></mass>\n"
           "  <inputs>\n    <signal name=\"controls/elevator\" initial=\"0\"/>\n"
           "    <signal name=\"controls/flaps\" initial=\"0\"/>\n  </inputs>\n"
           "  <components>\n" +
           components + "  </components>\n</aircraft>\n";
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

std::shared_ptr<const Vehicle> load(const TempDir& dir, const std::string& xml)
{
    Registry r;
    register_builtin_components(r);
    return load_vehicle(kestrel::test::write_file(dir.path / "a.xml", xml), r);
}

SignalId id(const Vehicle& v, const char* name)
{
    const auto s = v.signals.find(name);
    REQUIRE(s);
    return *s;
}

std::string load_error(const TempDir& dir, const std::string& xml)
{
    try {
        load(dir, xml);
    } catch (const LoadError& e) {
        CHECK(e.line() > 0);
        return e.what();
    }
    FAIL("no LoadError for a bad input");
    return {};
}

} // namespace

TEST_CASE("a control channel maps the stick through its table and clamps beyond the ends", "[controls]")
{
    TempDir dir("channel-map");
    const auto v = load(dir, aircraft_xml(k_elevator));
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
    TempDir dir("channel-aero");
    const auto v = load(dir, aircraft_xml(k_elevator + k_tail));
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
    TempDir dir("channel-bad");
    const auto channel = [](const std::string& attrs, const std::string& of = "input") {
        return "    <control_channel name=\"elevator\" " + attrs + ">\n      <table><breakpoints of=\"" + of +
               "\">-1 1</breakpoints><values>-20 20</values></table>\n    </control_channel>\n";
    };
    SECTION("unknown input signal")
    {
        const auto msg = load_error(
            dir, aircraft_xml(channel("input=\"controls/elevatr\" output=\"surfaces/elevator\" unit=\"deg\"")));
        CHECK_THAT(msg, Catch::Contains("<control_channel name=\"elevator\">") &&
                            Catch::Contains("unknown signal 'controls/elevatr'") && Catch::Contains("controls/elevator"));
    }
    SECTION("an output that clashes with an input, a core signal or another channel")
    {
        auto msg = load_error(dir, aircraft_xml(channel("input=\"controls/elevator\" output=\"controls/flaps\"")));
        CHECK_THAT(msg, Catch::Contains("<control_channel name=\"elevator\">") &&
                            Catch::Contains("output 'controls/flaps' clashes") && Catch::Contains("input"));
        msg = load_error(dir, aircraft_xml(channel("input=\"controls/elevator\" output=\"mass/total\"")));
        CHECK_THAT(msg, Catch::Contains("output 'mass/total' clashes"));
        msg = load_error(dir, aircraft_xml(k_elevator + "    <control_channel name=\"again\" input=\"controls/flaps\" "
                                                        "output=\"surfaces/elevator\"><table><breakpoints of=\"input\">"
                                                        "0 1</breakpoints><values>0 1</values></table>"
                                                        "</control_channel>\n"));
        CHECK_THAT(msg, Catch::Contains("<control_channel name=\"again\">") &&
                            Catch::Contains("output 'surfaces/elevator' clashes"));
    }
    SECTION("a table with an unknown axis, or more than one")
    {
        auto msg = load_error(
            dir, aircraft_xml(channel("input=\"controls/elevator\" output=\"surfaces/elevator\" unit=\"deg\"", "alpha")));
        CHECK_THAT(msg, Catch::Contains("<breakpoints>") && Catch::Contains("unknown table axis 'alpha'"));
        msg = load_error(dir, aircraft_xml("    <control_channel name=\"elevator\" input=\"controls/elevator\" "
                                           "output=\"surfaces/elevator\"><table><breakpoints of=\"input\">0 1"
                                           "</breakpoints><breakpoints of=\"input\">0 1</breakpoints><values>0 1\n"
                                           "0 1</values></table></control_channel>\n"));
        CHECK_THAT(msg, Catch::Contains("<table>") && Catch::Contains("exactly one"));
    }
    SECTION("values in a unit of the wrong dimension")
    {
        const auto msg = load_error(dir, aircraft_xml("    <control_channel name=\"elevator\" input=\"controls/elevator\" "
                                                      "output=\"surfaces/elevator\" unit=\"deg\"><table><breakpoints "
                                                      "of=\"input\">0 1</breakpoints><values unit=\"m\">0 1</values>"
                                                      "</table></control_channel>\n"));
        CHECK_THAT(msg, Catch::Contains("<values>") && Catch::Contains("expected a unit of angle"));
    }
    SECTION("an aerodynamic term that reads the deflection above its channel")
    {
        const auto msg = load_error(dir, aircraft_xml(k_tail + k_elevator));
        CHECK_THAT(msg, Catch::Contains("unknown signal 'surfaces/elevator'"));
    }
}
