#include "environment/msis_density.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

using namespace mast;

namespace {

// wgs-84, written out independently of msis_density.cpp
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;

// ecef position of a geodetic point (the closed form, the inverse of what is tested)
Vec3 ecef_of(double lat_deg, double lon_deg, double h_m) {
  const double e2 = kF * (2 - kF);
  const double lat = lat_deg * kDegToRad, lon = lon_deg * kDegToRad;
  const double n = kA / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  return Vec3((n + h_m) * std::cos(lat) * std::cos(lon), (n + h_m) * std::cos(lat) * std::sin(lon),
              (n * (1 - e2) + h_m) * std::sin(lat));
}

// bowring's iteration with its five passes always taken (what geodetic_from_ecef did before
// it stopped at a fixed point): latitude and height
std::pair<double, double> five_passes(const Vec3& r) {
  const double e2 = kF * (2.0 - kF), b = kA * (1.0 - kF), ep2 = e2 / (1.0 - e2);
  const double p = std::hypot(r.x(), r.y()), z = r.z();
  double beta = std::atan2(z, (1.0 - kF) * p), phi = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double sb = std::sin(beta), cb = std::cos(beta);
    phi = std::atan2(z + ep2 * b * sb * sb * sb, p - e2 * kA * cb * cb * cb);
    beta = std::atan2((1.0 - kF) * std::sin(phi), std::cos(phi));
  }
  const double sp = std::sin(phi), cp = std::cos(phi);
  return {phi, p * cp + z * sp - kA * kA / (kA / std::sqrt(1.0 - e2 * sp * sp))};
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST_CASE("msis_density: geodetic coordinates bit-equal to the five passes of Bowring's") {
  std::mt19937_64 gen(80);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(gen() >> 11) * 0x1.0p-53);
  };
  std::vector<Vec3> r = {Vec3(0, 0, 6356752.0), Vec3(0, 0, -7e6), Vec3(7e6, 0, 0),
                         Vec3(-7e6, 1e-9, 0),   Vec3(1, 1, 1),    Vec3(4e6, -4e6, 4e6)};
  for (int k = 0; k < 100000; ++k) {
    Vec3 u(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    if (u.norm() < 1e-3) continue;
    // the ground to the geostationary orbit, a tenth near the surface
    const double h = k % 10 == 0 ? uniform(-5e3, 10e3) : uniform(0, 36000e3);
    r.push_back((6378137.0 + h) * u.normalized());
  }
  int bad = 0;
  for (const Vec3& x : r) {
    const Geodetic g = geodetic_from_ecef(x);
    const auto [lat, alt] = five_passes(x);
    if (!same_bits(g.lat_rad, lat) || !same_bits(g.alt_m, alt)) ++bad;
  }
  CHECK(bad == 0);
}

TEST_CASE("msis_density: geodetic coordinates invert the closed form to < 1 mm") {
  for (double lat : {-90.0, -60.0, -0.5, 0.0, 23.4, 45.0, 89.9, 90.0}) {
    for (double h : {0.0, 400e3, 1000e3, 36000e3}) {
      const Geodetic g = geodetic_from_ecef(ecef_of(lat, 120.0, h));
      CHECK(g.lat_rad * kRadToDeg == doctest::Approx(lat).epsilon(0).scale(1).epsilon(1e-9));
      CHECK(std::abs(g.alt_m - h) < 1e-3);
      if (std::abs(lat) < 90.0) CHECK(g.lon_rad * kRadToDeg == doctest::Approx(120.0));
    }
  }
}

TEST_CASE("msis_density: day of year and time of day of a UTC Julian date") {
  // 2026-03-21 06:00 UTC: day 80 of a common year; 2024-12-31 23:00: day 366 of a leap year
  const UtcDay a = utc_day_of(julian_date_from_utc(2026, 3, 21, 6, 0, 0.0));
  CHECK(a.day_of_year == 80);
  CHECK(a.ut_s == doctest::Approx(21600.0).epsilon(1e-9));
  const UtcDay b = utc_day_of(julian_date_from_utc(2024, 12, 31, 23, 0, 0.0));
  CHECK(b.day_of_year == 366);
  CHECK(b.ut_s == doctest::Approx(82800.0).epsilon(1e-9));
  const UtcDay c = utc_day_of(julian_date_from_utc(2000, 1, 1, 0, 0, 0.0));
  CHECK(c.day_of_year == 1);
  CHECK(c.ut_s == doctest::Approx(0.0).scale(1.0).epsilon(1e-6));
}

TEST_CASE("msis_density: local solar time is noon under the Sun and 6 h a quarter turn east") {
  const Vec3 sun(0.3, 0.9, 0.3);
  const double ra_sun = std::atan2(sun.y(), sun.x());
  CHECK(apparent_solar_time_h(Vec3(std::cos(ra_sun), std::sin(ra_sun), 0.1) * 7e6, sun) ==
        doctest::Approx(12.0));
  CHECK(apparent_solar_time_h(Vec3(std::cos(ra_sun + kPi / 2), std::sin(ra_sun + kPi / 2), 0) * 7e6,
                              sun) == doctest::Approx(18.0));
  CHECK(apparent_solar_time_h(Vec3(-std::cos(ra_sun), -std::sin(ra_sun), 0) * 7e6, sun) ==
        doctest::Approx(0.0).scale(1.0));
}

TEST_CASE("msis_density: the model's inputs at a position, and its density there") {
  AtmosphereSpec spec;
  spec.model = AtmosphereModel::kNrlmsise00;
  spec.epoch_julian_date = julian_date_from_utc(2026, 3, 21, 6, 0, 0.0) + kTtMinusUtc_s / 86400.0;
  spec.earth_angle_at_epoch_rad = 0.5;
  spec.space_weather.f107_sfu = 120.0;
  spec.space_weather.ap_daily = 9.0;
  // 450 km above 30 N, 40 E of ecef, one hour after the epoch
  const double t_s = 3600.0;
  const double theta = 0.5 + spec.earth_rotation_rate_radps * t_s;
  const Vec3 ecef = ecef_of(30.0, 40.0, 450e3);
  const Vec3 eci(std::cos(theta) * ecef.x() - std::sin(theta) * ecef.y(),
                 std::sin(theta) * ecef.x() + std::cos(theta) * ecef.y(), ecef.z());
  const MsisInput in = msis_input_at(spec, eci, t_s);
  CHECK(in.day_of_year == 80);
  CHECK(in.ut_s == doctest::Approx(25200.0).epsilon(1e-8));
  CHECK(in.latitude_deg == doctest::Approx(30.0).epsilon(1e-9));
  CHECK(in.longitude_deg == doctest::Approx(40.0).epsilon(1e-9));
  CHECK(in.altitude_km == doctest::Approx(450.0).epsilon(1e-9));
  CHECK(in.f107_sfu == 120.0);
  CHECK(in.ap_daily == 9.0);
  CHECK_FALSE(in.use_ap_history);
  // local time against the sun's right ascension, independently
  const Vec3 sun = sun_direction_eci(spec.epoch_julian_date + t_s / 86400.0);
  double lst = 12.0 + (std::atan2(eci.y(), eci.x()) - std::atan2(sun.y(), sun.x())) * 12.0 / kPi;
  lst = std::fmod(lst + 48.0, 24.0);
  CHECK(in.local_solar_time_h == doctest::Approx(lst).epsilon(1e-12));
  // the density dispatch evaluates the model at those inputs
  CHECK(density_kgpm3(spec, eci, t_s) == nrlmsise00(in).drag_density_kgpm3);
  CHECK(density_kgpm3(spec, eci, t_s) > 1e-13);
  CHECK(density_kgpm3(spec, eci, t_s) < 1e-11);
}
