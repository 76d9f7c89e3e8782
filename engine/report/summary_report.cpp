#include "report/summary_report.h"

#include "report/column_label.h"
#include "report/html_page.h"
#include "report/markup.h"
#include "report/nice_ticks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace kestrel {

namespace {

// The x parameter's index in summary.parameters, or -1 for the flight index.
long x_parameter(const BatchSummary& s, const std::string& x)
{
    if (x.empty())
        return s.parameters.empty() ? -1 : 0;
    if (x == "index")
        return -1;
    std::vector<std::string> choices = s.parameters;
    choices.push_back("index");
    const std::size_t c = require_column(choices, x, "--x", s.path + " (its parameters)");
    return c + 1 == choices.size() ? -1 : static_cast<long>(c);
}

std::string status_class(const std::string& status)
{
    return status == "ok" ? "status-ok" : "status-bad";
}

} // namespace

PlotSpec summary_plot(const BatchSummary& s, const std::string& x, const std::string& y)
{
    const long xp = x_parameter(s, x);
    const std::size_t yv = require_column(s.values, y, "--y", s.path + " (its value columns)");
    // The second parameter, when there is one, splits the flights into series.
    long group = -1;
    for (std::size_t p = 0; p < s.parameters.size() && group < 0; ++p)
        if (static_cast<long>(p) != xp)
            group = static_cast<long>(p);

    PlotSpec spec;
    spec.title = s.values[yv];
    spec.x_title = xp < 0 ? "flight index" : axis_title(s.parameters[static_cast<std::size_t>(xp)]);
    spec.y_title = axis_title(s.values[yv]);
    std::map<double, std::vector<const BatchFlight*>> series;  // by the group parameter's value
    const double no_group = 0.0;
    for (const auto& f : s.flights)
        series[group < 0 ? no_group : f.parameters[static_cast<std::size_t>(group)]].push_back(&f);
    for (auto& [value, flights] : series) {
        const auto xof = [&](const BatchFlight* f) {
            return xp < 0 ? static_cast<double>(f->index) : f->parameters[static_cast<std::size_t>(xp)];
        };
        std::stable_sort(flights.begin(), flights.end(), [&](auto* a, auto* b) { return xof(a) < xof(b); });
        PlotSeries ser;
        ser.markers = true;
        if (group < 0)
            ser.label = spec.y_title;
        else {
            const ColumnLabel g = column_label(s.parameters[static_cast<std::size_t>(group)]);
            ser.label = g.name + " = " + tick_label(value, std::abs(value) > 0 ? std::abs(value) * 1e-6 : 1.0);
            if (!g.unit.empty())
                ser.label += " " + g.unit;
        }
        for (const BatchFlight* f : flights) {
            ser.x.push_back(xof(f));
            ser.y.push_back(f->values[yv]);
            ser.failed.push_back(!flight_ok(*f));
        }
        spec.series.push_back(std::move(ser));
    }
    return spec;
}

std::string make_summary_report(const BatchSummary& s, const SummaryReportOptions& options)
{
    const std::string title = options.title.empty() ? "Kestrel batch summary: " + file_name(s.path) : options.title;
    // Resolve the choices first, so that a wrong --x or --y fails before any work.
    std::vector<std::string> ys = options.y;
    if (ys.empty())
        ys = s.values;
    for (const auto& y : ys)
        require_column(s.values, y, "--y", s.path + " (its value columns)");
    x_parameter(s, options.x);

    std::size_t ok = 0;
    for (const auto& f : s.flights)
        ok += flight_ok(f) ? 1 : 0;
    std::string body = "<h1>" + escape_markup(title) + "</h1>\n<p>Batch summary <b>" + escape_markup(s.path) +
                       "</b>: " + std::to_string(s.flights.size()) + " flights, " + std::to_string(ok) + " ok, " +
                       std::to_string(s.flights.size() - ok) + " not.</p>\n";
    const auto status_col = std::find(s.header.begin(), s.header.end(), "status") - s.header.begin();
    const auto compare_col = std::find(s.header.begin(), s.header.end(), "compare") - s.header.begin();
    body += "<table class=\"summary\">\n<tr>";
    for (const auto& h : s.header)
        body += "<th>" + escape_markup(h) + "</th>";
    body += "</tr>\n";
    for (const auto& f : s.flights) {
        body += "<tr>";
        for (std::size_t c = 0; c < f.fields.size(); ++c) {
            std::string cls;
            if (static_cast<long>(c) == status_col)
                cls = status_class(f.status);
            else if (static_cast<long>(c) == compare_col && !f.compare.empty())
                cls = f.compare == "pass" ? "pass" : "fail";
            body += (cls.empty() ? "<td>" : "<td class=\"" + cls + "\">") + escape_markup(f.fields[c]) + "</td>";
        }
        body += "</tr>\n";
    }
    body += "</table>\n<h2>Plots</h2>\n";
    for (std::size_t i = 0; i < ys.size(); ++i)
        body += "<figure class=\"plot-box\" id=\"plot-" + std::to_string(i) + "\">\n" +
                render_svg(summary_plot(s, options.x, ys[i])) + "</figure>\n";
    return html_page(title, body);
}

} // namespace kestrel
