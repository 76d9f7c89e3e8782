#include "io/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

namespace kestrel {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string num17(double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string num6(double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// Wraps an angle difference in degrees into [-180, 180).
double wrap180(double x)
{
    if (!std::isfinite(x))
        return x;
    return x - 360.0 * std::floor((x + 180.0) / 360.0);
}

// Difference run - ref with the NaN / infinity conventions documented in compare.h.
double difference(double run, double ref, bool angle)
{
    if (run == ref || (std::isnan(run) && std::isnan(ref)))
        return 0.0;
    double d = run - ref;
    if (angle)
        d = wrap180(d);
    return std::isnan(d) ? inf : d;
}

const std::vector<double>& time_column(const CsvTable& table, const std::string& name)
{
    const auto index = table.find(name);
    if (!index)
        throw std::runtime_error(table.path + ": error: no time column '" + name + "' (use --time NAME)");
    const std::vector<double>& t = table.columns[*index];
    if (t.empty())
        throw std::runtime_error(table.path + ": error: no data rows");
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (std::isnan(t[i]))
            throw std::runtime_error(table.path + ":" + std::to_string(table.row_lines[i]) +
                                     ": error: time is not a number");
        if (i > 0 && !(t[i] > t[i - 1]))
            throw std::runtime_error(table.path + ":" + std::to_string(table.row_lines[i]) + ": error: time " +
                                     num17(t[i]) + " is not greater than the previous time " + num17(t[i - 1]));
    }
    return t;
}

// Where a REF time falls in RUN: value = (1 - f) * run[i] + f * run[i + 1] (or run[i] when f == 0).
struct Sample {
    std::size_t ref_row;
    std::size_t i;
    double f;
};

double interpolate(const std::vector<double>& y, const Sample& s, bool angle)
{
    const double a = y[s.i];
    if (s.f == 0.0)
        return a;
    const double b = angle ? a + wrap180(y[s.i + 1] - a) : y[s.i + 1];
    if (s.f == 1.0)
        return b;
    return a + s.f * (b - a);
}

// Accumulates the worst errors of one result over the samples.
struct Worst {
    ColumnResult& result;
    void add(double abs_err, double ref_mag, double floor, double t)
    {
        const double denom = std::max(ref_mag, floor);
        double rel = abs_err == 0.0 ? 0.0 : (denom > 0.0 ? abs_err / denom : inf);
        if (std::isnan(rel))
            rel = inf;
        if (std::isnan(result.t_max_abs) || abs_err > result.max_abs) {
            result.max_abs = abs_err;
            result.t_max_abs = t;
        }
        if (std::isnan(result.t_max_rel) || rel > result.max_rel) {
            result.max_rel = rel;
            result.t_max_rel = t;
        }
    }
};

void judge(ColumnResult& r)
{
    r.passed = !r.tolerated() || (r.abs_tol && r.max_abs <= *r.abs_tol) || (r.rel_tol && r.max_rel <= *r.rel_tol);
}

} // namespace

std::size_t CompareReport::passed() const
{
    return static_cast<std::size_t>(
        std::count_if(columns.begin(), columns.end(), [](const ColumnResult& c) { return c.tolerated() && c.passed; }));
}

std::size_t CompareReport::failed() const
{
    return static_cast<std::size_t>(
        std::count_if(columns.begin(), columns.end(), [](const ColumnResult& c) { return !c.passed; }));
}

CompareVerdict CompareReport::verdict() const
{
    CompareVerdict v;
    if (failed() > 0) {
        std::string names;
        for (const ColumnResult& c : columns)
            if (!c.passed)
                names += (names.empty() ? "" : ", ") + c.name;
        v.reasons.push_back("out of tolerance: " + names);
    }
    if (!span_covered() && !allow_partial)
        v.reasons.push_back("the run covers t = " + num6(run_t_first) + " to " + num6(run_t_last) +
                            " of the reference's t = " + num6(ref_t_first) + " to " + num6(ref_t_last) + ": " +
                            std::to_string(ref_rows_skipped) + " of " + std::to_string(ref_rows_skipped + common_rows) +
                            " reference rows not compared (--allow-partial accepts this)");
    if (columns.empty())
        v.reasons.push_back("no column is in both files");
    else if (std::none_of(columns.begin(), columns.end(), [](const ColumnResult& c) { return c.tolerated(); }))
        v.reasons.push_back("no column in both files has a tolerance: nothing was checked");
    if (!unmatched_rules.empty()) {
        std::string rules;
        for (const UnmatchedRule& u : unmatched_rules)
            rules += (rules.empty() ? "'" : ", '") + u.pattern + "' (" + u.origin + ")";
        v.reasons.push_back(std::string(unmatched_rules.size() == 1 ? "a tolerance rule matches" : "tolerance rules match") +
                            " no column in both files: " + rules);
    }
    v.passed = v.reasons.empty();
    return v;
}

CompareReport compare_tables(const CsvTable& run, const CsvTable& ref, const CompareOptions& options)
{
    const std::vector<double>& rt = time_column(run, options.time_column);
    const std::vector<double>& ft = time_column(ref, options.time_column);
    CompareReport report;

    // Align: for each REF time inside RUN's span, the RUN interval holding it.
    const double slack = options.time_slack * std::max(rt.back() - rt.front(), 1.0);
    std::vector<Sample> samples;
    samples.reserve(ft.size());
    std::size_t i = 0;
    for (std::size_t k = 0; k < ft.size(); ++k) {
        double t = ft[k];
        if (t < rt.front() - slack || t > rt.back() + slack)
            continue;
        t = std::clamp(t, rt.front(), rt.back());
        while (i + 1 < rt.size() && rt[i + 1] <= t)
            ++i;
        if (i + 1 == rt.size()) {  // at (or clamped to) RUN's last time
            samples.push_back({k, i, 0.0});
            continue;
        }
        samples.push_back({k, i, (t - rt[i]) / (rt[i + 1] - rt[i])});
    }
    if (samples.empty()) {
        throw std::runtime_error("compare: error: time ranges do not overlap: " + run.path + " has " +
                                 options.time_column + " in [" + num17(rt.front()) + ", " + num17(rt.back()) +
                                 "], " + ref.path + " in [" + num17(ft.front()) + ", " + num17(ft.back()) + "]");
    }
    report.common_rows = samples.size();
    report.ref_rows_skipped = ft.size() - samples.size();
    report.t_first = ft[samples.front().ref_row];
    report.t_last = ft[samples.back().ref_row];
    report.run_t_first = rt.front();
    report.run_t_last = rt.back();
    report.ref_t_first = ft.front();
    report.ref_t_last = ft.back();
    report.allow_partial = options.allow_partial;

    // Columns in both files (REF order), and those in one only.
    std::vector<std::string> common;
    std::unordered_map<std::string, std::pair<std::size_t, std::size_t>> where;  // name -> (run, ref)
    for (std::size_t c = 0; c < ref.header.size(); ++c) {
        const std::string& name = ref.header[c];
        if (name == options.time_column)
            continue;
        if (const auto r = run.find(name)) {
            common.push_back(name);
            where[name] = {*r, c};
        } else {
            report.ref_only.push_back(name);
        }
    }
    for (const std::string& name : run.header)
        if (name != options.time_column && !ref.find(name))
            report.run_only.push_back(name);

    std::vector<bool> rule_used(options.rules.size(), false);

    // Plain columns.
    for (const std::string& name : common) {
        ColumnResult result;
        result.name = name;
        result.members = {name};
        for (std::size_t r = 0; r < options.rules.size(); ++r) {
            const ToleranceRule& rule = options.rules[r];
            if (rule.norm || !glob_match(rule.patterns.front(), name))
                continue;
            rule_used[r] = true;
            if (rule.abs)
                result.abs_tol = rule.abs;
            if (rule.rel)
                result.rel_tol = rule.rel;
            result.angle = result.angle || rule.angle;
        }
        const auto [run_c, ref_c] = where[name];
        const std::vector<double>& y = run.columns[run_c];
        const std::vector<double>& yref = ref.columns[ref_c];
        double ref_max = 0.0;
        for (const Sample& s : samples)
            if (std::isfinite(yref[s.ref_row]))
                ref_max = std::max(ref_max, std::abs(yref[s.ref_row]));
        const double floor = options.rel_floor * ref_max;
        Worst worst{result};
        for (const Sample& s : samples) {
            const double d = difference(interpolate(y, s, result.angle), yref[s.ref_row], result.angle);
            worst.add(std::abs(d), std::abs(yref[s.ref_row]), floor, ft[s.ref_row]);
        }
        judge(result);
        report.columns.push_back(std::move(result));
    }

    // Norm rules.
    for (std::size_t r = 0; r < options.rules.size(); ++r) {
        const ToleranceRule& rule = options.rules[r];
        if (!rule.norm)
            continue;
        std::vector<std::string> members;
        std::string missing;
        for (const std::string& pattern : rule.patterns) {
            bool any = false;
            for (const std::string& name : common) {
                if (!glob_match(pattern, name))
                    continue;
                any = true;
                if (std::find(members.begin(), members.end(), name) == members.end())
                    members.push_back(name);
            }
            if (!any && missing.empty())
                missing = pattern;
        }
        if (!missing.empty()) {
            report.unmatched_rules.push_back({rule.origin, missing,
                                              rule.origin + ": error: norm rule: '" + missing +
                                                  "' matches no column present in both files"});
            continue;
        }
        rule_used[r] = true;
        ColumnResult result;
        result.norm = true;
        result.angle = rule.angle;
        result.abs_tol = rule.abs;
        result.rel_tol = rule.rel;
        result.members = members;
        result.name = "norm(";
        for (std::size_t m = 0; m < members.size(); ++m)
            result.name += (m ? "," : "") + members[m];
        result.name += ")";

        std::vector<double> d2(samples.size(), 0.0), ref2(samples.size(), 0.0);
        for (const std::string& name : members) {
            const auto [run_c, ref_c] = where[name];
            for (std::size_t s = 0; s < samples.size(); ++s) {
                const double yr = ref.columns[ref_c][samples[s].ref_row];
                const double d = difference(interpolate(run.columns[run_c], samples[s], rule.angle), yr, rule.angle);
                d2[s] += d * d;
                ref2[s] += std::isfinite(yr) ? yr * yr : 0.0;
            }
        }
        double ref_max = 0.0;
        for (double v : ref2)
            ref_max = std::max(ref_max, std::sqrt(v));
        Worst worst{result};
        for (std::size_t s = 0; s < samples.size(); ++s)
            worst.add(std::sqrt(d2[s]), std::sqrt(ref2[s]), options.rel_floor * ref_max, ft[samples[s].ref_row]);
        judge(result);
        report.columns.push_back(std::move(result));
    }

    for (std::size_t r = 0; r < options.rules.size(); ++r)
        if (!rule_used[r] && !options.rules[r].norm)
            report.unmatched_rules.push_back({options.rules[r].origin, options.rules[r].patterns.front(),
                                              options.rules[r].origin + ": error: rule '" +
                                                  options.rules[r].patterns.front() +
                                                  "' matches no column present in both files"});
    return report;
}

} // namespace kestrel
