// A double v = m 2^-k (m < 2^53) times 10^q is the integer m 10^q over 2^k: the product is
// exact in 128 bits for q <= 19, and its quotient and remainder by 2^k give the decimal digits
// and the rounding (the remainder against half of 2^k; an exact half goes to the even digit)
// with no error at all. The integer part of v (below 2^53) is exact in 64 bits, and v minus it
// is exact in double, so v's digits are those of the integer part and of the fraction scaled.

#include "output/decimal_text.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mast {

namespace {

__extension__ typedef unsigned __int128 u128;

// 10^0 to 10^19 (the largest below 2^64)
constexpr auto kPow10 = [] {
  std::array<std::uint64_t, 20> t{};
  t[0] = 1;
  for (std::size_t k = 1; k < t.size(); ++k) t[k] = 10 * t[k - 1];
  return t;
}();

// 2^53: below it a double's integer part is exact in 64 bits, and so is every q <= 19 scaling
constexpr double kFastLimit = 9007199254740992.0;

// number of decimal digits of n (1 for 0): from its bit width (log10(2) ~ 1233 / 4096), then
// one comparison
int digit_count(std::uint64_t n) {
  const std::uint64_t m = n | 1u;  // (as many digits as n, and 1 for 0)
  const int guess = static_cast<int>(std::bit_width(m) * 1233u >> 12);
  return guess + (guess < 20 && m >= kPow10[guess] ? 1 : 0);
}

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// n < 10^8 in exactly 8 digits at out: two halves of four, each two pairs (independent
// 32-bit divisions rather than one chain)
void put8(char* out, std::uint32_t n) {
  const std::uint32_t hi = n / 10000, lo = n % 10000;
  std::memcpy(out, kPairs + 2 * (hi / 100), 2);
  std::memcpy(out + 2, kPairs + 2 * (hi % 100), 2);
  std::memcpy(out + 4, kPairs + 2 * (lo / 100), 2);
  std::memcpy(out + 6, kPairs + 2 * (lo % 100), 2);
}

// n in decimal in exactly width digits (leading zeros; width <= 20)
char* put_digits(char* out, std::uint64_t n, int width) {
  char* p = out + width;
  while (p - out >= 8) {
    p -= 8;
    put8(p, static_cast<std::uint32_t>(n % 100000000u));
    n /= 100000000u;
  }
  if (p > out) {
    // the leading width % 8 digits
    char tmp[8];
    put8(tmp, static_cast<std::uint32_t>(n));
    const auto k = static_cast<std::size_t>(p - out);
    std::memcpy(out, tmp + 8 - k, k);
  }
  return out + width;
}

// f in [0, 1) times 10^q (q <= 19): its floor, and where the rest lies against one half (-1
// below, 0 exactly half, +1 above)
struct Scaled {
  std::uint64_t floor = 0;
  int vs_half = -1;
};
Scaled scale_fraction(double f, int q) {
  Scaled s;
  if (f == 0.0) return s;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(f);
  const int biased = static_cast<int>(bits >> 52);
  std::uint64_t m = bits & ((1ull << 52) - 1);
  int k = 1074;  // subnormal: m 2^-1074
  if (biased != 0) {
    m |= 1ull << 52;
    k = 1075 - biased;  // f < 1: k >= 53
  }
  // m 10^q < 2^117: below half of 2^k when k >= 118
  if (k >= 118) return s;
  const u128 scaled = static_cast<u128>(m) * kPow10[q];
  s.floor = static_cast<std::uint64_t>(scaled >> k);
  const u128 rest = scaled & ((static_cast<u128>(1) << k) - 1);
  const u128 half = static_cast<u128>(1) << (k - 1);
  s.vs_half = rest < half ? -1 : rest == half ? 0 : 1;
  return s;
}

// a (0 <= a < 2^53) times 10^q rounded to an integer, ties to even: int_part 10^q + frac,
// frac < 10^q
struct Rounded {
  std::uint64_t int_part = 0, frac = 0;
};
Rounded round_scaled(double a, int q) {
  Rounded r;
  r.int_part = static_cast<std::uint64_t>(a);
  const Scaled s = scale_fraction(a - static_cast<double>(r.int_part), q);
  // the parity of the whole: 10^q is even for q >= 1
  const bool odd = ((q == 0 ? r.int_part : s.floor) & 1u) != 0;
  r.frac = s.floor + (s.vs_half > 0 || (s.vs_half == 0 && odd) ? 1u : 0u);
  if (r.frac == kPow10[q]) {
    ++r.int_part;
    r.frac = 0;
  }
  return r;
}

char* fallback(char* out, char* end, double v, std::chars_format fmt, int precision) {
  const std::to_chars_result r = std::to_chars(out, end, v, fmt, precision);
  if (r.ec == std::errc()) return r.ptr;
  // (out .. end too short: the caller's bug; write what printf would never write)
  std::memcpy(out, "nan", 3);
  return out + 3;
}

}  // namespace

char* fixed_text(char* out, char* end, double v, int precision) {
  const double a = std::fabs(v);
  if (!(a < kFastLimit) || precision < 0 || precision > 19)
    return fallback(out, end, v, std::chars_format::fixed, precision);
  const Rounded r = round_scaled(a, precision);
  char* p = out;
  if (std::signbit(v)) *p++ = '-';
  p = put_digits(p, r.int_part, digit_count(r.int_part));
  if (precision > 0) {
    *p++ = '.';
    p = put_digits(p, r.frac, precision);
  }
  return p;
}

char* general_text(char* out, char* end, double v, int precision) {
  const int digits = precision == 0 ? 1 : precision;
  const double a = std::fabs(v);
  if (!(a < kFastLimit) || digits < 1 || digits > 15)
    return fallback(out, end, v, std::chars_format::general, precision);
  char* p = out;
  if (a == 0.0) {
    if (std::signbit(v)) *p++ = '-';
    *p++ = '0';
    return p;
  }
  // the decimal exponent of a: from its integer part, or from the fraction's leading zeros
  int exp10 = 0;
  if (a >= 1.0) {
    exp10 = digit_count(static_cast<std::uint64_t>(a)) - 1;
  } else {
    const int s = digits + 3;  // %g writes 1e-4 <= a as fixed: at most 3 + digits decimals
    const Scaled t = scale_fraction(a, s);
    if (t.floor == 0) return fallback(out, end, v, std::chars_format::general, precision);
    exp10 = digit_count(t.floor) - 1 - s;
  }
  // %g: style e from 10^digits, or below 1e-4 (the exponent after rounding)
  if (exp10 >= digits || exp10 < -4)
    return fallback(out, end, v, std::chars_format::general, precision);
  int decimals = digits - 1 - exp10;
  const Rounded r = round_scaled(a, decimals);
  std::uint64_t n = r.int_part * kPow10[decimals] + r.frac;
  if (n == kPow10[digits]) {
    // rounded up to the next power of ten: one decimal less, 10^(digits - 1)
    ++exp10;
    if (exp10 >= digits) return fallback(out, end, v, std::chars_format::general, precision);
    --decimals;
    n = kPow10[digits - 1];
  }
  char d[20];
  put_digits(d, n, digits);
  if (std::signbit(v)) *p++ = '-';
  // integer digits, then the decimals without trailing zeros
  int lead = 0;
  if (exp10 >= 0) {
    lead = exp10 + 1;
    std::memcpy(p, d, static_cast<std::size_t>(lead));
    p += lead;
  } else {
    *p++ = '0';
  }
  int last = digits;
  while (last > lead && d[last - 1] == '0') --last;
  if (last > lead) {
    *p++ = '.';
    for (int z = 0; z < -exp10 - 1; ++z) *p++ = '0';
    std::memcpy(p, d + lead, static_cast<std::size_t>(last - lead));
    p += last - lead;
  }
  return p;
}

}  // namespace mast
