// A small batch world for the batch tests: a falling ball with drag (its mass matters), a 2 s script
// that drops it, and a function that runs a batch file the way kestrel batch does.
#pragma once

#include "batch/summary.h"
#include "components/registry.h"
#include "script/runner.h"
#include "test_kit.h"

#include <atomic>
#include <stdexcept>
#include <string>

namespace kestrel::test {

inline std::string ball_xml()
{
    return aircraft_xml({.name = "ball",
                         .components = R"(<aerodynamics name="ball" axes="wind">
      <reference_area unit="m2">0.1</reference_area><drag><constant>0.5</constant></drag></aerodynamics>)"});
}

inline std::string drop_script(const std::string& end = "2 s")
{
    return R"(<?xml version="1.0"?>
<script name="drop">
  <aircraft file="ball.xml"/>
  <initial>
    <latitude unit="deg">0</latitude>
    <longitude unit="deg">0</longitude>
    <height unit="m">1000</height>
  </initial>
  <run step="0.01 s" end=")" + end + R"("/>
  <output file="drop.csv" rate="10 Hz">
    <column signal="time" unit="s" header="time"/>
    <column signal="position/height" unit="m" header="h"/>
    <column signal="velocity/down" unit="m/s" header="vd"/>
  </output>
</script>
)";
}

// A folder with ball.xml, drop.xml and batch.xml holding `batch`.
struct BatchWorld {
    TempDir dir{"batch"};
    std::filesystem::path batch;
    explicit BatchWorld(const std::string& batch_text)
    {
        dir.write("ball.xml", ball_xml());
        dir.write("drop.xml", drop_script());
        batch = dir.write("batch.xml", batch_text);
    }
};

// Flies drop.xml alone into the world's ref/ and keeps its output as ref/NAME: a reference a batch
// flight of the same script matches.
inline std::filesystem::path fly_reference(const BatchWorld& w, const std::string& name)
{
    if (!run_scenario(load_scenario(w.dir.path / "drop.xml"), w.dir.path / "ref", nullptr).ok)
        throw std::runtime_error("the reference flight of drop.xml failed");
    const auto path = w.dir.path / "ref" / name;
    std::filesystem::rename(w.dir.path / "ref/drop.csv", path);
    return path;
}

struct BatchRun {
    BatchResult result;
    std::string summary;
    std::size_t vehicle_loads = 0;
};

// Reads, checks and flies `file` into `out` as kestrel batch does (the summary text is returned).
inline BatchRun run_batch_file(const std::filesystem::path& file, const std::filesystem::path& out, unsigned threads,
                               Shard shard = {}, const std::atomic<bool>* interrupt = nullptr)
{
    const Registry registry = builtin_registry();
    const BatchSpec spec = read_batch(file);
    VehicleCache vehicles(registry, keep_vehicles(spec));
    check_batch(spec, registry, vehicles, shard);
    BatchOptions options;
    options.threads = threads;
    options.shard = shard;
    options.out = out;
    options.interrupt = interrupt;
    BatchRun run;
    run.result = kestrel::run_batch(spec, registry, vehicles, options);
    run.summary = summary_header(spec) + summary_rows(spec, run.result);
    run.vehicle_loads = vehicles.loads();
    return run;
}

} // namespace kestrel::test
