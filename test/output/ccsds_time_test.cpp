// UTC times of the CCSDS exports (engine/output/ccsds_time.cpp): the loader's epoch comes back
// as written, simulation time is added across midnight, month, year and leap day, J2000.

#include <doctest/doctest.h>

#include "environment/atmosphere.hpp"
#include "output/ccsds.hpp"

using namespace mast;

namespace {

// the epoch as the loader keeps it (UTC calendar time -> TT Julian date)
double epoch_tt(int y, int mo, int d, int h, int mi, double s) {
  return julian_date_from_utc(y, mo, d, h, mi, s) + kTtMinusUtc_s / 86400.0;
}

std::string utc(double jd_tt, double t_s) {
  return ccsds_time_string(ccsds_utc_us(jd_tt, t_s));
}

}  // namespace

TEST_CASE("an epoch_utc comes back to the millisecond, and t adds to it") {
  const double e = epoch_tt(2026, 6, 21, 12, 0, 0.25);
  CHECK(utc(e, 0.0) == "2026-06-21T12:00:00.250000");
  CHECK(utc(e, 1356.248) == "2026-06-21T12:22:36.498000");
  CHECK(utc(e, 43199.75) == "2026-06-22T00:00:00.000000");
  CHECK(utc(e, 86400.0 * 10 + 0.000001) == "2026-07-01T12:00:00.250001");
}

TEST_CASE("year end and leap day") {
  CHECK(utc(epoch_tt(2025, 12, 31, 23, 59, 59.0), 1.5) == "2026-01-01T00:00:00.500000");
  CHECK(utc(epoch_tt(2024, 2, 28, 23, 0, 0.0), 3600.0) == "2024-02-29T00:00:00.000000");
  CHECK(utc(epoch_tt(2024, 2, 29, 23, 0, 0.0), 3600.0) == "2024-03-01T00:00:00.000000");
  CHECK(utc(epoch_tt(2100, 2, 28, 12, 0, 0.0), 86400.0) == "2100-03-01T12:00:00.000000");
}

TEST_CASE("without an epoch: J2000 (TT) less the loader's TT - UTC of 69.184 s") {
  CHECK(utc(2451545.0, 0.0) == "2000-01-01T11:58:50.816000");
  CHECK(utc(2451545.0, -1.0) == "2000-01-01T11:58:49.816000");
}
