// `kestrel compare`: compares an engine output CSV (RUN) with a reference CSV (REF) column by column.
//
// Alignment: RUN is linearly interpolated onto REF's times. Only REF rows inside RUN's time span are
// used; a REF time outside it by at most time_slack * max(RUN span, 1) (round-off such as
// 30.00000000001368 against 30.0) is clamped to the span's end.
// Columns are matched by exact header text; the time column is not itself compared.
//
// Errors, per column, over the common times t_i (d_i = run(t_i) - ref_i):
//   abs error  |d_i|
//   rel error  |d_i| / max(|ref_i|, floor),   floor = rel_floor * max_i |ref_i|
// so near a zero crossing the relative error is measured against a fraction (default 1e-3) of the
// column's largest reference magnitude instead of exploding. A column whose reference is 0
// everywhere has rel error 0 where d = 0 and infinity elsewhere. NaN against a number is an
// infinite error; NaN against NaN (or equal infinities) is no error.
// Angle columns (rule flag `angle`, degrees): d_i is wrapped into [-180, 180) and RUN is interpolated
// on unwrapped values, so 179 vs -179 is a 2 degree error.
// Norm rules: d_i is the Euclidean norm of the member columns' differences and the reference
// magnitude is the norm of their reference values; the result is reported as "norm(a,b,c)".
//
// A column is within tolerance when (abs given and max abs error <= abs) or (rel given and
// max rel error <= rel). A column that no rule gives a tolerance is reported but never fails.
// When several rules match a column, later rules override earlier ones field by field (abs, rel);
// `angle` from any matching rule applies.
//
// The verdict (CompareReport::verdict, the one decision of compare, report and batch) passes only a
// comparison that checked what it was asked to: RUN covers REF's time span (every REF row was compared:
// with the time_slack clamp above, a REF end within round-off of RUN's counts as covered), unless
// allow_partial; some column in both files has a tolerance; every rule matches a column in both files;
// and every tolerance holds.
#pragma once

#include "io/csv_read.h"
#include "io/tolerance.h"

#include <cstddef>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace kestrel {

struct CompareOptions {
    std::string time_column = "time";
    std::vector<ToleranceRule> rules;  // in order of precedence: later overrides earlier
    double rel_floor = 1e-3;           // fraction of a column's max |ref| used as the rel-error floor
    double time_slack = 1e-9;          // fraction of RUN's time span (at least 1 time unit) clamped
    bool allow_partial = false;        // a RUN that covers only part of REF's time span may pass
};

struct ColumnResult {
    std::string name;                  // column name, or "norm(a,b,c)" for a norm rule
    std::vector<std::string> members;  // the compared column(s)
    bool norm = false;
    bool angle = false;
    double max_abs = 0.0;
    double t_max_abs = std::numeric_limits<double>::quiet_NaN();  // REF time of the worst abs error
    double max_rel = 0.0;
    double t_max_rel = std::numeric_limits<double>::quiet_NaN();  // REF time of the worst rel error
    std::optional<double> abs_tol;
    std::optional<double> rel_tol;
    bool passed = true;  // within tolerance; always true without a tolerance

    bool tolerated() const { return abs_tol.has_value() || rel_tol.has_value(); }
};

// A rule that matched no column present in both files.
struct UnmatchedRule {
    std::string origin;   // ToleranceRule::origin
    std::string pattern;  // the pattern that matched nothing (for a norm rule, its first such member)
    std::string message;  // "ORIGIN: error: ...", a located message
};

struct CompareVerdict {
    bool passed = true;
    std::vector<std::string> reasons;  // why not, one sentence each, in a fixed order; empty when passed
};

struct CompareReport {
    std::vector<ColumnResult> columns;      // plain columns in REF header order, then norm results
    std::vector<std::string> run_only;      // columns only in RUN (time column excluded)
    std::vector<std::string> ref_only;      // columns only in REF
    std::vector<UnmatchedRule> unmatched_rules;
    std::size_t common_rows = 0;            // REF rows compared
    std::size_t ref_rows_skipped = 0;       // REF rows outside RUN's time span
    double t_first = 0.0;                   // first and last compared REF time
    double t_last = 0.0;
    double run_t_first = 0.0;               // RUN's and REF's whole time spans
    double run_t_last = 0.0;
    double ref_t_first = 0.0;
    double ref_t_last = 0.0;
    bool allow_partial = false;             // CompareOptions::allow_partial

    std::size_t passed() const;  // tolerated columns within tolerance
    std::size_t failed() const;  // tolerated columns out of tolerance
    bool span_covered() const { return ref_rows_skipped == 0; }
    CompareVerdict verdict() const;
};

// Compares `run` against `ref`. Throws std::runtime_error for a missing time column, a time column
// that is not strictly increasing ("PATH:LINE: error: ..."), an empty table, or no common time.
CompareReport compare_tables(const CsvTable& run, const CsvTable& ref, const CompareOptions& options);

// The command `kestrel compare RUN.csv REF.csv [options]`; `args` are the arguments after "compare".
// Prints the report and its verdict to `out`, errors to `err`. Returns 0 when the verdict passes, 1
// when it does not, 2 for a usage, file or data error. `--help` prints the usage to `out` and returns 0.
int compare_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// The usage text printed by `kestrel compare --help`.
const char* compare_usage();

} // namespace kestrel
