// The parsers' bounds (issue 19): nesting depth in conditions and XML, values that leave the range of a
// double only once converted to SI, the list grammar, stray text, and what a temperature offset means.
// The cases that fit tests/bad_input/ are there; these are the edges next to them that must still load.
#include "reference_data.h"
#include "script/condition.h"
#include "script/scenario.h"
#include "test_kit.h"
#include "xml/document.h"

#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

using namespace kestrel;

namespace {

// Resolves `x` to variable 0 (dimensionless); any other name is unknown.
const NameResolver resolve_x = [](std::string_view name, std::string& why) -> std::optional<ValueRef> {
    if (name != "x") {
        why = "unknown";
        return std::nullopt;
    }
    ValueRef r;
    r.kind = ValueRef::Kind::variable;
    return r;
};

std::string nested(int levels, const std::string& inner)
{
    return std::string(static_cast<std::size_t>(levels), '(') + inner + std::string(static_cast<std::size_t>(levels), ')');
}

std::string condition_error(const std::string& text)
{
    try {
        Condition::parse(text, resolve_x);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return {};
}

// The script of tests/bad_input/baseline/.
std::string baseline_script() { return test::read_file(test::source_dir() / "tests/bad_input/baseline/script.xml"); }

} // namespace

TEST_CASE("a condition nests up to 100 levels of parentheses and 'not', and deeper is an error, never a crash", "[xml][condition]")
{
    const auto at_limit = Condition::parse(nested(max_condition_depth, "x > 1"), resolve_x);
    CHECK(at_limit.evaluate([](const ValueRef&) { return 2.0; }));
    CHECK_FALSE(at_limit.evaluate([](const ValueRef&) { return 0.0; }));

    std::string nots;
    for (int i = 0; i < max_condition_depth; ++i)
        nots += "not ";
    CHECK(Condition::parse(nots + "x > 1", resolve_x).evaluate([](const ValueRef&) { return 2.0; }));

    CHECK_THAT(condition_error(nested(max_condition_depth + 1, "x > 1")),
               Catch::Contains("nested more than 100 levels deep (the limit), at character 101"));
    CHECK_THAT(condition_error(nots + "not x > 1"), Catch::Contains("nested more than 100 levels deep"));
    // 100 000 levels: the parser stops at the limit, and the message quotes only the start.
    const std::string deep = condition_error(nested(100000, "x > 1"));
    CHECK_THAT(deep, Catch::Contains("nested more than 100 levels deep"));
    CHECK(deep.size() < 300);
}

TEST_CASE("a long chain of 'and' and 'or' is one level deep: it parses and evaluates without deep recursion", "[condition]")
{
    std::string chain = "x > 0";
    for (int i = 0; i < 20000; ++i)
        chain += i % 2 ? " and x > 0" : " or x > 0";
    const auto c = Condition::parse(chain, resolve_x);
    CHECK(c.evaluate([](const ValueRef&) { return 1.0; }));
    CHECK_FALSE(c.evaluate([](const ValueRef&) { return -1.0; }));
    // Precedence is kept: and binds tighter than or.
    const auto p = Condition::parse("x > 5 or x > 1 and x < 2", resolve_x);
    CHECK(p.evaluate([](const ValueRef&) { return 1.5; }));
    CHECK(p.evaluate([](const ValueRef&) { return 6.0; }));
    CHECK_FALSE(p.evaluate([](const ValueRef&) { return 3.0; }));
}

TEST_CASE("a condition's constant is checked in SI like every other value", "[condition]")
{
    CHECK_THAT(condition_error("x > 1e308 km"), Catch::Contains("'1e308 km' is out of range once converted to SI"));
    CHECK_THAT(condition_error("x > 1e-310"), Catch::Contains("is too small once converted to SI"));
    CHECK(condition_error("x > 0").empty());
}

TEST_CASE("elements nest 98 levels deep and the reader's own walks of such a tree do not fail", "[xml]")
{
    const auto with_depth = [](int levels) {
        // <aircraft> is level 1 and <description> level 2; its free text holds the rest.
        std::string inner;
        for (int i = 2; i < levels; ++i)
            inner += "<d>";
        inner += "x";
        for (int i = 2; i < levels; ++i)
            inner += "</d>";
        std::string xml = test::aircraft_xml();
        xml.insert(xml.find('>', xml.find("<aircraft")) + 1, "\n<description>" + inner + "</description>");
        return xml;
    };
    CHECK(test::load_text(with_depth(max_xml_depth)));
    const LoadError e = test::require_load_error(with_depth(max_xml_depth + 1),
                                                 {"malformed XML: XML_ELEMENT_DEPTH_EXCEEDED", "more than 98 levels"});
    CHECK(e.line() == 3);
}

TEST_CASE("a value that is finite only before its unit is applied fails at its element", "[xml][units]")
{
    test::require_load_error(test::aircraft_xml({.mass = R"(<total unit="kg">10</total><center_of_mass unit="km">1e306 0 0</center_of_mass><inertia unit="kg*m2"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia>)"}),
                             {"<center_of_mass>: '1e306 km' is out of range once converted to SI (m)"});
    test::require_load_error(test::aircraft_xml({.inputs = R"(<signal name="controls/x" unit="km" initial="1e306"/>)"}),
                             {"attribute 'initial': '1e306 km' is out of range once converted to SI (m)"});
    test::require_load_error(test::aircraft_xml({.mass = R"(<total unit="g">1e-310</total><inertia unit="kg*m2"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia>)"}),
                             {"<total>: '1e-310 g' is too small once converted to SI (kg)"});
    const std::string table = R"(<aerodynamics name="body" axes="wind"><reference_area unit="m2">1</reference_area>
<drag><table><breakpoints of="position/height" unit="km">0 1e306</breakpoints><values>0 0</values></table></drag></aerodynamics>)";
    test::require_load_error(test::aircraft_xml({.components = table}),
                             {"<breakpoints>: '1e306 km' is out of range once converted to SI (m)"});
    const std::string values = R"(<aerodynamics name="body" axes="wind"><reference_area unit="m2">1</reference_area>
<drag><table><breakpoints of="mach">0 1</breakpoints><values unit="%">0 1e-307</values></table></drag></aerodynamics>)";
    test::require_load_error(test::aircraft_xml({.components = values}),
                             {"<values>: '1e-307 %' is too small once converted to SI (1)"});
}

TEST_CASE("masses and inertias between the floors and the ceilings load", "[xml][mass]")
{
    const auto mass = [](const std::string& total, const std::string& moment) {
        return test::aircraft_xml({.mass = "<total unit=\"kg\">" + total + "</total><inertia unit=\"kg*m2\"><ixx>" + moment +
                                           "</ixx><iyy>" + moment + "</iyy><izz>" + moment + "</izz></inertia>"});
    };
    CHECK(test::load_text(mass("1e-6", "1e-12")));
    CHECK(test::load_text(mass("1e12", "1e24")));
    test::require_load_error(mass("0.9e-6", "1"), {"<total>: mass must lie within 1e-06 … 1e+12 kg"});
    test::require_load_error(mass("1.1e12", "1"), {"<total>: mass must lie within"});
    test::require_load_error(mass("1", "1e25"), {"<inertia>: inertia out of range"});
}

TEST_CASE("a list of numbers is separated all by whitespace or all by commas", "[xml]")
{
    const auto cm = [](const std::string& text) {
        return test::aircraft_xml({.mass = "<total unit=\"kg\">10</total><center_of_mass unit=\"m\">" + text +
                                           "</center_of_mass><inertia unit=\"kg*m2\"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia>"});
    };
    CHECK(test::load_text(cm("0.5 0 -0.1"))->mass.cm_bas.x() == 0.5);
    CHECK(test::load_text(cm("0.5, 0, -0.1"))->mass.cm_bas.z() == -0.1);
    CHECK(test::load_text(cm("0.5,0,\n -0.1"))->mass.cm_bas.z() == -0.1);
    test::require_load_error(cm("0,5 0 0"), {"a space between '5' and '0' where the numbers before are separated by commas"});
    test::require_load_error(cm("0 5,0"), {"a comma between '5' and '0' where the numbers before are separated by spaces"});
    test::require_load_error(cm("0,,5,0"), {"two commas with no number between them"});
    test::require_load_error(cm(",0,5,0"), {"a comma with no number before it"});
    test::require_load_error(cm("0,5,0,"), {"a comma with no number after it"});

    // The rows of one table agree on the separator, and a row is located by its own line.
    const auto lift = [](const std::string& rows) {
        return test::aircraft_xml({.components = R"(<aerodynamics name="body" axes="wind"><reference_area unit="m2">1</reference_area>
<lift><table><breakpoints of="alpha" unit="deg">-10 10</breakpoints><breakpoints of="mach">0 1</breakpoints>
<values>
-0.8, -0.7
0.8, 0.7
</values></table></lift></aerodynamics>)" + rows});
    };
    CHECK(test::load_text(lift("")));
    std::string mixed = lift("");
    mixed.replace(mixed.find("0.8, 0.7"), 8, "0.8 0.7");
    const LoadError e = test::require_load_error(mixed, {"<values>: a space between '0.8' and '0.7' where the numbers before are separated by commas"});
    CHECK(e.line() == test::line_of(mixed, "0.8 0.7"));
}

TEST_CASE("stray text after a child element is found, at its own line, in every element that takes none", "[xml]")
{
    std::string xml = test::aircraft_xml({.inputs = "<signal name=\"controls/x\"/>\n  stray"});
    const LoadError e = test::require_load_error(xml, {"<inputs>: unexpected text 'stray': this element takes no text"});
    CHECK(e.line() == test::line_of(xml, "stray"));
    // A comment between numbers still leaves one value.
    CHECK(test::load_text(test::aircraft_xml({.mass = R"(<total unit="kg">1<!-- c -->0</total><inertia unit="kg*m2"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia>)"}))->mass.mass == 10.0);
}

TEST_CASE("signal names have no empty part", "[xml][signals]")
{
    for (const char* bad : {"controls//x", "/controls/x", "controls/x/"})
        test::require_load_error(test::aircraft_xml({.inputs = std::string("<signal name=\"") + bad + "\"/>"}),
                                 {"signal name '", "' is not valid"});
    CHECK(test::load_text(test::aircraft_xml({.inputs = "<signal name=\"controls/a.b/c-d_e\"/>"})));
}

TEST_CASE("a temperature offset in degC or degF is a difference: 10 degC adds 10 K, as script.md says", "[units]")
{
    const test::TempDir dir("temperature-offset");
    dir.write("aircraft.xml", test::read_file(test::source_dir() / "tests/bad_input/baseline/aircraft.xml"));
    const auto with_offset = [&](const std::string& element) {
        std::string script = baseline_script();
        script.replace(script.find("<atmosphere model=\"us1976\"/>"), 28, "<atmosphere model=\"us1976\">" + element + "</atmosphere>");
        return load_scenario(dir.write("script.xml", script)).environment.atmosphere.at_geometric_height(0.0).temperature;
    };
    const double t0 = StandardAtmosphere1976::T0;
    CHECK(with_offset("<temperature_offset unit=\"degC\">10</temperature_offset>") == Approx(t0 + 10.0));
    CHECK(with_offset("<temperature_offset unit=\"K\">10</temperature_offset>") == Approx(t0 + 10.0));
    CHECK(with_offset("<temperature_offset>10</temperature_offset>") == Approx(t0 + 10.0));
    CHECK(with_offset("<temperature_offset unit=\"degF\">18</temperature_offset>") == Approx(t0 + 10.0));
}

TEST_CASE("a file in UTF-16 or with a NUL byte gets a human message at the right line", "[xml]")
{
    const auto error_of = [](const std::string& text) -> std::string {
        try {
            XmlDocument::from_text(text, "x.xml");
        } catch (const LoadError& e) {
            return std::string(e.what());
        }
        return {};
    };
    CHECK(error_of(std::string("\xFE\xFF\0<", 4)).find("x.xml:1: error: malformed XML: the file is UTF-16 (big-endian)") == 0);
    CHECK(error_of(std::string("\xFF\xFE\0\0<\0\0\0", 8)).find("UTF-32 (little-endian)") != std::string::npos);
    // UTF-16 without a byte-order mark: every other byte is NUL, the first at line 1.
    CHECK(error_of(std::string("<\0a\0/\0>\0", 8)).find("x.xml:1: error: malformed XML: a NUL byte at column 2") == 0);
    CHECK(error_of(std::string("<a>\n\n1\0</a>", 10)).find("x.xml:3: error: malformed XML: a NUL byte at column 2") == 0);
    CHECK(error_of("\xEF\xBB\xBF<a/>").empty()); // UTF-8 with its byte-order mark is UTF-8
}
