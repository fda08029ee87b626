// UTC times of the CCSDS exports: epoch plus simulation time, as calendar strings.

#include <cmath>
#include <cstdio>
#include <ctime>

#include "environment/atmosphere.hpp"
#include "output/ccsds.hpp"

namespace mast {

namespace {

constexpr double kUnixEpochJd = 2440587.5;  // 1970-01-01T00:00:00 as a Julian date
constexpr std::int64_t kUsPerDay = 86'400'000'000LL;

// the proleptic Gregorian date of a day count since 1970-01-01 (days_from_civil's inverse,
// after H. Hinnant's chrono-compatible low-level date algorithms)
void civil_from_days(std::int64_t z, int& y, int& m, int& d) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const auto doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(static_cast<std::int64_t>(yoe) + era * 400 + (m <= 2 ? 1 : 0));
}

}  // namespace

std::int64_t ccsds_utc_us(double epoch_julian_date_tt, double t_s) {
  const double epoch_ms =
      std::round((epoch_julian_date_tt - kUnixEpochJd) * 86'400'000.0 - kTtMinusUtc_s * 1000.0);
  return static_cast<std::int64_t>(epoch_ms) * 1000 + std::llround(t_s * 1e6);
}

std::string ccsds_time_string(std::int64_t utc_us) {
  std::int64_t days = utc_us / kUsPerDay, us = utc_us % kUsPerDay;
  if (us < 0) us += kUsPerDay, --days;
  int y = 0, m = 0, d = 0;
  civil_from_days(days, y, m, d);
  const auto s = us / 1'000'000;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%06lld", y, m, d,
                static_cast<int>(s / 3600), static_cast<int>(s / 60 % 60), static_cast<int>(s % 60),
                static_cast<long long>(us % 1'000'000));
  return buf;
}

std::string ccsds_now_utc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

}  // namespace mast
