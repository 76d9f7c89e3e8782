// Counter-based Gaussian noise: sample k of a stream is a pure function of (seed, k), so a run is
// bit-identical for a given seed and resumes exactly from a saved counter. No global generator.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace kestrel {

// Output number `index` (from 1) of the splitmix64 generator seeded with `seed` (Steele, Lea and Flood).
constexpr std::uint64_t splitmix64(std::uint64_t seed, std::uint64_t index)
{
    std::uint64_t z = seed + index * 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Standard normal sample k of the stream `seed`: Box–Muller on outputs 2k+1 and 2k+2.
inline double gaussian_sample(std::uint64_t seed, std::uint64_t k)
{
    constexpr double scale = 1.0 / 9007199254740992.0; // 2^-53
    const double u1 = static_cast<double>((splitmix64(seed, 2 * k + 1) >> 11) + 1) * scale; // (0, 1]
    const double u2 = static_cast<double>(splitmix64(seed, 2 * k + 2) >> 11) * scale;       // [0, 1)
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// FNV-1a of a name: a default seed that differs between components and never between runs.
constexpr std::uint64_t name_seed(std::string_view name)
{
    std::uint64_t h = 0xCBF29CE484222325ull;
    for (char c : name) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001B3ull;
    }
    return h;
}

} // namespace kestrel
