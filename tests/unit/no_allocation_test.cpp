// Proves that a step allocates nothing: this test executable replaces the global operator new with
// one that counts, and the counts around stepping must not move.
#include "reference_data.h"
#include "test_kit.h"
#include "io/csv_writer.h"
#include "sim/simulation.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <functional>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size)
{
    allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
// Every form is replaced, so that all allocations pair malloc with free (AddressSanitizer checks it).
void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
    allocations.fetch_add(1, std::memory_order_relaxed);
    return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

long allocations_during(const std::function<void()>& work)
{
    const long before = allocations.load();
    work();
    return allocations.load() - before;
}

} // namespace

TEST_CASE("an RK4 step, signal reads and input writes allocate nothing on the heap", "[alloc]")
{
    const auto root = kestrel::test::source_dir();
    for (const char* aircraft : {"aircraft/nasa/sphere.xml", "aircraft/nasa/brick.xml", "aircraft/c172/c172.xml"}) {
        INFO(aircraft);
        auto vehicle = kestrel::load_vehicle(root / aircraft);
        kestrel::Environment env;
        env.wind = kestrel::Wind::profile({0.0, 10000.0}, {kestrel::Vec3(1, 2, 0), kestrel::Vec3(10, -5, 1)});
        kestrel::Simulation sim(vehicle, env, 0.01);
        kestrel::InitialConditions ic;
        ic.position.h = 3000.0;
        ic.rates_bas = kestrel::Vec3(0.1, 0.2, 0.3);
        sim.reset(ic);
        sim.step();
        const auto& core = vehicle->core;
        const long n = allocations_during([&] {
            for (int i = 0; i < 1000; ++i) {
                REQUIRE(sim.step());
                (void)sim.signal(core.roll);
                (void)sim.signal(core.eci[0]);
                (void)sim.signal(core.aero_force[0]);
            }
        });
        CHECK(n == 0);
    }
}

TEST_CASE("writing CSV values and rows allocates nothing on the heap", "[alloc]")
{
    const kestrel::test::TempDir dir("alloc");
    const auto path = dir.path / "values.csv";
    {
        kestrel::CsvWriter w;
        w.open(path, {"a", "b", "c"});
        const long n = allocations_during([&] {
            for (int i = 0; i < 100000; ++i) {
                w.value(i * 0.1);
                w.value(-1.0 / (i + 1));
                w.value(6378137.0 + i);
                w.end_row();
            }
        });
        CHECK(n == 0);
        w.commit();
    }
}
