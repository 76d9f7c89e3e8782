#include "script/runner.h"

#include "script/checkpoint.h"
#include "io/csv_writer.h"
#include "io/output_lock.h"
#include "script/run_outputs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>

namespace kestrel {
namespace {

// Half a step: an event is due at the first step whose time has reached it.
bool due(double event_time, double now, double step) { return event_time <= now + 0.5 * step; }

class Runner {
public:
    Runner(const Scenario& s, Simulation& sim, std::ostream* log, const RunProgress* resume) : s_(s), sim_(sim), log_(log)
    {
        std::size_t capacity = 0;
        for (const auto& e : s.events)
            capacity += e.actions.size();
        if (resume) {
            vars_ = resume->variables;
            events_ = resume->events;
            motions_ = resume->motions;
        } else {
            for (const auto& v : s.variables)
                vars_.push_back(v.initial);
            events_.resize(s.events.size());
        }
        motions_.reserve(std::max(capacity, motions_.size()));
    }

    // The runner's part of a checkpoint (the caller adds the iteration and the outputs).
    void progress(RunProgress& p) const
    {
        p.variables = vars_;
        p.events = events_;
        p.motions = motions_;
    }

    double value(const ValueRef& r)
    {
        switch (r.kind) {
        case ValueRef::Kind::signal: return sim_.signal(r.index);
        case ValueRef::Kind::variable: return vars_[r.index];
        case ValueRef::Kind::constant: return r.value;
        }
        return 0.0;
    }

    // Fires what is due at the current time; returns false once an action or <end when> stops the run.
    bool events()
    {
        const double t = sim_.time();
        for (std::size_t i = 0; i < s_.events.size(); ++i) {
            const EventSpec& e = s_.events[i];
            EventState& st = events_[i];
            bool trigger = false;
            if (e.time) {
                trigger = !st.fired && due(*e.time, t, s_.step);
            } else {
                const bool now = e.when->evaluate([this](const ValueRef& r) { return value(r); });
                trigger = now && !st.was_true && !(st.fired && !e.repeat);
                st.was_true = now;
            }
            if (trigger) {
                st.fired = true;
                if (std::isnan(st.pending)) // a trigger while actions wait is absorbed
                    st.pending = t + e.delay;
            }
            if (!std::isnan(st.pending) && due(st.pending, t, s_.step)) {
                st.pending = std::numeric_limits<double>::quiet_NaN();
                if (log_)
                    *log_ << "t = " << t << " s: event '" << e.name << "'"
                          << (e.when ? " (" + e.when->text() + ")" : std::string()) << "\n";
                if (!act(e))
                    return false;
            }
        }
        advance_motions(t);
        if (s_.end_when && s_.end_when->evaluate([this](const ValueRef& r) { return value(r); })) {
            if (log_)
                *log_ << "t = " << t << " s: end (" << s_.end_when->text() << ")\n";
            return false;
        }
        return true;
    }

private:
    void write(const ValueRef& target, double v)
    {
        if (target.kind == ValueRef::Kind::signal)
            sim_.set_input(target.index, v);
        else
            vars_[target.index] = v;
    }

    bool act(const EventSpec& e)
    {
        const double t = sim_.time();
        for (const auto& a : e.actions) {
            if (a.kind == EventAction::Kind::end) {
                if (log_)
                    *log_ << "t = " << t << " s: end (event '" << e.name << "')\n";
                return false;
            }
            if (a.kind == EventAction::Kind::trim) {
                if (!trim_here(*a.trim))
                    return false;
                continue;
            }
            if (a.kind == EventAction::Kind::notify) {
                if (log_) {
                    *log_ << "t = " << t << " s: " << (a.message.empty() ? e.name : a.message);
                    for (const auto& c : a.shown)
                        *log_ << "  " << c.header << " = " << from_si(sim_.signal(c.signal), c.unit);
                    *log_ << "\n";
                }
                continue;
            }
            // A new action on a target replaces a ramp or approach still running on it.
            std::erase_if(motions_, [&](const Motion& m) {
                return m.target.kind == a.target.kind && m.target.index == a.target.index;
            });
            switch (a.kind) {
            case EventAction::Kind::set: write(a.target, a.source ? value(*a.source) : a.value); break;
            case EventAction::Kind::increment: write(a.target, value(a.target) + a.value); break;
            case EventAction::Kind::ramp: motions_.push_back({a.target, true, value(a.target), a.value, t, a.duration}); break;
            case EventAction::Kind::approach:
                motions_.push_back({a.target, false, value(a.target), a.value, t, a.duration});
                break;
            default: break;
            }
        }
        return true;
    }

    // Trims from where the aircraft is now (position, heading, component states) and goes on from the
    // trimmed state at the same time. A failed trim stops the run with the reason.
    bool trim_here(const TrimTarget& target)
    {
        const double t = sim_.time();
        const auto& cs = sim_.vehicle().core;
        InitialConditions base = s_.initial;
        base.position = {sim_.signal(cs.lat), sim_.signal(cs.lon), sim_.signal(cs.height)};
        base.attitude.yaw = sim_.signal(cs.yaw);
        base.heading.reset();
        base.state_values.clear();
        const auto& x = sim_.state();
        for (std::size_t i = rigid::count; i < x.size(); ++i)
            base.state_values.emplace_back(i - rigid::count, x[i]);
        // The trim resets the simulation; every input it does not solve for keeps its present value.
        TrimTarget held = target;
        const auto& signals = sim_.vehicle().signals;
        for (SignalId id = 0; id < signals.size(); ++id) {
            if (signals.info(id).access != SignalAccess::input)
                continue;
            const auto is = [id](const auto& c) { return c.signal == id; };
            if (std::none_of(held.controls.begin(), held.controls.end(), is) &&
                std::none_of(held.settings.begin(), held.settings.end(), is))
                held.settings.push_back({id, sim_.signal(id)});
        }
        const TrimResult r = trim(sim_, base, held, t);
        if (log_)
            *log_ << "t = " << t << " s: trim (" << trim_mode_name(target.mode) << "): "
                  << (r.ok ? "converged" : "failed") << " in " << r.iterations << " iterations, largest residual "
                  << r.residual << "\n";
        if (!r.ok) {
            failure_ = "the trim at t = " + std::to_string(t) + " s failed: " + r.message;
            return false;
        }
        apply_trim(sim_, r, t);
        return true;
    }

    void advance_motions(double t)
    {
        for (const auto& m : motions_) {
            const double f = (t - m.start) / m.duration;
            if (m.ramp)
                write(m.target, f >= 1.0 ? m.to : m.from + (m.to - m.from) * f);
            else // exponential approach: the gap shrinks by e^{-Δt/τ}
                write(m.target, m.to + (m.from - m.to) * std::exp(-f));
        }
        std::erase_if(motions_, [&](const Motion& m) { return m.ramp && t - m.start >= m.duration; });
    }

    const Scenario& s_;
    Simulation& sim_;
    std::ostream* log_;
    std::vector<double> vars_;
    std::vector<EventState> events_;
    std::vector<Motion> motions_;
    std::string failure_; // set when an action made the run fail (a trim that did not converge)

public:
    const std::string& failure() const { return failure_; }
};

} // namespace

namespace {

// The start of a fresh run: reset, the script's trim, the seed. False (with the reason) if the trim fails.
bool start(const Scenario& s, Simulation& sim, std::ostream* log, RunResult& result)
{
    sim.reset(s.initial, s.start_time);
    if (s.trim) {
        const TrimResult t = trim(sim, s.initial, *s.trim, s.start_time);
        if (log)
            *log << "trim (" << trim_mode_name(s.trim->mode) << "): "
                 << (t.ok ? "converged" : "failed") << " in " << t.iterations << " iterations, largest residual "
                 << t.residual << (t.ok ? "" : "; " + t.message) << "\n";
        if (!t.ok) {
            result.failure = "the trim failed: " + t.message;
            return false;
        }
        apply_trim(sim, t, s.start_time);
    }
    if (s.random_seed != 0)
        sim.set_input(sim.vehicle().core.random_seed, static_cast<double>(s.random_seed));
    return true;
}

void follow(RunWatch& w, Simulation& sim)
{
    for (std::size_t i = 0; i < w.signals.size(); ++i) {
        const double v = sim.signal(w.signals[i]);
        if (std::isnan(v) || std::isnan(w.min[i])) {
            w.min[i] = w.max[i] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        w.min[i] = std::min(w.min[i], v);
        w.max[i] = std::max(w.max[i], v);
    }
}

void save(const Scenario& s, Simulation& sim, const Runner& runner, std::uint64_t iteration, bool limit_was_exceeded,
          std::vector<std::unique_ptr<CsvWriter>>& writers, const std::filesystem::path& file, std::ostream* log)
{
    Checkpoint c;
    c.script = s.file;
    c.time = sim.time();
    c.fingerprint = scenario_fingerprint(s);
    c.sim = sim.snapshot();
    c.run.iteration = iteration;
    c.run.limit_was_exceeded = limit_was_exceeded;
    runner.progress(c.run);
    for (auto& w : writers) {
        c.run.outputs.push_back(w->text());
        c.run.output_rows.push_back(w->rows());
    }
    write_checkpoint(file, c);
    if (log)
        *log << "t = " << c.time << " s: checkpoint written to " << file.string() << "\n";
}

} // namespace

RunResult run_scenario(const Scenario& s, Simulation& sim, const std::filesystem::path& out_dir, std::ostream* log,
                       const RunOptions& options)
{
    RunResult result;
    const auto wall_start = std::chrono::steady_clock::now();
    // Before anything is flown: the folder is this run's alone, and no output overwrites an input.
    const OutputLock lock(out_dir);
    check_outputs(s, out_dir);
    const Checkpoint* resume = options.resume;
    if (resume) {
        sim.restore(resume->sim);
        if (log)
            *log << "t = " << sim.time() << " s: resumed from the checkpoint\n";
    } else if (!start(s, sim, log, result)) {
        return result;
    }

    std::vector<std::unique_ptr<CsvWriter>> writers = open_outputs(s, out_dir, resume ? &resume->run : nullptr);

    // What the run reads after every step is kept current by the step itself.
    for (const OutputSpec& o : s.outputs)
        for (const auto& c : o.columns)
            sim.watch(c.signal);
    for (const EventSpec& e : s.events) {
        if (e.when)
            for (SignalId id : e.when->signals())
                sim.watch(id);
        for (const EventAction& a : e.actions)
            if (a.source && a.source->kind == ValueRef::Kind::signal)
                sim.watch(a.source->index);
    }
    if (s.end_when)
        for (SignalId id : s.end_when->signals())
            sim.watch(id);

    RunWatch* watch = options.watch;
    if (watch) {
        for (SignalId id : watch->signals)
            sim.watch(id);
        watch->min.assign(watch->signals.size(), std::numeric_limits<double>::infinity());
        watch->max.assign(watch->signals.size(), -std::numeric_limits<double>::infinity());
    }

    Runner runner(s, sim, log, resume ? &resume->run : nullptr);
    bool saved = !options.save_at;
    RunEnd end = RunEnd::failed;
    const bool has_limits = !sim.vehicle().limits.empty();
    bool limit_was_exceeded = resume && resume->run.limit_was_exceeded;
    try {
        for (std::uint64_t n = resume ? resume->run.iteration : 0;; ++n) {
            // A checkpoint is taken before anything happens at its step, so a resume repeats nothing.
            if (!saved && due(*options.save_at, sim.time(), s.step)) {
                save(s, sim, runner, n, limit_was_exceeded, writers, options.save_file, log);
                result.checkpoint = options.save_file;
                saved = true;
            }
            // The aircraft's <limits>, at the rise of an exceedance: a crash, an overspeed, an over-g.
            bool limit_ends = false;
            if (has_limits) {
                const bool exceeded = sim.signal(sim.vehicle().core.limit_any) != 0.0;
                if (exceeded && !limit_was_exceeded) {
                    const std::string what = sim.limit_message();
                    if (log)
                        *log << "t = " << sim.time() << " s: limit exceeded: " << what << "\n";
                    if (result.limit.empty())
                        result.limit = what;
                    if (s.on_limit == LimitAction::fail) {
                        result.failure = "limit exceeded: " + what;
                        break;
                    }
                    limit_ends = s.on_limit == LimitAction::end;
                }
                limit_was_exceeded = exceeded;
            }
            if (watch)
                follow(*watch, sim);
            const bool go_on = !limit_ends && runner.events();
            if (!runner.failure().empty()) {
                result.failure = runner.failure();
                break;
            }
            const bool last = !go_on || n == s.step_count;
            for (std::size_t i = 0; i < s.outputs.size(); ++i) {
                const OutputSpec& o = s.outputs[i];
                if (n % o.every_steps != 0 && !last)
                    continue;
                CsvWriter& w = *writers[i];
                for (const auto& c : o.columns)
                    w.value(from_si(sim.signal(c.signal), c.unit));
                w.end_row();
            }
            if (last) {
                end = limit_ends ? RunEnd::limit_ended : RunEnd::completed;
                break;
            }
            if (options.interrupt && options.interrupt->load(std::memory_order_relaxed)) {
                result.failure = "interrupted at t = " + std::to_string(sim.time()) + " s";
                end = RunEnd::interrupted;
                break;
            }
            if (!sim.step()) {
                result.failure = sim.failure();
                end = RunEnd::non_finite;
                break;
            }
            if (options.progress && (n & 1023) == 0)
                options.progress(sim.time(), s.end_time());
        }
    } catch (const std::runtime_error& e) {
        // An output that cannot be written (a full disk): the others are kept as they are.
        result.failure = e.what();
        end = RunEnd::failed;
    }
    if (!saved && result.failure.empty())
        result.failure = "the run ended at t = " + std::to_string(sim.time()) + " s, before the checkpoint time " +
                         std::to_string(*options.save_at) + " s: no checkpoint was written";

    result.ok = result.failure.empty();
    result.end = result.ok ? end : end == RunEnd::completed || end == RunEnd::limit_ended ? RunEnd::failed : end;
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

RunResult run_scenario(const Scenario& scenario, const std::filesystem::path& out_dir, std::ostream* log,
                       const RunOptions& options)
{
    Simulation sim(scenario.vehicle, scenario.environment, scenario.step);
    return run_scenario(scenario, sim, out_dir, log, options);
}

} // namespace kestrel
