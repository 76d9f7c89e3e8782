// kestrel batch: a sweep's grid, threads that change nothing, shards that merge into the whole, the
// summary's statuses, comparisons and interrupts.
#include "batch_rig.h"

#include "io/output_file.h"
#include "script/runner.h"

#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

using namespace kestrel;
using namespace kestrel::test;

namespace {

const std::string sweep_batch = R"(<batch name="drops">
  <sweep script="drop.xml">
    <parameter name="height" path="script/initial/height" unit="m" values="1000 2000"/>
    <parameter name="mass" path="aircraft/mass/total" unit="kg" values="5 10 20 40"/>
  </sweep>
  <summary>
    <end signal="position/height" unit="m"/>
    <max signal="velocity/down" unit="m/s" header="fastest descent"/>
  </summary>
</batch>
)";

} // namespace

TEST_CASE("a sweep flies its grid (first parameter slowest) and two threads give the serial summary byte for byte",
          "[batch][threads]")
{
    BatchWorld w(sweep_batch);
    const auto serial = run_batch_file(w.batch, w.dir.path / "serial", 1);
    const auto threaded = run_batch_file(w.batch, w.dir.path / "threaded", 2);
    CHECK(serial.summary == threaded.summary);
    const auto rows = lines_of(serial.summary);
    REQUIRE(rows.size() == 9);
    CHECK(rows[0] == "index,script,height [m],mass [kg],status,steps,time [s],end position/height [m],"
                     "max fastest descent [m/s],compare,detail");
    CHECK(rows[1].rfind("0,drop.xml,1000,5,ok,200,2,", 0) == 0);
    CHECK(rows[2].rfind("1,drop.xml,1000,10,ok,", 0) == 0);
    CHECK(rows[8].rfind("7,drop.xml,2000,40,ok,", 0) == 0);
    // One vehicle per mass, shared by both heights.
    CHECK(serial.vehicle_loads == 4);
    for (int i = 0; i < 8; ++i) {
        const auto f = flight_folder(i, 8) / "drop.csv";
        CHECK(read_file(w.dir.path / "serial" / f) == read_file(w.dir.path / "threaded" / f));
    }
    // A lighter ball with the same drag falls slower: the mass really reached the aircraft.
    const auto end_height = [&](int row) {
        std::string r = rows[row];
        for (int k = 0; k < 7; ++k)
            r = r.substr(r.find(',') + 1);
        return std::stod(r.substr(0, r.find(',')));
    };
    CHECK(end_height(1) > end_height(4));
}

TEST_CASE("each flight of a sweep writes what the script edited by hand writes", "[batch]")
{
    BatchWorld w(sweep_batch);
    run_batch_file(w.batch, w.dir.path / "out", 2);
    // Flight 6 is height 2000 m, mass 20 kg: the same files written with those values.
    std::string script = drop_script();
    script.replace(script.find(">1000<"), 6, ">2000<");
    w.dir.write("by_hand/drop.xml", script);
    std::string ball = ball_xml();
    ball.replace(ball.find(R"(<total unit="kg">10</total>)"), 27, R"(<total unit="kg">20</total>)");
    w.dir.write("by_hand/ball.xml", ball);
    const RunResult r = run_scenario(load_scenario(w.dir.path / "by_hand/drop.xml"), w.dir.path / "by_hand", nullptr);
    REQUIRE(r.ok);
    CHECK(read_file(w.dir.path / "by_hand/drop.csv") == read_file(w.dir.path / "out" / flight_folder(6, 8) / "drop.csv"));
}

TEST_CASE("shards 1/3, 2/3 and 3/3 merge into the unsharded summary, and N slices cover every flight once", "[batch]")
{
    BatchWorld w(sweep_batch);
    const auto whole = run_batch_file(w.batch, w.dir.path / "whole", 2);
    const BatchSpec spec = read_batch(w.batch);
    std::vector<std::filesystem::path> folders;
    for (std::uint64_t k = 3; k >= 1; --k) { // out of order on purpose
        const auto folder = w.dir.path / ("shard-" + std::to_string(k));
        const auto run = run_batch_file(w.batch, folder, 1, {k, 3});
        write_atomic(folder / "summary.csv", run.summary);
        write_shard_record(folder, {fingerprint_batch(spec), spec.count(), k, 3, true});
        folders.push_back(folder);
    }
    CHECK(merge_shards(folders) == whole.summary);

    for (std::uint64_t count = 0; count <= 23; ++count)
        for (std::uint64_t n = 1; n <= 9; ++n) {
            std::vector<int> seen(count, 0);
            for (std::uint64_t k = 1; k <= n; ++k)
                for (std::uint64_t i = Shard{k, n}.first(count); i < Shard{k, n}.end(count); ++i)
                    ++seen[i];
            CHECK(std::count(seen.begin(), seen.end(), 1) == static_cast<long>(count));
        }

    SECTION("a missing, repeated or unfinished shard, or one of another batch, is named")
    {
        CHECK_THROWS_WITH(merge_shards({folders[0], folders[1]}), Catch::Contains("shards 1 of 3 are missing"));
        CHECK_THROWS_WITH(merge_shards({folders[0], folders[0], folders[1]}), Catch::Contains("is also"));
        write_shard_record(folders[2], {fingerprint_batch(spec), spec.count(), 1, 3, false});
        CHECK_THROWS_WITH(merge_shards(folders), Catch::Contains("run it again with --shard 1/3"));
        write_shard_record(folders[2], {"0000000000000000", spec.count(), 1, 3, true});
        CHECK_THROWS_WITH(merge_shards(folders), Catch::Contains("shard of another batch"));
    }
}

TEST_CASE("a failing flight is a summary row, the others fly, and the statuses name what happened", "[batch]")
{
    BatchWorld w(R"(<batch>
  <flight script="drop.xml"/>
  <flight script="missing.xml"/>
  <flight script="short.xml"/>
</batch>
)");
    w.dir.write("short.xml", drop_script("0.5 s"));
    const auto run = run_batch_file(w.batch, w.dir.path / "out", 2);
    const auto rows = lines_of(run.summary);
    REQUIRE(rows.size() == 4);
    CHECK(rows[1].rfind("0,drop.xml,ok,200,2,", 0) == 0);
    CHECK(std::regex_search(rows[2], std::regex("^1,missing.xml,load_error,0,,,.*missing.xml.*no such file")));
    CHECK(rows[3].rfind("2,short.xml,ok,50,0.5,", 0) == 0);
    CHECK(read_file(w.dir.path / "out" / flight_folder(1, 3) / "log.txt").find("status: load_error") != std::string::npos);
    CHECK(read_file(w.dir.path / "out" / flight_folder(0, 3) / "log.txt").find("status: ok") != std::string::npos);
}

TEST_CASE("each flight is compared with its reference under the batch's tolerances", "[batch]")
{
    BatchWorld w(R"(<batch>
  <flight script="drop.xml" reference="ref/good.csv"/>
  <flight script="drop.xml" reference="ref/bad.csv"/>
  <compare output="drop.csv" reference="unused" tolerances="drop.tol"/>
</batch>
)");
    w.dir.write("drop.tol", "h abs=0.01\nvd abs=0.01\n");
    std::string bad = read_file(fly_reference(w, "good.csv"));
    const auto last = bad.rfind(',');
    bad.insert(last + 1, "1");
    w.dir.write("ref/bad.csv", bad);
    const auto rows = lines_of(run_batch_file(w.batch, w.dir.path / "out", 2).summary);
    REQUIRE(rows.size() == 3);
    CHECK(std::regex_search(rows[1], std::regex(",ok,.*,pass,$")));
    CHECK(std::regex_search(rows[2], std::regex(",compare_failed,.*,fail,against .*bad.csv: out of tolerance: vd$")));
}

TEST_CASE("an interrupt before the first flight leaves nothing flown and says so", "[batch]")
{
    BatchWorld w(sweep_batch);
    std::atomic<bool> stop{true};
    const auto run = run_batch_file(w.batch, w.dir.path / "out", 2, {}, &stop);
    CHECK(run.result.interrupted);
    CHECK(lines_of(run.summary).size() == 1);
}

TEST_CASE("an interrupt in a flight ends it as interrupted with its outputs kept partial", "[batch]")
{
    BatchWorld w(sweep_batch);
    const auto s = load_scenario(w.dir.path / "drop.xml");
    std::atomic<bool> stop{true};
    RunOptions options;
    options.interrupt = &stop;
    const RunResult r = run_scenario(s, w.dir.path / "out", nullptr, options);
    CHECK(r.end == RunEnd::interrupted);
    CHECK_FALSE(r.ok);
    CHECK(std::filesystem::exists(w.dir.path / "out/drop.partial.csv"));
}
