#include "io/number_format.h"

#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace kestrel {

namespace number_format_detail {
namespace {
constexpr Pow10 pow10_table[] = {
#include "io/number_format_table.inc"
};
static_assert(sizeof pow10_table / sizeof pow10_table[0] == k_max - k_min + 1);
} // namespace
const Pow10& pow10_entry(int k) { return pow10_table[k - k_min]; }
} // namespace number_format_detail

namespace {

using namespace number_format_detail;
using u64 = std::uint64_t;
__extension__ typedef unsigned __int128 u128;

// The shortest decimal of a double: (10 s + t) 10^e, s < 10^16, t < 10 (the digits of s, then t).
// Sixteen bytes, so it comes back in two registers.
struct Decimal {
    u64 s;
    unsigned t;
    int e;
};

// Jeon's compute_mul_parity (Dragonbox): the parity of the integer part of
// f phi / 2^(128 - beta), and whether it is an integer as judged on the 64 fraction bits below it.
struct Parity {
    bool odd, integer;
};
inline Parity mul_parity(u64 f, const Pow10& phi, int beta)
{
    const u128 low = u128(f) * phi.lo;
    const u64 high = f * phi.hi + u64(low >> 64);
    return {((high >> (64 - beta)) & 1) != 0, ((high << beta) | (u64(low) >> (64 - beta))) == 0};
}

// The interval of 2^52 2^q is shorter below than above (Dragonbox's shorter interval case): its ends from the
// high half of phi alone. The thresholds on q (the left end an integer for q in [2, 3], a tie
// only at q = -77) are Jeon's, for binary64.
inline Decimal shorter_interval(int q)
{
    const int minus_k = floor_log10_three_quarters_pow2(q);
    const int beta = q + floor_log2_pow10(-minus_k);
    const u64 hi = pow10_entry(-minus_k).hi;
    u64 xi = (hi - (hi >> 54)) >> (11 - beta);
    const u64 zi = (hi + (hi >> 53)) >> (11 - beta);
    if (q < 2 || q > 3)
        ++xi;
    const u64 z10 = zi / 10;
    if (z10 * 10 >= xi)
        return {z10, 0, minus_k};
    u64 y = ((hi >> (10 - beta)) + 1) / 2;
    if (q == -77 && (y & 1))
        --y;
    else if (y < xi)
        ++y;
    return {y / 10, unsigned(y % 10), minus_k};
}

// v = c 2^q with the symmetric interval (Dragonbox's normal interval case, kappa = 2); its ends belong to it
// when c is even (ties go to even). z: the right end in units of 10^minus_k, floored; delta: the
// interval's width in those units, at least 100 (10^-minus_k 2^q >= 100). When `common`, the rare
// turns (an end exactly on a multiple of 10^(minus_k + 3), a tie between two multiples of
// 10^(minus_k + 2)) return false instead, for the caller to start again with common = false: the
// common path then keeps nothing across a call.
template <bool common>
inline bool symmetric_interval(u64 c, int q, Decimal& d)
{
    const int minus_k = floor_log10_pow2(q) - 2;
    const Pow10& phi = pow10_entry(-minus_k);
    const int beta = q + floor_log2_pow10(-minus_k);
    const u64 two_c = c << 1;
    const auto delta = unsigned(phi.hi >> (63 - beta));
    const u64 u = (two_c | 1) << beta;
    const u128 zp = u128(u) * phi.hi + u64((u128(u) * phi.lo) >> 64);
    const u64 z = u64(zp >> 64);
    u64 s = z / 1000;
    auto r = unsigned(z - s * 1000);
    // A multiple of 10^(minus_k + 3) in the interval: s (Jeon's "big divisor" step).
    if (r < delta) {
        if (r != 0 || u64(zp) != 0 || (c & 1) == 0) [[likely]] {
            d = {s, 0, minus_k + 2};
            return true;
        }
        if (common)
            return false;
        --s; // z itself, an integer left out (c odd): the multiple below, as Jeon's s-tilde
        r = 1000;
    } else if (r == delta) {
        if (common)
            return false;
        const Parity x = mul_parity(two_c - 1, phi, beta);
        if (x.odd || (x.integer && (c & 1) == 0)) {
            d = {s, 0, minus_k + 2};
            return true;
        }
    }
    // Otherwise the nearest multiple of 10^(minus_k + 2), ties to even ("small divisor" step). With
    // r <= 999, 1 <= t <= 9 before the decrement, since delta >= 100.
    const unsigned dist = r - delta / 2 + 50;
    unsigned t = dist / 100;
    if (dist == t * 100) {
        if (common)
            return false;
        const Parity y = mul_parity(two_c, phi, beta);
        if (y.odd != (((dist ^ 50) & 1) != 0) || (y.integer && (t & 1)))
            --t;
    }
    if (!common) { // after s-tilde (r = 1000) t would reach 10 were delta below 102: kept general
        s += t / 10;
        t %= 10;
    }
    d = {s, t, minus_k + 2};
    return true;
}

// The decimal of any finite v = c 2^q > 0, the rare turns included.
Decimal to_decimal_rare(u64 c, int q)
{
    if (c == u64(1) << 52 && q > -1074)
        return shorter_interval(q);
    Decimal d;
    symmetric_interval<false>(c, q, d);
    return d;
}

constexpr char digit_pairs[] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
                               "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
                               "8081828384858687888990919293949596979899";

// The 8 digits of x < 10^8 (leading zeros included) as text in one word, the first in the lowest
// byte: split into 4-digit, then 2-digit, then 1-digit lanes, each lane divided by a multiply and a
// shift that is exact for its range (products stay inside their lanes).
[[maybe_unused]] inline u64 eight_digits(std::uint32_t x)
{
    const std::uint32_t hi = x / 10000;
    u64 v = hi | (u64(x - hi * 10000) << 32);
    u64 t = ((v * 10486) >> 20) & 0x0000007f0000007full; // x / 100 for x < 10^4
    v = t | ((v - t * 100) << 16);
    t = ((v * 103) >> 10) & 0x000f000f000f000full; // x / 10 for x < 100
    v = t | ((v - t * 10) << 8);
    return v | 0x3030303030303030ull;
}

#if defined(__SSE2__)
// A constant the optimizer cannot see: GCC would turn each pmullw by 10 or 100 into three to five
// shifts and adds.
inline __m128i opaque(__m128i x)
{
    asm("" : "+x"(x));
    return x;
}
#endif

// The 16 digits of s < 10^16 (leading zeros included) at out; returns which are not '0' (bit i for out[i]).
inline unsigned write_16_digits(char* out, u64 s)
{
    const auto hi = std::uint32_t(s / 100000000), lo = std::uint32_t(s - u64(hi) * 100000000);
#if defined(__SSE2__)
    // eight_digits on both halves at once, in 64-, 32- and 16-bit lanes.
    __m128i v = _mm_set_epi64x(lo, hi);
    const __m128i q4 = _mm_srli_epi64(_mm_mul_epu32(v, _mm_set1_epi64x(109951163)), 40); // x / 10^4 for x < 10^8
    v = _mm_or_si128(q4, _mm_slli_epi64(_mm_sub_epi64(v, _mm_mul_epu32(q4, _mm_set1_epi64x(10000))), 32));
    const __m128i q2 = _mm_srli_epi16(_mm_mulhi_epu16(v, _mm_set1_epi16(5243)), 3); // x / 100 for x < 10^4
    v = _mm_or_si128(q2, _mm_slli_epi32(_mm_sub_epi16(v, _mm_mullo_epi16(q2, opaque(_mm_set1_epi16(100)))), 16));
    const __m128i q1 = _mm_mulhi_epu16(v, _mm_set1_epi16(6554)); // x / 10 for x < 100
    v = _mm_or_si128(q1, _mm_slli_epi16(_mm_sub_epi16(v, _mm_mullo_epi16(q1, opaque(_mm_set1_epi16(10)))), 8));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_add_epi8(v, _mm_set1_epi8('0')));
    return ~unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128()))) & 0xffff;
#else
    static_assert(std::endian::native == std::endian::little, "eight_digits puts the first digit in the lowest byte");
    const u64 a = eight_digits(hi), b = eight_digits(lo);
    std::memcpy(out, &a, 8);
    std::memcpy(out + 8, &b, 8);
    unsigned nonzero = 0;
    for (int i = 0; i < 16; ++i)
        nonzero |= unsigned(out[i] != '0') << i;
    return nonzero;
#endif
}

// Fixed text of an integer above 2^53 shows its exact value (below 10^23 here), as std::to_chars does.
[[gnu::noinline]] char* write_exact_integer(char* out, u64 bits)
{
    u128 x = u128((bits & ((u64(1) << 52) - 1)) | (u64(1) << 52)) << ((int(bits >> 52) & 0x7ff) - 1075);
    char tmp[40];
    char* p = tmp + sizeof tmp;
    do {
        *--p = char('0' + unsigned(x % 10));
        x /= 10;
    } while (x);
    const auto n = std::size_t(tmp + sizeof tmp - p);
    std::memcpy(out, p, n);
    return out + n;
}

[[gnu::noinline]] char* write_special(char* out, std::uint64_t bits)
{
    const char* text = bits << 12 ? "nan" : (bits >> 63 ? "-inf" : "inf");
    const auto n = std::strlen(text);
    std::memcpy(out, text, n);
    return out + n;
}

// The text of |v| (bits), v != 0 reading as dec. The digits go to a scratch block, then in fixed-size
// copies around the point: no loops, and the bytes copied past the text land in the room the caller
// leaves (format_double_room). The block's leading and trailing zeros give the length and drop the
// zeros that the shortest text does without: n digits from the first, the point p digits from it.
inline char* write_decimal(char* out, Decimal dec, u64 bits)
{
    char block[33];
    const unsigned nonzero = write_16_digits(block, dec.s) | unsigned(dec.t != 0) << 16;
    std::memset(block + 16, 0, 17);
    block[16] = char('0' + dec.t);
    // nonzero != 0 as v != 0, so the builtins are defined (std::countr_zero would test for 0). Indices
    // as long: no sign extensions in the addressing.
    const long first = __builtin_ctz(nonzero), last = 31 - __builtin_clz(nonzero), e = dec.e;
    const char* digits = block + first;
    const long n = last - first + 1;
    const long k = e + 16 - last; // the exponent of the last digit
    const long p = e + 17 - first; // n + k
    // Fixed notation unless scientific is strictly shorter, as std::to_chars chooses: the point inside
    // the digits is always shortest; trailing zeros (k >= 0) or leading ones (p <= 0) cost one a digit,
    // against the 4 or 5 characters of "e+XX" and the point of a scientific with n > 1.
    if (static_cast<unsigned long>(p - 1) < static_cast<unsigned long>(n - 1)) [[likely]] {
        std::memcpy(out, digits, 16);
        out[p] = '.';
        std::memcpy(out + p + 1, block + e + 17, 16); // digits + p
        return out + n + 1;
    }
    if (k >= 0 && k <= 4 + (n > 1)) {
        if ((int(bits >> 52) & 0x7ff) > 1075) // v = c 2^q with q > 0: at least 2^53
            return write_exact_integer(out, bits);
        std::memcpy(out, digits, 17);
        std::memcpy(out + n, "00000000", 8);
        return out + p;
    }
    if (p <= 0 && -p <= 2 + (n > 1)) {
        std::memcpy(out, "0.000000", 8);
        std::memcpy(out + 2 - p, digits, 17);
        return out + 2 - p + n;
    }
    out[0] = digits[0];
    out[1] = '.';
    std::memcpy(out + 2, digits + 1, 16);
    out += n > 1 ? n + 1 : 1;
    const long x = p - 1;
    *out++ = 'e';
    *out++ = x < 0 ? '-' : '+';
    const auto a = unsigned(x < 0 ? -x : x);
    if (a >= 100) {
        *out++ = char('0' + a / 100);
        std::memcpy(out, digit_pairs + 2 * (a % 100), 2);
    } else {
        std::memcpy(out, digit_pairs + 2 * a, 2);
    }
    return out + 2;
}

// Zero, subnormals, the powers of two of the normal binades, the infinities and NaN, and the rare
// turns of symmetric_interval: any double, all the way.
[[gnu::noinline]] char* format_rare(char* out, u64 bits)
{
    const u64 fraction = bits & ((u64(1) << 52) - 1);
    const int biased = int(bits >> 52) & 0x7ff;
    if (biased == 0x7ff)
        return write_special(out, bits);
    if (bits >> 63)
        *out++ = '-';
    if ((bits << 1) == 0) {
        *out++ = '0';
        return out;
    }
    // Below the least normal binade the gap to the next double down is the same as up.
    const u64 c = biased ? fraction | (u64(1) << 52) : fraction;
    const int q = (biased ? biased : 1) - 1075;
    return write_decimal(out, to_decimal_rare(c, q), bits);
}

} // namespace

char* format_double(char* out, double v)
{
    const auto bits = std::bit_cast<u64>(v);
    const u64 fraction = bits & ((u64(1) << 52) - 1);
    const auto biased = unsigned(bits >> 52) & 0x7ff;
    if (biased - 1 >= 0x7fe || fraction == 0) [[unlikely]]
        return format_rare(out, bits);
    // v = c 2^q, a normal double whose neighbours are equally far.
    const u64 c = fraction | (u64(1) << 52);
    const int q = int(biased) - 1075;
    Decimal dec;
    if (!symmetric_interval<true>(c, q, dec)) [[unlikely]]
        return format_rare(out, bits);
    if (bits >> 63)
        *out++ = '-';
    return write_decimal(out, dec, bits);
}

std::string format_double(double v)
{
    char buf[format_double_room];
    return std::string(buf, format_double(buf, v));
}

} // namespace kestrel
