// The batch's random numbers: a generator and distributions of our own, so that a dispersion draws the
// same values on every platform, compiler and standard library (std::normal_distribution does not).
// Each draw is a pure function of (seed, flight index, parameter index): a flight's draw does not depend
// on which thread, shard or order flies it. Only IEEE-754 +, -, *, / and sqrt are used (they are correctly
// rounded everywhere); the logarithm is ours; random.cpp is compiled without contraction into FMA.
#pragma once

#include <cstdint>

namespace kestrel {

// xoshiro256** (Blackman and Vigna, 2018), its state filled by SplitMix64 from the three keys.
class Random {
public:
    Random(std::uint64_t seed, std::uint64_t flight, std::uint64_t stream);
    std::uint64_t next();
    // Uniform in the open interval (0, 1), 53 random bits.
    double uniform();
    // Standard normal, by Marsaglia's polar method.
    double normal();

private:
    std::uint64_t s_[4];
};

// ln(x) for finite x > 0, to within about 1 ulp, from IEEE-exact operations only.
double portable_log(double x);

struct Distribution {
    enum class Kind { uniform, normal } kind = Kind::normal;
    double mean = 0.0, deviation = 0.0; // normal
    double min = -1e308, max = 1e308;   // uniform: the interval; normal: the truncation (by rejection)
};

// One draw. A truncated normal redraws until the value lies in [min, max]; readers keep the interval's
// probability at least 1e-3 (distribution_mass), so that takes a few draws.
double draw(const Distribution& d, Random& rng);

// The probability of [min, max] under the untruncated normal (load-time checks only: uses std::erfc).
double distribution_mass(const Distribution& d);

} // namespace kestrel
