// The ground ends a run (engine/sim/ground_check.hpp).

#include <doctest/doctest.h>

#include <string>

#include "core/errors.hpp"
#include "sim/ground_check.hpp"

TEST_CASE("ground_check: a CoG below the WGS-84 surface throws with the body, time and depth") {
  const mast::EarthConstants earth;
  const double a = earth.radius_m, b = a * (1 - mast::kWgs84Flattening);
  // 1 m above the equator and above the pole: no failure
  CHECK_NOTHROW(mast::check_above_ground("x", 1.0, {a + 1.0, 0, 0}, earth));
  CHECK_NOTHROW(mast::check_above_ground("x", 1.0, {0, 0, b + 1.0}, earth));
  // 10 km inside the sphere of the equatorial radius, but above the pole's surface
  CHECK_NOTHROW(mast::check_above_ground("x", 1.0, {0, 0, a - 10e3}, earth));
  try {
    mast::check_above_ground("sat_a", 2806.5, {a - 36e3, 0, 0}, earth);
    FAIL("no failure 36 km below the equator");
  } catch (const mast::NumericalFailure& e) {
    CHECK(e.body() == "sat_a");
    CHECK(e.t_s() == 2806.5);
    const std::string w = e.what();
    CHECK(w.find("sat_a is below the Earth's surface at t = 2806.5 s: 36000") == 0);
    CHECK(w.find("m below the WGS-84 ellipsoid") != std::string::npos);
  }
  CHECK_THROWS_AS(mast::check_above_ground("x", 0.0, {0, 0, b - 1.0}, earth), mast::NumericalFailure);
}
