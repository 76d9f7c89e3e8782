// Huge inputs load, or fail with a located LoadError, in bounded time and memory. The bounds are generous
// (a shared, noisy machine, sanitizer builds): they catch hangs and blow-ups, they are not benchmarks.
#include "sim/simulation.h"
#include "test_kit.h"
#include "xml/document.h"
#include "xml/table_reader.h"

#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

using namespace kestrel;
namespace fs = std::filesystem;

namespace {

constexpr double max_seconds = 30.0;
constexpr long max_extra_kib = 1024L * 1024L; // 1 GiB

// Peak resident memory of the process so far, in KiB: VmHWM, or ru_maxrss where /proc is missing.
long peak_rss_kib()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0)
            return std::stol(line.substr(6));
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

// Runs `load` and returns its time and how far it raised the peak. The peak is process-wide, so it is
// first lowered to the current RSS where the kernel allows (clear_refs 5); elsewhere an earlier, higher
// peak hides part of the growth, which only makes the bound looser.
struct Cost {
    double seconds;
    long extra_kib;
};
Cost measure(const std::function<void()>& load)
{
    std::ofstream("/proc/self/clear_refs") << "5";
    const long before = peak_rss_kib();
    const auto start = std::chrono::steady_clock::now();
    load();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Cost cost{seconds, peak_rss_kib() - before};
    WARN("took " << cost.seconds << " s, peak RSS +" << cost.extra_kib / 1024 << " MiB");
    return cost;
}

// A 10 kg body with the inputs test/u, test/v and test/w and the control-system table fcs/t, whose
// <breakpoints> and <values> `body` writes to the stream (so that no copy of the file is held here).
fs::path write_table_aircraft(const fs::path& file, const std::function<void(std::ostream&)>& body)
{
    std::ofstream out(file, std::ios::binary);
    out << "<?xml version=\"1.0\"?>\n<aircraft name=\"large input\">\n"
           "  <mass><total unit=\"kg\">10</total><center_of_mass unit=\"m\">0 0 0</center_of_mass>\n"
           "    <inertia unit=\"kg*m2\"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia></mass>\n"
           "  <inputs><signal name=\"test/u\"/><signal name=\"test/v\"/><signal name=\"test/w\"/></inputs>\n"
           "  <components>\n    <table name=\"t\">\n";
    body(out);
    out << "    </table>\n  </components>\n</aircraft>\n";
    return file;
}

// A 1-D table of n rows, one breakpoint and one value per line: t(u) = 2u on u = 0 … n-1.
void one_axis_rows(std::ostream& out, std::int64_t n)
{
    out << "<breakpoints of=\"test/u\">\n";
    for (std::int64_t i = 0; i < n; ++i)
        out << i << '\n';
    out << "</breakpoints>\n<values>\n";
    for (std::int64_t i = 0; i < n; ++i)
        out << 2 * i << '\n';
    out << "</values>\n";
}

// Breakpoints "0 1 … n-1" for `of`, on one line.
std::string axis(const char* of, std::int64_t n)
{
    std::string out = "<breakpoints of=\"" + std::string(of) + "\">";
    for (std::int64_t i = 0; i < n; ++i)
        out += std::to_string(i) + ' ';
    return out + "</breakpoints>\n";
}

// fcs/t of `vehicle` at the inputs u and v.
double table_at(const std::shared_ptr<const Vehicle>& vehicle, double u, double v = 0.0)
{
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position.h = 1000.0;
    sim.reset(ic);
    sim.set_input(*vehicle->signals.find("test/u"), u);
    sim.set_input(*vehicle->signals.find("test/v"), v);
    return sim.signal(*vehicle->signals.find("fcs/t"));
}

// The LoadError that loading `file` throws (a failure if it loads).
LoadError load_error(const fs::path& file)
{
    try {
        load_vehicle(file);
    } catch (const LoadError& e) {
        return e;
    }
    FAIL("the vehicle loaded, but it should not have");
    return LoadError("", 0, "", "");
}

} // namespace

TEST_CASE("a 50 MB aircraft file under the 64 MiB limit loads in bounded time and memory", "[large-input]")
{
    test::TempDir dir("large-input");
    // 3.3 million breakpoints and values, one per line: about 51 MB.
    constexpr std::int64_t n = 3'300'000;
    const auto file = write_table_aircraft(dir.path / "aircraft.xml", [&](std::ostream& out) { one_axis_rows(out, n); });
    const auto size = fs::file_size(file);
    INFO("file size " << size << " bytes");
    REQUIRE(size >= 50'000'000);
    REQUIRE(size <= max_xml_file_bytes);

    std::shared_ptr<const Vehicle> vehicle;
    const Cost cost = measure([&] { vehicle = load_vehicle(file); });
    CHECK(cost.seconds < max_seconds);
    CHECK(cost.extra_kib < max_extra_kib);
    CHECK(table_at(vehicle, 2'345'678.25) == Approx(4'691'356.5));
}

TEST_CASE("a file over 64 MiB is refused before it is read, naming the file and the limit", "[large-input]")
{
    test::TempDir dir("large-input");
    const auto file = write_table_aircraft(dir.path / "aircraft.xml", [](std::ostream& out) { one_axis_rows(out, 4); });
    fs::resize_file(file, max_xml_file_bytes + 1); // sparse: nothing is written, nothing need be read
    LoadError error("", 0, "", "");
    const Cost cost = measure([&] { error = load_error(file); });
    CHECK(error.file() == file.string());
    CHECK(error.line() == 0);
    CHECK(error.message() == "file is 67108865 bytes, more than the limit of 67108864 bytes for an XML file");
    CHECK(cost.seconds < 1.0);
    CHECK(cost.extra_kib < 64 * 1024);
}

TEST_CASE("a 1-D table of a million rows loads and interpolates exactly", "[large-input][table]")
{
    test::TempDir dir("large-input");
    const auto file =
        write_table_aircraft(dir.path / "aircraft.xml", [](std::ostream& out) { one_axis_rows(out, 1'000'000); });
    std::shared_ptr<const Vehicle> vehicle;
    const Cost cost = measure([&] { vehicle = load_vehicle(file); });
    CHECK(cost.seconds < max_seconds);
    CHECK(cost.extra_kib < max_extra_kib);
    CHECK(table_at(vehicle, 0.0) == 0.0);
    CHECK(table_at(vehicle, 123'456.5) == 246'913.0);
    CHECK(table_at(vehicle, 999'999.0) == 1'999'998.0);
    CHECK(table_at(vehicle, 2e6) == 1'999'998.0); // clamped
}

TEST_CASE("a 2-D table of a million rows loads and interpolates exactly", "[large-input][table]")
{
    test::TempDir dir("large-input");
    // t(u, v) = u (1 + v): row i holds i and 2i for v = 0 and 1.
    const auto file = write_table_aircraft(dir.path / "aircraft.xml", [](std::ostream& out) {
        constexpr std::int64_t n = 1'000'000;
        out << "<breakpoints of=\"test/u\">\n";
        for (std::int64_t i = 0; i < n; ++i)
            out << i << '\n';
        out << "</breakpoints>\n<breakpoints of=\"test/v\">0 1</breakpoints>\n<values>\n";
        for (std::int64_t i = 0; i < n; ++i)
            out << i << ' ' << 2 * i << '\n';
        out << "</values>\n";
    });
    std::shared_ptr<const Vehicle> vehicle;
    const Cost cost = measure([&] { vehicle = load_vehicle(file); });
    CHECK(cost.seconds < max_seconds);
    CHECK(cost.extra_kib < max_extra_kib);
    CHECK(table_at(vehicle, 123'456.5, 0.5) == 185'184.75);
    CHECK(table_at(vehicle, 999'999.0, 1.0) == 1'999'998.0);
}

TEST_CASE("a table whose breakpoints declare more values than the limit fails before allocating them",
          "[large-input][table]")
{
    test::TempDir dir("large-input");
    const std::string where = "<aircraft name=\"large input\">/<components>/<table name=\"t\">";
    SECTION("2-D: 30000 x 30000 breakpoints and as many rows, a 0.4 MB file")
    {
        // Without the limit this reserved 7 GB for 9e8 values before reading the first row.
        const auto file = write_table_aircraft(dir.path / "aircraft.xml", [](std::ostream& out) {
            out << axis("test/u", 30'000) << axis("test/v", 30'000) << "<values>\n";
            for (int i = 0; i < 30'000; ++i)
                out << "0\n";
            out << "</values>\n";
        });
        LoadError error("", 0, "", "");
        const Cost cost = measure([&] { error = load_error(file); });
        CHECK(error.file() == file.string());
        CHECK(error.line() == 7);
        CHECK(error.element() == where);
        CHECK(error.message() == "a table of 30000 x 30000 breakpoints has more values than the limit of 16777216 per table");
        CHECK(cost.seconds < max_seconds);
        CHECK(cost.extra_kib < 256 * 1024);
    }
    SECTION("3-D: 1000 x 1000 x 1000 breakpoints")
    {
        const auto file = write_table_aircraft(dir.path / "aircraft.xml", [](std::ostream& out) {
            out << axis("test/u", 1000) << axis("test/v", 1000) << axis("test/w", 1000) << "<values>0</values>\n";
        });
        const LoadError error = load_error(file);
        CHECK(error.line() == 7);
        CHECK(error.message() == "a table of 1000 x 1000 x 1000 breakpoints has more values than the limit of 16777216 per table");
    }
    SECTION("the limit is exact: 4097 x 4096 is over it, 4096 x 4096 is not")
    {
        CHECK(max_table_values == 4096u * 4096u);
        const auto over = write_table_aircraft(dir.path / "over.xml", [](std::ostream& out) {
            out << axis("test/u", 4097) << axis("test/v", 4096) << "<values>0</values>\n";
        });
        CHECK_THAT(load_error(over).message(), Catch::Contains("more values than the limit"));
        // At the limit the declared size passes; this one then fails on its single row.
        const auto at = write_table_aircraft(dir.path / "at.xml", [](std::ostream& out) {
            out << axis("test/u", 4096) << axis("test/v", 4096) << "<values>0</values>\n";
        });
        CHECK_THAT(load_error(at).message(), Catch::StartsWith("expected 4096 rows of values"));
    }
}

TEST_CASE("a 48 MB file of tiny elements is refused at the tag limit, without building its tree", "[large-input]")
{
    // Dense markup is what costs memory: 12 million <a/> would take gigabytes once parsed.
    test::TempDir dir("large-input");
    const auto file = dir.path / "tags.xml";
    {
        std::ofstream out(file, std::ios::binary);
        out << "<?xml version=\"1.0\"?>\n<aircraft name=\"tags\">\n  <description>\n";
        for (int i = 0; i < 120000; ++i) {
            for (int j = 0; j < 100; ++j)
                out << "<a/>";
            out << '\n';
        }
        out << "  </description>\n</aircraft>\n";
    }
    REQUIRE(fs::file_size(file) > 45'000'000);
    LoadError error("", 0, "", "");
    const Cost cost = measure([&] { error = load_error(file); });
    CHECK(error.file() == file.string());
    CHECK_THAT(error.message(), Catch::Contains("more than 1048576 tags in one file"));
    // The 1048577th '<' is on line 3 + 1048576 / 100 (100 per line after the three opening tags).
    CHECK(error.line() == 4 + (max_xml_tags - 3) / 100);
    CHECK(cost.seconds < max_seconds);
    CHECK(cost.extra_kib < 256L * 1024L); // the file's text, read once
}
