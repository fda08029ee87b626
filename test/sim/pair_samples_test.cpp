// The clearance monitor's own samples of a pair (sim/pair_samples.hpp): the windows about the
// events, their bounds, and, in runs, samples that bracket the reported minimum and reproduce
// it: the analytic near miss and vega_ssms's fly-by of micro_1 past micro_3.

#include "sim/pair_samples.hpp"

#include <doctest/doctest.h>

#include <cmath>

#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

PairSample check_at(double t, double d) {
  PairSample s;
  s.t_s = t;
  s.surface_m = d;
  s.cog_m = d + 1.0;
  s.exact = true;
  return s;
}

const PairState& pair(const Simulation& sim, int a, int b) {
  for (const PairState& p : sim.clearance().pairs())
    if (p.a == a && p.b == b) return p;
  FAIL("no such pair");
  return sim.clearance().pairs().front();
}

// the checks (kind check) of a pair's kept samples
std::vector<PairSample> checks(const PairState& p) {
  std::vector<PairSample> out;
  for (const PairSample& s : p.samples.kept())
    if (s.kind == PairSampleKind::kCheck) out.push_back(s);
  return out;
}

// the kept samples bracket t_min_surface_s and reproduce min_surface_m
void check_minimum_reproduced(const PairState& p) {
  const std::vector<PairSample> kept = p.samples.kept();
  REQUIRE(!kept.empty());
  double m = kept[0].surface_m, t_m = kept[0].t_s;
  bool before = false, after = false;
  for (const PairSample& s : kept) {
    if (s.surface_m < m) m = s.surface_m, t_m = s.t_s;
    before = before || (s.kind == PairSampleKind::kCheck && s.t_s < p.t_min_surface_s);
    after = after || (s.kind == PairSampleKind::kCheck && s.t_s > p.t_min_surface_s);
  }
  CHECK(m == p.min_surface_m);
  CHECK(t_m == p.t_min_surface_s);
  CHECK(before);
  CHECK(after);
  for (std::size_t k = 1; k < kept.size(); ++k) CHECK(kept[k - 1].t_s <= kept[k].t_s);
}

}  // namespace

TEST_CASE("the samples within +-60 s of an event are kept, the others are not") {
  PairSampleLog log;
  for (int k = 0; k <= 1000; ++k) {
    log.add(check_at(k, 50.0 + std::abs(k - 500.0) * 0.01));
    if (k == 501) log.mark(500.0);  // the local minimum is seen a check after it
  }
  const auto kept = log.kept();
  REQUIRE(kept.size() == 121);  // 440 .. 560
  CHECK(kept.front().t_s == 440.0);
  CHECK(kept.back().t_s == 560.0);
  CHECK(!log.thinned());
}

TEST_CASE("a pair's smallest sample is kept with its neighbours, outside any window") {
  PairSampleLog log;
  // receding from the first check: no local minimum, no event
  for (int k = 0; k < 500; ++k) log.add(check_at(10.0 + k, 0.5 + 0.1 * k));
  const auto kept = log.kept();
  REQUIRE(kept.size() == 2);
  CHECK(kept[0].t_s == 10.0);
  CHECK(kept[0].surface_m == 0.5);
  CHECK(kept[1].t_s == 11.0);
  // a refined minimum between two checks: it and the checks either side
  PairSampleLog b;
  for (int k = 0; k < 10; ++k) b.add(check_at(k, std::abs(k - 4.6) + 1.0));
  PairSample r = check_at(4.6, 1.0);
  r.kind = PairSampleKind::kRefined;
  b.add(r);
  for (int k = 10; k < 20; ++k) b.add(check_at(k, std::abs(k - 4.6) + 1.0));
  const auto kb = b.kept();
  REQUIRE(kb.size() == 3);
  CHECK(kb[0].t_s == 4.0);
  CHECK(kb[1].kind == PairSampleKind::kRefined);
  CHECK(kb[2].t_s == 5.0);
}

TEST_CASE("bounds: a 1 ms pair is thinned to the window cap, keeping its event and minimum") {
  PairSampleLog log;
  const double t_min = 100.0003;
  for (int k = 0; k <= 200000; ++k) {
    const double t = k * 1e-3;
    log.add(check_at(t, 1.0 + std::abs(t - t_min)));
    if (k == 100001) log.mark(t_min);
  }
  const auto kept = log.kept();
  MESSAGE(kept.size() << " samples kept of 120001 in the window");
  CHECK(log.thinned());
  CHECK(kept.size() <= kMaxPairSamplesPerWindow + kMaxPairSamplesRecent + 3);
  // the history before the event reaches back at most kMaxPairSamplesRecent checks
  CHECK(kept.front().t_s >= t_min - kMaxPairSamplesRecent * 1e-3 - 1e-3);
  CHECK(kept.back().t_s <= t_min + kPairSampleWindowS + 1e-3);
  CHECK(kept.back().t_s >= t_min + kPairSampleWindowS - 0.5);  // one stride (< 0.5 s) short
  // every check within 0.1 s of the event stays (200 at 1 ms), the smallest among them (at
  // 100.000 s, 0.3 ms from the minimum)
  int near = 0;
  double m = 1e9;
  for (const PairSample& s : kept) {
    near += std::abs(s.t_s - t_min) <= 0.1 - 1e-9;
    m = std::min(m, s.surface_m);
  }
  CHECK(near >= 199);
  CHECK(m == doctest::Approx(1.0003).epsilon(1e-9));
  // windows: at most kMaxPairSampleWindows, the closest kept
  PairSampleLog many;
  for (int w = 0; w < 40; ++w) {
    const double te = 1000.0 * w + 500.0, dmin = 2.0 + std::abs(w - 25.0);
    for (int k = 0; k < 1000; ++k) many.add(check_at(1000.0 * w + k, dmin + std::abs(k - 500.0)));
    many.mark(te);
  }
  std::set<int> windows;
  for (const PairSample& s : many.kept()) windows.insert(static_cast<int>(s.t_s / 1000.0));
  CHECK(windows.size() <= kMaxPairSampleWindows + 1);
  CHECK(windows.count(25) == 1);  // the closest (2 m)
  CHECK(windows.count(0) == 0);   // the farthest (27 m) was dropped
  CHECK(many.thinned());
}

TEST_CASE("near miss: the samples bracket the 0.30 m minimum and reproduce it") {
  // as clearance_test's near miss: a 0.2 m ball flies straight at 0.5 m/s past a 0.5 m sphere,
  // its track 1.0 m from the centre, gravity off: surface distance
  // d(t) = sqrt(1 + (0.5 (t - 20.37))^2) - 0.7, minimum 0.30 m at 20.37 s
  auto sc = test::single_body_scenario(test::table4_elements(), GravityModel::kNone, 60.0);
  sc->sim.output_dt_s = 1.0;
  sc->upper_stage.shapes = {test::sphere(0.5)};
  sc->upper_stage.initial_attitude_frame = AttitudeFrame::kLvlh;
  PayloadSpec ball;
  ball.name = "ball";
  ball.mass.mass_kg = 10.0;
  ball.mass.inertia_cog_kgm2 = Mat3::Identity() * 0.1;
  ball.shapes = {test::sphere(0.2)};
  const OrbitalElements el = test::table4_elements();
  const double n = std::sqrt(EarthConstants{}.mu_m3ps2 / std::pow(el.semi_major_axis_m, 3));
  const Vec3 r0(-10.185, 0.0, -1.0), w_lvlh(0.0, -n, 0.0);
  FreeInitialSpec f;
  f.pos_lvlh_m = r0;
  f.vel_lvlh_mps = Vec3(0.5, 0.0, 0.0) - w_lvlh.cross(r0);
  ball.free_initial = f;
  sc->payloads.push_back(ball);
  Simulation sim(sc);
  sim.run_to_end();
  const PairState& p = pair(sim, 0, 1);
  REQUIRE((p.flags & kFlagFlyby));
  check_minimum_reproduced(p);
  // consistent minima: the summary's, the fly-by refinement's, the samples'
  CHECK(p.flyby_min_m == p.min_surface_m);
  CHECK(p.t_flyby_s == p.t_min_surface_s);
  // the refined minimum is the analytic one within the refinement's step: a sub-step within
  // refine_dt_s / 2 of 20.37 s misses it by at most v^2 (dt/2)^2 / (2 * 1 m) = 3e-8 m (plus
  // the straight line's bending by the ball's 1e-6 m/s^2 of... nothing: gravity is off)
  const auto kept = p.samples.kept();
  int refined = 0;
  for (const PairSample& s : kept) refined += s.kind == PairSampleKind::kRefined;
  CHECK(refined >= 1);
  CHECK(std::abs(p.min_surface_m - 0.30) < 1e-6);
  CHECK(std::abs(p.t_min_surface_s - 20.37) < 1e-3);
  // every check is one of the analytic curve's values, and all of them are kept (the run is
  // shorter than the window: the pair's only pair, every check of the monitor)
  const auto cs = checks(p);
  CHECK(static_cast<long long>(cs.size()) == sim.clearance().pair_checks());
  double worst = 0.0;
  for (const PairSample& s : cs) {
    const double x = 0.5 * (s.t_s - 20.37);
    worst = std::max(worst, std::abs(s.surface_m - (std::sqrt(1.0 + x * x) - 0.7)));
    CHECK(s.rel_speed_mps == doctest::Approx(0.5).epsilon(1e-6));
  }
  MESSAGE(cs.size() << " checks, largest difference from the analytic distance " << worst
                    << " m; refined minimum " << p.min_surface_m << " m at " << p.t_min_surface_s);
  CHECK(worst < 1e-6);
}

TEST_CASE("vega_ssms: micro_1 / micro_3's fly-by, samples through the reported minimum") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/vega_ssms.json");
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  sim.run_to_end();
  int a = -1, b = -1;
  for (int i = 0; i < sim.body_count(); ++i) {
    if (sim.body_name(i) == "micro_1") a = i;
    if (sim.body_name(i) == "micro_3") b = i;
  }
  const PairState& p = pair(sim, a, b);
  REQUIRE((p.flags & kFlagFlyby));
  check_minimum_reproduced(p);
  CHECK(p.flyby_min_m == p.min_surface_m);
  // the checks either side of the minimum: each is above it by no more than the monitor's
  // closing-speed bound times its distance in time (|dv| + |w_a| r_a + |w_b| r_b, the bound of
  // the conservative advancement; rates below 0.1 rad/s, radii below 1 m)
  const auto cs = checks(p);
  const PairSample* before = nullptr;
  const PairSample* after = nullptr;
  for (const PairSample& s : cs) {
    if (s.t_s < p.t_min_surface_s) before = &s;
    if (s.t_s > p.t_min_surface_s && !after) after = &s;
  }
  REQUIRE(before);
  REQUIRE(after);
  for (const PairSample* s : {before, after}) {
    const double bound = (s->rel_speed_mps + 2 * 0.1 * 1.0) * std::abs(s->t_s - p.t_min_surface_s);
    CHECK(s->surface_m >= p.min_surface_m);
    CHECK(s->surface_m - p.min_surface_m <= bound);
  }
  // the window spans the flag's rise (3550.23 s) to 60 s after the minimum
  CHECK(cs.front().t_s <= p.t_flag_s[3]);
  CHECK(cs.back().t_s >= p.t_min_surface_s + kPairSampleWindowS - 1.0);
  MESSAGE("micro_1/micro_3: minimum "
          << p.min_surface_m << " m at " << p.t_min_surface_s << " s; checks at " << before->t_s
          << " s (" << before->surface_m << " m) and " << after->t_s << " s (" << after->surface_m
          << " m); " << p.samples.kept().size() << " samples kept");
}
