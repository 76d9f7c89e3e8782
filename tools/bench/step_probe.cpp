// kestrel_step_probe CASE N: steps a bundled case N times; kestrel_step_probe csv N writes N values
// (rows of 20) to a CSV file in the temporary folder. Run under valgrind --tool=callgrind with N = 0
// and N = 2000; the difference of the instruction counts over 2000 is the cost of one RK4 step or
// one value (instruction counts are steady on a noisy machine, where timings are not).
#include "bench_cases.h"
#include "io/csv_writer.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: kestrel_step_probe sphere|c172|uh60|csv N\n");
        return 2;
    }
    if (std::strcmp(argv[1], "csv") == 0) {
        const auto path = std::filesystem::temp_directory_path() / "kestrel_step_probe.csv";
        kestrel::CsvWriter w;
        w.open(path, std::vector<std::string>(20, "column"));
        const long n = std::atol(argv[2]);
        double v = 1.0 / 3.0;
        for (long i = 0; i < n; ++i) {
            w.value(v);
            v = v * 1.000001 + 0.37; // a different value each time, as a flight's are
            if (i % 20 == 19)
                w.end_row();
        }
        w.commit();
        std::filesystem::remove(path);
        std::printf("csv: %ld values\n", n);
        return 0;
    }
    for (const auto& c : kestrel::bench::cases) {
        if (std::strcmp(c.name, argv[1]) != 0)
            continue;
        const auto s = kestrel::bench::load_case(c);
        kestrel::Simulation sim(s.vehicle, s.environment, s.step);
        sim.restore(kestrel::bench::start_state(s));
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
