// Height above the WGS-84 ellipsoid (engine/environment/ground.cpp) against points built from
// geodetic coordinates with the forward formulas (an independent computation).

#include <doctest/doctest.h>

#include <cmath>

#include "core/constants.hpp"
#include "environment/ground.hpp"

using mast::Vec3;

namespace {

constexpr double kA = 6378137.0;

// the ECI point at geodetic latitude lat, longitude lon and height h above the ellipsoid:
// x = (N + h) cos(lat) cos(lon), y = ... sin(lon), z = (N (1 - e^2) + h) sin(lat)
Vec3 from_geodetic(double lat, double lon, double h) {
  const double f = mast::kWgs84Flattening, e2 = f * (2 - f);
  const double n = kA / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  return {(n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
          (n * (1 - e2) + h) * std::sin(lat)};
}

}  // namespace

TEST_CASE("ground: height above the WGS-84 ellipsoid matches the forward formulas") {
  for (double lat_deg : {0.0, 10.0, 45.0, -63.4, 89.0, 90.0, -90.0})
    for (double h : {-50e3, -1.0, 0.0, 120e3, 800e3, 36000e3}) {
      INFO("lat " << lat_deg << " deg, h " << h << " m");
      const Vec3 p = from_geodetic(lat_deg * M_PI / 180, 0.7, h);
      CHECK(std::abs(mast::height_above_ellipsoid_m(p, kA) - h) < 1e-3);
    }
  // the poles lie 21.385 km nearer the centre than the equator (b = a (1 - f))
  CHECK(mast::height_above_ellipsoid_m({0, 0, kA}, kA) == doctest::Approx(kA * mast::kWgs84Flattening).epsilon(1e-9));
  CHECK(mast::height_above_ellipsoid_m({0, 0, 0}, kA) == doctest::Approx(-kA * (1 - mast::kWgs84Flattening)));
  // a sphere (f = 0): the height is r - a
  CHECK(mast::height_above_ellipsoid_m({3e6, 4e6, 5e6}, kA, 0.0) == doctest::Approx(std::sqrt(50e12) - kA));
}
