#include "report/html_report.h"

#include "report/column_label.h"
#include "report/html_page.h"
#include "report/markup.h"

#include <algorithm>
#include <cstdio>

namespace kestrel {

namespace {

std::string tolerance_cell(const ColumnResult& c)
{
    std::string s;
    char buf[48];
    if (c.abs_tol) {
        std::snprintf(buf, sizeof buf, "abs %g", *c.abs_tol);
        s += buf;
    }
    if (c.rel_tol) {
        std::snprintf(buf, sizeof buf, "%srel %g", s.empty() ? "" : ", ", *c.rel_tol);
        s += buf;
    }
    if (c.angle)
        s += s.empty() ? "angle" : " (angle)";
    return s.empty() ? "none" : escape_markup(s);
}

// The table of one REF's comparison, with its verdict and the reasons for a FAIL.
std::string compare_section(const CsvTable& run, const CsvTable& ref, const CompareReport& r, const CompareVerdict& v)
{
    std::string s = "<h2>" + escape_markup(file_name(run.path)) + " against " + escape_markup(file_name(ref.path)) +
                    " <span class=\"verdict " + (v.passed ? "pass\">PASS" : "fail\">FAIL") + "</span></h2>\n";
    for (const auto& reason : v.reasons)
        s += "<p class=\"note\">FAIL: " + escape_markup(reason) + ".</p>\n";
    s += "<p class=\"note\">" + std::to_string(r.common_rows) + " common times, t = " + cell_number(r.t_first, "%.6g") +
         " to " + cell_number(r.t_last, "%.6g") + "; " + std::to_string(r.passed()) + " within tolerance, " +
         std::to_string(r.failed()) + " failed";
    if (r.ref_rows_skipped > 0)
        s += "; " + std::to_string(r.ref_rows_skipped) + " reference rows outside the run's time span skipped";
    s += ".</p>\n";
    for (const auto& u : r.unmatched_rules)
        s += "<p class=\"note\">" + escape_markup(u.message) + "</p>\n";
    s += "<table class=\"errors\">\n<tr><th>column</th><th>max abs error</th><th>at time</th><th>max rel error</th>"
         "<th>at time</th><th>tolerance</th><th>result</th></tr>\n";
    for (const ColumnResult& c : r.columns) {
        const char* result = !c.tolerated() ? "<td>&#8212;</td>" : c.passed ? "<td class=\"pass\">pass</td>"
                                                                            : "<td class=\"fail\">FAIL</td>";
        s += "<tr><td>" + escape_markup(c.name) + "</td><td class=\"num\">" + cell_number(c.max_abs) +
             "</td><td class=\"num\">" + cell_number(c.t_max_abs, "%.6g") + "</td><td class=\"num\">" +
             cell_number(c.max_rel) + "</td><td class=\"num\">" + cell_number(c.t_max_rel, "%.6g") + "</td><td>" +
             tolerance_cell(c) + "</td>" + result + "</tr>\n";
    }
    s += "</table>\n";
    if (!r.run_only.empty() || !r.ref_only.empty()) {
        s += "<p class=\"note\">Not compared:";
        const char* sep = " ";
        for (const auto& n : r.run_only) {
            s += sep + escape_markup(n) + " (run only)";
            sep = ", ";
        }
        for (const auto& n : r.ref_only) {
            s += sep + escape_markup(n) + " (reference only)";
            sep = ", ";
        }
        s += ".</p>\n";
    }
    return s;
}

} // namespace

std::vector<std::string> report_signals(const CsvTable& run, const std::vector<CsvTable>& refs,
                                        const ReportOptions& options)
{
    std::vector<std::string> chosen;
    for (const auto& wanted : options.signals)
        chosen.push_back(run.header[require_column(run.header, wanted, "--signals", run.path)]);
    if (!options.signals.empty())
        return chosen;
    for (const auto& h : run.header) {
        if (h == options.compare.time_column)
            continue;
        const bool in_ref = std::any_of(refs.begin(), refs.end(), [&](const CsvTable& ref) { return ref.find(h).has_value(); });
        if (refs.empty() || in_ref)
            chosen.push_back(h);
    }
    return chosen;
}

PlotSpec table_plot(const std::vector<const CsvTable*>& tables, const std::string& x, const std::vector<std::string>& y,
                    const std::string& title)
{
    PlotSpec spec;
    spec.title = title;
    spec.x_title = axis_title(x);
    spec.y_title = y.size() == 1 ? axis_title(y[0]) : std::string();
    if (y.size() > 1) {
        // Several columns share the y axis: its title is their common unit, if they have one.
        const std::string unit = column_label(y[0]).unit;
        const bool same = std::all_of(y.begin(), y.end(), [&](const std::string& h) { return column_label(h).unit == unit; });
        spec.y_title = same && !unit.empty() ? "[" + unit + "]" : "value";
    }
    // Files are named by their base names, or by their paths where two base names are the same.
    std::vector<std::string> bases, names;
    for (const CsvTable* t : tables)
        bases.push_back(file_name(t->path));
    for (std::size_t i = 0; i < tables.size(); ++i)
        names.push_back(std::count(bases.begin(), bases.end(), bases[i]) > 1 ? tables[i]->path : bases[i]);
    for (std::size_t i = 0; i < tables.size(); ++i) {
        const CsvTable& t = *tables[i];
        const std::size_t xc = require_column(t.header, x, "--x", t.path);
        for (const auto& col : y) {
            const auto yc = i == 0 ? std::optional(require_column(t.header, col, "--y", t.path)) : find_column(t.header, col);
            if (!yc)
                continue;
            PlotSeries ser;
            ser.label = y.size() == 1 ? names[i] : names[i] + ": " + col;
            ser.x = t.columns[xc];
            ser.y = t.columns[*yc];
            spec.series.push_back(std::move(ser));
        }
    }
    return spec;
}

Report make_report(const CsvTable& run, const std::vector<CsvTable>& refs, ReportOptions options)
{
    // The time column may be named as its header reads or by its name without the unit ("time").
    options.compare.time_column = run.header[require_column(run.header, options.compare.time_column, "--time", run.path)];
    Report report;
    report.compared = !refs.empty();
    const std::string title = options.title.empty() ? "Kestrel report: " + file_name(run.path) : options.title;

    std::string body = "<h1>" + escape_markup(title) + "</h1>\n<table class=\"files\">\n<tr><th>role</th><th>file</th>"
                       "<th>rows</th></tr>\n<tr><td>run</td><td>" + escape_markup(run.path) + "</td><td class=\"num\">" +
                       std::to_string(run.rows()) + "</td></tr>\n";
    for (const auto& ref : refs)
        body += "<tr><td>reference</td><td>" + escape_markup(ref.path) + "</td><td class=\"num\">" +
                std::to_string(ref.rows()) + "</td></tr>\n";
    body += "</table>\n";

    std::string sections;
    for (const auto& ref : refs) {
        const CompareReport r = compare_tables(run, ref, options.compare);
        const CompareVerdict v = r.verdict();
        report.failed += r.failed();
        report.passed = report.passed && v.passed;
        sections += compare_section(run, ref, r, v);
    }
    if (report.compared)
        body += std::string("<p>Overall: <span class=\"verdict overall ") +
                (report.passed ? "pass\">PASS" : "fail\">FAIL") + "</span> <span class=\"note\">(" +
                std::to_string(report.failed) + " tolerated column(s) out of tolerance; PASS or FAIL as kestrel compare decides)</span></p>\n";
    body += sections;

    std::vector<const CsvTable*> tables{&run};
    for (const auto& ref : refs)
        tables.push_back(&ref);
    const std::vector<std::string> signals = report_signals(run, refs, options);
    body += "<h2>Plots</h2>\n";
    for (std::size_t i = 0; i < signals.size(); ++i) {
        std::vector<const CsvTable*> with_time;
        for (const CsvTable* t : tables)
            if (t == &run || t->find(options.compare.time_column))
                with_time.push_back(t);
        const PlotSpec spec = table_plot(with_time, options.compare.time_column, {signals[i]}, signals[i]);
        body += "<figure class=\"plot-box\" id=\"plot-" + std::to_string(i) + "\">\n" + render_svg(spec) + "</figure>\n";
    }
    report.html = html_page(title, body);
    return report;
}

} // namespace kestrel
