#include "batch/random.h"

#include <cmath>
#include <stdexcept>

namespace kestrel {
namespace {

std::uint64_t splitmix(std::uint64_t& x)
{
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

} // namespace

Random::Random(std::uint64_t seed, std::uint64_t flight, std::uint64_t stream)
{
    // Each key passes through SplitMix64 in turn, so nearby keys give unrelated states.
    std::uint64_t x = seed;
    x = splitmix(x) ^ flight;
    x = splitmix(x) ^ stream;
    for (auto& s : s_)
        s = splitmix(x);
}

std::uint64_t Random::next()
{
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}

double Random::uniform()
{
    // (k + 0.5) / 2^53 for k in [0, 2^53): never 0 nor 1.
    return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53;
}

double Random::normal()
{
    for (;;) {
        const double u = 2.0 * uniform() - 1.0;
        const double v = 2.0 * uniform() - 1.0;
        const double s = u * u + v * v;
        if (s < 1.0 && s > 0.0)
            return u * std::sqrt(-2.0 * portable_log(s) / s);
    }
}

double portable_log(double x)
{
    // x = m 2^e with m in [sqrt(1/2), sqrt(2)) (frexp and the doubling are exact), then
    // ln m = 2 atanh(t), t = (m - 1)/(m + 1), |t| < 0.172: the odd series to t^25 is below 1e-19.
    int e = 0;
    double m = std::frexp(x, &e);
    if (m < 0.70710678118654752440) {
        m *= 2.0;
        --e;
    }
    const double t = (m - 1.0) / (m + 1.0);
    const double t2 = t * t;
    double series = 1.0 / 25.0;
    for (int k = 23; k >= 1; k -= 2)
        series = 1.0 / k + t2 * series;
    // ln 2 split so that e * ln2_hi is exact for |e| < 2^11.
    constexpr double ln2_hi = 6.93147180369123816490e-01;
    constexpr double ln2_lo = 1.90821492927058770002e-10;
    const double de = static_cast<double>(e);
    return de * ln2_hi + (2.0 * t * series + de * ln2_lo);
}

double draw(const Distribution& d, Random& rng)
{
    if (d.kind == Distribution::Kind::uniform)
        return d.min + (d.max - d.min) * rng.uniform();
    // At a mass of at least 1e-3 a million tries all miss with probability below e^-1000.
    for (int i = 0; i < 1000000; ++i) {
        const double v = d.mean + d.deviation * rng.normal();
        if (v >= d.min && v <= d.max)
            return v;
    }
    throw std::runtime_error("a truncated normal found no value in its interval in a million draws");
}

double distribution_mass(const Distribution& d)
{
    if (d.kind == Distribution::Kind::uniform)
        return 1.0;
    if (d.deviation == 0.0)
        return d.mean >= d.min && d.mean <= d.max ? 1.0 : 0.0;
    const double a = (d.min - d.mean) / (d.deviation * std::sqrt(2.0));
    const double b = (d.max - d.mean) / (d.deviation * std::sqrt(2.0));
    return 0.5 * (std::erfc(a) - std::erfc(b));
}

} // namespace kestrel
