// A batch's bad input is a located error before any flight starts; its draws are reproducible; its
// paths into the XML set exactly what they name.
#include "batch_rig.h"

#include "batch/random.h"
#include "check/validate.h"
#include "xml/document.h"
#include "xml/error.h"

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>
#include <tinyxml2.h>

using namespace kestrel;
using namespace kestrel::test;

namespace {

// The batch error of `text` (in batch.xml beside ball.xml and drop.xml): read and checked as kestrel batch does.
LoadError batch_error(const std::string& text, const std::vector<std::pair<std::string, std::string>>& files = {})
{
    BatchWorld w(text);
    for (const auto& [name, content] : files)
        w.dir.write(name, content);
    const Registry registry = builtin_registry();
    try {
        const BatchSpec spec = read_batch(w.batch);
        VehicleCache vehicles(registry, true);
        check_batch(spec, registry, vehicles, {});
    } catch (const LoadError& e) {
        return e;
    }
    FAIL("no error for " << text);
    throw std::logic_error("unreachable");
}

std::string sweep(const std::string& parameter)
{
    return "<batch>\n  <sweep script=\"drop.xml\">\n    " + parameter + "\n  </sweep>\n</batch>\n";
}

} // namespace

TEST_CASE("bad sweeps and dispersions are located errors in the batch file", "[batch]")
{
    SECTION("a path that names nothing lists what is there")
    {
        const auto e = batch_error(sweep(R"(<parameter name="h" path="script/initial/heigth" values="1"/>)"));
        CHECK(std::filesystem::path(e.file()).filename() == "batch.xml");
        CHECK(e.line() == 3);
        CHECK_THAT(e.what(), Catch::Contains("has no <heigth>") && Catch::Contains("<height>"));
    }
    SECTION("a value of the wrong dimension")
    {
        const auto e = batch_error(sweep(R"(<parameter name="m" path="aircraft/mass/total" unit="m" values="3"/>)"));
        CHECK(e.line() == 2);
        CHECK_THAT(e.what(), Catch::Contains("flight 0 (aircraft/mass/total = 3 m) does not load") &&
                                 Catch::Contains("ball.xml"));
    }
    SECTION("an empty sweep")
    {
        CHECK_THAT(batch_error(sweep(R"(<parameter name="h" path="script/initial/height" values=" "/>)")).what(),
                   Catch::Contains("batch.xml:3") && Catch::Contains("an empty sweep"));
        CHECK_THAT(batch_error(sweep(R"(<parameter name="h" path="script/initial/height" from="2" to="1" step="1"/>)")).what(),
                   Catch::Contains("an empty sweep"));
        CHECK_THAT(batch_error("<batch>\n  <sweep script=\"drop.xml\"/>\n</batch>\n").what(),
                   Catch::Contains("batch.xml:2") && Catch::Contains("at least one <parameter>"));
    }
    SECTION("a negative deviation, a truncation that holds almost nothing")
    {
        const std::string d = R"(<batch>
  <dispersion script="drop.xml" flights="4" seed="1">
    <parameter name="m" path="aircraft/mass/total" unit="kg" distribution="normal" mean="10" deviation="-1"/>
  </dispersion>
</batch>
)";
        CHECK_THAT(batch_error(d).what(), Catch::Contains("batch.xml:3") && Catch::Contains("deviation must not be negative"));
        std::string far = d;
        far.replace(far.find("deviation=\"-1\""), 14, R"(deviation="1" min="20" max="21")");
        CHECK_THAT(batch_error(far).what(), Catch::Contains("less than 0.1 %"));
    }
    SECTION("a summary signal the aircraft lacks, or in a unit of another dimension")
    {
        CHECK_THAT(batch_error(R"(<batch><flight script="drop.xml"/><summary><end signal="position/heigth"/></summary></batch>)").what(),
                   Catch::Contains("has no signal 'position/heigth'"));
        CHECK_THAT(batch_error(R"(<batch><flight script="drop.xml"/><summary><end signal="position/height" unit="kg"/></summary></batch>)").what(),
                   Catch::Contains("measures mass, not length"));
    }
    SECTION("a compare whose output the script does not write, or whose reference is missing")
    {
        CHECK_THAT(batch_error(R"(<batch><flight script="drop.xml" reference="r.csv"/>
<compare output="x.csv" reference="r.csv" tolerances="t.tol"/></batch>)").what(),
                   Catch::Contains("t.tol"));
        const std::pair<std::string, std::string> tol{"t.tol", "h abs=1\n"};
        CHECK_THAT(batch_error(R"(<batch><flight script="drop.xml" reference="r.csv"/>
<compare output="x.csv" reference="r.csv" tolerances="t.tol"/></batch>)", {tol}).what(),
                   Catch::Contains("writes no output 'x.csv'; it writes drop.csv"));
        CHECK_THAT(batch_error(R"(<batch><flight script="drop.xml" reference="r.csv"/>
<compare output="drop.csv" reference="r.csv" tolerances="t.tol"/></batch>)", {tol}).what(),
                   Catch::Contains("flight 0's reference") && Catch::Contains("r.csv' does not exist"));
    }
}

TEST_CASE("paths into the XML set an element's text, an attribute, or one number of a list", "[batch]")
{
    tinyxml2::XMLDocument doc;
    doc.Parse(R"(<script><event name="a" time="1 s"/><event name="b" time="2 s"/>
<set signal="x" value="0"/><set signal="y" value="0"/><t unit="deg">1 2 3</t><h>5</h></script>)");
    const auto edit = [&](const std::string& path, const std::string& value, const std::string& unit = "") {
        apply_edits(doc, "s.xml", {XmlEdit{path, value, unit, "b.xml", 7, "<parameter>"}});
    };
    edit("script/event[b]@time", "9", "s");
    CHECK(std::strcmp(doc.RootElement()->FirstChildElement("event")->NextSiblingElement()->Attribute("time"), "9 s") == 0);
    edit("script/event[1]@time", "4 s");
    CHECK(std::strcmp(doc.RootElement()->FirstChildElement("event")->Attribute("time"), "4 s") == 0);
    edit("script/set[signal=y]@value", "0.5");
    CHECK(std::strcmp(doc.RootElement()->FirstChildElement("set")->NextSiblingElement("set")->Attribute("value"), "0.5") == 0);
    edit("script/t#2", "7", "deg");
    CHECK(std::strcmp(doc.RootElement()->FirstChildElement("t")->GetText(), "1 7 3") == 0);
    edit("script/h", "6", "m");
    CHECK(std::strcmp(doc.RootElement()->FirstChildElement("h")->Attribute("unit"), "m") == 0);

    CHECK_THROWS_WITH(edit("script/event@time", "1"), Catch::Contains("b.xml:7") && Catch::Contains("has 2 <event>"));
    CHECK_THROWS_WITH(edit("script/event[c]@time", "1"), Catch::Contains("no <event name=\"c\">"));
    CHECK_THROWS_WITH(edit("script/event[3]@time", "1"), Catch::Contains("has 2 <event>, not 3"));
    CHECK_THROWS_WITH(edit("script/event[a]@tiem", "1"), Catch::Contains("has no attribute 'tiem'"));
    CHECK_THROWS_WITH(edit("script/t#4", "1"), Catch::Contains("past the end"));
    CHECK_THROWS_WITH(edit("script/t#2", "1", "rad"), Catch::Contains("in the element's unit (deg)"));
    CHECK_THROWS_WITH(edit("aircraft/h", "1"), Catch::Contains("must start with the root element <script>"));
}

TEST_CASE("the batch's random numbers are the same everywhere and reproducible per flight", "[batch]")
{
    // Pinned: any platform, compiler or library that draws otherwise fails here.
    Random r(42, 7, 1);
    CHECK(r.next() == 0x7e9d2581b6f71851ull);
    CHECK(std::bit_cast<std::uint64_t>(Random(42, 7, 1).normal()) == 0xbf7c25b54db01252ull);
    CHECK(std::bit_cast<std::uint64_t>(portable_log(0.3)) == 0xbff34378fcbda721ull);
    CHECK(Random(42, 7, 1).uniform() == Random(42, 7, 1).uniform());
    CHECK(Random(42, 7, 1).uniform() != Random(42, 8, 1).uniform());
    CHECK(Random(42, 7, 1).uniform() != Random(42, 7, 2).uniform());

    for (double x : {1e-300, 1e-10, 0.1, 0.5, 0.7071, 0.99999, 1.0, 1.5, 2.0, 3.14159, 1e10, 1e300})
        CHECK(std::abs(portable_log(x) - std::log(x)) <= 4e-16 * std::max(1.0, std::abs(std::log(x))));

    // 20 000 normal draws have the mean and deviation of their distribution, truncation holds.
    Distribution d;
    d.mean = 3.0;
    d.deviation = 2.0;
    double sum = 0.0, sum2 = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        Random rng(1, i, 0);
        const double v = draw(d, rng);
        sum += v;
        sum2 += v * v;
    }
    const double mean = sum / n;
    CHECK(mean == Approx(3.0).margin(4 * 2.0 / std::sqrt(n)));
    CHECK(std::sqrt(sum2 / n - mean * mean) == Approx(2.0).epsilon(0.03));
    d.min = 2.5;
    d.max = 4.0;
    for (int i = 0; i < 1000; ++i) {
        Random rng(1, i, 0);
        const double v = draw(d, rng);
        CHECK((v >= 2.5 && v <= 4.0));
    }
}

TEST_CASE("a dispersion draws the same values on one thread, two threads and in any shard", "[batch]")
{
    BatchWorld w(R"(<batch>
  <dispersion script="drop.xml" flights="6" seed="2026">
    <parameter name="mass" path="aircraft/mass/total" unit="kg" distribution="normal" mean="10" deviation="2" min="5" max="15"/>
    <parameter name="height" path="script/initial/height" unit="m" distribution="uniform" min="900" max="1100"/>
  </dispersion>
</batch>
)");
    const auto one = run_batch_file(w.batch, w.dir.path / "one", 1);
    const auto two = run_batch_file(w.batch, w.dir.path / "two", 2);
    CHECK(one.summary == two.summary);
    const auto shard = run_batch_file(w.batch, w.dir.path / "shard", 1, {2, 2});
    const std::string tail = one.summary.substr(one.summary.find("\n3,"));
    CHECK(shard.summary.substr(shard.summary.find('\n')) == tail);
    CHECK(one.vehicle_loads >= 6); // every flight its own mass
}

TEST_CASE("kestrel validate takes a batch file: its scripts' every error, then the checks before a flight",
          "[batch][validate]")
{
    const Registry registry = builtin_registry();
    BatchWorld w(sweep(R"(<parameter name="h" path="script/initial/heigth" values="1"/>)"));
    auto v = validate_file(w.batch, registry);
    REQUIRE(v.errors.size() == 1);
    CHECK_THAT(v.errors[0].what(), Catch::Contains("batch.xml:3") && Catch::Contains("has no <heigth>"));

    // A script with two errors: both, listed at the sweep that names it; the flight checks are skipped.
    std::string bad = drop_script();
    bad.replace(bad.find(R"(<run step="0.01 s")"), 18, R"(<run step="0.01 kg")");
    bad.replace(bad.find(R"(<latitude unit="deg">)"), 21, R"(<latitude unit="kg">)");
    w.dir.write("drop.xml", bad);
    v = validate_file(w.batch, registry);
    REQUIRE(v.errors.size() == 2);
    CHECK_THAT(v.errors[0].what(), Catch::Contains("drop.xml") && Catch::Contains("<latitude>"));
    CHECK_THAT(v.errors[1].what(), Catch::Contains("drop.xml") && Catch::Contains("<run>"));
    CHECK(v.skipped >= 1);
}
