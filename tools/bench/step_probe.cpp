// kestrel_step_probe CASE N: steps a bundled case N times. Run under valgrind --tool=callgrind with
// N = 0 and N = 10000; the difference of the instruction counts over 10000 is the cost of one RK4 step
// (instruction counts are steady on a noisy machine, where timings are not).
#include "bench_cases.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: kestrel_step_probe sphere|c172 STEPS\n");
        return 2;
    }
    for (const auto& c : kestrel::bench::cases) {
        if (std::strcmp(c.name, argv[1]) != 0)
            continue;
        const auto s = kestrel::bench::load_case(c);
        kestrel::Simulation sim(s.vehicle, s.environment, s.step);
        sim.reset(s.initial, s.start_time);
        const long n = std::atol(argv[2]);
        for (long i = 0; i < n; ++i)
            if (!sim.step())
                return 1;
        std::printf("%s: %ld steps, height %.3f m\n", c.name, n, sim.signal(s.vehicle->core.height));
        return 0;
    }
    std::fprintf(stderr, "unknown case '%s'\n", argv[1]);
    return 2;
}
