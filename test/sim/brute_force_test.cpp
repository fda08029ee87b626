// The brute-force baseline (SimulationOptions::brute_force, mast run --brute-force) against the
// normal multi-rate run, and one Simulation (one ODE world) reused across runs.

#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "mc/dispersion.hpp"
#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"
#include "sim/simulation.hpp"

using namespace mast;

namespace {

std::shared_ptr<const Scenario> small_scenario(const std::string& dispersions = "") {
  return test::load_text_ok(test::small_campaign_scenario_json(dispersions));
}

// the small scenario with an AOCS: detumble from 2 s, LVLH hold from 30 s, a 0.5 m/s delta-v
// at 40 s (after both separations), so that the brute force's stack carries every load kind
std::shared_ptr<const Scenario> small_scenario_with_aocs() {
  auto sc = std::make_shared<Scenario>(*small_scenario());
  AocsSpec& a = sc->aocs;
  a.enabled = true;
  a.torque_limit_nm = Vec3(20, 20, 20);
  a.thrust_n = 400.0;
  AttitudeCommand detumble;
  detumble.t_s = 2.0;
  detumble.mode = AttitudeMode::kDetumble;
  AttitudeCommand hold;
  hold.t_s = 30.0;
  hold.mode = AttitudeMode::kLvlhHold;
  a.attitude = {detumble, hold};
  OrbitCommand dv;
  dv.t_s = 40.0;
  dv.mode = OrbitMode::kDeltaV;
  dv.dv_frame = DeltaVFrame::kLvlh;
  dv.dv_mps = Vec3(0.5, 0, 0);
  a.orbit = {dv};
  return sc;
}

bool same_state(const RigidState& a, const RigidState& b) {
  return a.pos_m == b.pos_m && a.vel_mps == b.vel_mps && a.rate_body_radps == b.rate_body_radps &&
         a.quat_body_to_eci.coeffs() == b.quat_body_to_eci.coeffs();
}

}  // namespace

TEST_CASE("brute force: a fixed 1 ms step, every payload on its joint from t = 0, GJK on every pair") {
  const auto sc = small_scenario();
  SimulationOptions o;
  o.brute_force = true;
  Simulation brute(sc, o);
  // at t = 0 both payloads (windows at 9.8 s and 19.8 s) are ODE bodies on their fixed joints
  for (int b = 1; b < brute.body_count(); ++b) {
    CHECK(brute.body_in_ode(b));
    CHECK(brute.payload_phase(b) == PayloadPhase::kJointed);
  }
  CHECK(brute.body_in_ode(0));
  brute.advance_to(5.0);
  // the 1 ms steps add up to 5 s within rounding: the last one ends at 5 s or a hair beyond
  // (then 5 s is looked ahead to from the 4999th)
  CHECK(std::llabs(brute.steps_taken() - 5000) <= 1);
  CHECK(brute.time_s() == 5.0);
  CHECK(brute.joint_loads().empty());  // none before a window starts
  brute.run_to_end();
  CHECK(brute.steps_taken() == std::llround(sc->sim.t_end_s / 1e-3));
  // without a broad phase every active pair gets GJK at every step: sat_a vs the stage from
  // its free time on, nano_b vs the stage and vs sat_a likewise
  std::int64_t expected = 0;
  for (const PairState& p : brute.clearance().pairs())
    if (p.active) expected += std::llround((sc->sim.t_end_s - p.t_active_s) / 1e-3) + 1;
  CHECK(brute.clearance().narrow_checks() >= expected - 3);
  Simulation normal(sc);
  normal.run_to_end();
  CHECK(normal.clearance().narrow_checks() < brute.clearance().narrow_checks() / 10);
  CHECK(normal.steps_taken() * 20 < brute.steps_taken());
}

TEST_CASE("brute force: the same minima, verdicts and separations as the normal run") {
  for (const bool with_aocs : {false, true}) {
    CAPTURE(with_aocs);
    const auto sc = with_aocs ? small_scenario_with_aocs() : small_scenario();
    Simulation normal(sc);
    SimulationOptions o;
    o.brute_force = true;
    Simulation brute(sc, o);
    if (with_aocs) {
      // detumbling the whole stack (both payloads still attached) from 2 s: the rate loop
      // scales its torque by the stack's inertia. With the upper stage's inertia alone (sat_a
      // makes the stack's ~1.5 times larger about x and y) the rates would differ by ~4 % at
      // 9.7 s; the loop's sampling (1 s vs 1 ms hold) accounts for ~1e-3
      normal.advance_to(9.7);
      brute.advance_to(9.7);
      const Vec3 wn = normal.body_state_eci(0).rate_body_radps;
      const Vec3 wb = brute.body_state_eci(0).rate_body_radps;
      MESSAGE("detumbling at 9.7 s: |w| " << wn.norm() << " rad/s, brute force differs by "
                                         << (wn - wb).norm() / wn.norm() << " (relative)");
      CHECK((wn - wb).norm() < 2e-3 * wn.norm());
    }
    normal.run_to_end();
    brute.run_to_end();
    REQUIRE(normal.clearance().pairs().size() == brute.clearance().pairs().size());
    for (size_t i = 0; i < normal.clearance().pairs().size(); ++i) {
      const PairState& n = normal.clearance().pairs()[i];
      const PairState& b = brute.clearance().pairs()[i];
      CAPTURE(i);
      CHECK(n.active == b.active);
      CHECK(n.flags == b.flags);
      // the acceptance of issue 10: within 1 mm or 0.1 %
      const double delta = std::abs(n.min_surface_m - b.min_surface_m);
      MESSAGE("pair " << normal.body_name(n.a) << "/" << normal.body_name(n.b) << ": min "
                      << n.min_surface_m << " m, brute force " << b.min_surface_m << " m, delta "
                      << delta * 1e3 << " mm");
      CHECK(delta <= std::max(1e-3, 1e-3 * b.min_surface_m));
    }
    REQUIRE(normal.separations().size() == brute.separations().size());
    for (size_t i = 0; i < normal.separations().size(); ++i) {
      const SeparationResult& n = normal.separations()[i];
      const SeparationResult& b = brute.separations()[i];
      // the actuation is stepped at 2 ms normally (the scenario's separation_dt_s), 1 ms here
      CHECK((n.rel_vel_eci_mps - b.rel_vel_eci_mps).norm() <= 1e-3 * n.rel_vel_eci_mps.norm());
      CHECK(std::abs(n.t_release_s - b.t_release_s) < 1e-9);
    }
    // the AOCS saw the same rigid stack: the burn's delta-v and the final attitude agree
    if (with_aocs) {
      CHECK((normal.burn_dv_achieved_eci_mps() - brute.burn_dv_achieved_eci_mps()).norm() < 1e-3);
      const double angle = normal.body_state_eci(0).quat_body_to_eci.angularDistance(
          brute.body_state_eci(0).quat_body_to_eci);
      // (the LVLH hold from 30 s converges with a 22 s time constant from attitudes that the
      // different sampling of the detumbling left 1e-3 apart)
      MESSAGE("upper stage attitude, normal vs brute force at the end: " << angle << " rad");
      CHECK(angle < 2e-3);
    }
  }
}

TEST_CASE("a Simulation reused for another run equals a new one bit for bit") {
  const auto nominal = small_scenario(R"([
    {"target": "*", "parameter": "mass_kg", "sigma": 0.02, "relative": true},
    {"target": "*", "parameter": "t_sep_s", "sigma": 0.01},
    {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.05, "relative": true}
  ])");
  DrawRecord d;
  const auto run0 = apply_dispersions(*nominal, 3, 0, d);
  const auto run7 = apply_dispersions(*nominal, 3, 7, d);
  SimulationOptions o;
  o.record_joint_loads = false;
  o.ode_windows = true;  // windows on ODE's fixed joints: the world holds bodies and joints
  Simulation reused(run0, o);
  // stop the first run mid-way, with bodies and joints in the world (a window is open)
  reused.advance_to(nominal->payloads[0].separation.t_sep_s - 0.05);
  REQUIRE(reused.body_in_ode(1));
  reused.reset(run7);
  Simulation fresh(run7, o);
  for (double t = 1.0; t <= nominal->sim.t_end_s; t += 1.0) {
    reused.advance_to(t);
    fresh.advance_to(t);
    for (int b = 0; b < fresh.body_count(); ++b)
      REQUIRE(same_state(reused.body_state_relative(b), fresh.body_state_relative(b)));
  }
  CHECK(reused.steps_taken() == fresh.steps_taken());
  for (size_t i = 0; i < fresh.clearance().pairs().size(); ++i) {
    CHECK(reused.clearance().pairs()[i].min_surface_m == fresh.clearance().pairs()[i].min_surface_m);
    CHECK(reused.clearance().pairs()[i].flags == fresh.clearance().pairs()[i].flags);
  }
  REQUIRE(reused.separations().size() == fresh.separations().size());
  for (size_t i = 0; i < fresh.separations().size(); ++i)
    CHECK(reused.separations()[i].rel_vel_eci_mps == fresh.separations()[i].rel_vel_eci_mps);
  CHECK(reused.events().size() == fresh.events().size());
}
