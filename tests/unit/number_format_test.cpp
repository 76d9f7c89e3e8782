// format_double (engine/io/number_format.h): round trip on millions of doubles, the same text as
// std::to_chars (shortest) byte for byte, the exact spellings, the rare turns of Dragonbox, and the
// powers of ten rechecked with big integers.
#include "io/number_format.h"

#include <catch2/catch.hpp>

#include <bit>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using kestrel::format_double;
namespace nf = kestrel::number_format_detail;

namespace {

std::string text_of(double v)
{
    char buf[64];
    return std::string(buf, format_double(buf, v));
}

struct Tally {
    long count = 0, failed_round_trips = 0, longer = 0, too_long = 0, same = 0;
};

// Round trip, and against std::to_chars: never more than one character longer, usually the same text.
void check(double v, Tally& t)
{
    char buf[64], ref[64];
    std::memset(buf, '#', sizeof buf);
    char* end = format_double(buf, v);
    const auto n = end - buf;
    const auto r = std::to_chars(ref, ref + sizeof ref, v);
    const auto rn = r.ptr - ref;
    double back = 0;
    const auto fr = std::from_chars(buf, end, back);
    ++t.count;
    if (fr.ec != std::errc() || fr.ptr != end || std::bit_cast<std::uint64_t>(back) != std::bit_cast<std::uint64_t>(v)) {
        if (t.failed_round_trips++ < 5)
            UNSCOPED_INFO("no round trip: " << std::string(buf, end) << " for " << std::string(ref, r.ptr));
    }
    if (n > rn + 1 || n > kestrel::format_double_max_chars)
        ++t.too_long;
    if (n > rn)
        ++t.longer;
    if (n == rn && std::memcmp(buf, ref, std::size_t(n)) == 0)
        ++t.same;
    else if (t.count - t.same <= 5)
        UNSCOPED_INFO("differs from std::to_chars: " << std::string(buf, end) << " vs " << std::string(ref, r.ptr));
    for (int i = kestrel::format_double_room; i < int(sizeof buf); ++i)
        if (buf[i] != '#')
            ++t.too_long;
}

// Little-endian base-2^32 natural numbers: just enough to check the table exactly.
using Big = std::vector<std::uint32_t>;

void trim(Big& a)
{
    while (!a.empty() && a.back() == 0)
        a.pop_back();
}
__extension__ typedef unsigned __int128 u128;
Big big_of(u128 g)
{
    Big a(4, 0);
    for (int i = 0; i < 4; ++i)
        a[std::size_t(i)] = std::uint32_t(g >> (32 * i));
    trim(a);
    return a;
}
Big mul(const Big& a, const Big& b)
{
    Big r(a.size() + b.size() + 1, 0);
    for (std::size_t i = 0; i < a.size(); ++i) {
        std::uint64_t carry = 0;
        for (std::size_t j = 0; j < b.size(); ++j) {
            const std::uint64_t cur = std::uint64_t(a[i]) * b[j] + r[i + j] + carry;
            r[i + j] = std::uint32_t(cur);
            carry = cur >> 32;
        }
        for (std::size_t j = i + b.size(); carry; ++j) {
            const std::uint64_t cur = std::uint64_t(r[j]) + carry;
            r[j] = std::uint32_t(cur);
            carry = cur >> 32;
        }
    }
    trim(r);
    return r;
}
Big pow_big(std::uint32_t base, int n)
{
    Big r{1};
    for (int i = 0; i < n; ++i)
        r = mul(r, Big{base});
    return r;
}
Big pow2(int n)
{
    Big r(std::size_t(n / 32 + 1), 0);
    r.back() = std::uint32_t(1) << (n % 32);
    return r;
}
int compare(const Big& a, const Big& b) // both trimmed
{
    if (a.size() != b.size())
        return a.size() < b.size() ? -1 : 1;
    for (std::size_t i = a.size(); i-- > 0;)
        if (a[i] != b[i])
            return a[i] < b[i] ? -1 : 1;
    return 0;
}

} // namespace

TEST_CASE("format_double writes the expected text for simple and special values", "[csv]")
{
    CHECK(text_of(0.0) == "0");
    CHECK(text_of(-0.0) == "-0");
    CHECK(text_of(1.0) == "1");
    CHECK(text_of(-1.0) == "-1");
    CHECK(text_of(0.1) == "0.1");
    CHECK(text_of(0.1 + 0.2) == "0.30000000000000004");
    CHECK(text_of(123.456) == "123.456");
    CHECK(text_of(1.0 / 3.0) == "0.3333333333333333");
    CHECK(text_of(100.0) == "100");
    CHECK(text_of(10000.0) == "10000");
    CHECK(text_of(1e5) == "1e+05");
    CHECK(text_of(1e-5) == "1e-05");
    CHECK(text_of(1e-4) == "1e-04");
    CHECK(text_of(0.0001234) == "0.0001234");
    CHECK(text_of(1e100) == "1e+100");
    CHECK(text_of(-2.5e20) == "-2.5e+20");
    CHECK(text_of(1.2345e-7) == "1.2345e-07");
    CHECK(text_of(123456789012345680000.0) == "123456789012345683968"); // exact digits, as std::to_chars
    CHECK(text_of(9007199254740993.0) == "9007199254740992");
    CHECK(text_of(9007199254740992.0) == "9007199254740992"); // 2^53 and 2^54
    CHECK(text_of(18014398509481984.0) == "18014398509481984");
    CHECK(text_of(123456.0) == "123456");
    CHECK(text_of(1e15) == "1e+15");
    CHECK(text_of(1.5e16) == "1.5e+16");
    CHECK(text_of(1e21) == "1e+21");
    CHECK(text_of(1e23) == "1e+23");
    CHECK(text_of(0.001) == "0.001");
    CHECK(text_of(std::ldexp(1.0, -25)) == "2.9802322387695312e-08"); // 2^52 2^-77: a tie, to even
    CHECK(text_of(std::ldexp(1.0, 1023)) == "8.98846567431158e+307");
    CHECK(text_of(5e-324) == "5e-324");
    CHECK(text_of(1.5e-323) == "1.5e-323");
    CHECK(text_of(2.225073858507201e-308) == "2.225073858507201e-308"); // the largest subnormal
    CHECK(text_of(-DBL_MAX) == "-1.7976931348623157e+308");
    CHECK(text_of(DBL_MIN) == "2.2250738585072014e-308");
    CHECK(text_of(std::nan("")) == "nan");
    CHECK(text_of(-std::nan("")) == "nan");
    CHECK(text_of(HUGE_VAL) == "inf");
    CHECK(text_of(-HUGE_VAL) == "-inf");
}

TEST_CASE("format_double reads back bit for bit and matches std::to_chars on millions of doubles", "[csv]")
{
    Tally t;
    std::mt19937_64 rng(20240611);
    const auto from_bits = [](std::uint64_t b) { return std::bit_cast<double>(b); };
    for (int i = 0; i < 3000000; ++i) { // any bits, NaNs excluded
        const double v = from_bits(rng());
        if (!std::isnan(v))
            check(v, t);
    }
    for (int i = 0; i < 2000000; ++i) // a random significand in every binade, subnormals included
        check(from_bits((rng() & 0x800fffffffffffffull) | (rng() % 2047) << 52), t);
    for (int i = 0; i < 300000; ++i) // integers of every size
        check(double(std::int64_t(rng()) >> (rng() % 64)), t);
    for (int i = 0; i < 300000; ++i) { // the 17-digit flight-signal kind, and short decimals
        check(std::ldexp(double(rng() >> 11), -52) * 1000.0, t);
        check(double(std::int64_t(rng() % 2000001) - 1000000) / 1000.0, t);
    }
    for (int e = -1074; e <= 1023; ++e) { // powers of two, their neighbours, and every binade's ends
        const double p = std::ldexp(1.0, e);
        check(p, t);
        check(std::nextafter(p, 0.0), t);
        check(std::nextafter(p, HUGE_VAL), t);
    }
    for (int e = -323; e <= 308; ++e) { // powers of ten and their neighbours
        const double p = std::strtod(("1e" + std::to_string(e)).c_str(), nullptr);
        check(p, t);
        check(std::nextafter(p, 0.0), t);
        check(std::nextafter(p, HUGE_VAL), t);
    }
    double hi = DBL_MAX, lo = DBL_MIN, sub = DBL_MIN;
    for (int i = 0; i < 5000; ++i) { // near the largest, the least normal, the subnormals' top and bottom
        check(hi, t);
        check(lo, t);
        check(sub, t);
        check(from_bits(std::uint64_t(i + 1)), t);
        hi = std::nextafter(hi, 0.0);
        lo = std::nextafter(lo, HUGE_VAL);
        sub = std::nextafter(sub, 0.0);
    }
    for (int i = 0; i < 200000; ++i) { // decimal ties: x.25 and x.75 where the ulp is 1/4, x.5 at 1/2
        const auto n = double(rng() >> 14 | (std::uint64_t(1) << 49));
        check(n + 0.25, t);
        check(n + 0.75, t);
        check(double(rng() >> 12 | (std::uint64_t(1) << 51)) + 0.5, t);
    }
    std::printf("format_double: %ld values, %ld round-trip failures, %ld longer than std::to_chars, %ld not its text\n",
                t.count, t.failed_round_trips, t.longer, t.count - t.same);
    CHECK(t.count > 5000000);
    CHECK(t.failed_round_trips == 0);
    CHECK(t.too_long == 0);
    CHECK(t.same == t.count);
}

TEST_CASE("format_double matches std::to_chars on the rare turns of Dragonbox and at the edges", "[csv]")
{
    Tally t;
    std::mt19937_64 rng(977);
    const auto from_bits = [](std::uint64_t b) { return std::bit_cast<double>(b); };
    for (int i = 0; i < 1000000; ++i) { // more random doubles, another seed
        const double v = from_bits(rng());
        if (!std::isnan(v))
            check(v, t);
    }
    for (std::uint64_t e = 1; e < 2047; ++e) // every power of two (the shorter interval) and 4 ulps around
        for (int d = -4; d <= 4; ++d)
            check(from_bits((e << 52) + std::uint64_t(std::int64_t(d))), t);
    for (int i = 0; i < 200000; ++i) { // integers near 2^53, 2^54 and 2^55: c odd, z an integer ending in 000
        check(9007199254740992.0 + double(i - 100000), t);
        check(18014398509481984.0 + 2.0 * double(i - 100000), t);
        check(36028797018963968.0 + 4.0 * double(i), t);
    }
    for (int i = 1; i <= 300000; ++i) { // small integers and short decimals: ends on multiples, ties
        check(double(i), t);
        check(double(i) / 100.0, t);
        check(double(i) * 1e-7, t);
        check(double(i) * 1e17, t);
    }
    for (std::uint64_t i = 1; i <= 100000; ++i) { // the lowest and the highest subnormals, and random ones
        check(from_bits(i), t);
        check(from_bits((std::uint64_t(1) << 52) - i), t);
        check(from_bits(rng() >> 12), t);
    }
    for (int j = -30; j <= 30; ++j) // where fixed gives way to scientific, both sides
        for (const double m : {1.0, 1.5, 9.5, 12.0, 12.5, 123.0, 1234.5, 98765.0, 123456789.0, 1.2345678901234567})
            for (const double v : {std::pow(10.0, double(j)) * m, -std::pow(10.0, double(j)) * m}) {
                check(v, t);
                check(std::nextafter(v, 0.0), t);
                check(std::nextafter(v, HUGE_VAL), t);
            }
    CHECK(t.count > 3000000);
    CHECK(t.failed_round_trips == 0);
    CHECK(t.too_long == 0);
    CHECK(t.same == t.count);
}

TEST_CASE("format_double's powers of ten are exact, by big-integer arithmetic", "[csv]")
{
    // Entry k: phi = ceil(10^k 2^(127 - E)), E = floor(log2 10^k), so 2^127 <= phi < 2^128. Checked
    // without division as (phi - 1) D < N <= phi D, with 10^k 2^(127 - E) = N / D in integers.
    for (int k = nf::k_min; k <= nf::k_max; ++k) {
        const auto& entry = nf::pow10_entry(k);
        const int e = nf::floor_log2_pow10(k);
        Big n, d;
        if (k >= 0) {
            n = mul(pow_big(10, k), 127 - e >= 0 ? pow2(127 - e) : Big{1});
            d = 127 - e >= 0 ? Big{1} : pow2(e - 127);
        } else {
            n = pow2(127 - e);
            d = pow_big(10, -k);
        }
        // E really is floor(log2 10^k): 2^E <= 10^k < 2^(E+1), i.e. 2^127 D <= N < 2^128 D.
        INFO("k = " << k);
        REQUIRE(compare(mul(pow2(127), d), n) <= 0);
        REQUIRE(compare(n, mul(pow2(128), d)) < 0);
        const u128 phi = u128(entry.hi) << 64 | entry.lo;
        REQUIRE(entry.hi >> 63 == 1);
        REQUIRE(compare(mul(big_of(phi - 1), d), n) < 0);
        REQUIRE(compare(n, mul(big_of(phi), d)) <= 0);
    }
}

TEST_CASE("format_double's fixed-point logarithms are exact over the exponents they serve", "[csv]")
{
    for (int q = -1074; q <= 971; ++q) {
        INFO("q = " << q);
        REQUIRE(nf::floor_log10_pow2(q) == int(std::floor(q * std::log10(2.0L))));
        REQUIRE(nf::floor_log10_three_quarters_pow2(q) == int(std::floor(q * std::log10(2.0L) + std::log10(0.75L))));
    }
    for (int e = nf::k_min; e <= nf::k_max; ++e) {
        INFO("e = " << e);
        REQUIRE(nf::floor_log2_pow10(e) == int(std::floor(e * std::log2(10.0L))));
    }
    // The table holds every power asked for: 10^(2 - floor(q log10 2)) for the symmetric intervals of
    // the normal and subnormal doubles, 10^-floor(log10(3/4 2^q)) for the shorter ones.
    for (int q = -1074; q <= 971; ++q) {
        INFO("q = " << q);
        REQUIRE(2 - nf::floor_log10_pow2(q) >= nf::k_min);
        REQUIRE(2 - nf::floor_log10_pow2(q) <= nf::k_max);
        REQUIRE(-nf::floor_log10_three_quarters_pow2(q) >= nf::k_min);
        REQUIRE(-nf::floor_log10_three_quarters_pow2(q) <= nf::k_max);
    }
}
