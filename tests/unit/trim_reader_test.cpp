// The <trim> element of a script: what it reads, and a located error for each bad input.
#include <catch2/catch.hpp>

#include "script/trim_reader.h"
#include "trim_fixture.h"
#include "xml/error.h"

#include <cmath>

using namespace kestrel;
using namespace trim_test;

namespace {

// Reads `trim_xml` (on line 3 of a script) for the test airplane, as the script loader would.
TrimTarget read(const std::string& trim_xml)
{
    const auto v = load_airplane();
    XmlDocument doc = XmlDocument::from_text(
        "<?xml version=\"1.0\"?>\n<script name=\"trim\">\n" + trim_xml + "\n</script>\n", "script.xml");
    const XmlNode root = doc.root("script");
    const TrimTarget t = read_trim(root.required_child("trim"), *v);
    doc.check_all_used();
    return t;
}

struct BadTrim {
    const char* xml;
    int line;
    const char* element; // the end of the element path
    const char* message;
};

// clang-format off
const BadTrim k_bad[] = {
    {R"(<trim mode="cruise" airspeed="100 kt"/>)", 3, "<trim>", "attribute 'mode' is 'cruise'"},
    {R"(<trim airspeed="100 kt"/>)", 3, "<trim>", "missing required attribute 'mode'"},
    {R"(<trim mode="level"/>)", 3, "<trim>", "needs either airspeed (true) or calibrated_airspeed"},
    {R"(<trim mode="level" airspeed="100 kt" calibrated_airspeed="90 kt"/>)", 3, "<trim>", "not both"},
    {R"(<trim mode="level" airspeed="100"/>)", 3, "<trim>", "attribute 'airspeed' = '100' needs a unit of velocity"},
    {R"(<trim mode="level" airspeed="-5 kt"/>)", 3, "<trim>", "the airspeed must be positive"},
    {R"(<trim mode="turn" airspeed="100 kt"/>)", 3, "<trim>", "missing required attribute 'bank'"},
    {R"(<trim mode="turn" airspeed="100 kt" bank="30 deg" axes="longitudinal"/>)", 3, "<trim>", "a turn balances all six axes"},
    {R"(<trim mode="level" airspeed="100 kt" bank="30 deg"/>)", 3, "<trim>", "attribute 'bank' is for mode=\"turn\""},
    {R"(<trim mode="ground" airspeed="100 kt"/>)", 3, "<trim>", "attribute 'airspeed' has no meaning on the ground"},
    {R"(<trim mode="level" airspeed="100 kt" tolerance="0"/>)", 3, "<trim>", "tolerance must be positive"},
    {R"(<trim mode="level" airspeed="100 kt" max_iterations="2.5"/>)", 3, "<trim>", "max_iterations must be a whole number"},
    {R"(<trim mode="level" airspeed="100 kt" speed="3"/>)", 3, "<trim>", "unknown attribute 'speed'"},
    {"<trim mode=\"level\" airspeed=\"100 kt\">\n<control signal=\"controls/elevatr\" min=\"-1\" max=\"1\"/></trim>", 4,
     "<trim>/<control>", "unknown signal 'controls/elevatr'; closest known: controls/elevator"},
    {"<trim mode=\"level\" airspeed=\"100 kt\">\n<control signal=\"velocity/u\" min=\"-1\" max=\"1\"/></trim>", 4,
     "<trim>/<control>", "signal 'velocity/u' is computed by the engine; a trim control must be an input"},
    {"<trim mode=\"level\" airspeed=\"100 kt\">\n<control signal=\"controls/elevator\" min=\"1\" max=\"1\"/></trim>", 4,
     "<trim>/<control>", "min (1) must be less than max (1)"},
    {"<trim mode=\"level\" airspeed=\"100 kt\">\n<control signal=\"controls/elevator\" max=\"1\"/></trim>", 4,
     "<trim>/<control>", "missing required attribute 'min'"},
    {"<trim mode=\"level\" airspeed=\"100 kt\">\n<control signal=\"controls/elevator\" min=\"-1\" max=\"1\" initial=\"2\"/></trim>", 4,
     "<trim>/<control>", "initial (2) must lie within min and max"},
    {"<trim mode=\"level\" airspeed=\"100 kt\"><control signal=\"controls/throttle\" min=\"0\" max=\"1\"/>\n"
     "<set signal=\"controls/throttle\" value=\"1\"/></trim>", 4, "<trim>/<set>", "signal 'controls/throttle' appears twice"},
    {"<trim mode=\"climb\" airspeed=\"80 kt\">\n<set signal=\"time\" value=\"1 s\"/></trim>", 4,
     "<trim>/<set>", "signal 'time' is computed by the engine; a trim setting must be an input"},
    {"<trim mode=\"ground\">\n<control signal=\"controls/elevator\" min=\"-1\" max=\"1\"/></trim>", 4,
     "<trim>/<control>", "a ground trim holds the controls"},
    {"<trim mode=\"ground\">\n<hold state=\"propulsion/engine/rpm\"/></trim>", 4,
     "<trim>/<hold>", "the aircraft has no state 'propulsion/engine/rpm'; it has no component states"},
    {"<trim mode=\"level\" airspeed=\"100 kt\">\n<contrl signal=\"controls/elevator\" min=\"-1\" max=\"1\"/></trim>", 4,
     "<trim>", "unknown element <contrl>"},
};
// clang-format on

} // namespace

TEST_CASE("a <trim> element is read into its target, in SI", "[trim][xml]")
{
    const TrimTarget t = read(R"(<trim mode="level" airspeed="100 kt" height="3000 ft" heading="90 deg">)"
                              R"(<control signal="controls/elevator" min="-1" max="1"/>)"
                              R"(<control signal="controls/throttle" min="0" max="1" initial="0.6"/></trim>)");
    CHECK(t.mode == TrimTarget::Mode::level);
    CHECK(t.airspeed_kind == TrimTarget::Airspeed::true_airspeed);
    CHECK(t.airspeed == Approx(100.0 * kt));
    CHECK(*t.height == Approx(3000.0 * ft));
    CHECK(*t.heading == Approx(90.0 * deg));
    REQUIRE(t.controls.size() == 2);
    CHECK(t.controls[0].min == -1.0);
    CHECK(t.controls[0].max == 1.0);
    CHECK_FALSE(t.controls[0].initial);
    CHECK(*t.controls[1].initial == 0.6);
    CHECK(t.axes == TrimTarget::Axes::automatic);
    CHECK_FALSE(t.tolerance);

    const TrimTarget c = read(R"(<trim mode="climb" calibrated_airspeed="75 kt" tolerance="1e-9" max_iterations="30">)"
                              R"(<control signal="controls/elevator" min="-1" max="1"/>)"
                              R"(<set signal="controls/throttle" value="1"/></trim>)");
    CHECK(c.airspeed_kind == TrimTarget::Airspeed::calibrated);
    CHECK(*c.tolerance == 1e-9);
    CHECK(c.max_iterations == 30);
    REQUIRE(c.settings.size() == 1);
    CHECK(c.settings[0].value == 1.0);

    const TrimTarget turn = read(R"(<trim mode="turn" airspeed="100 kt" bank="-30 deg"/>)");
    CHECK(turn.bank == Approx(-30.0 * deg));
    CHECK(read(R"(<trim mode="ground" height="10 m"/>)").mode == TrimTarget::Mode::ground);
}

TEST_CASE("every bad <trim> is a located error that names the element", "[trim][xml]")
{
    for (const auto& bad : k_bad) {
        INFO(bad.xml);
        try {
            read(bad.xml);
            FAIL("no error");
        } catch (const LoadError& e) {
            INFO(e.what());
            CHECK(e.line() == bad.line);
            CHECK(e.element().size() >= std::string(bad.element).size());
            CHECK(e.element().compare(e.element().size() - std::string(bad.element).size(), std::string::npos,
                                      bad.element) == 0);
            CHECK(e.message().find(bad.message) != std::string::npos);
            CHECK(std::string(e.what()).find("script.xml:" + std::to_string(bad.line) + ": error: ") != std::string::npos);
        }
    }
}
