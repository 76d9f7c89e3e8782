#include "script/runner.h"

#include "script/csv_writer.h"

#include <chrono>
#include <memory>
#include <ostream>

namespace kestrel {
namespace {

struct ActiveRamp {
    SignalId signal;
    double from, to, start, duration;
};

// Half a step: an event is due at the first step whose time has reached it.
bool due(double event_time, double now, double step) { return event_time <= now + 0.5 * step; }

} // namespace

RunResult run_scenario(const Scenario& s, Simulation& sim, const std::filesystem::path& out_dir, std::ostream* log)
{
    RunResult result;
    const auto wall_start = std::chrono::steady_clock::now();
    sim.reset(s.initial, s.start_time);

    std::vector<std::unique_ptr<CsvWriter>> writers;
    for (const auto& o : s.outputs) {
        std::vector<std::string> header;
        for (const auto& c : o.columns)
            header.push_back(c.header);
        writers.push_back(std::make_unique<CsvWriter>());
        writers.back()->open(out_dir / o.file, header);
    }

    std::size_t ramp_capacity = 0;
    for (const auto& e : s.events)
        ramp_capacity += e.actions.size();
    std::vector<ActiveRamp> ramps;
    ramps.reserve(ramp_capacity);
    std::size_t next_event = 0;

    for (std::uint64_t n = 0;; ++n) {
        const double t = sim.time();
        while (next_event < s.events.size() && due(s.events[next_event].time, t, s.step)) {
            const EventSpec& e = s.events[next_event++];
            if (log)
                *log << "t = " << t << " s: event '" << e.name << "'\n";
            for (const auto& a : e.actions) {
                // A new action on a signal replaces a ramp still running on it.
                std::erase_if(ramps, [&](const ActiveRamp& r) { return r.signal == a.signal; });
                if (a.kind == EventAction::Kind::set)
                    sim.set_input(a.signal, a.value);
                else
                    ramps.push_back({a.signal, sim.signal(a.signal), a.value, t, a.duration});
            }
        }
        for (const auto& r : ramps) {
            const double f = (t - r.start) / r.duration;
            sim.set_input(r.signal, f >= 1.0 ? r.to : r.from + (r.to - r.from) * f);
        }
        std::erase_if(ramps, [&](const ActiveRamp& r) { return t - r.start >= r.duration; });

        for (std::size_t i = 0; i < s.outputs.size(); ++i) {
            const OutputSpec& o = s.outputs[i];
            if (n % o.every_steps != 0 && n != s.step_count)
                continue;
            CsvWriter& w = *writers[i];
            for (const auto& c : o.columns)
                w.value(from_si(sim.signal(c.signal), c.unit));
            w.end_row();
        }
        if (n == s.step_count)
            break;
        if (!sim.step()) {
            result.failure = sim.failure();
            break;
        }
    }

    result.ok = result.failure.empty();
    result.steps = sim.steps();
    result.simulated_time = sim.time() - s.start_time;
    for (auto& w : writers) {
        if (result.ok) {
            w->commit();
            result.outputs.push_back(w->final_path());
        } else {
            result.outputs.push_back(w->abandon());
        }
    }
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
}

RunResult run_scenario(const Scenario& scenario, const std::filesystem::path& out_dir, std::ostream* log)
{
    Simulation sim(scenario.vehicle, scenario.environment, scenario.step);
    return run_scenario(scenario, sim, out_dir, log);
}

} // namespace kestrel
