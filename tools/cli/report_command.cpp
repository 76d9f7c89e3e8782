// kestrel report RUN.csv [REF.csv ...] -o report.html: a self-contained HTML page of a run against its
// references, or of a batch summary (engine/report/, schemas/report.md).
#include "commands.h"

#include "cli_args.h"

#include "io/compare.h"
#include "io/csv_read.h"
#include "io/tolerance.h"
#include "report/column_label.h"
#include "report/html_report.h"
#include "io/output_file.h"
#include "report/rfc4180.h"
#include "report/summary_csv.h"
#include "report/summary_report.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

namespace {

using kestrel::UsageError;

constexpr const char* usage_text =
    "usage: kestrel report RUN.csv [REF.csv ...] -o REPORT.html [options]\n"
    "       kestrel report SUMMARY.csv -o REPORT.html [--x PARAM] [--y COL,...] [--title TEXT]\n"
    "\n"
    "Writes one self-contained HTML page (inline SVG and CSS, no script, nothing fetched): the files,\n"
    "the worst errors of RUN against each REF per column, the verdict kestrel compare gives under the\n"
    "same tolerances, and a plot per signal. A batch summary (kestrel batch) gives its table and a plot\n"
    "of each value against a swept parameter.\n"
    "\n"
    "options:\n"
    "  -o, --out FILE       the page to write (written as FILE.partial, then renamed)\n"
    "  --signals COL,...    the columns to plot (default: those of RUN also in a REF; all without REF)\n"
    "  --tolerances FILE    tolerance rules, as kestrel compare reads them (kestrel compare --help)\n"
    "  --abs COL=TOL        absolute tolerance; COL may be a glob\n"
    "  --rel COL=TOL        relative tolerance\n"
    "  --angle COL          COL is in degrees: differences wrapped into [-180, 180)\n"
    "  --rel-floor X        relative-error floor, as kestrel compare takes it (default 1e-3)\n"
    "  --allow-partial      a run that covers only part of a reference's span may pass, as in compare\n"
    "  --time COL           the time column (default: time)\n"
    "  --title TEXT         the page's title\n"
    "  --x PARAM            batch summary: the parameter on the x axis (default: the first)\n"
    "  --y COL,...          batch summary: the value columns to plot (default: all)\n"
    "\n"
    "Exit status: 0 the page is written (whatever its verdict, which is printed), 1 a file that cannot\n"
    "be read or written, 2 a usage error (an unknown option, a column a file does not have).\n";

struct Args {
    std::vector<std::string> files;
    std::string out;
    kestrel::ReportOptions report;
    kestrel::SummaryReportOptions summary;
    bool summary_options = false;  // --x or --y given
    bool help = false;
};

Args parse(const std::vector<std::string>& args)
{
    Args a;
    kestrel::ArgReader r(args);
    while (r.next()) {
        const std::string& arg = r.arg();
        if (arg == "--help" || arg == "-h") {
            a.help = true;
            return a;
        } else if (arg == "-o" || arg == "--out") {
            a.out = r.value();
        } else if (arg == "--signals") {
            a.report.signals = kestrel::split_list(r.value());
            if (a.report.signals.empty())
                throw UsageError("--signals needs at least one column");
        } else if (kestrel::read_compare_option(r, a.report.compare)) {
        } else if (arg == "--title") {
            a.report.title = a.summary.title = r.value();
        } else if (arg == "--x") {
            a.summary.x = r.value();
            a.summary_options = true;
        } else if (arg == "--y") {
            a.summary.y = kestrel::split_list(r.value());
            a.summary_options = true;
        } else if (r.is_option()) {
            throw UsageError("unknown option '" + r.given() + "'");
        } else {
            a.files.push_back(arg);
        }
    }
    if (a.files.empty())
        throw UsageError("expected RUN.csv (or a batch summary), got no file");
    if (a.out.empty())
        throw UsageError("-o REPORT.html is required");
    return a;
}

// The first record of a file, to tell a batch summary from a numeric table without reading it all.
std::vector<std::string> first_record(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error(path + ": error: cannot open file");
    std::string line;
    std::getline(in, line);
    const kestrel::TextCsv head = kestrel::parse_text_csv(line, path);
    return head.records.empty() ? std::vector<std::string>{} : head.records[0];
}

} // namespace

int command_report(const std::vector<std::string>& args)
{
    Args a;
    try {
        a = parse(args);
    } catch (const UsageError& e) {
        std::cerr << "kestrel report: error: " << e.what() << "\n(kestrel report --help describes the options)\n";
        return 2;
    } catch (const kestrel::OptionFileError& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
    if (a.help) {
        std::cout << usage_text;
        return 0;
    }
    try {
        if (kestrel::is_batch_summary_header(first_record(a.files[0]))) {
            if (a.files.size() > 1)
                throw UsageError("a batch summary (" + a.files[0] + ") takes no reference files");
            const auto summary = kestrel::parse_batch_summary(kestrel::read_text_csv(a.files[0]));
            kestrel::write_atomic(a.out, kestrel::make_summary_report(summary, a.summary));
            std::cout << "report: batch summary of " << summary.flights.size() << " flights; wrote " << a.out << "\n";
            return 0;
        }
        if (a.summary_options)
            throw UsageError("--x and --y are for a batch summary; " + a.files[0] + " is not one (use --signals)");
        const kestrel::CsvTable run = kestrel::read_csv(a.files[0]);
        std::vector<kestrel::CsvTable> refs;
        for (std::size_t i = 1; i < a.files.size(); ++i)
            refs.push_back(kestrel::read_csv(a.files[i]));
        const kestrel::Report report = kestrel::make_report(run, refs, a.report);
        kestrel::write_atomic(a.out, report.html);
        if (report.compared)
            std::cout << "report: " << (report.passed ? "PASS" : "FAIL (the page lists the reasons)") << ", "
                      << report.failed << " tolerated column(s) out of tolerance; wrote " << a.out << "\n";
        else
            std::cout << "report: no reference; wrote " << a.out << "\n";
        return 0;
    } catch (const UsageError& e) {
        std::cerr << "kestrel report: error: " << e.what() << "\n";
        return 2;
    } catch (const kestrel::ColumnError& e) {
        std::cerr << "kestrel report: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
}
