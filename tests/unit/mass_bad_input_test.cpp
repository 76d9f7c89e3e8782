// Bad point masses, fuel tanks and structure groups: each is a located LoadError naming the element.
#include <catch2/catch.hpp>

#include "mass_test_support.h"

using namespace kestrel;
using namespace kestrel::test;
using namespace kestrel::test::mass_items;

TEST_CASE("bad mass items are located errors that name the element", "[mass][bad-input]")
{
    TempDir dir("mass-bad");
    const std::string flow = "    <signal name=\"propulsion/engine/fuel-flow\" unit=\"kg/s\"/>\n";
    const auto tank = [](const std::string& attrs, const std::string& body) {
        return "    <fuel_tank name=\"main\"" + attrs + ">" + body + "</fuel_tank>\n";
    };
    const std::string where = "<location unit=\"m\">0 0 0</location>";

    SECTION("negative fixed mass")
    {
        const auto msg = load_error(dir, aircraft_xml("", "    <point_mass name=\"pilot\">" + where +
                                                              "<mass unit=\"kg\">-5</mass></point_mass>\n"));
        CHECK_THAT(msg, Catch::Contains("<mass>") && Catch::Contains("must not be negative"));
        CHECK_THAT(msg, Catch::Contains("point_mass"));
    }
    SECTION("a mass signal that starts negative")
    {
        const auto msg = load_error(dir, aircraft_xml("    <signal name=\"payload/pilot\" unit=\"kg\" initial=\"-1\"/>\n",
                                                      "    <point_mass name=\"pilot\" mass=\"payload/pilot\">" + where +
                                                          "</point_mass>\n"));
        CHECK_THAT(msg, Catch::Contains("<point_mass name=\"pilot\">") && Catch::Contains("starts negative"));
    }
    SECTION("a mass signal of the wrong dimension or not an input")
    {
        auto msg = load_error(dir, aircraft_xml("    <signal name=\"payload/pilot\" unit=\"m\"/>\n",
                                                "    <point_mass name=\"pilot\" mass=\"payload/pilot\">" + where +
                                                    "</point_mass>\n"));
        CHECK_THAT(msg, Catch::Contains("<point_mass name=\"pilot\">") && Catch::Contains("expected a mass"));
        msg = load_error(dir, aircraft_xml("", "    <point_mass name=\"pilot\" mass=\"mass/total\">" + where +
                                                   "</point_mass>\n"));
        CHECK_THAT(msg, Catch::Contains("must name an input signal"));
    }
    SECTION("both a mass signal and a <mass>, or neither")
    {
        auto msg = load_error(dir, aircraft_xml("    <signal name=\"payload/pilot\" unit=\"kg\"/>\n",
                                                "    <point_mass name=\"pilot\" mass=\"payload/pilot\">" + where +
                                                    "<mass unit=\"kg\">1</mass></point_mass>\n"));
        CHECK_THAT(msg, Catch::Contains("<point_mass name=\"pilot\">") && Catch::Contains("not both"));
        msg = load_error(dir, aircraft_xml("", "    <point_mass name=\"pilot\">" + where + "</point_mass>\n"));
        CHECK_THAT(msg, Catch::Contains("missing the mass"));
    }
    SECTION("capacity below contents")
    {
        const auto msg = load_error(dir, aircraft_xml(flow, tank(" flow=\"propulsion/engine/fuel-flow\"",
                                                                 where + "<capacity unit=\"kg\">50</capacity>"
                                                                         "<contents unit=\"kg\">60</contents>")));
        CHECK_THAT(msg, Catch::Contains("<fuel_tank name=\"main\">/<contents>") &&
                            Catch::Contains("the contents (60 kg) exceed the capacity (50 kg)"));
    }
    SECTION("negative contents, zero capacity")
    {
        auto msg = load_error(dir, aircraft_xml(flow, tank("", where + "<capacity unit=\"kg\">50</capacity>"
                                                                       "<contents unit=\"kg\">-1</contents>")));
        CHECK_THAT(msg, Catch::Contains("<contents>") && Catch::Contains("must not be negative"));
        msg = load_error(dir, aircraft_xml(flow, tank("", where + "<capacity unit=\"kg\">0</capacity>")));
        CHECK_THAT(msg, Catch::Contains("<capacity>") && Catch::Contains("must be positive"));
    }
    SECTION("unknown flow signal")
    {
        const auto msg = load_error(dir, aircraft_xml(flow, tank(" flow=\"propulsion/engine/fuel-flw\"",
                                                                 where + "<capacity unit=\"kg\">50</capacity>")));
        CHECK_THAT(msg, Catch::Contains("<fuel_tank name=\"main\">") &&
                            Catch::Contains("unknown signal 'propulsion/engine/fuel-flw'") &&
                            Catch::Contains("propulsion/engine/fuel-flow"));
    }
    SECTION("a flow that is not a mass flow")
    {
        const auto msg = load_error(dir, aircraft_xml("    <signal name=\"controls/throttle\"/>\n",
                                                      tank(" flow=\"controls/throttle\"",
                                                           where + "<capacity unit=\"kg\">50</capacity>")));
        CHECK_THAT(msg, Catch::Contains("<fuel_tank name=\"main\">") && Catch::Contains("expected a mass flow"));
    }
    SECTION("two tanks that draw one flow")
    {
        const std::string body = where + "<capacity unit=\"kg\">50</capacity>";
        const auto msg = load_error(
            dir, aircraft_xml(flow, tank(" flow=\"propulsion/engine/fuel-flow\"", body) +
                                        "    <fuel_tank name=\"aux\" flow=\"propulsion/engine/fuel-flow\">" + body +
                                        "</fuel_tank>\n"));
        CHECK_THAT(msg, Catch::Contains("<fuel_tank name=\"aux\">") && Catch::Contains("already drawn") &&
                            Catch::Contains("<compartment>"));
    }
    SECTION("a structure group without a shape, with two, or with a bad one")
    {
        const std::string head = "    <structure_group name=\"wing\"><mass unit=\"kg\">10</mass>" + where;
        auto msg = load_error(dir, aircraft_xml("", head + "</structure_group>\n"));
        CHECK_THAT(msg, Catch::Contains("<structure_group name=\"wing\">") && Catch::Contains("missing the shape"));
        msg = load_error(dir, aircraft_xml("", head + "<box unit=\"m\">1 1 1</box><sphere unit=\"m\"><radius>1</radius>"
                                                      "</sphere></structure_group>\n"));
        CHECK_THAT(msg, Catch::Contains("only one shape"));
        msg = load_error(dir, aircraft_xml("", head + "<box unit=\"m\">1 -1 1</box></structure_group>\n"));
        CHECK_THAT(msg, Catch::Contains("<box>") && Catch::Contains("must be positive"));
        msg = load_error(dir, aircraft_xml("", head + "<cylinder axis=\"x\" unit=\"m\"><radius>1</radius>"
                                                      "<inner_radius>1</inner_radius><length>1</length></cylinder>"
                                                      "</structure_group>\n"));
        CHECK_THAT(msg, Catch::Contains("<cylinder>") && Catch::Contains("less than the radius"));
        msg = load_error(dir, aircraft_xml("", "    <structure_group name=\"wing\"><mass unit=\"kg\">-3</mass>" + where +
                                                   "<box unit=\"m\">1 1 1</box></structure_group>\n"));
        CHECK_THAT(msg, Catch::Contains("<mass>") && Catch::Contains("must be positive"));
    }
}
