// summary.json's re-approaches (output/reapproach_json.cpp): each minimum with the orbit it
// falls in, counted from the pair's monitoring start over the initial orbit's period, and the
// clearance requirement judged on it.

#include "output/reapproach_json.hpp"

#include <doctest/doctest.h>

#include <cmath>

#include "test_support.hpp"

using namespace mast;

TEST_CASE("re-approaches in summary.json: orbit numbers and the clearance verdict") {
  const OrbitalElements el = test::table4_elements();  // 800 km circular
  auto sc = test::single_body_scenario(el, GravityModel::kPointMass, 10.0);
  const double period = 2.0 * M_PI * std::sqrt(std::pow(el.semi_major_axis_m, 3) /
                                               sc->sim.gravity.earth.mu_m3ps2);
  CHECK(initial_orbit_period_s(*sc) == doctest::Approx(period).epsilon(1e-12));

  PairState p;
  p.t_active_s = 1000.0;
  auto add = [&](double t, double d, bool exact) {
    Reapproach r;
    r.t_s = t;
    r.distance_m = d;
    r.exact = exact;
    r.rel_speed_mps = 0.25;
    p.reapproaches.push_back(r);
  };
  add(1000.0 + 0.5 * period, 0.004, true);     // first orbit, below 5 mm
  add(1000.0 + 1.5 * period, 0.02, true);      // second
  add(1000.0 + 10.2 * period, 30.0, false);    // eleventh, the bounding-sphere gap

  {
    Simulation sim(sc);
    const nlohmann::json j = reapproaches_json(sim, p);
    REQUIRE(j.size() == 3);
    CHECK(j[0]["orbit"] == 1);
    CHECK(j[1]["orbit"] == 2);
    CHECK(j[2]["orbit"] == 11);
    CHECK(j[0]["t_s"] == p.reapproaches[0].t_s);
    CHECK(j[1]["surface_distance_m"] == 0.02);
    CHECK(j[2]["surface_exact"] == false);
    CHECK(j[0]["relative_speed_mps"] == 0.25);
    // no clearance requirement: no verdict
    CHECK_FALSE(j[0].contains("min_clearance_pass"));
  }
  sc->requirements.min_clearance_m = 0.005;
  Simulation judged(sc);
  const nlohmann::json k = reapproaches_json(judged, p);
  CHECK(k[0]["min_clearance_pass"] == false);
  CHECK(k[1]["min_clearance_pass"] == true);
  CHECK(k[2]["min_clearance_pass"] == true);
}
