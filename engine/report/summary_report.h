// The report of a batch summary (summary_csv.h): the summary table with each status coloured, and
// for each value column a plot of it against a swept parameter, one series per distinct value of
// a second parameter, failed flights drawn as crosses.
#pragma once

#include "report/summary_csv.h"
#include "report/svg_plot.h"

#include <string>
#include <vector>

namespace kestrel {

struct SummaryReportOptions {
    std::string title;           // empty: "Kestrel batch summary: FILE"
    std::string x;               // the parameter on the x axis; empty: the first (or index, when none)
    std::vector<std::string> y;  // the value columns to plot; empty: every one
};

// The plot of value column `y` against parameter `x` (both as named on the command line; ColumnError
// when the summary has no such parameter or value column).
PlotSpec summary_plot(const BatchSummary& summary, const std::string& x, const std::string& y);

// The page. Throws ColumnError for an --x or --y the summary does not have.
std::string make_summary_report(const BatchSummary& summary, const SummaryReportOptions& options);

} // namespace kestrel
