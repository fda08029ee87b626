#include "dynamics/reference_orbit.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace mast;

namespace {

GravityField point_mass() {
  GravityField g;
  g.model = GravityModel::kPointMass;
  return g;
}

struct KeplerCase {
  const char* name;
  double a_m, e;
};

// propagates the reference orbit in steps of `step_s` (the simulation's coast step) and
// compares with Kepler's equation
double max_error_vs_kepler(const KeplerCase& kc, double t_end, double step_s, double ref_dt) {
  const GravityField g = point_mass();
  OrbitalElements el;
  el.semi_major_axis_m = kc.a_m;
  el.eccentricity = kc.e;
  el.inclination_rad = 98.696 * kDegToRad;
  el.raan_rad = 0.4;
  el.arg_perigee_rad = 0.3;
  const CartesianState s0 = elements_to_state(el, g.earth.mu_m3ps2);
  ReferenceOrbit ref(g, ref_dt);
  ref.reset(0.0, s0);
  double worst = 0.0;
  for (double t = 0.0; t < t_end;) {
    const double t1 = std::min(t_end, t + step_s);
    ref.advance_to(t1);
    t = t1;
    const CartesianState k = kepler_propagate(s0, t, g.earth.mu_m3ps2);
    worst = std::max(worst, (ref.state().pos_m - k.pos_m).norm());
  }
  return worst;
}

}  // namespace

TEST_CASE("reference orbit: Kepler orbits return to the start within 1 mm after one period") {
  const GravityField g = point_mass();
  for (const KeplerCase kc : {KeplerCase{"800 km circular", 6378137.0 + 800e3, 0.0},
                              KeplerCase{"e = 0.1", 7.3e6, 0.1}}) {
    CAPTURE(kc.name);
    OrbitalElements el;
    el.semi_major_axis_m = kc.a_m;
    el.eccentricity = kc.e;
    el.inclination_rad = 98.696 * kDegToRad;
    const CartesianState s0 = elements_to_state(el, g.earth.mu_m3ps2);
    const double period = orbital_period_s(kc.a_m, g.earth.mu_m3ps2);
    ReferenceOrbit ref(g, 0.5);
    ref.reset(0.0, s0);
    for (double t = 1.0; t < period; t += 1.0) ref.advance_to(t);
    ref.advance_to(period);
    const double err_pos = (ref.state().pos_m - s0.pos_m).norm();
    const double err_vel = (ref.state().vel_mps - s0.vel_mps).norm();
    MESSAGE(std::string(kc.name) << ": position error after one period " << err_pos * 1e3 << " mm, velocity "
                    << err_vel * 1e6 << " um/s");
    CHECK(err_pos < 1e-3);
    CHECK(err_vel < 1e-6);
    // all along the way against Kepler's equation
    const double worst = max_error_vs_kepler(kc, period, 1.0, 0.5);
    MESSAGE(std::string(kc.name) << ": worst error vs Kepler's equation over the period " << worst * 1e3
                    << " mm");
    CHECK(worst < 1e-3);
  }
}

TEST_CASE("reference orbit: Hermite interpolation inside a step matches Kepler") {
  const GravityField g = point_mass();
  OrbitalElements el;
  el.semi_major_axis_m = 7.3e6;
  el.eccentricity = 0.1;
  el.inclination_rad = 0.5;
  const CartesianState s0 = elements_to_state(el, g.earth.mu_m3ps2);
  ReferenceOrbit ref(g, 0.5);
  ref.reset(0.0, s0);
  ref.advance_to(10.0);  // 20 RK4 nodes
  for (double t : {0.1, 2.25, 5.0, 7.77, 9.99}) {
    const Vec3 k = kepler_propagate(s0, t, g.earth.mu_m3ps2).pos_m;
    CHECK((ref.position_at(t) - k).norm() < 1e-6);
  }
}

TEST_CASE("reference orbit: shift moves the point without touching time") {
  ReferenceOrbit ref(point_mass(), 0.5);
  ref.reset(5.0, {Vec3(7e6, 0, 0), Vec3(0, 7500, 0)});
  ref.shift(Vec3(1, 2, 3), Vec3(0.1, 0, 0));
  CHECK(ref.time_s() == 5.0);
  CHECK(ref.state().pos_m == Vec3(7e6 + 1, 2, 3));
  CHECK(ref.state().vel_mps == Vec3(0.1, 7500, 0));
}

TEST_CASE("reference orbit: the interval before the last stays exact after a short step") {
  // the fly-by refinement re-reads the step before the last: after a 0.3 s step and then a
  // 6 ms one, positions inside the 0.3 s step are those of its own nodes (before, they were
  // extrapolated from the 6 ms segment: metres off 0.3 s back)
  GravityField g;
  g.model = GravityModel::kJ2;
  ReferenceOrbit ref(g, 0.5);
  ref.reset(2800.0, {Vec3(7.0e6, 1.0e5, -2.0e5), Vec3(100.0, 7400.0, 900.0)});
  ref.advance_to(2800.3);
  std::vector<Vec3> inside, vel;
  for (int k = 0; k <= 30; ++k) {
    inside.push_back(ref.position_at(2800.0 + 0.01 * k));
    vel.push_back(ref.velocity_at(2800.0 + 0.01 * k));
  }
  ref.advance_to(2800.306);
  for (int k = 0; k <= 30; ++k) {
    CHECK((ref.position_at(2800.0 + 0.01 * k) - inside[static_cast<size_t>(k)]).norm() == 0.0);
    CHECK((ref.velocity_at(2800.0 + 0.01 * k) - vel[static_cast<size_t>(k)]).norm() == 0.0);
  }
  // and the last interval is as before: its end is the state
  CHECK(ref.position_at(2800.306) == ref.state().pos_m);
  // one more step drops the first interval; the 6 ms one is now the interval before the last,
  // its start node still exact
  ref.advance_to(2800.9);
  CHECK((ref.position_at(2800.3) - inside[30]).norm() == 0.0);
}
