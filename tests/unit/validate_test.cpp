// kestrel validate's loading: it goes on after an error and reports every located error, each once,
// withholding those that follow from an earlier one (xml/diagnostics.h), and its first error is the
// one the throwing loaders give.
#include "script/scenario.h"
#include "check/validate.h"
#include "test_kit.h"
#include "xml/diagnostics.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

using namespace kestrel;
namespace fs = std::filesystem;

namespace {

// The errors of an aircraft in text, loaded with a collector.
Validation validate_text(const std::string& xml)
{
    Diagnostics diag;
    load_vehicle_text(xml, test::inline_name, test::builtin_registry(), diag);
    return {diag.in_file_order(), diag.skipped()};
}

std::string all(const std::vector<LoadError>& errors)
{
    std::string out;
    for (const auto& e : errors)
        out += std::string(e.what()) + "\n";
    return out;
}

// `e` is at `line` of `file` and says `fragment`.
void check_error(const LoadError& e, const std::string& file, int line, const std::string& fragment)
{
    INFO(e.what());
    CHECK(e.file() == file);
    CHECK(e.line() == line);
    CHECK_THAT(e.message(), Catch::Contains(fragment));
}

std::string gains(const std::string& components)
{
    return test::aircraft_xml({.inputs = R"(    <signal name="test/u"/>)", .components = components});
}

// A script around an aircraft file, with `body` after its <run>.
std::string script_xml(const std::string& body)
{
    return R"(<?xml version="1.0"?>
<script name="validate test">
  <aircraft file="aircraft.xml"/>
  <initial><height unit="m">1000</height></initial>
  <run step="0.01 s" end="1 s"/>
)" + body + "</script>\n";
}

} // namespace

TEST_CASE("three independent errors in three components are all reported, in order", "[validate]")
{
    const std::string xml = gains(R"(    <gain name="a"><input>test/u</input><gain>two</gain></gain>
    <lag name="b"><input>test/u</input><time_constant>0</time_constant></lag>
    <gain name="ok"><input>test/u</input><gain>1</gain></gain>
    <drag_chute deploy="test/u"><area unit="m2">-1</area><drag_coefficient>1</drag_coefficient>
      <attachment unit="m">0 0 0</attachment></drag_chute>)");
    const Validation v = validate_text(xml);
    INFO(all(v.errors));
    REQUIRE(v.errors.size() == 3);
    check_error(v.errors[0], test::inline_name, test::line_of(xml, "name=\"a\""), "'two' is not a number");
    check_error(v.errors[1], test::inline_name, test::line_of(xml, "name=\"b\""), "must be positive");
    check_error(v.errors[2], test::inline_name, test::line_of(xml, "<area"), "<area> must be positive");
    CHECK(v.skipped == 0);
    // The first is the error the loader throws.
    const LoadError thrown = test::require_load_error(xml, {"'two' is not a number"});
    CHECK(std::string(v.errors[0].what()) == thrown.what());
}

TEST_CASE("a component that fails is not reported again by those that read it", "[validate]")
{
    SECTION("its signals: by its name, and by the output it names")
    {
        const std::string xml = gains(R"(    <gain name="a" unit="furlong"><input>test/u</input><gain>1</gain></gain>
    <gain name="b"><input>fcs/a</input><gain>2</gain></gain>
    <gain name="c" unit="parsec" output="surface/elevator"><input>test/u</input><gain>1</gain></gain>
    <sum name="d"><input>surface/elevator</input><input>test/u</input></sum>
    <gain name="e"><input>fcs/d</input><gain>1</gain></gain>)");
        const Validation v = validate_text(xml);
        INFO(all(v.errors));
        REQUIRE(v.errors.size() == 2);
        check_error(v.errors[0], test::inline_name, test::line_of(xml, "name=\"a\""), "furlong");
        check_error(v.errors[1], test::inline_name, test::line_of(xml, "name=\"c\""), "parsec");
        CHECK(v.skipped == 2); // b's read of fcs/a, d's of surface/elevator; e reads d, which loaded
    }
    SECTION("an unknown signal that no failed element claims is still an error")
    {
        const std::string xml = gains(R"(    <gain name="a" unit="furlong"><input>test/u</input><gain>1</gain></gain>
    <gain name="b"><input>test/typo</input><gain>2</gain></gain>)");
        const Validation v = validate_text(xml);
        INFO(all(v.errors));
        REQUIRE(v.errors.size() == 2);
        check_error(v.errors[1], test::inline_name, test::line_of(xml, "test/typo"), "unknown signal 'test/typo'");
        CHECK(v.skipped == 0);
    }
}

TEST_CASE("the C172 with a broken crankshaft gives one error, not one for each thing on it", "[validate]")
{
    // The engine and the propeller attach to the shaft, the tank feeds the engine's fuel flow, the
    // shafts' checks need every component: all left out, each a skipped check.
    std::string xml = test::read_file(fs::path(KESTREL_SOURCE_DIR) / "aircraft/c172/c172.xml");
    const std::string good = "<shaft name=\"crankshaft\" rotation=\"clockwise\">";
    const auto at = xml.find(good);
    REQUIRE(at != std::string::npos);
    xml.replace(at, good.size(), "<shaft name=\"crankshaft\" rotation=\"sideways\">");
    const Validation v = validate_text(xml);
    INFO(all(v.errors));
    REQUIRE(v.errors.size() == 1);
    check_error(v.errors[0], test::inline_name, test::line_of(xml, "rotation=\"sideways\""),
                "attribute 'rotation' is 'sideways'");
    CHECK(v.skipped >= 3);
}

TEST_CASE("unknown elements and attributes anywhere are all reported", "[validate]")
{
    const std::string xml = R"(<?xml version="1.0"?>
<aircraft name="strays" colour="red">
  <mass><total unit="kg">10</total><weight unit="kg">10</weight>
    <inertia unit="kg*m2"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia></mass>
  <inputs>
    <signal name="test/u" units="m"/>
  </inputs>
  <components>
    <gain name="g"><input>test/u</input><gain>1</gain><bias>2</bias></gain>
  </components>
  <paint><red/></paint>
</aircraft>
)";
    const Validation v = validate_text(xml);
    INFO(all(v.errors));
    REQUIRE(v.errors.size() == 5);
    check_error(v.errors[0], test::inline_name, 2, "unknown attribute 'colour'");
    check_error(v.errors[1], test::inline_name, 3, "unknown element <weight>");
    check_error(v.errors[2], test::inline_name, 6, "unknown attribute 'units'");
    check_error(v.errors[3], test::inline_name, 9, "unknown element <bias>");
    check_error(v.errors[4], test::inline_name, 11, "unknown element <paint>"); // not its <red> as well
    CHECK(std::string(v.errors[0].what()) == test::require_load_error(xml, {"colour"}).what());
}

TEST_CASE("a script's bad event, bad output and bad aircraft are all reported", "[validate]")
{
    const test::TempDir dir("validate");
    const std::string aircraft =
        test::aircraft_xml({.inputs = R"(    <signal name="test/u"/>
    <signal name="test/v" unit="furlong"/>)",
                            .components = R"(    <gain name="a"><input>test/u</input><gain>two</gain></gain>)"});
    const std::string script = script_xml(R"(  <event time="0.5 s"><set signal="test/u" value="3 m"/></event>
  <event time="0.6 s"><set signal="test/v" value="1"/></event>
  <output file="out.csv"><column signal="time"/><column signal="position/heigth"/></output>
)");
    dir.write("aircraft.xml", aircraft);
    const fs::path path = dir.write("script.xml", script);
    const Validation v = validate_file(path, test::builtin_registry());
    INFO(all(v.errors));
    REQUIRE(v.errors.size() == 4);
    // The aircraft's, where the script names it; then the script's in its order.
    const std::string aircraft_file = (dir.path / "aircraft.xml").string();
    check_error(v.errors[0], aircraft_file, test::line_of(aircraft, "furlong"), "unknown unit 'furlong'");
    check_error(v.errors[1], aircraft_file, test::line_of(aircraft, "name=\"a\""), "'two'");
    check_error(v.errors[2], path.string(), test::line_of(script, "3 m"), "'3 m' is a length");
    check_error(v.errors[3], path.string(), test::line_of(script, "heigth"), "unknown signal 'position/heigth'");
    CHECK(v.skipped == 1); // the second event sets the input that failed

    SECTION("an aircraft that cannot be read at all leaves out what needs it")
    {
        const fs::path lone = dir.write("lone/script.xml", script_xml(R"(  <wind/>
  <event time="0.5 s"><set signal="test/u" value="3 m"/></event>
)"));
        const Validation w = validate_file(lone, test::builtin_registry());
        INFO(all(w.errors));
        REQUIRE(w.errors.size() == 2);
        CHECK_THAT(w.errors[0].message(), Catch::Contains("does not exist"));
        CHECK_THAT(w.errors[1].message(), Catch::Contains("a <wind> needs"));
        CHECK(w.skipped == 1);
    }
}

TEST_CASE("every bundled aircraft and script is valid", "[validate]")
{
    const fs::path root(KESTREL_SOURCE_DIR);
    int files = 0;
    for (const char* folder : {"aircraft", "scripts"})
        for (const auto& entry : fs::recursive_directory_iterator(root / folder))
            if (entry.path().extension() == ".xml") {
                const Validation v = validate_file(entry.path(), test::builtin_registry());
                INFO(entry.path().string() << "\n" << all(v.errors));
                CHECK(v.errors.empty());
                CHECK(v.skipped == 0);
                ++files;
            }
    CHECK(files >= 18);
}

TEST_CASE("an unknown root element is a located error naming the kinds of file", "[validate]")
{
    const test::TempDir dir("validate");
    const fs::path path = dir.write("odd.xml", "<?xml version=\"1.0\"?>\n<vehicle name=\"x\"/>\n");
    const Validation v = validate_file(path, test::builtin_registry());
    REQUIRE(v.errors.size() == 1);
    check_error(v.errors[0], path.string(), 2, "root element must be " + known_file_kinds());
    CHECK(v.errors[0].element() == "<vehicle name=\"x\">");
    CHECK_THAT(known_file_kinds(), Catch::Contains("<aircraft>") && Catch::Contains("<script>"));
}

TEST_CASE("validating each bad input gives the one error its loader throws", "[validate][bad-input]")
{
    // Every case folder holds one mistake (tests/bad_input/README.md); validating the script, and the
    // aircraft on its own, must give it exactly once, as the first and only error.
    const fs::path root = fs::weakly_canonical(fs::path(KESTREL_SOURCE_DIR) / "tests" / "bad_input");
    const Registry registry = test::builtin_registry();
    int cases = 0;
    for (const auto& folder : fs::directory_iterator(root)) {
        if (!folder.is_directory())
            continue;
        ++cases;
        for (const char* name : {"script.xml", "aircraft.xml"}) {
            const fs::path path = folder.path() / name;
            std::optional<std::string> thrown;
            try {
                if (std::string(name) == "script.xml")
                    load_scenario(path, registry);
                else
                    load_vehicle(path, registry);
            } catch (const LoadError& e) {
                thrown = e.what();
            }
            Diagnostics diag;
            if (std::string(name) == "script.xml")
                load_scenario(path, registry, diag);
            else
                load_vehicle(path, registry, diag);
            const auto errors = diag.in_file_order();
            INFO(path.string() << "\nthrown: " << thrown.value_or("nothing") << "\ncollected:\n" << all(errors));
            REQUIRE(errors.size() == (thrown ? 1u : 0u));
            if (thrown)
                CHECK(errors[0].what() == *thrown);
            if (!thrown)
                CHECK(diag.skipped() == 0);

            // Through the dispatch by root element: the same, unless the root is the mistake.
            const Validation v = validate_file(path, registry);
            REQUIRE(v.errors.size() == errors.size());
            if (thrown && thrown->find("root element must be") == std::string::npos)
                CHECK(v.errors[0].what() == *thrown);
        }
    }
    CHECK(cases > 70);
}
