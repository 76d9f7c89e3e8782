// A damaged checkpoint is refused, never resumed: every record carries its CRC-32, so any byte changed
// anywhere is found and named by file and line; records that are whole but do not agree with each
// other or with the script (time, steps, events, rows written) are refused at their line too.
#include <catch2/catch.hpp>

#include "io/crc32.h"
#include "io/record_io.h"
#include "script/checkpoint.h"
#include "script/runner.h"
#include "test_kit.h"
#include "xml/error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <fstream>
#include <sstream>

using namespace kestrel;
using kestrel::test::TempDir;
namespace fs = std::filesystem;

namespace {

const fs::path source = KESTREL_SOURCE_DIR;

// A checkpoint of `script` at `t`, as text.
std::string saved(const TempDir& dir, const fs::path& script, double t)
{
    RunOptions save;
    save.save_at = t;
    save.save_file = dir.path / "good.kcp";
    REQUIRE(run_scenario(load_scenario(script), dir.path / "out", nullptr, save).ok);
    return test::read_file(save.save_file);
}

// Reads `text` as a checkpoint for `s`: the located error it is refused with, or "" if accepted.
struct Reader {
    const TempDir& dir;
    const Scenario& s;
    Simulation sim{s.vehicle, s.environment, s.step};
    fs::path file = dir.path / "bad.kcp";

    std::string refusal(const std::string& text, int& line)
    {
        {
            // A new file each time: truncating one makes some file systems write it out at close.
            fs::remove(file);
            std::ofstream out(file, std::ios::binary);
            out << text;
        }
        try {
            read_checkpoint(file, s, sim);
        } catch (const LoadError& e) {
            line = e.line();
            return e.what();
        }
        return {};
    }
    std::string refusal(const std::string& text)
    {
        int line = 0;
        return refusal(text, line);
    }
};

// Other values for a byte: a flipped low bit, a flipped high bit, and a change that still looks right
// (another digit, another hexadecimal letter, a tab for a space, a space for a newline).
std::vector<char> changes(char b)
{
    char likely = static_cast<char>(b ^ 0x20);
    if (b >= '0' && b <= '9')
        likely = static_cast<char>('0' + (b - '0' + 1) % 10);
    else if (b >= 'a' && b <= 'f')
        likely = b == 'f' ? 'a' : static_cast<char>(b + 1);
    else if (b == ' ')
        likely = '\t';
    else if (b == '\n')
        likely = ' ';
    return {static_cast<char>(b ^ 0x01), static_cast<char>(b ^ 0x80), likely};
}

// Changes the byte at each of `positions` in every way of changes(): each must be refused at a line
// of the file (a line that exists, counting the one past the last for an extra one).
void require_every_change_refused(Reader& reader, const std::string& good, const std::vector<std::size_t>& positions)
{
    const int lines = static_cast<int>(std::count(good.begin(), good.end(), '\n'));
    std::size_t tried = 0;
    for (std::size_t at : positions) {
        for (char to : changes(good[at])) {
            std::string bad = good;
            bad[at] = to;
            int line = 0;
            const std::string error = reader.refusal(bad, line);
            INFO("byte " << at << " changed from " << int(good[at]) << " to " << int(to) << ": " << error);
            if (error.empty() || line < 1 || line > lines + 1 ||
                error.rfind(reader.file.string() + ":" + std::to_string(line) + ": error: ", 0) != 0)
                FAIL("not refused with a located error");
            ++tried;
        }
    }
    CHECK(tried == 3 * positions.size());
}

// The byte offsets where each record begins (a text record's bytes belong to it).
std::vector<std::size_t> record_starts(const std::string& text)
{
    std::vector<std::size_t> out;
    for (std::size_t at = 0; at < text.size();) {
        out.push_back(at);
        const auto end = text.find('\n', at);
        const std::string head = text.substr(at, end - at);
        std::istringstream words(head);
        std::string name;
        std::size_t count = 0;
        words >> name >> count;
        const bool is_text = name == "script" || name == "run.output";
        at = end + 1 + (is_text ? count + 1 : 0);
    }
    return out;
}

// `text` with record `name` (the `nth` of that name) replaced by what `write` writes, its checksum right.
std::string replaced(const std::string& text, const std::string& name, const std::function<void(RecordWriter&)>& write,
                     int nth = 0)
{
    const auto starts = record_starts(text);
    for (std::size_t i = 0; i < starts.size(); ++i) {
        if (text.compare(starts[i], name.size() + 1, name + " ") != 0 || nth-- > 0)
            continue;
        const std::size_t end = i + 1 < starts.size() ? starts[i + 1] : text.size();
        std::ostringstream record;
        RecordWriter out(record);
        write(out);
        return text.substr(0, starts[i]) + record.str() + text.substr(end);
    }
    FAIL("no record " << name);
    return {};
}

// The values of record `name` as text, after the count and before the checksum.
std::vector<std::string> values(const std::string& text, const std::string& name)
{
    const auto at = text.find("\n" + name + " ") + 1;
    std::istringstream words(text.substr(at, text.find('\n', at) - at));
    std::vector<std::string> out;
    for (std::string w; words >> w;)
        out.push_back(w);
    return {out.begin() + 2, out.end() - 1};
}

} // namespace

TEST_CASE("crc32 is the CRC-32 of zlib, gzip and PNG", "[checkpoint]")
{
    CHECK(crc32("123456789") == 0xCBF43926u);
    CHECK(crc32("") == 0u);
    CHECK(crc32("6789", crc32("12345")) == 0xCBF43926u);
}

TEST_CASE("a checkpoint with any single byte changed is refused with its file and line", "[checkpoint]")
{
    TempDir dir("checkpoint-bytes");
    SECTION("every byte of a sphere's checkpoint")
    {
        const fs::path script = source / "scripts/nasa/atmos_01.xml";
        const std::string good = saved(dir, script, 1.0);
        const Scenario s = load_scenario(script);
        Reader reader{dir, s};
        REQUIRE(reader.refusal(good).empty());
        std::vector<std::size_t> every(good.size());
        for (std::size_t i = 0; i < every.size(); ++i)
            every[i] = i;
        require_every_change_refused(reader, good, every);
    }
    SECTION("bytes of every record of a C172 checkpoint: its first and last, its checksum and 24 between")
    {
        const fs::path script = source / "scripts/c172/takeoff.xml";
        const std::string good = saved(dir, script, 12.345);
        const Scenario s = load_scenario(script);
        Reader reader{dir, s};
        REQUIRE(reader.refusal(good).empty());
        auto starts = record_starts(good);
        CHECK(starts.size() > 20);
        starts.push_back(good.size());
        std::vector<std::size_t> sample;
        for (std::size_t r = 0; r + 1 < starts.size(); ++r) {
            const std::size_t first = starts[r], last = starts[r + 1] - 1;
            const std::size_t line_end = good.find('\n', first);
            for (std::size_t k = 0; k < 8; ++k)
                sample.push_back(line_end - 8 + k); // the checksum's digits
            for (std::size_t k = 0; k <= 24; ++k)
                sample.push_back(first + (last - first) * k / 24);
        }
        std::sort(sample.begin(), sample.end());
        sample.erase(std::unique(sample.begin(), sample.end()), sample.end());
        require_every_change_refused(reader, good, sample);
    }
}

TEST_CASE("a checkpoint's records must agree with each other and with the script, even with checksums right", "[checkpoint]")
{
    TempDir dir("checkpoint-cross");
    // Events at a time and on a condition, one delayed; a ramp; an output every 5 steps.
    dir.write("aircraft.xml", test::aircraft_xml({.name = "cross", .inputs = R"(<signal name="test/u" unit=""/>)"}));
    const auto script = dir.write("script.xml", R"x(<?xml version="1.0"?>
<script name="cross">
  <aircraft file="aircraft.xml"/>
  <planet model="sphere" gravity="central" rotating="false"><gravitational_parameter unit="m3/s2">0</gravitational_parameter></planet>
  <initial><height unit="m">1000</height></initial>
  <run step="0.01 s" end="2 s"/>
  <event time="0.2 s"><ramp signal="test/u" to="2" duration="1.5 s"/></event>
  <event when="test/u > 0.5" delay="1 s"><set signal="test/u" value="0"/></event>
  <output file="out.csv" rate="20 Hz"><column signal="time" header="t"/><column signal="test/u" header="u"/></output>
</script>
)x");
    const std::string good = saved(dir, script, 0.9);
    const Scenario s = load_scenario(script);
    Reader reader{dir, s};
    REQUIRE(reader.refusal(good).empty());
    REQUIRE(values(good, "run.iteration") == std::vector<std::string>{"90"});

    const auto integer = [](const char* name, std::uint64_t v) {
        return [=](RecordWriter& out) { out.integer(name, v); };
    };
    const auto refused = [&](const std::string& text, const std::string& record, const std::string& message) {
        int line = 0;
        const std::string error = reader.refusal(text, line);
        INFO(error);
        CHECK(line == test::line_of(text, record + " "));
        CHECK_THAT(error, Catch::Contains(": error: " + record + ": "));
        CHECK_THAT(error, Catch::Contains(message));
    };
    const auto at_line = [&](const std::string& text, int expected_line, const std::string& message) {
        int line = 0;
        const std::string error = reader.refusal(text, line);
        INFO(error);
        CHECK(line == expected_line);
        CHECK_THAT(error, Catch::Contains(message));
    };

    const double later = 0.95;
    refused(replaced(good, "time", [&](RecordWriter& out) { out.doubles("time", &later, 1); }), "time",
            "is not the simulation's time");
    // The steps and the time moved together: the runner's step is not theirs.
    const std::string steps_and_time = replaced(
        replaced(good, "sim.steps", integer("sim.steps", 95)), "time", [&](RecordWriter& out) { out.doubles("time", &later, 1); });
    refused(steps_and_time, "run.iteration", "step 90 of the run is at");
    refused(replaced(good, "run.iteration", integer("run.iteration", 89)), "run.iteration", "step 89 of the run is at");
    refused(replaced(good, "run.iteration", integer("run.iteration", 500)), "run.iteration", "past the run's end");
    refused(replaced(good, "run.output-rows", integer("run.output-rows", 17)), "run.output-rows",
            "out.csv has 17 rows, and 18 are written before step 90 (one every 5 steps)");
    refused(replaced(good, "sim.k1-valid", integer("sim.k1-valid", 2)), "sim.k1-valid", "expected 0 or 1, found 2");
    refused(replaced(good, "run.limit-exceeded", integer("run.limit-exceeded", 1)), "run.limit-exceeded",
            "no limit of the aircraft");

    // Events: event 1 (at 0.2 s) has fired; event 2 waits for its delay. The ramp runs.
    const Checkpoint c = read_checkpoint(dir.path / "good.kcp", s, reader.sim);
    REQUIRE(c.run.events.size() == 2);
    CHECK((c.run.events[0].fired && !c.run.events[0].was_true && std::isnan(c.run.events[0].pending)));
    CHECK((c.run.events[1].fired && c.run.events[1].was_true && c.run.events[1].pending > 1.5));
    REQUIRE(c.run.motions.size() == 1);
    const auto with_events = [&](std::vector<double> v) {
        return replaced(good, "run.events", [v](RecordWriter& out) { out.doubles("run.events", v); });
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    refused(with_events({0, 0, nan, 1, 1, 1.5}), "run.events", "event 1 ('" + s.events[0].name + "', line 7): not fired by");
    refused(with_events({0.5, 0, nan, 1, 1, 1.5}), "run.events", "must be 0 or 1");
    refused(with_events({1, 1, nan, 1, 1, 1.5}), "run.events", "an event at a time has no condition");
    refused(with_events({1, 0, nan, 0, 1, 1.5}), "run.events", "event 2 ('" + s.events[1].name + "', line 8): its delayed actions are due");
    refused(with_events({1, 0, nan, 1, 1, 0.5}), "run.events", "due at 0.5 s");
    const Motion& m = c.run.motions[0];
    const std::vector<double> motion{static_cast<double>(m.target.kind), static_cast<double>(m.target.index), 1.0, m.from,
                                     m.to, 0.95, m.duration};
    refused(replaced(good, "run.motions", [&](RecordWriter& out) { out.doubles("run.motions", motion); }), "run.motions",
            "motion 1 (from 0.95 s for 1.5 s) cannot be running at");

    // The output's text: its rows, header and values per row, each at its line.
    const auto head = good.find("\nrun.output ") + 1;
    const auto body = good.find('\n', head) + 1;
    const auto rows = good.substr(body, good.find("\nend ", body) - body);
    const int first = test::line_of(good, "run.output ") + 1;
    const auto with_output = [&](const std::string& csv) {
        return replaced(good, "run.output", [&](RecordWriter& out) { out.text("run.output", csv); });
    };
    at_line(with_output(rows.substr(0, rows.rfind('\n', rows.size() - 2) + 1)), first,
            "run.output: out.csv: the text holds 17 rows, and run.output-rows says 18");
    at_line(with_output("t,v" + rows.substr(3)), first, "the header is not the script's (t,u)");
    std::string short_row = rows;
    short_row.erase(short_row.find(',', short_row.find('\n') + 1), 2);
    at_line(with_output(short_row), first + 1, "row 1 does not have the output's 2 values");
    at_line(with_output(rows.substr(0, rows.size() - 1)), first + 18, "does not end with a newline");
}

TEST_CASE("a checkpoint of another format version, or with more after its end, is refused", "[checkpoint]")
{
    TempDir dir("checkpoint-version");
    const fs::path script = source / "scripts/nasa/atmos_01.xml";
    const std::string good = saved(dir, script, 1.0);
    const Scenario s = load_scenario(script);
    Reader reader{dir, s};
    // Version 2 had no checksums: its first line is refused by version, not as damage.
    const std::string old = "kestrel-checkpoint 1 2\nscript 3\nx.k\ntime 1 0p+0\n";
    CHECK_THAT(reader.refusal(old), Catch::Contains("bad.kcp:1: error: kestrel-checkpoint: format version 2 is not "
                                                    "this Kestrel's (3); a checkpoint is read by a Kestrel of its own "
                                                    "format: fly the run again with --save-at"));
    const int lines = static_cast<int>(std::count(good.begin(), good.end(), '\n'));
    CHECK_THAT(reader.refusal(good + "x"),
               Catch::Contains("bad.kcp:" + std::to_string(lines + 1) + ": error: end: the file goes on after its last record"));
    CHECK_THAT(reader.refusal(replaced(good, "script", [](RecordWriter& out) { out.text("script", "scripts/a.xml"); })),
               Catch::Contains("bad.kcp:2: error: script: the script's path 'scripts/a.xml' is not absolute"));
    CHECK_THAT(reader.refusal(good.substr(0, good.find('\n')) + "\n"),
               Catch::Contains("bad.kcp:2: error: script: the file ends where the record 'script' was expected"));
}
