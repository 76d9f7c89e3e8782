// Shortest round-trip text of a double, without locale, allocation or shared mutable state: the
// fewest significant digits that read back (strtod, std::from_chars) to the same bits, the closest
// to the value among those (ties to even), as std::to_chars(first, last, v) writes, text for text.
// The digits come from Dragonbox (J. Jeon, "Dragonbox: A New Floating-Point Binary-to-Decimal
// Conversion Algorithm", 2020), which is proven to give the shortest correctly rounded decimal with
// one 64x128-bit product in the common case; it costs well under half of libstdc++'s.
#pragma once

#include <string>

namespace kestrel {

// The most characters of format_double's text: sign, 17 digits, point and "e-308".
inline constexpr int format_double_max_chars = 24;
// The bytes format_double may write at `out`: past its text it leaves scratch (fixed-size copies).
inline constexpr int format_double_room = 36;

// Writes v at `out` (format_double_room bytes must be writable) and returns the end (no terminating NUL). Fixed notation unless scientific
// ("1e+05", "-2.5e-07": 'e', a sign, at least two exponent digits) is strictly shorter, as
// std::to_chars chooses; fixed text of an integer above 2^53 shows its exact digits, as std::to_chars
// does. -0.0 is "-0"; NaN is "nan" and the infinities "inf" and "-inf".
char* format_double(char* out, double v);

// The same text as a string (for messages and files written once, not per value: it allocates).
std::string format_double(double v);

namespace number_format_detail {
// Exposed for the tests, which check them against exact arithmetic over the ranges used.
constexpr int k_min = -292, k_max = 326; // the decimal exponents of the powers table
struct Pow10 {
    unsigned long long hi, lo; // phi = hi * 2^64 + lo = ceil(10^k * 2^(127 - E)), E = floor(log2 10^k)
};
const Pow10& pow10_entry(int k);
// floor(q log10 2), floor(log10(3/4 * 2^q)) and floor(e log2 10), by fixed-point multiplication.
constexpr int floor_log10_pow2(int q) { return (q * 315653) >> 20; }
constexpr int floor_log10_three_quarters_pow2(int q) { return (q * 315653 - 131237) >> 20; }
constexpr int floor_log2_pow10(int e) { return (e * 1741647) >> 19; }
} // namespace number_format_detail

} // namespace kestrel
