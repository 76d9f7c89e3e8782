// Tests of the verdict of a comparison (issue 19, defect 3): a comparison that compared nothing, or less
// than the reference holds, does not pass; kestrel compare, kestrel report and kestrel batch agree.
#include "batch_rig.h"
#include "io/compare.h"
#include "io/csv_read.h"
#include "io/tolerance.h"
#include "report/html_report.h"
#include "script/runner.h"
#include "script/scenario.h"
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace kestrel;

namespace {

// "time,NAMES" with rows t = t0, t0 + 0.1, ... (n rows), every value 1 + t.
std::string table(const std::string& names, int n, double t0 = 0.0, const char* last_time = nullptr)
{
    std::string text = "time," + names + "\n";
    const std::size_t columns = static_cast<std::size_t>(std::count(names.begin(), names.end(), ',')) + 1;
    char buf[48];
    for (int i = 0; i < n; ++i) {
        const double t = t0 + 0.1 * i;
        if (last_time && i == n - 1)
            text += last_time;
        else {
            std::snprintf(buf, sizeof buf, "%.17g", t);
            text += buf;
        }
        for (std::size_t c = 0; c < columns; ++c) {
            std::snprintf(buf, sizeof buf, ",%.17g", 1.0 + t);
            text += buf;
        }
        text += "\n";
    }
    return text;
}

struct Outcome {
    int rc = -1;
    std::string out, err;
};

Outcome compare(const std::vector<std::string>& args)
{
    std::ostringstream out, err;
    Outcome o;
    o.rc = compare_main(args, out, err);
    o.out = out.str();
    o.err = err.str();
    return o;
}

// The verdict of kestrel report on the same files and tolerance options.
bool report_passes(const std::string& run, const std::string& ref, const std::vector<ToleranceRule>& rules,
                   bool allow_partial = false)
{
    ReportOptions options;
    options.compare.rules = rules;
    options.compare.allow_partial = allow_partial;
    return make_report(read_csv(run), {read_csv(ref)}, options).passed;
}

} // namespace

TEST_CASE("kestrel compare fails a run that covers 10 of 301 reference rows, and --allow-partial accepts it", "[compare]")
{
    const test::TempDir dir("verdict");
    const std::string ref = dir.write("ref.csv", table("a", 301)).string();
    const std::string run = dir.write("run.csv", table("a", 10)).string();
    const Outcome partial = compare({run, ref, "--abs", "a=1e-9"});
    CHECK(partial.rc == 1);
    CHECK(partial.out.find("compare: FAIL: the run covers t = 0 to 0.9 of the reference's t = 0 to 30: 291 of 301 "
                           "reference rows not compared (--allow-partial accepts this)") != std::string::npos);
    CHECK(compare({run, ref, "--abs", "a=1e-9", "--allow-partial"}).rc == 0);
    CHECK_FALSE(report_passes(run, ref, {parse_tolerance_option("--abs", "a=1e-9")}));
    CHECK(report_passes(run, ref, {parse_tolerance_option("--abs", "a=1e-9")}, true));
    // A reference that starts before the run is not covered either.
    const std::string late = dir.write("late.csv", table("a", 300, 0.1)).string();
    CHECK(compare({late, ref, "--abs", "a=1e-9"}).rc == 1);
    // A run longer than the reference covers it.
    CHECK(compare({ref, run, "--abs", "a=1e-9"}).rc == 0);
}

TEST_CASE("kestrel compare: a reference end within time_slack of the run's end is covered", "[compare]")
{
    // NASA sim 06 ends at 30.00000000001368 where the run ends at 30: round-off, not a shorter run.
    const test::TempDir dir("verdict");
    const std::string ref = dir.write("ref.csv", table("a", 301, 0.0, "30.00000000001368")).string();
    const std::string run = dir.write("run.csv", table("a", 301)).string();
    const Outcome o = compare({run, ref, "--abs", "a=1e-9"});
    CHECK(o.rc == 0);
    CHECK(o.out.find("compare: PASS") != std::string::npos);
    // One sample short of the reference is not round-off.
    const std::string short_run = dir.write("short.csv", table("a", 300)).string();
    CHECK(compare({short_run, ref, "--abs", "a=1e-9"}).rc == 1);
}

TEST_CASE("kestrel compare fails when no column is in both files, or none of them has a tolerance", "[compare]")
{
    const test::TempDir dir("verdict");
    const std::string ref = dir.write("ref.csv", table("a", 11)).string();
    const std::string run = dir.write("run.csv", table("b", 11)).string();
    const Outcome disjoint = compare({run, ref});
    CHECK(disjoint.rc == 1);
    CHECK(disjoint.out.find("compare: FAIL: no column is in both files") != std::string::npos);
    CHECK_FALSE(report_passes(run, ref, {}));

    const Outcome untolerated = compare({ref, ref});
    CHECK(untolerated.rc == 1);
    CHECK(untolerated.out.find("compare: FAIL: no column in both files has a tolerance: nothing was checked") !=
          std::string::npos);
    CHECK(compare({ref, ref, "--abs", "a=0"}).rc == 0);
}

TEST_CASE("kestrel compare fails when a tolerance rule names no column (a typo), and --strict is still accepted", "[compare]")
{
    const test::TempDir dir("verdict");
    const std::string ref = dir.write("ref.csv", table("eiPosition_ft_X,eiPosition_ft_Y", 11)).string();
    const std::string tol = dir.write("t.tol", "eiPosition_ft_X abs=0.05\neiPositon_ft_Y abs=0.05\n").string();
    const Outcome typo = compare({ref, ref, "--tolerances", tol});
    CHECK(typo.rc == 1);
    CHECK(typo.err == tol + ":2: error: rule 'eiPositon_ft_Y' matches no column present in both files\n");
    CHECK(typo.out.find("compare: FAIL: a tolerance rule matches no column in both files: 'eiPositon_ft_Y' (" + tol +
                        ":2)") != std::string::npos);
    CHECK_FALSE(report_passes(ref, ref, read_tolerance_file(tol)));
    CHECK(compare({ref, ref, "--tolerances", tol, "--strict"}).rc == 1);
    CHECK(compare({ref, ref, "--abs", "eiPosition_ft_*=0", "--strict"}).rc == 0);

    const std::string norm = dir.write("n.tol", "norm eiPosition_ft_X eiPosition_ft_Z abs=0.05\n").string();
    const Outcome skipped = compare({ref, ref, "--abs", "eiPosition_ft_*=0", "--tolerances", norm});
    CHECK(skipped.rc == 1);
    CHECK(skipped.err.find(norm + ":1: error: norm rule: 'eiPosition_ft_Z' matches no column present in both files") !=
          std::string::npos);
}

TEST_CASE("CompareReport::verdict gives every reason at once, and passes a full, tolerated, matched comparison",
          "[compare]")
{
    const auto ref = parse_csv(table("a,b", 301), "ref.csv");
    const auto run = parse_csv(table("a,c", 10), "run.csv");
    CompareOptions options;
    options.rules = {*parse_tolerance_line("a abs=0", "t.tol:1"), *parse_tolerance_line("typo abs=1", "t.tol:2")};
    const CompareReport r = compare_tables(run, ref, options);
    CHECK(r.ref_t_first == 0.0);
    CHECK(r.ref_t_last == Approx(30.0));
    CHECK(r.run_t_last == Approx(0.9));
    CHECK_FALSE(r.span_covered());
    const CompareVerdict v = r.verdict();
    CHECK_FALSE(v.passed);
    REQUIRE(v.reasons.size() == 2);
    CHECK(v.reasons[0].rfind("the run covers t = 0 to 0.9 of the reference's t = 0 to 30", 0) == 0);
    CHECK(v.reasons[1] == "a tolerance rule matches no column in both files: 'typo' (t.tol:2)");

    options.allow_partial = true;
    options.rules.pop_back();
    CHECK(compare_tables(run, ref, options).verdict().passed);
    options.rules = {*parse_tolerance_line("a abs=0", "t.tol:1")};
    const auto off = parse_csv("time,a\n0,1\n1,5\n", "off.csv");
    const CompareVerdict broken = compare_tables(off, parse_csv("time,a\n0,1\n1,2\n", "r.csv"), options).verdict();
    CHECK(broken.reasons == std::vector<std::string>{"out of tolerance: a"});
}

TEST_CASE("kestrel batch fails a flight's compare as kestrel compare does: a partial reference, a typo in a rule",
          "[batch]")
{
    test::BatchWorld w(R"(<batch>
  <flight script="drop.xml" reference="ref/good.csv"/>
  <flight script="drop.xml" reference="ref/longer.csv"/>
  <compare output="drop.csv" reference="unused" tolerances="drop.tol"/>
</batch>
)");
    w.dir.write("drop.tol", "h abs=0.01\nvd abs=0.01\n");
    // The reference goes on a second after the flight's end: the flight covers only part of it.
    w.dir.write("ref/longer.csv", test::read_file(test::fly_reference(w, "good.csv")) + "3,0,0\n");
    auto rows = test::lines_of(test::run_batch_file(w.batch, w.dir.path / "out", 2).summary);
    REQUIRE(rows.size() == 3);
    CHECK(std::regex_search(rows[1], std::regex(",ok,.*,pass,$")));
    CHECK(std::regex_search(rows[2], std::regex(",compare_failed,.*,fail,against .*longer.csv: the run covers t = 0 "
                                                "to 2 of the reference's t = 0 to 3")));

    w.dir.write("drop.tol", "h abs=0.01\nvd abs=0.01\nhh abs=1\n");
    rows = test::lines_of(test::run_batch_file(w.batch, w.dir.path / "out2", 2).summary);
    REQUIRE(rows.size() == 3);
    CHECK(std::regex_search(rows[1], std::regex(",compare_failed,.*,fail,against .*good.csv: a tolerance rule "
                                                "matches no column in both files: 'hh' \\(.*drop.tol:3\\)")));
}
