// The `kestrel compare` command: argument parsing and the printed report.
#include "io/compare.h"

#include "cli_args.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string_view>

namespace kestrel {

namespace {

std::string format(const char* fmt, double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

struct Parsed {
    std::vector<std::string> files;
    CompareOptions options;
    bool only_tolerated = false;
    bool help = false;
};

Parsed parse_args(const std::vector<std::string>& args)
{
    Parsed p;
    ArgReader r(args);
    while (r.next()) {
        if (r.arg() == "--help" || r.arg() == "-h") {
            p.help = true;
            return p;
        } else if (read_compare_option(r, p.options)) {
        } else if (r.arg() == "--only-tolerated") {
            r.no_value();
            p.only_tolerated = true;
        } else if (r.arg() == "--strict") {
            r.no_value();  // what it asked for is now always so; scripts that pass it keep working
        } else if (r.is_option()) {
            throw UsageError("unknown option '" + r.given() + "'");
        } else {
            p.files.push_back(r.arg());
        }
    }
    if (p.files.size() != 2)
        throw UsageError("expected two files, RUN.csv and REF.csv, got " + std::to_string(p.files.size()));
    return p;
}

std::string tolerance_text(const ColumnResult& c)
{
    std::string s;
    if (c.abs_tol)
        s += "abs " + format("%g", *c.abs_tol);
    if (c.rel_tol)
        s += std::string(s.empty() ? "" : " ") + "rel " + format("%g", *c.rel_tol);
    s = s.empty() ? "no tolerance" : "tol " + s;
    if (c.angle)
        s += " (angle)";
    return s;
}

void print_report(const CompareReport& report, const Parsed& p, std::ostream& out)
{
    out << "compare: " << p.files[0] << " vs " << p.files[1] << ": " << report.common_rows
        << " common times, t=" << format("%.6g", report.t_first) << " to " << format("%.6g", report.t_last);
    if (report.ref_rows_skipped > 0)
        out << " (" << report.ref_rows_skipped << " reference rows outside the run's time span skipped)";
    out << '\n';

    std::vector<std::vector<std::string>> rows;
    for (const ColumnResult& c : report.columns) {
        if (p.only_tolerated && !c.tolerated())
            continue;
        rows.push_back({c.name, "max abs " + format("%.3e", c.max_abs), "at t=" + format("%.6g", c.t_max_abs),
                        "max rel " + format("%.2e", c.max_rel), tolerance_text(c),
                        c.tolerated() ? (c.passed ? "ok" : "FAIL") : ""});
    }
    std::vector<std::size_t> width(6, 0);
    for (const auto& row : rows)
        for (std::size_t f = 0; f < row.size(); ++f)
            width[f] = std::max(width[f], row[f].size());
    for (const auto& row : rows) {
        std::string line;
        for (std::size_t f = 0; f < row.size(); ++f) {
            line += row[f];
            if (f + 1 < row.size())
                line += std::string(width[f] - row[f].size() + 3, ' ');
        }
        while (!line.empty() && line.back() == ' ')
            line.pop_back();
        out << line << '\n';
    }

    if (!report.run_only.empty() || !report.ref_only.empty()) {
        out << "not compared:";
        const char* sep = " ";
        for (const auto& name : report.run_only) {
            out << sep << name << " (run only)";
            sep = ", ";
        }
        for (const auto& name : report.ref_only) {
            out << sep << name << " (reference only)";
            sep = ", ";
        }
        out << '\n';
    }
    out << "compare: " << rows.size() << " columns, " << report.passed() << " within tolerance, " << report.failed()
        << " failed\n";
    const CompareVerdict verdict = report.verdict();
    if (verdict.passed)
        out << "compare: PASS\n";
    for (const std::string& reason : verdict.reasons)
        out << "compare: FAIL: " << reason << '\n';
}

} // namespace

const char* compare_usage()
{
    return "usage: kestrel compare RUN.csv REF.csv [options]\n"
           "\n"
           "Compares RUN (e.g. engine output) with REF (e.g. a NASA check-case trajectory). RUN is linearly\n"
           "interpolated onto REF's times; REF rows outside RUN's time span are not compared. Every column\n"
           "present in both files (matched by header text) is reported with its worst absolute error, the\n"
           "time of that error, and its worst relative error |d| / max(|ref|, floor), where floor is\n"
           "--rel-floor (default 1e-3) times the column's largest |ref|.\n"
           "\n"
           "options:\n"
           "  --abs COL=TOL      absolute tolerance; COL may be a glob with '*' and '?'\n"
           "  --rel COL=TOL      relative tolerance\n"
           "  --angle COL        COL is in degrees: wrap differences into [-180, 180)\n"
           "  --tolerances FILE  rules, one a line, '#' comments:\n"
           "                       GLOB [abs=TOL] [rel=TOL] [angle]\n"
           "                       norm COL... [abs=TOL] [rel=TOL] [angle]   (error norm of several columns)\n"
           "  --time NAME        the time column (default: time)\n"
           "  --rel-floor X      relative-error floor as a fraction of a column's max |ref| (default 1e-3)\n"
           "  --allow-partial    RUN may cover only part of REF's time span (the rows outside are skipped)\n"
           "  --only-tolerated   print only columns that have a tolerance\n"
           "  --strict           accepted and no longer needed: a rule that matches no column always fails\n"
           "  --help             this text\n"
           "\n"
           "A column passes when its max abs error <= abs or its max rel error <= rel (only the tolerances\n"
           "given count); a column without a tolerance is reported but never fails. Later rules override\n"
           "earlier ones. The comparison passes when every tolerance holds and it checked what it was asked\n"
           "to: RUN covers REF's time span (a REF end within round-off, 1e-9 of RUN's span, counts), unless\n"
           "--allow-partial; some column in both files has a tolerance; every rule matches a column in both\n"
           "files. Otherwise it prints each reason as 'compare: FAIL: ...'.\n"
           "Exit status: 0 pass, 1 fail, 2 usage, file or data error.\n";
}

int compare_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
    Parsed parsed;
    try {
        parsed = parse_args(args);
    } catch (const UsageError& e) {
        err << "compare: error: " << e.what() << "\n" << "usage: kestrel compare RUN.csv REF.csv [options] (see --help)\n";
        return 2;
    } catch (const std::exception& e) {
        err << e.what() << '\n';
        return 2;
    }
    if (parsed.help) {
        out << compare_usage();
        return 0;
    }

    CompareReport report;
    try {
        const CsvTable run = read_csv(parsed.files[0]);
        const CsvTable ref = read_csv(parsed.files[1]);
        report = compare_tables(run, ref, parsed.options);
    } catch (const std::exception& e) {
        err << e.what() << '\n';
        return 2;
    }
    for (const UnmatchedRule& rule : report.unmatched_rules)
        err << rule.message << '\n';
    print_report(report, parsed, out);
    return report.verdict().passed ? 0 : 1;
}

} // namespace kestrel
