// Re-approaches over one day against an independent reference: two free spheres under
// point-mass gravity fly two Kepler orbits, propagated here in closed form (Kepler's equation
// with the f and g functions, Battin §4.3) and sampled every millisecond around each minimum.
// Issue 21's target: every re-approach within 1 cm and 0.1 s of the reference, none missed.

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "sim/simulation.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

struct Kepler {
  Vec3 r0, v0;
  double mu, a, n, sigma0, r0n;
  Kepler(const Vec3& r, const Vec3& v, double mu_m3ps2) : r0(r), v0(v), mu(mu_m3ps2) {
    r0n = r.norm();
    a = 1.0 / (2.0 / r0n - v.squaredNorm() / mu);
    n = std::sqrt(mu / (a * a * a));
    sigma0 = r.dot(v) / std::sqrt(mu);
  }
  // the position dt after the epoch: Newton on Kepler's equation in the eccentric-anomaly
  // difference, n dt = dE + sigma0/sqrt(a) (1 - cos dE) - (1 - r0/a) sin dE
  Vec3 position(double dt) const {
    const double m = n * dt, sa = std::sqrt(a);
    double de = m;
    for (int i = 0; i < 50; ++i) {
      const double f = de + sigma0 / sa * (1.0 - std::cos(de)) - (1.0 - r0n / a) * std::sin(de) - m;
      const double fp = 1.0 + sigma0 / sa * std::sin(de) - (1.0 - r0n / a) * std::cos(de);
      const double step = f / fp;
      de -= step;
      if (std::abs(step) < 1e-15) break;
    }
    const double f = 1.0 - a / r0n * (1.0 - std::cos(de));
    const double g = dt + std::sqrt(a * a * a / mu) * (std::sin(de) - de);
    return f * r0 + g * v0;
  }
};

struct Minimum {
  double t_s, d_m;
};

}  // namespace

TEST_CASE("re-approaches over one day: within 1 cm and 0.1 s of a Kepler reference, none missed") {
  // a 0.2 m ball 3 m along-track of a 0.5 m sphere, on a relative ellipse (radial 1 cm/s: ~10 m
  // radial, ~19 m along-track, cross-track 5 mm/s: ~5 m) drifting along-track by a slight
  // velocity offset (-3 dv t: ~30 m over the day), so that the pair comes back within the
  // report distance twice an orbit or so, each time at another distance
  const OrbitalElements el = test::table4_elements();
  const double mu = EarthConstants{}.mu_m3ps2;
  const double n = std::sqrt(mu / std::pow(el.semi_major_axis_m, 3));
  const double day = 86400.0;
  auto sc = test::single_body_scenario(el, GravityModel::kPointMass, day);
  sc->upper_stage.shapes = {test::sphere(0.5)};
  sc->upper_stage.initial_attitude_frame = AttitudeFrame::kLvlh;
  PayloadSpec p;
  p.name = "ball";
  p.mass.mass_kg = 10.0;
  p.mass.inertia_cog_kgm2 = Mat3::Identity() * 0.1;
  p.shapes = {test::sphere(0.2)};
  FreeInitialSpec f;
  f.pos_lvlh_m = Vec3(3.0, 0.0, 0.0);
  const Vec3 w_lvlh(0.0, -n, 0.0);
  f.vel_lvlh_mps = Vec3(30.0 / (3.0 * day), 0.005, 0.01) - w_lvlh.cross(f.pos_lvlh_m);
  p.free_initial = f;
  sc->payloads.push_back(p);
  const double radii = 0.7;

  Simulation sim(sc);
  const BodyStateEci s0 = sim.body_state_eci(0), s1 = sim.body_state_eci(1);
  sim.run_to_end();
  const PairState* pair = nullptr;
  for (const PairState& q : sim.clearance().pairs())
    if (q.a == 0 && q.b == 1) pair = &q;
  REQUIRE(pair != nullptr);
  const std::vector<Reapproach>& found = pair->reapproaches;

  const Kepler stage(s0.pos_eci_m, s0.vel_eci_mps, mu), ball(s1.pos_eci_m, s1.vel_eci_mps, mu);
  auto distance = [&](double t) { return (ball.position(t) - stage.position(t)).norm() - radii; };
  // the reference minimum within [t - 1.5, t + 1.5] s: 1 ms samples, then the parabola
  // through the three around the smallest (its error is far below a micrometre there)
  auto reference_minimum = [&](double t_c) {
    const double h = 1e-3;
    double best_t = t_c - 1.5, best_d = distance(best_t);
    for (double t = t_c - 1.5; t <= t_c + 1.5; t += h) {
      const double d = distance(t);
      if (d < best_d) best_d = d, best_t = t;
    }
    const double dm = distance(best_t - h), dp = distance(best_t + h);
    const double den = dm - 2.0 * best_d + dp;
    const double shift = den > 0.0 ? 0.5 * h * (dm - dp) / den : 0.0;
    return Minimum{best_t + shift, best_d - 0.125 * (dm - dp) * (dm - dp) / std::max(den, 1e-300)};
  };

  // every local minimum of the reference below the report distance (1 s scan, then refined)
  std::vector<Minimum> reference;
  const double limit = sc->collision.report_distance_m;
  double d_prev2 = distance(0.0), d_prev = distance(1.0);
  for (double t = 2.0; t <= day; t += 1.0) {
    const double d = distance(t);
    if (d_prev < d_prev2 && d_prev < d && d_prev < limit) reference.push_back(reference_minimum(t - 1.0));
    d_prev2 = d_prev;
    d_prev = d;
  }
  MESSAGE(found.size() << " re-approaches found, " << reference.size() << " in the reference");
  REQUIRE(reference.size() >= 20);  // the case is worth its day: many re-approaches
  CHECK(found.size() == reference.size());

  double worst_d = 0.0, worst_t = 0.0, lo = 1e300, hi = 0.0;
  for (const Reapproach& r : found) {
    // the reference minimum nearest in time
    const Minimum* m = &reference.front();
    for (const Minimum& q : reference)
      if (std::abs(q.t_s - r.t_s) < std::abs(m->t_s - r.t_s)) m = &q;
    INFO("re-approach at " << r.t_s << " s, " << r.distance_m << " m; reference " << m->t_s
                           << " s, " << m->d_m << " m");
    CHECK(std::abs(r.distance_m - m->d_m) < 0.01);
    CHECK(std::abs(r.t_s - m->t_s) < 0.1);
    worst_d = std::max(worst_d, std::abs(r.distance_m - m->d_m));
    worst_t = std::max(worst_t, std::abs(r.t_s - m->t_s));
    lo = std::min(lo, r.distance_m);
    hi = std::max(hi, r.distance_m);
  }
  MESSAGE("distances " << lo << " to " << hi << " m; largest differences " << worst_d * 1e3
                       << " mm, " << worst_t << " s");
}
