// Bad point masses, fuel tanks and structure groups: each is a located LoadError naming the element.
#include <catch2/catch.hpp>

#include "mass_test_support.h"

using namespace kestrel;
using namespace kestrel::test;
using namespace kestrel::test::mass_items;

TEST_CASE("bad mass items are located errors that name the element", "[mass][bad-input]")
{
    const std::string flow = "    <signal name=\"propulsion/engine/fuel-flow\" unit=\"kg/s\"/>\n";
    const auto tank = [](const std::string& attrs, const std::string& body) {
        return "    <fuel_tank name=\"main\"" + attrs + ">" + body + "</fuel_tank>\n";
    };
    const std::string where = "<location unit=\"m\">0 0 0</location>";

    SECTION("negative fixed mass")
    {
        require_load_error(
            mass_aircraft("", "    <point_mass name=\"pilot\">" + where + "<mass unit=\"kg\">-5</mass></point_mass>\n"),
            {"<mass>", "must not be negative", "point_mass"});
    }
    SECTION("a mass signal that starts negative")
    {
        require_load_error(
            mass_aircraft("    <signal name=\"payload/pilot\" unit=\"kg\" initial=\"-1\"/>\n",
                          "    <point_mass name=\"pilot\" mass=\"payload/pilot\">" + where + "</point_mass>\n"),
            {"<point_mass name=\"pilot\">", "starts negative"});
    }
    SECTION("a mass signal of the wrong dimension or not an input")
    {
        require_load_error(
            mass_aircraft("    <signal name=\"payload/pilot\" unit=\"m\"/>\n",
                          "    <point_mass name=\"pilot\" mass=\"payload/pilot\">" + where + "</point_mass>\n"),
            {"<point_mass name=\"pilot\">", "expected a mass"});
        require_load_error(
            mass_aircraft("", "    <point_mass name=\"pilot\" mass=\"mass/total\">" + where + "</point_mass>\n"),
            {"must name an input signal"});
    }
    SECTION("both a mass signal and a <mass>, or neither")
    {
        require_load_error(mass_aircraft("    <signal name=\"payload/pilot\" unit=\"kg\"/>\n",
                                         "    <point_mass name=\"pilot\" mass=\"payload/pilot\">" + where +
                                             "<mass unit=\"kg\">1</mass></point_mass>\n"),
                           {"<point_mass name=\"pilot\">", "not both"});
        require_load_error(mass_aircraft("", "    <point_mass name=\"pilot\">" + where + "</point_mass>\n"),
                           {"missing the mass"});
    }
    SECTION("capacity below contents")
    {
        require_load_error(
            mass_aircraft(flow,
                          tank(" flow=\"propulsion/engine/fuel-flow\"", where + "<capacity unit=\"kg\">50</capacity>"
                                                                                "<contents unit=\"kg\">60</contents>")),
            {"<fuel_tank name=\"main\">/<contents>", "the contents (60 kg) exceed the capacity (50 kg)"});
    }
    SECTION("negative contents, zero capacity")
    {
        require_load_error(mass_aircraft(flow, tank("", where + "<capacity unit=\"kg\">50</capacity>"
                                                                "<contents unit=\"kg\">-1</contents>")),
                           {"<contents>", "must not be negative"});
        require_load_error(mass_aircraft(flow, tank("", where + "<capacity unit=\"kg\">0</capacity>")),
                           {"<capacity>", "must be positive"});
    }
    SECTION("unknown flow signal")
    {
        require_load_error(mass_aircraft(flow, tank(" flow=\"propulsion/engine/fuel-flw\"",
                                                    where + "<capacity unit=\"kg\">50</capacity>")),
                           {"<fuel_tank name=\"main\">", "unknown signal 'propulsion/engine/fuel-flw'",
                            "propulsion/engine/fuel-flow"});
    }
    SECTION("a flow that is not a mass flow")
    {
        require_load_error(
            mass_aircraft("    <signal name=\"controls/throttle\"/>\n",
                          tank(" flow=\"controls/throttle\"", where + "<capacity unit=\"kg\">50</capacity>")),
            {"<fuel_tank name=\"main\">", "expected a mass flow"});
    }
    SECTION("two tanks that draw one flow")
    {
        const std::string body = where + "<capacity unit=\"kg\">50</capacity>";
        require_load_error(mass_aircraft(flow, tank(" flow=\"propulsion/engine/fuel-flow\"", body) +
                                                   "    <fuel_tank name=\"aux\" flow=\"propulsion/engine/fuel-flow\">" +
                                                   body + "</fuel_tank>\n"),
                           {"<fuel_tank name=\"aux\">", "already drawn", "<compartment>"});
    }
    SECTION("a structure group without a shape, with two, or with a bad one")
    {
        const std::string head = "    <structure_group name=\"wing\"><mass unit=\"kg\">10</mass>" + where;
        require_load_error(mass_aircraft("", head + "</structure_group>\n"),
                           {"<structure_group name=\"wing\">", "missing the shape"});
        require_load_error(mass_aircraft("", head + "<box unit=\"m\">1 1 1</box><sphere unit=\"m\"><radius>1</radius>"
                                                    "</sphere></structure_group>\n"),
                           {"only one shape"});
        require_load_error(mass_aircraft("", head + "<box unit=\"m\">1 -1 1</box></structure_group>\n"),
                           {"<box>", "must be positive"});
        require_load_error(mass_aircraft("", head + "<cylinder axis=\"x\" unit=\"m\"><radius>1</radius>"
                                                    "<inner_radius>1</inner_radius><length>1</length></cylinder>"
                                                    "</structure_group>\n"),
                           {"<cylinder>", "less than the radius"});
        require_load_error(mass_aircraft("", "    <structure_group name=\"wing\"><mass unit=\"kg\">-3</mass>" + where +
                                                 "<box unit=\"m\">1 1 1</box></structure_group>\n"),
                           {"<mass>", "must be positive"});
    }
}
