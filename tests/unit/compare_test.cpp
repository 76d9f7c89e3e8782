// Tests of the CSV reader, tolerance rules and `kestrel compare` (engine/io).
#include "io/compare.h"
#include "io/csv_read.h"
#include "io/tolerance.h"
#include "reference_data.h"
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace kestrel;

namespace {

// Builds CSV text: header "time,<names>", one row per time, values from f(column, t).
template <class F>
std::string make_csv(const std::vector<std::string>& names, const std::vector<double>& times, F f)
{
    std::string text = "time";
    for (const auto& n : names)
        text += "," + n;
    text += "\n";
    char buf[40];
    for (double t : times) {
        std::snprintf(buf, sizeof buf, "%.17g", t);
        text += buf;
        for (std::size_t c = 0; c < names.size(); ++c) {
            std::snprintf(buf, sizeof buf, ",%.17g", f(c, t));
            text += buf;
        }
        text += "\n";
    }
    return text;
}

std::vector<double> times(double t0, double dt, int n)
{
    std::vector<double> t;
    for (int i = 0; i < n; ++i)
        t.push_back(t0 + dt * i);
    return t;
}

const ColumnResult& column(const CompareReport& report, const std::string& name)
{
    for (const auto& c : report.columns)
        if (c.name == name)
            return c;
    throw std::runtime_error("no result for column " + name);
}

ToleranceRule rule(const std::string& line) { return *parse_tolerance_line(line, "test:1"); }

std::string error_of(const std::function<void()>& f)
{
    try {
        f();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no error)";
}

int run_main(const std::vector<std::string>& args, std::string* out_text = nullptr, std::string* err_text = nullptr)
{
    std::ostringstream out, err;
    const int rc = compare_main(args, out, err);
    if (out_text)
        *out_text = out.str();
    if (err_text)
        *err_text = err.str();
    return rc;
}

} // namespace

TEST_CASE("csv_read parses scientific notation, CRLF line ends, spaces, quoted names and a trailing blank line")
{
    const CsvTable t = parse_csv(" time , \"x\",y\r\n0.0,2.09556463255E7,-0.0\r\n0.10000000000000007, +1.5e-3 ,nan\r\n\r\n",
                                 "mem.csv");
    REQUIRE(t.header == std::vector<std::string>{"time", "x", "y"});
    REQUIRE(t.rows() == 2);
    CHECK(t.columns[1][0] == 2.09556463255E7);
    CHECK(t.columns[0][1] == 0.10000000000000007);
    CHECK(t.columns[1][1] == 1.5e-3);
    CHECK(std::isnan(t.columns[2][1]));
    CHECK(t.row_lines == std::vector<std::size_t>{2, 3});
    CHECK(t.find("y") == std::size_t{2});
    CHECK_FALSE(t.find("z"));
}

TEST_CASE("csv_read reports a ragged row with file and line")
{
    const test::TempDir dir("compare");
    const std::string f = dir.write("f.csv", "time,a,b\n0,1,2\n1,2\n").string();
    CHECK(error_of([&] { read_csv(f); }) == f + ":3: error: row has 2 fields but the header has 3");
}

TEST_CASE("csv_read reports a non-numeric or empty field with file and line")
{
    CHECK(error_of([] { parse_csv("time,a\n0,1\n\n1,abc\n", "x.csv"); }).rfind("x.csv:4: error: field 2 (a)", 0) == 0);
    CHECK(error_of([] { parse_csv("time,a\n0,\n", "x.csv"); }).rfind("x.csv:2: error:", 0) == 0);
    CHECK(error_of([] { parse_csv("time,a,a\n", "x.csv"); }).rfind("x.csv:1: error: duplicate column", 0) == 0);
    CHECK(error_of([] { read_csv("/nonexistent/kestrel.csv"); }) == "/nonexistent/kestrel.csv: error: cannot open file");
}

TEST_CASE("compare of identical tables gives zero error and passes every tolerance")
{
    const auto text = make_csv({"a", "b"}, times(0, 0.1, 50), [](std::size_t c, double t) { return c ? std::sin(t) : 1e7 + t; });
    const CsvTable run = parse_csv(text, "run"), ref = parse_csv(text, "ref");
    CompareOptions options;
    options.rules = {rule("* abs=0 rel=0")};
    const CompareReport report = compare_tables(run, ref, options);
    REQUIRE(report.columns.size() == 2);
    CHECK(report.common_rows == 50);
    for (const auto& c : report.columns) {
        CHECK(c.max_abs == 0.0);
        CHECK(c.max_rel == 0.0);
        CHECK(c.passed);
    }
    CHECK(report.failed() == 0);
    CHECK(report.passed() == 2);
}

TEST_CASE("compare finds an offset column's worst error value and its time, and fails it")
{
    const auto t = times(0, 0.5, 11);
    const auto ref = parse_csv(make_csv({"a", "b"}, t, [](std::size_t, double) { return 10.0; }), "ref");
    const auto run = parse_csv(make_csv({"a", "b"}, t,
                                        [](std::size_t c, double tt) { return c == 1 ? (tt == 2.0 ? 10.3 : 10.1) : 10.0; }),
                               "run");
    CompareOptions options;
    options.rules = {rule("b abs=0.2"), rule("a abs=0")};
    const CompareReport report = compare_tables(run, ref, options);
    const ColumnResult& b = column(report, "b");
    CHECK(b.max_abs == Approx(0.3).epsilon(1e-12));
    CHECK(b.t_max_abs == 2.0);
    CHECK(b.max_rel == Approx(0.03).epsilon(1e-12));
    CHECK_FALSE(b.passed);
    CHECK(column(report, "a").passed);
    CHECK(report.failed() == 1);
}

TEST_CASE("compare interpolation onto reference times is exact for linear data sampled at different rates")
{
    const auto line = [](std::size_t c, double t) { return c ? -2.5 * t + 1e3 : 3.0 * t - 2.0; };
    const auto run = parse_csv(make_csv({"y", "z"}, times(0, 0.1, 101), line), "run");  // t in [0, 10]
    const auto ref = parse_csv(make_csv({"y", "z"}, times(-0.37, 0.37, 40), line), "ref");  // t in [-0.37, 14.06]
    const CompareReport report = compare_tables(run, ref, {});
    CHECK(report.common_rows == 28);  // t = 0, 0.37, ..., 9.99
    CHECK(report.ref_rows_skipped == 12);
    CHECK(report.t_first == Approx(0.0).margin(1e-15));
    CHECK(report.t_last == Approx(9.99));
    CHECK(column(report, "y").max_abs < 1e-12);
    CHECK(column(report, "z").max_abs < 1e-12);
}

TEST_CASE("compare angle rule: 179 vs -179 is a 2 degree error, and interpolation across the wrap is unwrapped")
{
    CompareOptions options;
    options.rules = {rule("psi abs=2.0000001 angle")};

    const auto ref2 = parse_csv("time,psi\n0,179\n", "ref");
    const auto run2 = parse_csv("time,psi\n0,-179\n", "run");
    const ColumnResult one = column(compare_tables(run2, ref2, options), "psi");
    CHECK(one.max_abs == Approx(2.0));
    CHECK(one.passed);
    CHECK(column(compare_tables(run2, ref2, {}), "psi").max_abs == Approx(358.0));

    // RUN goes 170 -> -170 (i.e. 190): halfway it is 180 == -180, not 0.
    const auto run3 = parse_csv("time,psi\n0,170\n1,-170\n", "run");
    const auto ref3 = parse_csv("time,psi\n0.5,-180\n0.75,-175\n", "ref");
    const ColumnResult across = column(compare_tables(run3, ref3, options), "psi");
    CHECK(across.max_abs < 1e-9);
    CHECK(column(compare_tables(run3, ref3, {}), "psi").max_abs == Approx(180.0));
}

TEST_CASE("compare norm rule takes the Euclidean norm of several columns' errors")
{
    const auto ref = parse_csv("time,x,y,z\n0,100,0,0\n1,100,0,0\n", "ref");
    const auto run = parse_csv("time,x,y,z\n0,100,0,0\n1,103,4,0\n", "run");
    CompareOptions options;
    options.rules = {rule("norm x y z abs=4.9"), rule("norm ? abs=5.1")};
    const CompareReport report = compare_tables(run, ref, options);
    REQUIRE(report.columns.size() == 5);
    const ColumnResult& n1 = column(report, "norm(x,y,z)");
    CHECK(n1.norm);
    CHECK(n1.members == std::vector<std::string>{"x", "y", "z"});
    CHECK(n1.max_abs == Approx(5.0));
    CHECK(n1.t_max_abs == 1.0);
    CHECK(n1.max_rel == Approx(0.05));
    CHECK_FALSE(n1.passed);
    CHECK(report.columns[4].name == "norm(x,y,z)");  // the glob form, same members
    CHECK(report.columns[4].passed);
    CHECK(column(report, "x").max_abs == Approx(3.0));  // members still reported one by one
}

TEST_CASE("glob rules match with '*' and '?', and later rules override earlier ones field by field")
{
    CHECK(glob_match("eiPosition_ft_*", "eiPosition_ft_X"));
    CHECK(glob_match("*", ""));
    CHECK(glob_match("*_ft_?", "gePosition_ft_Z"));
    CHECK(glob_match("a*b*c", "aXXbYYbc"));
    CHECK_FALSE(glob_match("eiPosition_ft_*", "eiVelocity_ft_s_X"));
    CHECK_FALSE(glob_match("a?", "a"));
    CHECK_FALSE(glob_match("time", "time2"));

    const auto ref = parse_csv("time,pos_X,pos_Y,vel_X\n0,1,1,1\n1,1,1,1\n", "ref");
    const auto run = parse_csv("time,pos_X,pos_Y,vel_X\n0,1,1,1\n1,1.1,1.1,1.1\n", "run");
    CompareOptions options;
    options.rules = {rule("pos_* abs=0.05 rel=0.2"), rule("pos_Y abs=0.2")};
    const CompareReport report = compare_tables(run, ref, options);
    CHECK(column(report, "pos_X").abs_tol == 0.05);
    CHECK(column(report, "pos_Y").abs_tol == 0.2);
    CHECK(column(report, "pos_Y").rel_tol == 0.2);  // kept from the earlier rule
    CHECK(column(report, "pos_X").passed);           // abs 0.1 > 0.05 but rel 0.1 <= 0.2: either suffices
    CHECK_FALSE(column(report, "vel_X").tolerated());
    CHECK(column(report, "vel_X").passed);  // no rule: reported, never fails
    CHECK(report.failed() == 0);
    CHECK(report.passed() == 2);
    options.rules = {rule("pos_* abs=0.05 rel=0.05")};
    CHECK(compare_tables(run, ref, options).failed() == 2);
}

TEST_CASE("relative error is floored at rel_floor times the column's max |ref| near zero")
{
    const auto ref = parse_csv("time,a,zero\n0,0,0\n1,1e-9,0\n2,1000,0\n", "ref");
    const auto run = parse_csv("time,a,zero\n0,0.5,0\n1,1e-9,0\n2,1000,1e-3\n", "run");
    const CompareReport report = compare_tables(run, ref, {});
    CHECK(column(report, "a").max_rel == Approx(0.5 / (1e-3 * 1000)));
    CHECK(column(report, "a").t_max_rel == 0.0);
    CHECK(column(report, "zero").max_rel == std::numeric_limits<double>::infinity());
}

TEST_CASE("tolerance file parse errors carry file:line")
{
    const test::TempDir dir("compare");
    const std::string good =
        dir.write("good.tol",
                  "# comment\n\neiPosition_ft_*   abs=0.05\nairDensity_slug_ft3 rel=5e-5  # trailing\n"
                  "eulerAngle_deg_*  abs=0.02  angle\nnorm gePosition_ft_X gePosition_ft_Y gePosition_ft_Z  abs=0.05\n")
            .string();
    const auto rules = read_tolerance_file(good);
    REQUIRE(rules.size() == 4);
    CHECK(rules[0].abs == 0.05);
    CHECK_FALSE(rules[0].rel);
    CHECK(rules[1].rel == 5e-5);
    CHECK(rules[2].angle);
    CHECK(rules[3].norm);
    CHECK(rules[3].patterns.size() == 3);
    CHECK(rules[3].origin == good + ":6");

    const std::vector<std::pair<std::string, std::string>> bad = {
        {"a abs=0.1\nb abs=x\n", ":2: error: bad abs tolerance 'x'"},
        {"\n\na rel=-1\n", ":3: error: bad rel tolerance '-1'"},
        {"a tol=1\n", ":1: error: unknown setting 'tol=1'"},
        {"a\n", ":1: error: rule for 'a' gives no abs=, rel= or angle"},
        {"a b abs=1\n", ":1: error: more than one column glob 'b'"},
        {"norm abs=1\n", ":1: error: norm rule names no column"},
        {"a abs=1 abs=2\n", ":1: error: abs= given twice"},
    };
    for (const auto& [text, message] : bad) {
        const std::string f = dir.write("f.tol", text).string();
        const std::string what = error_of([&] { read_tolerance_file(f); });
        INFO(what);
        CHECK(what.rfind(f + message, 0) == 0);
    }
}

TEST_CASE("compare of non-overlapping time ranges is an error")
{
    const auto run = parse_csv("time,a\n0,1\n1,1\n", "run");
    const auto ref = parse_csv("time,a\n2,1\n3,1\n", "ref");
    CHECK(error_of([&] { compare_tables(run, ref, {}); }).rfind("compare: error: time ranges do not overlap", 0) == 0);
    // Touching ranges share one row, which is enough.
    CHECK(compare_tables(run, parse_csv("time,a\n1,1\n3,1\n", "ref"), {}).common_rows == 1);
}

TEST_CASE("compare rejects a non-increasing or missing time column with file:line")
{
    const auto good = parse_csv("time,a\n0,1\n1,1\n", "good");
    const auto repeated = parse_csv("time,a\n0,1\n\n0.5,1\n0.5,2\n", "bad.csv");
    CHECK(error_of([&] { compare_tables(repeated, good, {}); }) ==
          "bad.csv:5: error: time 0.5 is not greater than the previous time 0.5");
    CHECK(error_of([&] { compare_tables(good, parse_csv("t,a\n0,1\n", "ref.csv"), {}); }).rfind("ref.csv: error: no time column 'time'", 0) == 0);
    CompareOptions options;
    options.time_column = "t";
    CHECK(compare_tables(parse_csv("t,a\n0,1\n1,1\n", "r"), parse_csv("t,a\n0.5,1\n", "f"), options).common_rows == 1);
}

TEST_CASE("compare_main exits 0 within tolerance, 1 when a tolerance is broken, 2 on usage or file errors")
{
    const test::TempDir dir("compare");
    const std::string ref =
        dir.write("ref.csv", "time,eiPosition_ft_X,eiPosition_ft_Y,only_ref\n0,0,0,0\n1,10,20,0\n2,20,40,0\n").string();
    const std::string run =
        dir.write("run.csv", "time,eiPosition_ft_X,eiPosition_ft_Y,only_run\n0,0,0,0\n2,20.02,40,0\n").string();
    const std::string ragged = dir.write("ragged.csv", "time,a\n0,1\n1\n").string();
    const std::string tol = dir.write("tol.tol", "eiPosition_ft_* abs=0.05\n").string();
    const std::string bad_tol = dir.write("bad_tol.tol", "eiPosition_ft_* abs=\n").string();

    std::string out, err;
    CHECK(run_main({run, ref, "--tolerances", tol}, &out, &err) == 0);
    CHECK(out.find("eiPosition_ft_X   max abs 2.000e-02   at t=2   max rel 1.00e-03   tol abs 0.05   ok") !=
          std::string::npos);
    CHECK(out.find("not compared: only_run (run only), only_ref (reference only)\n") != std::string::npos);
    CHECK(out.find("compare: 2 columns, 2 within tolerance, 0 failed\n") != std::string::npos);
    CHECK(err.empty());

    CHECK(run_main({run, ref, "--abs", "eiPosition_ft_X=0.01"}, &out) == 1);
    CHECK(out.find("FAIL") != std::string::npos);
    CHECK(out.find("compare: 2 columns, 0 within tolerance, 1 failed\n") != std::string::npos);
    CHECK(run_main({run, ref, "--abs", "eiPosition_ft_X=0.01", "--rel=eiPosition_ft_X=2e-3"}) == 0);
    CHECK(run_main({run, ref, "--abs", "eiPosition_ft_X=0.01", "--only-tolerated"}, &out) == 1);
    CHECK(out.find("eiPosition_ft_Y") == std::string::npos);

    // A rule matching nothing is a failure (it was one only with --strict, which is still accepted).
    CHECK(run_main({run, ref, "--abs", "nothing_*=1"}, &out, &err) == 1);
    CHECK(err.find("--abs nothing_*=1: error: rule 'nothing_*' matches no column present in both files") !=
          std::string::npos);
    CHECK(run_main({run, ref, "--abs", "nothing_*=1", "--strict"}) == 1);
    CHECK(run_main({run, ref, "--abs", "only_ref=1", "--strict"}) == 1);

    CHECK(run_main({run}, nullptr, &err) == 2);
    CHECK(err.find("usage: kestrel compare") != std::string::npos);
    CHECK(run_main({run, ref, "--bogus"}) == 2);
    CHECK(run_main({run, ref, "--abs", "x"}) == 2);
    CHECK(run_main({run, ref, "--time"}) == 2);
    CHECK(run_main({run, ref, "--time", "t"}) == 2);
    CHECK(run_main({ragged, ref}, nullptr, &err) == 2);
    CHECK(err == ragged + ":3: error: row has 1 fields but the header has 2\n");
    CHECK(run_main({run, ref, "--tolerances", bad_tol}, nullptr, &err) == 2);
    CHECK(err.rfind(bad_tol + ":1: error:", 0) == 0);
    CHECK(run_main({run, "/nonexistent/ref.csv"}) == 2);
}

TEST_CASE("compare_main --help prints the usage to out and returns 0")
{
    std::string out, err;
    CHECK(run_main({"--help"}, &out, &err) == 0);
    CHECK(out.rfind("usage: kestrel compare RUN.csv REF.csv [options]", 0) == 0);
    CHECK(err.empty());
}

TEST_CASE("compare: NASA check case 2, sim 04 against sim 06, agree within check-case tolerances")
{
    const auto sim04 = test::reference_file("nasa-check-cases/Atmos_02_TumblingBrickNoDamping/Atmos_02_sim_04.csv");
    const auto sim06 = test::reference_file("nasa-check-cases/Atmos_02_TumblingBrickNoDamping/Atmos_02_sim_06.csv");
    if (!sim04 || !sim06)
        return;
    CompareOptions options;
    options.rules = {rule("eiPosition_ft_* abs=0.05"), rule("eulerAngle_deg_* abs=0.02 angle"),
                     rule("norm eiPosition_ft_* abs=0.05")};
    const CompareReport report = compare_tables(read_csv(sim04->string()), read_csv(sim06->string()), options);
    CHECK(report.common_rows == 301);  // sim 06's last time 30.00000000001368 is clamped onto sim 04's 30.0
    CHECK(report.failed() == 0);
    CHECK(report.passed() == 7);
    CHECK(column(report, "eulerAngle_deg_Roll").max_abs < 0.02);
}
