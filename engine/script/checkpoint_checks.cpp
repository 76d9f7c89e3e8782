#include "script/checkpoint_checks.h"

#include <algorithm>
#include <cmath>
#include <charconv>

namespace kestrel {
namespace {

std::string number(double v)
{
    char buffer[40];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, r.ptr);
}

bool has_trim_action(const Scenario& s)
{
    return std::any_of(s.events.begin(), s.events.end(), [](const EventSpec& e) {
        return std::any_of(e.actions.begin(), e.actions.end(),
                           [](const EventAction& a) { return a.kind == EventAction::Kind::trim; });
    });
}

// Time and step counts: the simulation's clock, the runner's step and the script's start agree. A
// <trim> action restarts the simulation's clock at its time, so with one sim.steps counts from there.
void check_clock(const RecordReader& in, const CheckpointLines& lines, const Checkpoint& c, const Scenario& s)
{
    const SimulationSnapshot& sim = c.sim;
    const double tolerance = 1e-6 * s.step; // rounding of sums of steps, far below one step
    const double clock = sim.start_time + static_cast<double>(sim.steps) * s.step;
    if (!std::isfinite(c.time) || !(std::abs(c.time - clock) <= tolerance))
        in.fail_at(lines.time, "time", number(c.time) + " s is not the simulation's time, sim.start-time + sim.steps × step = " +
                                           number(clock) + " s");
    const std::uint64_t n = c.run.iteration;
    if (n > s.step_count)
        in.fail_at(lines.iteration, "run.iteration", "step " + std::to_string(n) + " is past the run's end (" +
                                                         std::to_string(s.step_count) + " steps)");
    const double expected = s.start_time + static_cast<double>(n) * s.step;
    if (!(std::abs(c.time - expected) <= tolerance))
        in.fail_at(lines.iteration, "run.iteration", "step " + std::to_string(n) + " of the run is at " + number(expected) +
                                                         " s, and the checkpoint's time is " + number(c.time) + " s");
    if (has_trim_action(s) ? sim.steps > n : sim.steps != n || sim.start_time != s.start_time)
        in.fail_at(lines.iteration, "run.iteration",
                   "step " + std::to_string(n) + " of the run does not agree with the simulation's " +
                       std::to_string(sim.steps) + " steps from " + number(sim.start_time) +
                       " s (the script starts at " + number(s.start_time) + " s)");
}

bool flag(double v) { return v == 0.0 || v == 1.0; }

void check_events(const RecordReader& in, const CheckpointLines& lines, const Checkpoint& c, const Scenario& s)
{
    const std::vector<double>& raw = lines.events_read;
    const double previous = c.time - s.step; // the last step whose events were handled
    for (std::size_t i = 0; i < s.events.size(); ++i) {
        const EventSpec& e = s.events[i];
        const EventState& st = c.run.events[i];
        const auto bad = [&](const std::string& why) {
            in.fail_at(lines.events, "run.events", "event " + std::to_string(i + 1) + " ('" + e.name + "', line " +
                                                       std::to_string(e.line) + "): " + why);
        };
        if (!flag(raw[3 * i]) || !flag(raw[3 * i + 1]))
            bad("its fired and condition values must be 0 or 1");
        if (c.run.iteration == 0 && (st.fired || st.was_true || !std::isnan(st.pending)))
            bad("nothing can have happened before the run's first step");
        if (!std::isnan(st.pending) && (!st.fired || !std::isfinite(st.pending) || !(st.pending > previous)))
            bad("its delayed actions are due at " + number(st.pending) + " s, which no trigger of it before " +
                number(c.time) + " s can have set");
        if (st.was_true && !e.when)
            bad("an event at a time has no condition to have been true");
        // A time event fires at the first step that reaches it; away from that boundary, it has or has not.
        if (e.time && c.run.iteration > 0) {
            const double margin = *e.time - (previous + 0.5 * s.step);
            if ((margin < -1e-6 * s.step && !st.fired) || (margin > 1e-6 * s.step && st.fired))
                bad(std::string(st.fired ? "fired" : "not fired") + " by " + number(c.time) + " s, and it is due at " +
                    number(*e.time) + " s");
        }
    }
}

void check_motions(const RecordReader& in, const CheckpointLines& lines, const Checkpoint& c)
{
    const std::vector<double>& raw = lines.motions_read;
    for (std::size_t i = 0; i < c.run.motions.size(); ++i) {
        const Motion& m = c.run.motions[i];
        if (!flag(raw[7 * i + 2]) || !(m.duration > 0.0) || !std::isfinite(m.duration) || !std::isfinite(m.start) ||
            !(m.start < c.time) || c.run.iteration == 0)
            in.fail_at(lines.motions, "run.motions",
                       "motion " + std::to_string(i + 1) + " (from " + number(m.start) + " s for " + number(m.duration) +
                           " s) cannot be running at " + number(c.time) + " s");
    }
}

// Rows so far: one at every step that is a multiple of the output's period, before this one.
void check_outputs(const RecordReader& in, const CheckpointLines& lines, const Checkpoint& c, const Scenario& s)
{
    for (std::size_t i = 0; i < s.outputs.size(); ++i) {
        const OutputSpec& o = s.outputs[i];
        const std::uint64_t expected = (c.run.iteration + o.every_steps - 1) / o.every_steps;
        const std::uint64_t rows = c.run.output_rows[i];
        if (rows != expected)
            in.fail_at(lines.output_rows, "run.output-rows",
                       o.file + " has " + std::to_string(rows) + " rows, and " + std::to_string(expected) +
                           " are written before step " + std::to_string(c.run.iteration) + " (one every " +
                           std::to_string(o.every_steps) + " steps)");
        const std::string& text = c.run.outputs[i];
        const int first = lines.outputs[i] + 1;
        const auto bad = [&](std::uint64_t line, const std::string& why) {
            in.fail_at(first + static_cast<int>(line), "run.output", o.file + ": " + why);
        };
        std::string header;
        for (const auto& col : o.columns)
            header += (header.empty() ? "" : ",") + col.header;
        std::uint64_t line = 0;
        for (std::size_t at = 0; at < text.size(); ++line) {
            const auto end = text.find('\n', at);
            if (end == std::string::npos)
                bad(line, "the text does not end with a newline");
            const std::string_view row(text.data() + at, end - at);
            if (line == 0 && row != header)
                bad(line, "the header is not the script's (" + header.substr(0, 60) + ")");
            if (line > 0 && static_cast<std::size_t>(std::count(row.begin(), row.end(), ',')) + 1 != o.columns.size())
                bad(line, "row " + std::to_string(line) + " does not have the output's " +
                              std::to_string(o.columns.size()) + " values");
            at = end + 1;
        }
        if (line != rows + 1)
            bad(0, "the text holds " + std::to_string(line == 0 ? 0 : line - 1) + " rows, and run.output-rows says " +
                       std::to_string(rows));
    }
}

} // namespace

void cross_check(const RecordReader& in, const CheckpointLines& lines, const Checkpoint& c, const Scenario& s)
{
    check_clock(in, lines, c, s);
    check_events(in, lines, c, s);
    check_motions(in, lines, c);
    if (c.run.limit_was_exceeded && (s.vehicle->limits.empty() || c.run.iteration == 0))
        in.fail_at(lines.limit, "run.limit-exceeded", "no limit of the aircraft can have been exceeded at the step before");
    check_outputs(in, lines, c, s);
}

} // namespace kestrel
