// kestrel_bench: steps per second with and without CSV output, load time, the cost of one CSV value,
// and batch throughput on one and two threads (Google Benchmark).
#include "bench_cases.h"
#include "batch/batch_run.h"
#include "components/registry.h"
#include "io/csv_writer.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <thread>
#include <vector>

namespace {

using kestrel::bench::cases;

void steps(benchmark::State& state, const kestrel::bench::BenchCase& c)
{
    const auto s = kestrel::bench::load_case(c);
    const auto start = kestrel::bench::start_state(s);
    kestrel::Simulation sim(s.vehicle, s.environment, s.step);
    sim.restore(start);
    for (auto _ : state) {
        if (!sim.step())
            sim.restore(start);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["real_time_factor"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * s.step, benchmark::Counter::kIsRate);
}

// Steps with a 20-column CSV written every `every` steps.
void steps_with_output(benchmark::State& state, const kestrel::bench::BenchCase& c, int every)
{
    const auto s = kestrel::bench::load_case(c);
    const auto start = kestrel::bench::start_state(s);
    kestrel::Simulation sim(s.vehicle, s.environment, s.step);
    sim.restore(start);
    const auto& core = s.vehicle->core;
    const kestrel::SignalId columns[20] = {core.time,      core.lat,      core.lon,      core.height,   core.vel_ned[0],
                                           core.vel_ned[1], core.vel_ned[2], core.roll,    core.pitch,    core.yaw,
                                           core.p,         core.q,        core.r,        core.true_airspeed, core.mach,
                                           core.alpha,     core.beta,     core.aero_force[0], core.aero_force[1],
                                           core.aero_force[2]};
    std::vector<std::string> header;
    for (auto id : columns) {
        header.push_back(s.vehicle->signals.info(id).name);
        sim.watch(id); // as the script runner does for its outputs
    }
    const auto path = std::filesystem::temp_directory_path() / ("kestrel_bench_" + std::string(c.name) + ".csv");
    kestrel::CsvWriter w;
    w.open(path, header);
    long n = 0;
    for (auto _ : state) {
        if (!sim.step())
            sim.restore(start);
        if (++n % every == 0) {
            for (auto id : columns)
                w.value(sim.signal(id));
            w.end_row();
        }
    }
    w.commit();
    std::filesystem::remove(path);
    state.SetItemsProcessed(state.iterations());
}

void load(benchmark::State& state, const kestrel::bench::BenchCase& c)
{
    for (auto _ : state)
        benchmark::DoNotOptimize(kestrel::bench::load_case(c));
}

void csv_value(benchmark::State& state)
{
    const auto path = std::filesystem::temp_directory_path() / "kestrel_bench_values.csv";
    kestrel::CsvWriter w;
    w.open(path, {"a"});
    double v = 20955646.325460006;
    for (auto _ : state) {
        w.value(v);
        w.end_row();
        v += 0.1234567;
    }
    w.commit();
    std::filesystem::remove(path);
    state.SetItemsProcessed(state.iterations());
}

// A batch of flights of the shared vehicle, split over `threads` threads; items are RK4 steps.
void batch(benchmark::State& state, const kestrel::bench::BenchCase& c)
{
    const int threads = static_cast<int>(state.range(0));
    const auto s = kestrel::bench::load_case(c);
    const auto start = kestrel::bench::start_state(s);
    constexpr int flights = 8, steps_each = 10000; // long enough that starting a flight is noise
    for (auto _ : state) {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t)
            pool.emplace_back([&, t] {
                for (int f = t; f < flights; f += threads) {
                    kestrel::Simulation sim(s.vehicle, s.environment, s.step);
                    sim.restore(start);
                    for (int i = 0; i < steps_each && sim.step(); ++i) {
                    }
                }
            });
        for (auto& p : pool)
            p.join();
    }
    state.SetItemsProcessed(state.iterations() * flights * steps_each);
}

// kestrel batch's own machinery over the bundled C172 takeoff sweep (12 flights of 20 000 to 27 000 steps,
// loads, outputs and summary included); counters give flights and RK4 steps per second of wall time.
void batch_sweep(benchmark::State& state)
{
    const auto file = kestrel::bench::source_dir() / "scripts/batch/c172_takeoff_sweep.xml";
    kestrel::Registry registry;
    kestrel::register_builtin_components(registry);
    const kestrel::BatchSpec spec = kestrel::read_batch(file);
    const auto out = std::filesystem::temp_directory_path() / "kestrel_bench_batch";
    double flights = 0.0, steps = 0.0;
    for (auto _ : state) {
        kestrel::VehicleCache vehicles(registry, kestrel::keep_vehicles(spec));
        kestrel::check_batch(spec, registry, vehicles, {});
        kestrel::BatchOptions options;
        options.threads = static_cast<unsigned>(state.range(0));
        options.out = out;
        const auto r = kestrel::run_batch(spec, registry, vehicles, options);
        flights += static_cast<double>(r.flights.size());
        steps += static_cast<double>(r.steps);
    }
    std::filesystem::remove_all(out);
    state.counters["flights_per_s"] = benchmark::Counter(flights, benchmark::Counter::kIsRate);
    state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
}

int register_all()
{
    for (const auto& c : cases) {
        if (!std::filesystem::exists(kestrel::bench::source_dir() / c.script))
            continue;
        const std::string n = c.name;
        benchmark::RegisterBenchmark(("steps/" + n).c_str(), steps, c);
        benchmark::RegisterBenchmark(("steps_csv_10hz/" + n).c_str(), steps_with_output, c,
                                     static_cast<int>(std::lround(0.1 / kestrel::bench::load_case(c).step)));
        benchmark::RegisterBenchmark(("steps_csv_every_step/" + n).c_str(), steps_with_output, c, 1);
        benchmark::RegisterBenchmark(("load/" + n).c_str(), load, c)->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("batch/" + n).c_str(), batch, c)->Arg(1)->Arg(2)->UseRealTime()->Unit(
            benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark("csv_value", csv_value);
    if (std::filesystem::exists(kestrel::bench::source_dir() / "scripts/batch/c172_takeoff_sweep.xml"))
        benchmark::RegisterBenchmark("batch_sweep/c172_takeoff", batch_sweep)->Arg(1)->Arg(2)->UseRealTime()->Unit(
            benchmark::kSecond);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    register_all();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
