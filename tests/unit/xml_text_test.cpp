// An aircraft read from text in memory (XmlDocument::from_text, load_vehicle_text) is the aircraft of
// the same file: the same vehicle, and the same located errors with the caller's name for the file.
#include "reference_data.h"
#include "sim/simulation.h"
#include "test_kit.h"
#include "xml/document.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

using namespace kestrel;
namespace fs = std::filesystem;

namespace {


std::optional<LoadError> error_of(const std::function<void()>& load)
{
    try {
        load();
    } catch (const LoadError& e) {
        return e;
    }
    return std::nullopt;
}

// Loads `text` from a file and from memory: both load, or both fail at the same line and element
// with the same message, each naming its own file.
void check_same(const std::string& text)
{
    const test::TempDir dir("xml-text");
    const auto file = dir.write("aircraft.xml", text);
    const auto from_file = error_of([&] { load_vehicle(file); });
    const auto from_text = error_of([&] { test::load_text(text); });
    REQUIRE(from_file.has_value() == from_text.has_value());
    if (!from_file)
        return;
    INFO(from_file->what());
    CHECK(from_file->file() == file.string());
    CHECK(from_text->file() == test::inline_name);
    CHECK(from_text->line() == from_file->line());
    CHECK(from_text->element() == from_file->element());
    CHECK(from_text->message() == from_file->message());
}

} // namespace

TEST_CASE("every bad-input aircraft fails from text as from its file, naming the text's display name", "[xml]")
{
    int cases = 0;
    for (const auto& entry : fs::directory_iterator(test::source_dir() / "tests/bad_input")) {
        const auto file = entry.path() / "aircraft.xml";
        if (!fs::is_regular_file(file))
            continue;
        INFO(file.string());
        check_same(test::read_file(file));
        ++cases;
    }
    CHECK(cases > 50);
}

TEST_CASE("malformed, empty and two-rooted texts fail as the same files do", "[xml]")
{
    check_same("");
    check_same("<?xml version=\"1.0\"?>\n<aircraft name=\"a\">\n  <mass>\n</aircraft>\n");
    check_same(test::aircraft_xml() + "<aircraft name=\"second\"/>\n");
    check_same("<?xml version=\"1.0\"?>\n<vehicle/>\n");
    check_same(test::aircraft_xml({.extra = "  <wings/>"}));
}

TEST_CASE("a text has the size and tag limits of a file", "[xml]")
{
    SECTION("one byte over the size limit")
    {
        const std::string text(max_xml_file_bytes + 1, ' ');
        const auto e = error_of([&] { XmlDocument::from_text(text, "big.xml"); });
        REQUIRE(e);
        CHECK(e->file() == "big.xml");
        CHECK(e->line() == 0);
        CHECK(e->message() == "file is 67108865 bytes, more than the limit of 67108864 bytes for an XML file");
    }
    SECTION("one tag over the tag limit, at the same line as in a file")
    {
        std::string text = "<?xml version=\"1.0\"?>\n<aircraft name=\"tags\">\n  <description>\n";
        std::string line;
        for (int j = 0; j < 100; ++j)
            line += "<a/>";
        for (std::size_t i = 0; i < max_xml_tags / 100 + 1; ++i)
            text += line + "\n";
        text += "  </description>\n</aircraft>\n";
        check_same(text);
        const auto e = error_of([&] { test::load_text(text); });
        REQUIRE(e);
        CHECK_THAT(e->message(), Catch::Contains("more than 1048576 tags in one file"));
        CHECK(e->line() == 4 + static_cast<int>((max_xml_tags - 3) / 100));
    }
}

TEST_CASE("the C172 from text is the C172 from its file: the same signals and the same flight, bit for bit", "[xml]")
{
    const auto file = test::source_dir() / "aircraft/c172/c172.xml";
    const auto a = load_vehicle(file);
    const auto b = test::load_text(test::read_file(file));
    CHECK(b->name == a->name);
    CHECK(b->file == test::inline_name);
    REQUIRE(b->signals.size() == a->signals.size());
    for (SignalId id = 0; id < a->signals.size(); ++id)
        CHECK(b->signals.info(id).name == a->signals.info(id).name);
    InitialConditions ic;
    ic.position.h = 1000.0;
    ic.vel_ned = Vec3(50.0, 0.0, 0.0);
    Simulation sa(a, Environment{}, 0.01), sb(b, Environment{}, 0.01);
    sa.reset(ic);
    sb.reset(ic);
    for (int i = 0; i < 100; ++i) {
        REQUIRE(sa.step());
        REQUIRE(sb.step());
    }
    CHECK(sa.state() == sb.state());
}
