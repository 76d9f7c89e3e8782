// One loaded vehicle, many simulations on many threads: each must give bit for bit what it gives alone.
#include "reference_data.h"
#include "script/scenario.h"
#include "sim/simulation.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <thread>
#include <vector>

using namespace kestrel;

namespace {

// Flies case `k` of `scenario` (started k metres higher, so that each thread's case differs) for the
// whole run and returns the final state and signals. No Catch2 macros here: they are not thread-safe.
std::vector<double> fly(const Scenario& scenario, int k)
{
    Simulation sim(scenario.vehicle, scenario.environment, scenario.step);
    InitialConditions ic = scenario.initial;
    ic.position.h += k;
    sim.reset(ic, scenario.start_time);
    for (std::uint64_t i = 0; i < scenario.step_count; ++i)
        if (!sim.step())
            return {};
    std::vector<double> out = sim.state();
    for (SignalId id = 0; id < scenario.vehicle->signals.size(); ++id)
        out.push_back(sim.signal(id));
    return out;
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace

TEST_CASE("eight simulations sharing one vehicle on threads match the same runs alone, bit for bit", "[threads]")
{
    const auto root = kestrel::test::source_dir();
    for (const char* script : {"scripts/nasa/atmos_03.xml", "scripts/nasa/atmos_06.xml", "scripts/c172/cruise.xml"}) {
        INFO(script);
        const Scenario scenario = load_scenario(root / script);
        constexpr int n = 8;
        std::vector<std::vector<double>> alone(n), together(n);
        for (int i = 0; i < n; ++i)
            alone[i] = fly(scenario, i);
        std::vector<std::thread> threads;
        for (int i = 0; i < n; ++i)
            threads.emplace_back([&, i] { together[i] = fly(scenario, i); });
        for (auto& t : threads)
            t.join();
        for (int i = 0; i < n; ++i) {
            REQUIRE_FALSE(alone[i].empty());
            CHECK(bit_identical(alone[i], together[i]));
        }
        CHECK_FALSE(bit_identical(alone[0], alone[1])); // the cases do differ
    }
}
