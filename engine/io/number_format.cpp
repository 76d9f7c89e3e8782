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

// Round to odd of g * cp / 2^127 (Giulietti section 9): the integer part, its lowest bit set when a
// fraction remains, judged on the top 63 fraction bits only. g exceeds 10^-k slightly, and dropping
// the low bits is what makes an exact integer quotient come out even (the paper proves it does).
inline u64 rop(const Pow10& g, u64 cp)
{
    const auto x1 = u64((u128(g.lo) * cp) >> 64);
    const u128 y = u128(g.hi) * cp;
    const u64 z = (u64(y) >> 1) + x1;
    const u64 integer = u64(y >> 64) + (z >> 63);
    return integer | u64((z << 1) != 0);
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

// The 17 digits of d < 10^17 (leading zeros included) at out; returns which are not '0' (bit i for out[i]).
inline unsigned write_17_digits(char* out, u64 d)
{
    const auto top = std::uint32_t(d / 10000000000000000);
    d -= top * u64(10000000000000000);
    const auto hi = std::uint32_t(d / 100000000), lo = std::uint32_t(d - u64(hi) * 100000000);
    out[0] = char('0' + top);
#if defined(__SSE2__)
    // eight_digits on both halves at once, in 64-, 32- and 16-bit lanes.
    __m128i v = _mm_set_epi64x(lo, hi);
    const __m128i q4 = _mm_srli_epi64(_mm_mul_epu32(v, _mm_set1_epi64x(109951163)), 40); // x / 10^4 for x < 10^8
    v = _mm_or_si128(q4, _mm_slli_epi64(_mm_sub_epi64(v, _mm_mul_epu32(q4, _mm_set1_epi64x(10000))), 32));
    const __m128i q2 = _mm_srli_epi16(_mm_mulhi_epu16(v, _mm_set1_epi16(5243)), 3); // x / 100 for x < 10^4
    v = _mm_or_si128(q2, _mm_slli_epi32(_mm_sub_epi16(v, _mm_mullo_epi16(q2, _mm_set1_epi16(100))), 16));
    const __m128i q1 = _mm_mulhi_epu16(v, _mm_set1_epi16(6554)); // x / 10 for x < 100
    v = _mm_or_si128(q1, _mm_slli_epi16(_mm_sub_epi16(v, _mm_mullo_epi16(q1, _mm_set1_epi16(10))), 8));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 1), _mm_add_epi8(v, _mm_set1_epi8('0')));
    const auto zeros = unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128())));
    return (~zeros & 0xffff) << 1 | (top != 0);
#else
    static_assert(std::endian::native == std::endian::little, "eight_digits puts the first digit in the lowest byte");
    const u64 a = eight_digits(hi), b = eight_digits(lo);
    std::memcpy(out + 1, &a, 8);
    std::memcpy(out + 9, &b, 8);
    unsigned nonzero = top != 0;
    for (int i = 1; i < 17; ++i)
        nonzero |= unsigned(out[i] != '0') << i;
    return nonzero;
#endif
}

// Fixed text of an integer above 2^53 shows its exact value (below 10^23 here), as std::to_chars does.
[[gnu::noinline]] char* write_exact_integer(char* out, u128 x)
{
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

} // namespace

char* format_double(char* out, double v)
{
    const auto bits = std::bit_cast<u64>(v);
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

    // v = c 2^q; the doubles that read back as v are those of [c - 1/2, c + 1/2] 2^q (the lower
    // half-gap is 1/4 at a power of two), ends included when c is even (ties go to even).
    const u64 c = biased ? fraction | (u64(1) << 52) : fraction;
    const int q = (biased ? biased : 1) - 1075;
    const u64 open = c & 1;
    const u64 cb = c << 2, cbr = cb + 2;
    u64 cbl = cb - 2;
    int k = floor_log10_pow2(q);
    if (fraction == 0 && biased > 1) [[unlikely]] {
        cbl = cb - 1;
        k = floor_log10_three_quarters_pow2(q);
    }
    // 10^k is at most the interval's width, so it holds s 10^k or (s + 1) 10^k, and at most one
    // multiple of 10^(k+1). vb, vbl, vbr: 4 v, 4 vl, 4 vr in units of 10^k, rounded to odd.
    const int h = q + floor_log2_pow10(-k) + 2;
    const Pow10& g = pow10_entry(k);
    const u64 vb = rop(g, cb << h), vbl = rop(g, cbl << h), vbr = rop(g, cbr << h);
    const u64 s = vb >> 2;
    u64 d;
    const u64 sp10 = s / 10 * 10, tp10 = sp10 + 10;
    const bool upin = vbl + open <= sp10 << 2, wpin = (tp10 << 2) + open <= vbr;
    if (upin != wpin) {
        d = upin ? sp10 : tp10;
    } else {
        const u64 t = s + 1;
        const bool uin = vbl + open <= s << 2, win = (t << 2) + open <= vbr;
        if (uin != win) {
            d = uin ? s : t;
        } else { // both read back: the closer, ties to even
            const auto cmp = std::int64_t(vb - ((s + t) << 1));
            d = cmp < 0 || (cmp == 0 && (s & 1) == 0) ? s : t;
        }
    }

    // v reads as d 10^k. The digits go to a scratch block, then in fixed-size copies around the point:
    // no loops, and the bytes copied past the text land in the room the caller leaves
    // (format_double_room). The block's leading and trailing zeros give the length and drop the
    // zeros that the shortest text does without: n digits, the point p digits from the first.
    char block[33];
    const unsigned nonzero = write_17_digits(block, d); // d >= 1
    std::memset(block + 17, 0, 16);
    const int first = std::countr_zero(nonzero), last = 31 - std::countl_zero(nonzero);
    const char* digits = block + first;
    const int n = last - first + 1;
    k += 16 - last;
    const int p = n + k;
    // Fixed notation unless scientific is strictly shorter, as std::to_chars chooses: the point inside
    // the digits is always shortest; trailing zeros (k >= 0) or leading ones (p <= 0) cost one a digit,
    // against the 4 or 5 characters of "e+XX" and the point of a scientific with n > 1.
    if (unsigned(p - 1) < unsigned(n - 1)) [[likely]] {
        std::memcpy(out, digits, 16);
        out[p] = '.';
        std::memcpy(out + p + 1, digits + p, 16);
        return out + n + 1;
    }
    if (k >= 0 && k <= 4 + (n > 1)) {
        if (q > 0) // above 2^53
            return write_exact_integer(out, u128(c) << q);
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
    const int e = p - 1;
    *out++ = 'e';
    *out++ = e < 0 ? '-' : '+';
    const unsigned a = unsigned(e < 0 ? -e : e);
    if (a >= 100) {
        *out++ = char('0' + a / 100);
        std::memcpy(out, digit_pairs + 2 * (a % 100), 2);
    } else {
        std::memcpy(out, digit_pairs + 2 * a, 2);
    }
    return out + 2;
}

} // namespace kestrel
