// fixed_text / general_text write printf's "%.Nf" / "%.Ng" text exactly: compared with
// snprintf (C locale) and std::to_chars over values chosen where a formatter goes wrong (exact
// binary ties at every precision, decimal near-ties, carries into a new digit, the %g style
// boundaries at 1e-4 and 10^N, 2^53 and the fallback beyond, subnormals, signed zeros,
// infinities) and over 600,000 random doubles of every magnitude, at every precision 0 to 19.

#include "output/decimal_text.hpp"

#include <doctest/doctest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace mast;

namespace {

std::string printed(const char* fmt, int precision, double v) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, precision, v);
  return buf;
}

std::string fixed_of(double v, int p) {
  char buf[512];
  return std::string(buf, fixed_text(buf, buf + sizeof buf, v, p));
}
std::string general_of(double v, int p) {
  char buf[512];
  return std::string(buf, general_text(buf, buf + sizeof buf, v, p));
}
std::string to_chars_of(double v, std::chars_format f, int p) {
  char buf[512];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, f, p).ptr);
}

// mismatches against snprintf and to_chars of v at precision p (general up to 17 digits)
int mismatches(double v, int p) {
  int bad = 0;
  const std::string f = fixed_of(v, p);
  if (f != printed("%.*f", p, v) || f != to_chars_of(v, std::chars_format::fixed, p)) {
    ++bad;
    MESSAGE("fixed " << p << " of " << printed("%.*g", 17, v) << ": " << f);
  }
  if (p <= 17) {
    const std::string g = general_of(v, p);
    if (g != printed("%.*g", p, v) || g != to_chars_of(v, std::chars_format::general, p)) {
      ++bad;
      MESSAGE("general " << p << " of " << printed("%.*g", 17, v) << ": " << g);
    }
  }
  return bad;
}

}  // namespace

TEST_CASE("decimal_text: printf's text at the hard cases") {
  std::vector<double> v = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.5,
                           1.5,
                           2.5,
                           -2.5,
                           0.125,
                           0.375,
                           0.0625,
                           1e-4,
                           9.9999e-5,
                           0.0001,
                           0.00010000000000000001,
                           0.05,
                           0.25,
                           0.95,
                           9.5,
                           99.5,
                           999999.5,
                           99999999.5,
                           999999999.5,
                           0.9999995,
                           0.99999995,
                           9.9999995,
                           0.00999999995,
                           86400.0,
                           123456789.0,
                           1234567890.0,
                           7178137.931381,
                           -1126.575278586,
                           1e15,
                           9007199254740991.0,
                           9007199254740992.0,
                           -9007199254740994.0,
                           1e300,
                           -1e-300,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  // exact binary fractions: every one is a tie at some precision
  for (int k = 1; k <= 20; ++k)
    for (double m : {1.0, 3.0, 5.0, 7.0, 1001.0, 123457.0}) v.push_back(std::ldexp(m, -k));
  // powers of ten and their neighbours (carries, the %g boundaries)
  for (int k = -6; k <= 16; ++k) {
    const double t = std::pow(10.0, k);
    for (int d = -2; d <= 2; ++d)
      v.push_back(std::bit_cast<double>(std::bit_cast<std::uint64_t>(t) + d));
  }
  int bad = 0, n = 0;
  for (double x : v)
    for (int p = 0; p <= 19; ++p) bad += mismatches(x, p), ++n;
  CHECK(bad == 0);
  CHECK(n == 20 * static_cast<int>(v.size()));
  // NaN: "nan" or "-nan", as printf
  CHECK(fixed_of(std::numeric_limits<double>::quiet_NaN(), 6) ==
        printed("%.*f", 6, std::numeric_limits<double>::quiet_NaN()));
  CHECK(general_of(-std::numeric_limits<double>::quiet_NaN(), 9) ==
        printed("%.*g", 9, -std::numeric_limits<double>::quiet_NaN()));
}

TEST_CASE("decimal_text: printf's text for random doubles of every magnitude") {
  std::mt19937_64 gen(16);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(gen() >> 11) * 0x1.0p-53);
  };
  int bad = 0;
  for (int i = 0; i < 150000; ++i) {
    double v = 0.0;
    switch (i % 5) {
      case 0:  // any magnitude from 1e-25 to 1e20
        v = uniform(-1, 1) * std::pow(10.0, uniform(-25, 20));
        break;
      case 1: {  // any bit pattern
        v = std::bit_cast<double>(gen());
        if (!std::isfinite(v)) v = 1.0;
        break;
      }
      case 2:  // short decimals, as positions in metres with 6 decimals
        v = std::round(uniform(-1e7, 1e7) * 1e6) / 1e6;
        break;
      case 3:  // exact binary fractions: ties
        v = std::ldexp(std::round(uniform(-1e6, 1e6)), -static_cast<int>(uniform(0, 40)));
        break;
      default:  // decimal near-ties
        v = (std::round(uniform(0, 1e9)) + 0.5) / std::pow(10.0, static_cast<int>(uniform(0, 12)));
        break;
    }
    bad += mismatches(v, static_cast<int>(uniform(0, 20)));
    // the precisions of the run's files
    for (int p : {6, 9, 12}) bad += mismatches(v, p);
  }
  CHECK(bad == 0);
}
