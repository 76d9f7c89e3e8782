// Tests of the report library (engine/report/): the SVG plot, the HTML report and its verdict, the
// decimation, the batch summary reader and its plots.
#include "io/compare.h"
#include "io/csv_read.h"
#include "report/column_label.h"
#include "report/decimate.h"
#include "report/html_report.h"
#include "report/markup.h"
#include "report/nice_ticks.h"
#include "report/rfc4180.h"
#include "report/summary_csv.h"
#include "report/summary_report.h"
#include "report/svg_plot.h"
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <utility>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace kestrel;

namespace {

std::size_t count(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
        ++n;
    return n;
}

// A table "time,height [ft],speed_kt" with rows t = 0, 0.1, ..., height = 100 + 10 t + offset.
std::string run_csv(std::size_t rows, double offset, const char* time_header = "time")
{
    std::string text = std::string(time_header) + ",height [ft],speed_kt\n";
    char buf[96];
    for (std::size_t i = 0; i < rows; ++i) {
        const double t = 0.1 * static_cast<double>(i);
        std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g\n", t, 100.0 + 10.0 * t + offset, 55.0 + std::sin(t));
        text += buf;
    }
    return text;
}

const char* const summary_text =
    "index,script,mass [kg],flaps [deg],status,steps,time [s],end height [ft],max speed [kt],compare,detail\n"
    "0,scripts/a.xml,1000,0,ok,200,10,500,80,pass,\n"
    "1,scripts/a.xml,1100,0,ok,200,10,450,78,pass,\n"
    "2,\"scripts/b,c.xml\",1000,10,limit_exceeded,120,6,,,fail,\"over-g at t = 6 s, \"\"wing\"\"\n"
    "second line\"\n"
    "3,scripts/a.xml,1100,10,ok,200,10,430,75,,\n";

PlotSeries line(const std::string& label, std::vector<double> x, std::vector<double> y)
{
    PlotSeries s;
    s.label = label;
    s.x = std::move(x);
    s.y = std::move(y);
    return s;
}

} // namespace

TEST_CASE("report: an SVG plot has both axes, ticks with labels, axis titles with units and one path and legend entry per series",
          "[report]")
{
    PlotSpec spec;
    spec.title = "height";
    spec.x_title = axis_title("time [s]");
    spec.y_title = axis_title("height [ft]");
    spec.series.push_back(line("run.csv", {0, 1, 2, 3}, {0, 10, 20, 30}));
    spec.series.push_back(line("ref.csv", {0, 1, 2, 3}, {0, 11, 19, 31}));
    const std::string svg = render_svg(spec);
    CHECK(count(svg, "class=\"axis x-axis\"") == 1);
    CHECK(count(svg, "class=\"axis y-axis\"") == 1);
    CHECK(count(svg, "class=\"tick\"") >= 6);
    CHECK(count(svg, "class=\"tick-label\"") == count(svg, "class=\"tick\""));
    CHECK(svg.find(">time [s]</text>") != std::string::npos);
    CHECK(svg.find(">height [ft]</text>") != std::string::npos);
    CHECK(count(svg, "<path class=\"series\"") == 2);
    CHECK(count(svg, "class=\"legend-entry\"") == 2);
    CHECK(svg.find(">run.csv</text>") != std::string::npos);
    CHECK(svg.find(">ref.csv</text>") != std::string::npos);
    CHECK(svg.find(std::string("stroke=\"") + series_colour(0)) != std::string::npos);
    CHECK(svg.find(std::string("stroke-dasharray=\"") + series_dash(1)) != std::string::npos);
    CHECK(svg.find("xmlns") == std::string::npos);
    spec.standalone = true;
    CHECK(render_svg(spec).find("xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
}

TEST_CASE("report: plot text is escaped, and no report text can hold the string http", "[report]")
{
    CHECK(escape_markup("a<b & \"c\"") == "a&lt;b &amp; &quot;c&quot;");
    CHECK(escape_markup("see HTTP and https") == "see &#72;TTP and &#104;ttps");
    test::TempDir dir("report");
    const auto run = dir.write("http_run.csv", run_csv(50, 0.0));
    const auto ref = dir.write("ref.csv", run_csv(50, 0.5));
    ReportOptions options;
    options.title = "from http://example <b>";
    const Report report = make_report(read_csv(run.string()), {read_csv(ref.string())}, options);
    CHECK(report.html.find("http") == std::string::npos);
    CHECK(report.html.find("HTTP") == std::string::npos);
    CHECK(report.html.find("<script") == std::string::npos);
    CHECK(report.html.find("&lt;b&gt;") != std::string::npos);
    CHECK(count(report.html, "<svg class=\"plot\"") == 2);  // height and speed_kt, both in the REF
}

TEST_CASE("report: column units come from NAME [UNIT] headers or NASA-style suffixes that parse as units", "[report]")
{
    CHECK(column_label("velocity/u [ft/s]").name == "velocity/u");
    CHECK(column_label("velocity/u [ft/s]").unit == "ft/s");
    CHECK(column_label("altitudeMsl_ft").unit == "ft");
    CHECK(column_label("altitudeMsl_ft").name == "altitudeMsl");
    CHECK(column_label("localGravity_ft_s2").unit == "ft/s2");
    CHECK(column_label("eiVelocity_ft_s_X").unit == "ft/s");
    CHECK(column_label("eiVelocity_ft_s_X").name == "eiVelocity_X");
    CHECK(column_label("eulerAngle_deg_Yaw").unit == "deg");
    CHECK(column_label("some_thing").unit.empty());
    CHECK(column_label("time").unit.empty());
    CHECK(axis_title("speed_kt") == "speed [kt]");
    CHECK(find_column({"time", "height [ft]"}, "height") == std::size_t{1});
    CHECK_THROWS_WITH(require_column({"time", "height [ft]"}, "heigth", "--signals", "run.csv"),
                      "--signals: run.csv has no column 'heigth'; its columns: time, height [ft]");
}

TEST_CASE("report: the report's PASS or FAIL is the decision of kestrel compare under the same tolerances", "[report]")
{
    test::TempDir dir("report");
    const auto run = dir.write("run.csv", run_csv(100, 0.0)).string();
    const auto ref = dir.write("ref.csv", run_csv(100, 0.02)).string();
    for (const double tol : {0.05, 0.01}) {
        std::ostringstream out, err;
        const std::string abs = "height*=" + std::to_string(tol);
        const int rc = compare_main({run, ref, "--abs", abs}, out, err);
        ReportOptions options;
        options.compare.rules.push_back(parse_tolerance_option("--abs", abs));
        const Report report = make_report(read_csv(run), {read_csv(ref)}, options);
        INFO("tolerance " << tol);
        CHECK(report.compared);
        CHECK(report.passed == (rc == 0));
        CHECK(rc == (tol > 0.02 ? 0 : 1));
        CHECK(report.html.find(report.passed ? "verdict overall pass\">PASS" : "verdict overall fail\">FAIL") !=
              std::string::npos);
        CHECK(report.html.find(report.passed ? ">pass</td>" : ">FAIL</td>") != std::string::npos);
    }
}

TEST_CASE("report: the report plots the signals asked for and names the columns a RUN has when one is missing", "[report]")
{
    test::TempDir dir("report");
    const CsvTable run = read_csv(dir.write("run.csv", run_csv(20, 0.0)).string());
    ReportOptions options;
    options.signals = {"height"};
    CHECK(report_signals(run, {}, options) == std::vector<std::string>{"height [ft]"});
    options.signals = {"altitude"};
    CHECK_THROWS_AS(make_report(run, {}, options), ColumnError);
    options.signals = {};
    const Report report = make_report(run, {}, options);
    CHECK_FALSE(report.compared);
    CHECK(count(report.html, "<svg class=\"plot\"") == 2);
}

TEST_CASE("report: decimation bounds the points per pixel column and keeps a one-sample spike", "[report]")
{
    const std::size_t n = 100000;
    std::vector<double> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = static_cast<double>(i) * 1e-3;
        y[i] = std::sin(x[i]) + (i % 2 == 0 ? 0.01 : -0.01);
    }
    y[54321] = 25.0;
    y[65432] = -30.0;
    const auto runs = decimate(x, y, x.front(), x.back(), 600);
    REQUIRE(runs.size() == 1);
    CHECK(runs[0].size() <= 2 * 600 + 2);
    bool high = false, low = false;
    for (const auto& p : runs[0]) {
        high = high || p.y == 25.0;
        low = low || p.y == -30.0;
    }
    CHECK(high);
    CHECK(low);
    CHECK(runs[0].front().x == x.front());
    CHECK(runs[0].back().x == x.back());
}

TEST_CASE("report: a 100 000-row run gives a small report whose plot still reaches its spike", "[report]")
{
    test::TempDir dir("report");
    std::string text = run_csv(100000, 0.0);
    const CsvTable run = parse_csv(text, "big.csv");
    CsvTable spiked = run;
    spiked.path = "spiked.csv";
    spiked.columns[1][70000] = 1e6;
    const Report report = make_report(run, {spiked}, {});
    CHECK(report.html.size() < 500000);
    CHECK_FALSE(report.passed);  // no tolerance given: nothing was checked, which kestrel compare does not pass
    // The spike sets the y range: the top tick is at least 1e6.
    CHECK(report.html.find(">1000000</text>") != std::string::npos);
}

TEST_CASE("report: NaN and infinite values break a curve into runs, a gap each", "[report]")
{
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const std::vector<double> x{0, 1, 2, 3, 4, 5, 6, 7};
    const std::vector<double> y{1, 2, nan, 3, 4, inf, 5, 6};
    const auto runs = decimate(x, y, 0, 7, 100);
    REQUIRE(runs.size() == 3);
    CHECK(runs[0].size() == 2);
    CHECK(runs[1].front().x == 3);
    PlotSpec spec;
    spec.series.push_back(line("gappy", x, y));
    const std::string svg = render_svg(spec);
    CHECK(count(svg, "<path class=\"series\"") == 1);
    const auto d = svg.substr(svg.find("<path class=\"series\""));
    CHECK(count(d.substr(0, d.find("/>")), "M") == 3);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
}

TEST_CASE("report: a constant column gets a y range of non-zero width around its value", "[report]")
{
    for (const double v : {0.0, 5.0, -2.5e7}) {
        const Ticks t = nice_ticks(v, v);
        INFO("value " << v);
        CHECK(t.lo < v);
        CHECK(t.hi > v);
        CHECK(t.values.size() >= 2);
    }
    PlotSpec spec;
    spec.series.push_back(line("flat", {0, 1, 2}, {5, 5, 5}));
    const std::string svg = render_svg(spec);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(count(svg, "class=\"tick-label\"") >= 4);
    CHECK(tick_label(0.30000000000000004, 0.1) == "0.3");
    CHECK(tick_label(-1e-17, 0.5) == "0.0");  // round-off about zero is no "-0.0"
    CHECK(tick_label(2.5e7, 5e6) == "2.5e+07");
}

TEST_CASE("report: a batch summary is read with quoted fields holding commas, quotes and line breaks", "[report]")
{
    const TextCsv csv = parse_text_csv(summary_text, "summary.csv");
    REQUIRE(csv.records.size() == 5);
    CHECK(csv.lines == std::vector<std::size_t>{1, 2, 3, 4, 6});
    CHECK(is_batch_summary_header(csv.records[0]));
    const BatchSummary s = parse_batch_summary(csv);
    CHECK(s.parameters == std::vector<std::string>{"mass [kg]", "flaps [deg]"});
    CHECK(s.values == std::vector<std::string>{"end height [ft]", "max speed [kt]"});
    REQUIRE(s.flights.size() == 4);
    CHECK(s.flights[2].script == "scripts/b,c.xml");
    CHECK(s.flights[2].detail == "over-g at t = 6 s, \"wing\"\nsecond line");
    CHECK(s.flights[2].status == "limit_exceeded");
    CHECK(std::isnan(s.flights[2].values[0]));
    CHECK(s.flights[3].values[1] == 75.0);
    CHECK(s.flights[3].compare.empty());

    CHECK_THROWS_WITH(parse_batch_summary(parse_text_csv(std::string(summary_text) + "4,x.xml,1,2,flying,1,1,1,1,,\n",
                                                         "summary.csv")),
                      Catch::Contains("summary.csv:7: error: unknown status 'flying'"));
    CHECK_THROWS_WITH(parse_batch_summary(parse_text_csv(std::string(summary_text) + "4,x.xml,1\n", "summary.csv")),
                      Catch::Contains("summary.csv:7: error: this row has 3 fields, expected 11"));
    CHECK_THROWS_WITH(parse_text_csv("index,detail\n0,\"open\n", "s.csv"), Catch::Contains("s.csv:2: error: a quoted"));
}

TEST_CASE("report: a batch summary plots each value against the first parameter, a series per second parameter value, "
          "failed flights as crosses",
          "[report]")
{
    const BatchSummary s = parse_batch_summary(parse_text_csv(summary_text, "summary.csv"));
    const PlotSpec spec = summary_plot(s, "", "end height");
    CHECK(spec.x_title == "mass [kg]");
    CHECK(spec.y_title == "end height [ft]");
    REQUIRE(spec.series.size() == 2);  // flaps 0 and flaps 10
    CHECK(spec.series[0].label == "flaps = 0 deg");
    CHECK(spec.series[1].label == "flaps = 10 deg");
    CHECK(spec.series[1].failed == std::vector<bool>{true, false});
    const std::string svg = render_svg(spec);
    CHECK(count(svg, "<path class=\"series\"") == 2);
    CHECK(count(svg, "class=\"marker-failed\"") == 2);  // the flight and its legend entry
    CHECK(count(svg, "class=\"marker\"") == 3);

    const PlotSpec by_flaps = summary_plot(s, "flaps", "max speed [kt]");
    CHECK(by_flaps.x_title == "flaps [deg]");
    CHECK(by_flaps.series.size() == 2);  // mass 1000 and 1100
    CHECK_THROWS_AS(summary_plot(s, "speed", "end height"), ColumnError);

    SummaryReportOptions options;
    const std::string html = make_summary_report(s, options);
    CHECK(count(html, "<svg class=\"plot\"") == 2);
    CHECK(count(html, "class=\"status-ok\"") == 3);
    CHECK(count(html, "class=\"status-bad\"") == 1);
    CHECK(html.find("http") == std::string::npos);
    options.y = {"min height"};
    CHECK_THROWS_WITH(make_summary_report(s, options),
                      Catch::Contains("its value columns) has no column 'min height'; its columns: end height [ft]"));
}

namespace {

// Runs `kestrel ARGS` with its output to files in `dir`; returns the exit code and stderr.
std::pair<int, std::string> kestrel_cli(const test::TempDir& dir, const std::string& args)
{
    const std::string cmd = std::string("\"") + KESTREL_CLI + "\" " + args + " >\"" + (dir.path / "stdout").string() +
                            "\" 2>\"" + (dir.path / "stderr").string() + "\"";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_file(dir.path / "stderr")};
}

} // namespace

TEST_CASE("report: kestrel report writes a batch summary's page, and exits 2 for usage and 1 for a bad file, "
          "writing nothing",
          "[report]")
{
    test::TempDir dir("report");
    const std::string summary = dir.write("summary.csv", summary_text).string();
    const std::string run = dir.write("run.csv", run_csv(30, 0.0)).string();
    const std::string page = (dir.path / "page.html").string();
    const auto q = [](const std::string& s) { return "\"" + s + "\""; };

    CHECK(kestrel_cli(dir, "report " + q(summary) + " --x flaps --y \"end height\" -o " + q(page)).first == 0);
    const std::string html = test::read_file(page);
    CHECK(count(html, "<svg class=\"plot\"") == 1);
    CHECK(html.find("over-g at t = 6 s, &quot;wing&quot;") != std::string::npos);
    std::filesystem::remove(page);

    const auto [missing_rc, missing_err] = kestrel_cli(dir, "report " + q(run + ".nope") + " -o " + q(page));
    CHECK(missing_rc == 1);
    CHECK_THAT(missing_err, Catch::Contains("run.csv.nope: error: cannot open file"));
    const auto [column_rc, column_err] = kestrel_cli(dir, "report " + q(run) + " --signals altitude -o " + q(page));
    CHECK(column_rc == 2);
    CHECK_THAT(column_err, Catch::Contains("no column 'altitude'; its columns: time, height [ft], speed_kt"));
    CHECK(kestrel_cli(dir, "report " + q(run) + " --frobnicate -o " + q(page)).first == 2);
    CHECK(kestrel_cli(dir, "report " + q(run)).first == 2);  // no -o
    CHECK(kestrel_cli(dir, "report " + q(summary) + " " + q(run) + " -o " + q(page)).first == 2);
    const std::string bad = dir.write("bad.csv", "time,x\n0,1\n1,oops\n").string();
    const auto [bad_rc, bad_err] = kestrel_cli(dir, "report " + q(bad) + " -o " + q(page));
    CHECK(bad_rc == 1);
    CHECK_THAT(bad_err, Catch::Contains("bad.csv:3: error"));
    CHECK_FALSE(std::filesystem::exists(page));
    CHECK_FALSE(std::filesystem::exists(page + ".partial"));

    CHECK(kestrel_cli(dir, "report " + q(run) + " " + q(run) + " --rel 'height*=1e-9' -o " + q(page)).first == 0);
    CHECK(test::read_file(page).find("verdict overall pass\">PASS") != std::string::npos);
}

TEST_CASE("report: files with the same base name are told apart in the legend by their paths", "[report]")
{
    const CsvTable a = parse_csv("time,h\n0,1\n1,2\n", "a/out.csv");
    const CsvTable b = parse_csv("time,h\n0,1\n1,3\n", "b/out.csv");
    const CsvTable c = parse_csv("time,h\n0,1\n1,4\n", "ref.csv");
    const PlotSpec spec = table_plot({&a, &b, &c}, "time", {"h"}, "h");
    REQUIRE(spec.series.size() == 3);
    CHECK(spec.series[0].label == "a/out.csv");
    CHECK(spec.series[1].label == "b/out.csv");
    CHECK(spec.series[2].label == "ref.csv");
}
