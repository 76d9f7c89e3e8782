#include "batch/batch_run.h"

#include "io/compare.h"
#include "io/csv_read.h"
#include "script/runner.h"
#include "xml/error.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <fstream>
#include <sstream>
#include <thread>

namespace kestrel {
namespace {

// One line of a message, for the summary's detail column.
std::string one_line(std::string text)
{
    for (char& c : text)
        if (c == '\n' || c == '\r')
            c = ' ';
    return text.size() > 2000 ? text.substr(0, 2000) + "…" : text;
}

// The verdict of kestrel compare on the flight's output, with its reasons in the detail.
void compare_flight(const BatchCompare& c, const std::filesystem::path& output, const std::string& reference,
                    FlightOutcome& o)
{
    try {
        CompareOptions options;
        options.rules = c.rules;
        const CompareVerdict v = compare_tables(read_csv(output.string()), read_csv(reference), options).verdict();
        if (v.passed) {
            o.compare = "pass";
            return;
        }
        std::string why;
        for (const auto& reason : v.reasons)
            why += (why.empty() ? "" : "; ") + reason;
        o.compare = "fail";
        o.status = FlightStatus::compare_failed;
        o.detail = one_line("against " + reference + ": " + why);
    } catch (const std::exception& e) {
        o.compare = "fail";
        o.status = FlightStatus::compare_failed;
        o.detail = one_line(e.what());
    }
}

FlightOutcome fly(const BatchSpec& spec, const Registry& registry, VehicleCache& vehicles, std::uint64_t index,
                  const BatchOptions& options)
{
    FlightOutcome o;
    o.finished = true;
    const PlannedFlight plan = plan_flight(spec, index);
    const std::filesystem::path folder = options.out / flight_folder(index, spec.count());
    std::ostringstream log;
    // Every flight has its folder and log, a flight that does not load too.
    const auto not_loaded = [&](const std::exception& e) {
        o.status = FlightStatus::load_error;
        o.detail = one_line(e.what());
        std::error_code ec;
        std::filesystem::create_directories(folder, ec);
        std::ofstream(folder / "log.txt") << e.what() << "\nstatus: load_error\n";
        return o;
    };
    Scenario scenario;
    std::vector<SignalId> ids;
    try {
        scenario = load_flight(plan, registry, vehicles);
        ids = summary_signals(spec, *scenario.vehicle);
    } catch (const std::exception& e) {
        return not_loaded(e);
    }
    for (const auto& note : scenario.notes)
        log << note << "\n";
    RunWatch watch;
    watch.signals = ids;
    RunOptions run;
    run.interrupt = options.interrupt;
    run.watch = &watch;
    Simulation sim(scenario.vehicle, scenario.environment, scenario.step);
    RunResult r;
    try {
        std::filesystem::create_directories(folder);
        r = run_scenario(scenario, sim, folder, &log, run);
    } catch (const std::exception& e) {
        r.ok = false;
        r.end = RunEnd::failed;
        r.failure = e.what();
    }
    o.steps = r.steps;
    o.time = sim.time();
    switch (r.end) {
    case RunEnd::completed: o.status = FlightStatus::ok; break;
    case RunEnd::limit_ended: o.status = FlightStatus::limit_exceeded; break;
    case RunEnd::non_finite: o.status = FlightStatus::non_finite; break;
    case RunEnd::interrupted: o.status = FlightStatus::interrupted; break;
    case RunEnd::failed: o.status = r.limit.empty() ? FlightStatus::run_failed : FlightStatus::limit_exceeded; break;
    }
    if (!r.ok)
        o.detail = one_line(r.failure);
    else if (!r.limit.empty())
        o.detail = one_line("limit exceeded: " + r.limit);
    for (std::size_t i = 0; i < spec.values.size(); ++i) {
        const SummaryValue& v = spec.values[i];
        const double si = v.kind == SummaryValue::Kind::end ? sim.signal(ids[i])
                        : v.kind == SummaryValue::Kind::min ? watch.min[i]
                                                            : watch.max[i];
        o.values.push_back(from_si(si, v.to));
    }
    if (r.ok && spec.compare && !plan.reference.empty() && o.status == FlightStatus::ok)
        compare_flight(*spec.compare, folder / spec.compare->output, plan.reference, o);
    log << "status: " << status_name(o.status) << (o.detail.empty() ? "" : ": " + o.detail) << "\n";
    std::ofstream(folder / "log.txt") << log.str();
    return o;
}

} // namespace

const char* status_name(FlightStatus s)
{
    switch (s) {
    case FlightStatus::ok: return "ok";
    case FlightStatus::load_error: return "load_error";
    case FlightStatus::non_finite: return "non_finite";
    case FlightStatus::limit_exceeded: return "limit_exceeded";
    case FlightStatus::compare_failed: return "compare_failed";
    case FlightStatus::run_failed: return "run_failed";
    case FlightStatus::interrupted: return "interrupted";
    }
    return "run_failed";
}

std::filesystem::path flight_folder(std::uint64_t index, std::uint64_t count)
{
    const std::size_t width = std::max<std::size_t>(4, std::to_string(count > 0 ? count - 1 : 0).size());
    std::string digits = std::to_string(index);
    return std::filesystem::path("flights") / (std::string(width - std::min(width, digits.size()), '0') + digits);
}

BatchResult run_batch(const BatchSpec& spec, const Registry& registry, VehicleCache& vehicles, const BatchOptions& options)
{
    const auto start = std::chrono::steady_clock::now();
    const std::uint64_t count = spec.count();
    BatchResult result;
    result.first = options.shard.first(count);
    const std::uint64_t end = options.shard.end(count);
    result.flights.resize(end - result.first);

    std::atomic<std::uint64_t> next{result.first}, done{0}, failed{0}, steps{0};
    std::mutex mutex;
    std::condition_variable flown;
    const auto stopped = [&] { return options.interrupt && options.interrupt->load(std::memory_order_relaxed); };
    const auto work = [&] {
        for (;;) {
            if (stopped())
                return;
            const std::uint64_t i = next.fetch_add(1);
            if (i >= end)
                return;
            FlightOutcome& o = result.flights[i - result.first];
            o = fly(spec, registry, vehicles, i, options);
            steps += o.steps;
            if (o.status != FlightStatus::ok)
                ++failed;
            {
                std::lock_guard lock(mutex);
                ++done;
            }
            flown.notify_all();
        }
    };
    unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    threads = static_cast<unsigned>(std::min<std::uint64_t>(threads, std::max<std::uint64_t>(1, end - result.first)));
    const auto report = [&] {
        if (options.progress)
            options.progress({done.load(), failed.load(), end - result.first,
                              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    };
    {
        std::vector<std::jthread> pool;
        for (unsigned t = 0; t < threads; ++t)
            pool.emplace_back(work);
        // Woken by each finished flight, so the batch ends when its last flight does.
        std::unique_lock lock(mutex);
        while (done.load() < end - result.first && !stopped()) {
            lock.unlock();
            report();
            lock.lock();
            flown.wait_for(lock, std::chrono::milliseconds(100),
                           [&] { return done.load() == end - result.first || stopped(); });
        }
    }
    report();
    result.interrupted = stopped();
    result.vehicle_loads = vehicles.loads();
    result.steps = steps.load();
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

} // namespace kestrel
