// Clearance monitoring and collision detection (paper §3.6): near misses, contacts, the four
// kinds, the broad phase, and the collision case of the reference scenario.

#include <doctest/doctest.h>

#include <cstdio>

#include <cmath>
#include <limits>
#include <random>

#include "geometry/distance.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

using namespace mast;
using mast::test::box;
using mast::test::revolved;
using mast::test::sphere;

namespace {

// gravity off: an upper stage with a 1 m box, and free spheres flying past it
std::shared_ptr<Scenario> flyby_scenario(const Vec3& pos_lvlh, const Vec3& vel_lvlh, double t_end) {
  auto sc = test::single_body_scenario(test::table4_elements(), GravityModel::kNone, t_end);
  sc->sim.output_dt_s = 1.0;
  sc->upper_stage.shapes = {box(Vec3(1, 1, 1))};
  sc->upper_stage.initial_attitude_frame = AttitudeFrame::kLvlh;
  PayloadSpec p;
  p.name = "ball";
  p.mass.mass_kg = 10.0;
  p.mass.inertia_cog_kgm2 = Mat3::Identity() * 0.1;
  p.shapes = {sphere(0.2)};
  FreeInitialSpec f;
  f.pos_lvlh_m = pos_lvlh;
  f.vel_lvlh_mps = vel_lvlh;
  p.free_initial = f;
  sc->payloads.push_back(p);
  return sc;
}

const PairState& pair(const Simulation& sim, int a, int b) {
  for (const PairState& p : sim.clearance().pairs())
    if (p.a == a && p.b == b) return p;
  FAIL("no such pair");
  return sim.clearance().pairs().front();
}

}  // namespace

TEST_CASE("near miss: closest approach 0.30 m, no collision, fly-by refined within 1 mm") {
  // a 0.2 m ball flies straight at 0.5 m/s past a 0.5 m sphere, its track 1.0 m from the
  // sphere's centre: surface distance sqrt(1 + (v (t - t0))^2) - 0.7, minimum 0.30 m at
  // t0 = 20.37 s (off the coast grid, so the coarse samples miss the minimum)
  // initial_lvlh velocities are seen in the rotating LVLH frame (rate n about -y): take the
  // frame's w x r off, so that the ball flies straight at 0.5 m/s along x in inertial space
  const OrbitalElements el = test::table4_elements();
  const double n = std::sqrt(EarthConstants{}.mu_m3ps2 / std::pow(el.semi_major_axis_m, 3));
  const Vec3 r0(-10.185, 0.0, -1.0);
  const Vec3 w_lvlh(0.0, -n, 0.0);
  auto sc = flyby_scenario(r0, Vec3(0.5, 0.0, 0.0) - w_lvlh.cross(r0), 60.0);
  sc->upper_stage.shapes = {sphere(0.5)};
  Simulation sim(sc);
  sim.run_to_end();
  const PairState& p = pair(sim, 0, 1);
  CHECK(!(p.flags & kFlagGeometry));
  CHECK(!(p.flags & kFlagConstantSpheres));
  REQUIRE((p.flags & kFlagFlyby));
  MESSAGE("fly-by: refined minimum " << p.flyby_min_m << " m at " << p.t_flyby_s
                                     << " s; sampled minimum " << p.min_surface_m);
  CHECK(p.flyby_min_m == doctest::Approx(0.30).epsilon(1e-3 / 0.30));
  CHECK(std::abs(p.t_flyby_s - 20.37) < 0.01);
  CHECK(!sim.stopped_by_collision());
}

TEST_CASE("contact: a fast ball cannot tunnel through a thin plate between coast steps") {
  // a 2 cm plate and a 5 cm ball at 20 m/s: one 1 s coast step would jump 20 m past it
  auto sc = flyby_scenario(Vec3(-30.0, 0.0, 0.0), Vec3(20.0, 0.0, 0.0), 10.0);
  sc->upper_stage.shapes = {box(Vec3(0.02, 1, 1))};
  sc->payloads[0].shapes = {sphere(0.05)};
  Simulation sim(sc);
  sim.run_to_end();
  REQUIRE(sim.stopped_by_collision());
  const PairState& p = pair(sim, 0, 1);
  CHECK((p.flags & kFlagGeometry));
  // contact when the ball's centre is 0.06 m from the plate's mid-plane: 29.94 m in 1.497 s
  MESSAGE("contact at " << sim.time_s() << " s (analytic 1.497 s), surface distance "
                        << p.surface_distance_m << " m");
  CHECK(sim.time_s() == doctest::Approx(1.497).epsilon(1e-3));
  CHECK(p.surface_distance_m <= sc->collision.threshold_m);
  CHECK(p.surface_distance_m > -0.02);  // not deep inside: stepped down to the contact
  bool alert = false;
  for (const Event& e : sim.events()) alert |= e.kind == EventKind::kCollision;
  CHECK(alert);
}

TEST_CASE("continue after a collision, for analysis") {
  auto sc = flyby_scenario(Vec3(-3.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), 10.0);
  sc->collision.continue_after_collision = true;
  Simulation sim(sc);
  sim.run_to_end();
  CHECK(!sim.stopped_by_collision());
  CHECK(sim.time_s() == 10.0);
  CHECK((pair(sim, 0, 1).flags & kFlagGeometry));
}

TEST_CASE("the broad phase never skips a pair the all-pairs check flags (randomised)") {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<Shape> kinds = {box(Vec3(0.6, 0.3, 0.9)), sphere(0.25), [] {
                                      Shape c;
                                      c.kind = ShapeKind::kCylinder;
                                      c.radius_m = 0.2;
                                      c.height_m = 0.8;
                                      return c;
                                    }()};
  int flagged = 0, checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 5;
    std::vector<BodyGeometry> g(n);
    std::vector<BodyKinematics> k(n);
    for (int i = 0; i < n; ++i) {
      g[i].shapes = {kinds[static_cast<size_t>(trial + i) % kinds.size()]};
      g[i].shapes[0].placement.pos_m = Vec3(u(rng), u(rng), u(rng)) * 0.2;
      g[i].cog_body_m = Vec3(u(rng), u(rng), u(rng)) * 0.1;
      g[i].radius_m = enclosing_radius(g[i].shapes, g[i].cog_body_m);
      k[i].quat = Quat(Eigen::AngleAxisd(3.0 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
      k[i].origin_m = Vec3(u(rng), u(rng), u(rng)) * 1.2;
      k[i].cog_m = k[i].origin_m + k[i].quat * g[i].cog_body_m;
      k[i].free = true;
    }
    CollisionSpec spec;
    spec.near_distance_m = 0.0;  // the tightest broad phase: GJK only when spheres overlap
    ClearanceMonitor m;
    m.reset(g, spec);
    m.update(0.0, k, nullptr);
    for (const PairState& p : m.pairs()) {
      // the all-pairs check: GJK on every pair
      std::vector<PlacedShape> a = {place_shape(g[p.a].shapes[0], k[p.a].origin_m, k[p.a].quat)};
      std::vector<PlacedShape> b = {place_shape(g[p.b].shapes[0], k[p.b].origin_m, k[p.b].quat)};
      const double d = compound_distance(a, b).distance_m;
      ++checked;
      if (d <= spec.threshold_m) {
        ++flagged;
        CHECK((p.flags & kFlagGeometry));
        CHECK(p.surface_exact);
      } else {
        CHECK(!(p.flags & kFlagGeometry));
      }
      // the broad-phase stand-in is never above the true distance
      CHECK(p.surface_distance_m <= d + 1e-9);
    }
  }
  MESSAGE(checked << " pairs checked, " << flagged << " touching");
  CHECK(flagged > 50);
}

TEST_CASE("collision case: spheres first, then geometric contact; stops at contact") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/collision_case.json");
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  sim.run_to_end();
  REQUIRE(sim.stopped_by_collision());
  const int mini = sim.body_index("mini_sat"), micro = sim.body_index("micro_0");
  const PairState& p = pair(sim, mini, micro);
  REQUIRE((p.flags & kFlagGeometry));
  REQUIRE((p.flags & kFlagConstantSpheres));
  CHECK(p.t_flag_s[1] <= p.t_flag_s[0]);  // constant spheres (bit 1) before geometry (bit 0)
  CHECK(sim.time_s() == p.t_flag_s[0]);
  const double t_contact = sim.time_s();
  // a finely stepped reference: 0.05 s coast steps and 0.1 ms close-approach steps
  auto fine = std::make_shared<Scenario>(*r.scenario);
  fine->sim.step.coast_dt_s = 0.05;
  fine->collision.min_step_s = 1e-4;
  Simulation ref(fine);
  ref.run_to_end();
  REQUIRE(ref.stopped_by_collision());
  MESSAGE("contact at " << t_contact << " s; finely stepped reference " << ref.time_s()
                        << " s; spheres at " << p.t_flag_s[1] << " s, " << t_contact - 1300.0
                        << " s after the first separation");
  CHECK(std::abs(t_contact - ref.time_s()) < r.scenario->sim.output_dt_s);
  CHECK(t_contact > 1340.0);
  CHECK(t_contact < 1370.0);
}

TEST_CASE("vega_ssms: no collision; every monitored pair has its minimum clearance") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/vega_ssms.json");
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  sim.run_to_end();
  CHECK(!sim.stopped_by_collision());
  int active = 0;
  double worst = 1e300;
  for (const PairState& p : sim.clearance().pairs()) {
    if (!p.active) continue;
    ++active;
    CHECK(!(p.flags & (kFlagGeometry | kFlagConstantSpheres | kFlagGrowingSpheres)));
    CHECK(std::isfinite(p.min_surface_m));
    worst = std::min(worst, p.min_surface_m);
  }
  MESSAGE(active << " pairs monitored; smallest clearance " << worst << " m; "
                 << sim.clearance().narrow_checks() << " GJK checks");
  CHECK(active == 20 * 21 / 2);  // every payload is free by the end: all pairs monitored
  // the tightest is a CubeSat leaving its slot past the dispenser wall (15 mm design gap)
  CHECK(worst > 0.005);
}

TEST_CASE("re-approach: a fly-by's minimum is located between the coast samples to < 1 mm") {
  // as the near miss above, the track 3.0 m from the sphere's centre: surface distance
  // sqrt(9 + (v (t - t0))^2) - 0.7, minimum 2.30 m at t0 = 20.37 s, one local minimum below the
  // report distance; its orbit is the first
  const OrbitalElements el = test::table4_elements();
  const double n = std::sqrt(EarthConstants{}.mu_m3ps2 / std::pow(el.semi_major_axis_m, 3));
  const Vec3 r0(-10.185, 0.0, -3.0);
  const Vec3 w_lvlh(0.0, -n, 0.0);
  auto sc = flyby_scenario(r0, Vec3(0.5, 0.0, 0.0) - w_lvlh.cross(r0), 60.0);
  sc->upper_stage.shapes = {sphere(0.5)};
  Simulation sim(sc);
  sim.run_to_end();
  const PairState& p = pair(sim, 0, 1);
  REQUIRE(p.reapproaches.size() == 1);
  const Reapproach& r = p.reapproaches[0];
  MESSAGE("re-approach " << r.distance_m << " m at " << r.t_s << " s, " << r.rel_speed_mps
                         << " m/s");
  CHECK(r.exact);
  CHECK(std::abs(r.distance_m - 2.30) < 1e-3);
  CHECK(std::abs(r.t_s - 20.37) < 0.01);
  CHECK(r.rel_speed_mps == doctest::Approx(0.5).epsilon(1e-3));
  // the pair's minimum is the better of the located one and the fly-by refinement's (1 ms
  // re-simulation), never a coarser sample: 3.0 - 0.7 m
  CHECK(p.min_surface_m <= r.distance_m);
  CHECK(std::abs(p.min_surface_m - 2.30) < 1e-4);
}

TEST_CASE("growing spheres: the growth stops at sphere_growth_cap_s") {
  // a ball 2 m from the stage's centre recedes at 0.5 mm/s: the spheres (0.5 + 0.2 m) grow by
  // 1 mm/s each, so the uncapped ones reach it at 1.3 / 1.5e-3 = 867 s; capped at 300 s they
  // stop at 0.7 + 0.6 m and never do
  const OrbitalElements el = test::table4_elements();
  const double n = std::sqrt(EarthConstants{}.mu_m3ps2 / std::pow(el.semi_major_axis_m, 3));
  const Vec3 r0(0.0, 0.0, -2.0);
  const Vec3 w_lvlh(0.0, -n, 0.0);
  auto sc = flyby_scenario(r0, Vec3(0.0, 0.0, -0.0005) - w_lvlh.cross(r0), 1500.0);
  sc->upper_stage.shapes = {sphere(0.5)};
  sc->collision.sphere_grace_period_s = 0.0;
  Simulation free_growth(sc);
  free_growth.run_to_end();
  const PairState& a = pair(free_growth, 0, 1);
  REQUIRE((a.flags & kFlagGrowingSpheres));
  CHECK(std::abs(a.t_flag_s[2] - 1.3 / 1.5e-3) < 2.0);
  auto capped = std::make_shared<Scenario>(*sc);
  capped->collision.sphere_growth_cap_s = 300.0;
  Simulation cap(capped);
  cap.run_to_end();
  CHECK(!(pair(cap, 0, 1).flags & kFlagGrowingSpheres));
}

TEST_CASE("growing spheres: the loader's cap is one period of the initial orbit") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/vega_ssms.json");
  REQUIRE(r.ok());
  const Scenario& sc = *r.scenario;
  const double mu = sc.sim.gravity.earth.mu_m3ps2;
  const double a = state_to_elements(sc.upper_stage.initial_eci, mu).semi_major_axis_m;
  CHECK(sc.collision.sphere_growth_cap_s == doctest::Approx(orbital_period_s(a, mu)));
  CHECK(sc.collision.sphere_growth_cap_s > 6000.0);  // 800 km: 100.9 min
}

TEST_CASE("growing spheres: a pair whose bodies are both older than the cap is not checked") {
  // point-mass gravity: a ball 1.5 m along-track of the stage with a radial velocity of
  // 1 cm/s flies a closed relative ellipse (Clohessy-Wiltshire: 9 m radial, 19 m along-track)
  // and a slight along-track velocity drifts it inwards, so it comes back after one orbit
  // closer than it started. Capped at 300 s the spheres (0.5 + 0.2 m) reach 0.7 + 0.6 m: the
  // pair comes back within that, when both bodies are far older than the cap; unchecked then.
  // Uncapped, they are 12 m larger by then and flag.
  const OrbitalElements el = test::table4_elements();
  const double mu = EarthConstants{}.mu_m3ps2;
  const double n = std::sqrt(mu / std::pow(el.semi_major_axis_m, 3));
  const double period = 2.0 * M_PI / n;
  // along-track drift of -3 v t per orbit (CW): 0.4 m inwards
  const double kDriftMps = 0.4 / (3.0 * period);
  const Vec3 r0(1.5, 0.0, 0.0);
  const Vec3 w_lvlh(0.0, -n, 0.0);
  auto sc = flyby_scenario(r0, Vec3(kDriftMps, 0.0, 0.01) - w_lvlh.cross(r0), period + 60.0);
  sc->sim.gravity.model = GravityModel::kPointMass;
  sc->upper_stage.shapes = {sphere(0.5)};
  sc->collision.sphere_growth_cap_s = 300.0;
  Simulation capped(sc);
  capped.run_to_end();
  const PairState& a = pair(capped, 0, 1);
  MESSAGE("min CoG distance " << a.min_cog_m << " m at " << a.t_min_cog_s << " s (period "
                              << period << " s)");
  REQUIRE(a.t_min_cog_s > 300.0);
  REQUIRE(a.min_cog_m < 0.7 + 2 * 0.001 * 300.0);  // the capped spheres would intersect
  CHECK(a.min_cog_m > 0.7);                          // the constant ones do not
  // (a close fly-by it is: approach and recession within 10 m; never a sphere flag)
  CHECK((a.flags & (kFlagGrowingSpheres | kFlagConstantSpheres | kFlagGeometry)) == 0);
  auto uncapped = std::make_shared<Scenario>(*sc);
  uncapped->collision.sphere_growth_cap_s = std::numeric_limits<double>::infinity();
  Simulation grown(uncapped);
  grown.run_to_end();
  CHECK((pair(grown, 0, 1).flags & kFlagGrowingSpheres));
}

TEST_CASE("a body free from t = 0 is checked before the first step") {
  // a 0.1 m cube 0.5 m from a 1 cm plate, closing at 1 m/s: the first 1 s coast step would
  // carry it through the plate; contact when its face is threshold_m (1 mm) from the plate's,
  // (0.5 - 0.05 - 0.005 - 0.001) m / 1 m/s = 0.444 s
  auto sc = flyby_scenario(Vec3(0.0, 0.0, -0.5), Vec3(0.0, 0.0, 1.0), 3.0);
  sc->upper_stage.shapes = {box(Vec3(1, 1, 0.01))};
  sc->payloads[0].shapes = {box(Vec3(0.1, 0.1, 0.1))};
  Simulation sim(sc);
  sim.run_to_end();
  REQUIRE(sim.stopped_by_collision());
  const PairState& p = pair(sim, 0, 1);
  MESSAGE("contact at " << p.t_flag_s[0] << " s (analytic 0.444 s)");
  CHECK(p.t_flag_s[0] == doctest::Approx(0.444).epsilon(2e-3));
}

TEST_CASE("a pair faster than min_step_s can resolve is caught by the swept test") {
  // a 0.1 m cube at 1000 m/s, 45 degrees to a 1 cm plate through its centre: the 1 ms floor
  // of the close-approach steps is 1 m of travel, ten times the cube; contact when the cube's
  // face is 1 mm from the plate's: its centre at z = -0.056 m, (20 - 0.056) / 707.107 s
  const double v = 1000.0, c45 = std::sqrt(0.5);
  auto sc = flyby_scenario(Vec3(-20.0, 0.0, -20.0), Vec3(v * c45, 0.0, v * c45), 1.0);
  sc->upper_stage.shapes = {box(Vec3(1, 1, 0.01))};
  sc->payloads[0].shapes = {box(Vec3(0.1, 0.1, 0.1))};
  Simulation sim(sc);
  sim.run_to_end();
  REQUIRE(sim.stopped_by_collision());
  const PairState& p = pair(sim, 0, 1);
  const double t_analytic = (20.0 - 0.056) / (v * c45);
  MESSAGE("contact at " << p.t_flag_s[0] << " s (analytic " << t_analytic << " s), distance "
                        << p.contact_distance_m << " m; the run stopped at " << sim.time_s()
                        << " s; " << sim.clearance().swept_tests() << " swept tests");
  CHECK(std::abs(p.t_flag_s[0] - t_analytic) < 2e-6);
  CHECK(p.contact_distance_m <= sc->collision.threshold_m);
  CHECK(p.contact_distance_m >= 0.0);
  CHECK(p.min_surface_m <= sc->collision.threshold_m);
  CHECK(sim.clearance().swept_tests() > 0);
  bool alert = false;
  for (const Event& e : sim.events()) alert |= e.kind == EventKind::kCollision;
  CHECK(alert);
}

TEST_CASE("fly-by: the refinement finds the surface-distance minimum, not the CoG minimum's") {
  // a 2 m rod spinning at 0.05 rad/s flies past a 0.5 m sphere at 0.2 m/s, its track 1.9 m
  // from the centre (CoG minimum at 20.37 s); the rod points at the sphere about 2.3 s later,
  // where the surface distance has its minimum (0.476 m by a 2 ms kinematic model, 0.56 m
  // over the step of the CoG minimum)
  const OrbitalElements el = test::table4_elements();
  const double n = std::sqrt(EarthConstants{}.mu_m3ps2 / std::pow(el.semi_major_axis_m, 3));
  const Vec3 r0(-0.2 * 20.37, 0.0, -1.9);
  const Vec3 w_lvlh(0.0, -n, 0.0);
  auto sc = flyby_scenario(r0, Vec3(0.2, 0.0, 0.0) - w_lvlh.cross(r0), 45.0);
  sc->upper_stage.shapes = {sphere(0.5)};
  sc->payloads[0].shapes = {box(Vec3(2.0, 0.1, 0.1))};
  sc->payloads[0].free_initial->rate_body_radps = Vec3(0.0, 0.05, 0.0);
  Simulation sim(sc);
  sim.run_to_end();
  const PairState& p = pair(sim, 0, 1);
  REQUIRE((p.flags & kFlagFlyby));
  // the reference: the same flight sampled every 2 ms
  auto fine = std::make_shared<Scenario>(*sc);
  fine->sim.step.coast_dt_s = 0.002;
  Simulation ref(fine);
  ref.run_to_end();
  const PairState& q = pair(ref, 0, 1);
  MESSAGE("fly-by refined " << p.flyby_min_m << " m at " << p.t_flyby_s << " s; run minimum "
                            << p.min_surface_m << " m at " << p.t_min_surface_s
                            << " s; 2 ms reference " << q.min_surface_m << " m at "
                            << q.t_min_surface_s << " s");
  CHECK(p.flyby_min_m <= p.min_surface_m);
  CHECK(std::abs(p.flyby_min_m - q.min_surface_m) < 2e-4);
  CHECK(std::abs(p.t_flyby_s - q.t_min_surface_s) < 0.05);
  CHECK(p.t_flyby_s > 21.0);  // not the CoG minimum's step
}

namespace {

// the same scenario with every pair checked at every update, against the pairs' calendar:
// flags, fly-bys and every minimum below the report distance the same; a minimum above it
// (a pair never nearer than its zone) at most that of the calendar's checks
void check_calendar_matches_all_pairs(const std::shared_ptr<const Scenario>& sc) {
  SimulationOptions every;
  every.all_pairs_every_update = true;
  Simulation cal(sc), all(sc, every);
  cal.run_to_end();
  all.run_to_end();
  CHECK(cal.time_s() == all.time_s());
  // (with every body moved by gravity alone, the calendar's run skips the grid times at which
  // no check is due)
  CHECK(cal.steps_taken() <= all.steps_taken());
  const auto& a = cal.clearance().pairs();
  const auto& b = all.clearance().pairs();
  REQUIRE(a.size() == b.size());
  int near = 0, far = 0, flagged = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].active == b[i].active);
    if (!b[i].active) continue;
    CHECK(a[i].flags == b[i].flags);
    for (int f = 0; f < 4; ++f)
      if (b[i].flags & (1u << f)) CHECK(a[i].t_flag_s[f] == b[i].t_flag_s[f]);
    flagged += b[i].flags != 0;
    if (b[i].flags & kFlagFlyby) CHECK(a[i].flyby_min_m == b[i].flyby_min_m);
    if (b[i].min_surface_m < sc->collision.report_distance_m) {
      ++near;
      CHECK(a[i].min_surface_m == b[i].min_surface_m);
      CHECK(a[i].t_min_surface_s == b[i].t_min_surface_s);
    } else {
      ++far;
      CHECK(a[i].min_surface_m >= b[i].min_surface_m);
    }
    // the run's last update checks every pair
    if (all.time_s() >= sc->sim.t_end_s) CHECK(a[i].cog_distance_m == b[i].cog_distance_m);
  }
  MESSAGE(sc->name << ": " << near << " pairs below the report distance, " << far
                   << " never nearer, " << flagged << " flagged; pair checks "
                   << cal.clearance().pair_checks() << " (calendar) vs "
                   << all.clearance().pair_checks() << " (every pair, every update); kicks "
                   << cal.clearance().schedule_kicks());
  CHECK(cal.clearance().pair_checks() < all.clearance().pair_checks());
}

}  // namespace

TEST_CASE("the pairs' calendar gives the all-pairs verdicts and minima (vega_ssms, collision)") {
  for (const char* f : {"/scenarios/vega_ssms.json", "/scenarios/collision_case.json"}) {
    const LoadResult r = load_scenario_file(std::string(MAST_SOURCE_DIR) + f);
    REQUIRE(r.ok());
    check_calendar_matches_all_pairs(r.scenario);
  }
}

TEST_CASE("the pairs' calendar gives the all-pairs verdicts and minima (rideshare, 30 payloads)") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/rideshare_150.json");
  REQUIRE(r.ok());
  auto sc = std::make_shared<Scenario>(*r.scenario);
  sc->payloads.resize(30);
  check_calendar_matches_all_pairs(sc);
}

TEST_CASE("the pairs' calendar for bodies moved by gravity alone gives the all-pairs verdicts") {
  // eight free payloads from t = 0 around an upper stage, no drag, J3: pairs on relative-motion
  // ellipses and along-track drifts (a radial offset of x drifts 1.5 n x along track), so that
  // they approach, pass within a few metres and recede under the gravity gradient alone; their
  // pairs are scheduled from the gradient between them, not from the bodies' slacks, and a
  // kick of either does not bring them (sim/pair_schedule.hpp). The last two start 70 m apart
  // across the orbit plane at rest relative to each other (beyond the zone: far, closing at
  // nothing): the gradient alone brings them together, 3 m apart along track, a quarter of an
  // orbit later; without the gradient's bound their pair would next be due after the run.
  std::string payloads;
  const double pos[10][3] = {{0, 0, -20},  {300, 0, 0},   {-250, 8, 15},  {120, -5, -12},
                             {-60, 30, 4}, {40, 2, 6},    {-180, -3, -9}, {12, 0, 2},
                             {500, 35, 0}, {503, -35, 0}};
  const double vel[10][3] = {{0.0, 0, 0},   {0, 0, 0.02},  {0.01, 0, 0}, {-0.005, 0, 0.003},
                             {0, -0.01, 0}, {0.002, 0, 0}, {0, 0, 0.01}, {0, 0, 0},
                             {0, 0, 0},     {0, 0, 0}};
  for (int i = 0; i < 10; ++i) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  R"(%s{"name": "sat_%d", "mass_kg": %d, "moi_kgm2": [0.3, 0.35, 0.25],
        "shapes": [{"type": "box", "size_m": [0.4, 0.4, 0.5]}],
        "initial_lvlh": {"pos_m": [%g, %g, %g], "vel_mps": [%g, %g, %g],
                         "rate_body_dps": [%d, 1, 0.5]}})",
                  i ? ",\n" : "", i, 10 + i, pos[i][0], pos[i][1], pos[i][2], vel[i][0],
                  vel[i][1], vel[i][2], i % 3);
    payloads += buf;
  }
  const std::string text =
      test::coast_scenario_text("gravity_only", 6000, 60, "j3", 700000, 0.01, 98, 0.2, payloads);
  const LoadResult r = load_scenario_text(text);
  for (const Diagnostic& e : r.errors) MESSAGE(e.path << ": " << e.message);
  REQUIRE(r.ok());
  check_calendar_matches_all_pairs(r.scenario);
  // the pairs came near (the case is not vacuous): the last two within 5 m of each other
  Simulation sim(r.scenario);
  sim.run_to_end();
  const PairState& p = pair(sim, 9, 10);
  MESSAGE("the pair brought together by the gradient: " << p.min_surface_m << " m at "
                                                          << p.t_min_surface_s << " s");
  CHECK(p.min_surface_m < 10.0);
  CHECK(p.t_min_surface_s > 1000.0);
}

TEST_CASE("a body moved by gravity alone and the upper stage: the pair's bound without kicks") {
  // a free payload 150 m across the orbit plane from the upper stage and 4 m along track, at
  // rest relative to it: gravity alone brings it through the orbit plane past the stage a
  // quarter of an orbit later. The payload is moved by gravity alone, so it is never kicked;
  // its pair with the stage (not such a body) is bounded by the stage's slack and the
  // payload's own drift from the reference point over a horizon of at most 190 s, G D_f T
  // (sim/pair_schedule.hpp). The calendar's verdicts are the all-pairs ones, and the pass is
  // found (the pair starts beyond its zone, the report distance of 50 m).
  const std::string payloads = R"({"name": "sat", "mass_kg": 12, "moi_kgm2": [0.3, 0.35, 0.25],
        "shapes": [{"type": "box", "size_m": [0.4, 0.4, 0.5]}],
        "initial_lvlh": {"pos_m": [4, 150, 0], "vel_mps": [0, 0, 0],
                         "rate_body_dps": [1, 1, 0.5]}})";
  const std::string text =
      test::coast_scenario_text("gravity_and_stage", 3000, 60, "j3", 700000, 0.001, 98, 0.2, payloads);
  const LoadResult r = load_scenario_text(text);
  for (const Diagnostic& e : r.errors) MESSAGE(e.path << ": " << e.message);
  REQUIRE(r.ok());
  check_calendar_matches_all_pairs(r.scenario);
  Simulation sim(r.scenario);
  sim.run_to_end();
  const PairState& p = pair(sim, 0, 1);
  MESSAGE("the payload past the stage: " << p.min_surface_m << " m at " << p.t_min_surface_s
                                         << " s; " << sim.clearance().pair_checks() << " checks");
  CHECK(p.min_surface_m < 10.0);
  CHECK(p.t_min_surface_s > 1000.0);
}
