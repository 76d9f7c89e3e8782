// `kestrel report RUN.csv [REF.csv ...]`: one self-contained HTML page with the worst errors of RUN
// against each REF, the verdict `kestrel compare` would give under the same tolerances, and a plot
// per chosen signal (schemas/report.md).
#pragma once

#include "io/compare.h"
#include "io/csv_read.h"
#include "report/svg_plot.h"

#include <cstddef>
#include <string>
#include <vector>

namespace kestrel {

struct ReportOptions {
    std::string title;                 // empty: "Kestrel report: RUN"
    std::vector<std::string> signals;  // as named on the command line; empty: the default choice
    CompareOptions compare;            // the time column and the tolerance rules, as compare takes them
};

struct Report {
    std::string html;
    bool compared = false;    // there was at least one REF
    bool passed = true;       // every REF within tolerance, as kestrel compare decides (exit 0)
    std::size_t failed = 0;   // tolerated columns out of tolerance, over all REFs
};

// The RUN columns to plot: those `options.signals` names (each must be in RUN: ColumnError
// otherwise), else every RUN column other than time that some REF has too, else (no REF) every one.
std::vector<std::string> report_signals(const CsvTable& run, const std::vector<CsvTable>& refs,
                                        const ReportOptions& options);

// One plot of the columns `y` against column `x` of each table that has them (series named by file,
// and by column when there are several); each table must have `x`. The time-series plot of the
// report and of `kestrel plot`.
PlotSpec table_plot(const std::vector<const CsvTable*>& tables, const std::string& x, const std::vector<std::string>& y,
                    const std::string& title);

// The report. Throws what compare_tables throws (a missing time column, no common time), and
// ColumnError for a signal RUN does not have.
Report make_report(const CsvTable& run, const std::vector<CsvTable>& refs, ReportOptions options);

} // namespace kestrel
