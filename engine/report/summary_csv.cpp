#include "report/summary_csv.h"

#include "xml/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kestrel {

namespace {

bool parse_number(std::string_view s, double& v)
{
    s = trim_space(s);
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

std::size_t column(const std::vector<std::string>& header, std::string_view name, const std::string& path)
{
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
        throw std::runtime_error(path + ":1: error: a batch summary needs a column '" + std::string(name) + "'");
    return static_cast<std::size_t>(it - header.begin());
}

} // namespace

bool is_batch_status(std::string_view status)
{
    for (const char* s : {"ok", "load_error", "non_finite", "limit_exceeded", "compare_failed", "run_failed", "interrupted"})
        if (status == s)
            return true;
    return false;
}

bool is_batch_summary_header(const std::vector<std::string>& header)
{
    return !header.empty() && trim_space(header[0]) == "index" &&
           std::find(header.begin(), header.end(), "status") != header.end() &&
           std::find(header.begin(), header.end(), "detail") != header.end();
}

BatchSummary parse_batch_summary(const TextCsv& csv)
{
    const std::string& path = csv.path;
    if (csv.records.empty())
        throw std::runtime_error(path + ": error: the file is empty (a batch summary needs a header row)");
    BatchSummary summary;
    summary.path = path;
    for (const auto& h : csv.records[0])
        summary.header.emplace_back(trim_space(h));
    const auto& header = summary.header;
    if (!is_batch_summary_header(header))
        throw std::runtime_error(path + ":1: error: not a batch summary: the header must start with 'index' and "
                                        "hold 'status' and 'detail'");
    const std::size_t script = column(header, "script", path), status = column(header, "status", path);
    const std::size_t steps = column(header, "steps", path), time = column(header, "time [s]", path);
    const std::size_t compare = column(header, "compare", path), detail = column(header, "detail", path);
    if (!(script == 1 && script < status && status + 1 == steps && steps + 1 == time && time < compare &&
          compare + 1 == detail && detail + 1 == header.size()))
        throw std::runtime_error(path + ":1: error: batch summary columns out of order: expected index, script, "
                                        "parameters..., status, steps, time [s], values..., compare, detail");
    summary.parameters.assign(header.begin() + static_cast<long>(script) + 1, header.begin() + static_cast<long>(status));
    summary.values.assign(header.begin() + static_cast<long>(time) + 1, header.begin() + static_cast<long>(compare));

    for (std::size_t r = 1; r < csv.records.size(); ++r) {
        const auto& rec = csv.records[r];
        const std::string where = path + ":" + std::to_string(csv.lines[r]) + ": error: ";
        if (rec.size() != header.size())
            throw std::runtime_error(where + "this row has " + std::to_string(rec.size()) + " fields, expected " +
                                     std::to_string(header.size()) + " (one per header column)");
        BatchFlight f;
        f.line = csv.lines[r];
        f.fields = rec;
        double index = 0.0;
        if (!parse_number(rec[0], index) || index < 0 || index != std::floor(index))
            throw std::runtime_error(where + "index '" + rec[0] + "' is not a whole number >= 0");
        f.index = static_cast<std::size_t>(index);
        f.script = rec[script];
        f.status = std::string(trim_space(rec[status]));
        if (!is_batch_status(f.status))
            throw std::runtime_error(where + "unknown status '" + f.status +
                                     "'; expected ok, load_error, non_finite, limit_exceeded, compare_failed, "
                                     "run_failed or interrupted");
        // A value may be empty (a flight that did not fly); a parameter was set for every flight.
        const auto numbers = [&](std::size_t from, std::size_t to, bool may_be_empty, std::vector<double>& out) {
            for (std::size_t c = from; c < to; ++c) {
                double v = std::numeric_limits<double>::quiet_NaN();
                if ((!may_be_empty || !trim_space(rec[c]).empty()) && !(parse_number(rec[c], v) && std::isfinite(v)))
                    throw std::runtime_error(where + "column '" + header[c] + "': '" + rec[c] + "' is not a finite number");
                out.push_back(v);
            }
        };
        numbers(script + 1, status, false, f.parameters);
        numbers(time + 1, compare, true, f.values);
        f.compare = std::string(trim_space(rec[compare]));
        f.detail = rec[detail];
        summary.flights.push_back(std::move(f));
    }
    return summary;
}

} // namespace kestrel
