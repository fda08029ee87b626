// The clearance stage (sim/stage_clearance.cpp) on a fly-by of two free spheres crossing on
// straight lines (gravity off): while another payload sits in its 1 ms separation window (the
// free bodies read from their dense output at every 1 ms step) and without it (coast steps cut
// by the conservative bound, the minimum refined between checks), the minimum comes out at the
// analytic distance and time.

#include <doctest/doctest.h>

#include <cmath>

#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

using namespace mast;

namespace {

// two 0.2 m spheres placed in the stage's LVLH frame at t = 0: A 30 m along x, B 10 m beyond
// it and 2 m to the side, closing at 0.37 m/s: they pass ~1.6 m apart (surfaces) near 27 s,
// while the payload "sat" (window from t_sep - 1 s) is on its joint in ODE
std::string scenario(bool window_during_flyby) {
  const double t_sep = window_during_flyby ? 27.3 : 50.0;
  return R"({
  "schema_version": 1, "name": "flyby_in_window",
  "simulation": {"t_end_s": 60, "output_dt_s": 10,
                 "step": {"coast_dt_s": 1.0, "separation_dt_s": 0.001,
                          "pre_separation_window_s": 1.0},
                 "environment": {"gravity_model": "none"}},
  "upper_stage": {"name": "upper_stage", "mass_kg": 800, "moi_kgm2": [400, 420, 300],
                  "shapes": [{"type": "box", "size_m": [1.6, 1.6, 2.0]}],
                  "initial": {"orbit": {"altitude_m": 600000, "eccentricity": 0,
                                        "inclination_deg": 97.8, "raan_deg": 0,
                                        "arg_latitude_deg": 0}}},
  "payloads": [
    {"name": "sat", "mass_kg": 100, "cog_body_m": [0, 0, 0.4], "moi_kgm2": [10, 11, 8],
     "shapes": [{"type": "box", "size_m": [0.6, 0.6, 0.8], "pos_m": [0, 0, 0.4]}],
     "attachment": {"point_us_m": [0, 0, 1.0], "normal_us": [0, 0, 1]},
     "separation": {"t_sep_s": )" + std::to_string(t_sep) + R"(, "t_act_s": 0.01,
       "actuators": [{"model": "cosine", "pos_us_m": [0, 0, 1.0], "f_max_n": 200, "k_npm": 20000}]}},
    {"name": "ball_a", "mass_kg": 5, "moi_kgm2": [0.1, 0.1, 0.1],
     "shapes": [{"type": "sphere", "radius_m": 0.2}],
     "initial_lvlh": {"pos_m": [30, 0, 0], "vel_mps": [0, 0, 0]}},
    {"name": "ball_b", "mass_kg": 5, "moi_kgm2": [0.1, 0.1, 0.1],
     "shapes": [{"type": "sphere", "radius_m": 0.2}],
     "initial_lvlh": {"pos_m": [40, 0, 2], "vel_mps": [-0.37, 0, 0]}}]
})";
}

struct Result {
  double min_m, t_min_s;
  bool in_ode_at_flyby;
};

Result run(bool window, bool ode_windows) {
  const LoadResult r = load_scenario_text(scenario(window));
  for (const Diagnostic& e : r.errors) MESSAGE(e.path << ": " << e.message);
  REQUIRE(r.ok());
  SimulationOptions o;
  o.ode_windows = ode_windows;
  Simulation sim(r.scenario, o);
  const int a = sim.body_index("ball_a"), b = sim.body_index("ball_b");
  // at the fly-by's time, is anything in ODE?
  sim.advance_to(27.0);
  const bool ode = sim.body_in_ode(0);
  sim.run_to_end();
  for (const PairState& p : sim.clearance().pairs())
    if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return {p.min_surface_m, p.t_min_surface_s, ode};
  FAIL("pair not found");
  return {};
}

}  // namespace

TEST_CASE("a fly-by of two free bodies during another payload's window: refined to the analytic minimum") {
  // B's x offset from A is 10 m in LVLH at t = 0 (the LVLH frame rotates with the orbit but,
  // gravity off, both move on straight lines in ECI: their relative motion is the LVLH
  // velocity plus the frame's rotation at t = 0, w x r). The analytic minimum follows from
  // the same two straight lines, computed here from the run's own initial states.
  const LoadResult r = load_scenario_text(scenario(true));
  for (const Diagnostic& e : r.errors) MESSAGE(e.path << ": " << e.message);
  REQUIRE(r.ok());
  Simulation s0(r.scenario);
  const int a = s0.body_index("ball_a"), b = s0.body_index("ball_b");
  const Vec3 dr = s0.body_state_eci(b).pos_eci_m - s0.body_state_eci(a).pos_eci_m;
  const Vec3 dv = s0.body_state_eci(b).vel_eci_mps - s0.body_state_eci(a).vel_eci_mps;
  const double t_star = -dr.dot(dv) / dv.squaredNorm();
  const double d_star = (dr + t_star * dv).norm() - 0.4;
  REQUIRE(t_star > 26.3);
  REQUIRE(t_star < 28.3);

  // the window on ODE's fixed joint (1 ms ODE steps through the fly-by), and rigid (no ODE)
  const Result with = run(true, true), without = run(false, true), rigid = run(true, false);
  MESSAGE("analytic " << d_star << " m at " << t_star << " s; with the window " << with.min_m
                      << " m at " << with.t_min_s << " s; without " << without.min_m << " m at "
                      << without.t_min_s << " s");
  CHECK(with.in_ode_at_flyby);
  CHECK_FALSE(without.in_ode_at_flyby);
  // refine_dt_s = 1 ms: the sampled minimum of |r0 + v t| is within (v dt)^2 / (8 d) ~ 1e-8 m
  CHECK(std::abs(with.min_m - d_star) < 1e-6);
  CHECK(std::abs(with.t_min_s - t_star) < 2e-3);
  CHECK(std::abs(without.min_m - d_star) < 1e-6);
  CHECK(std::abs(without.t_min_s - t_star) < 2e-3);
  CHECK_FALSE(rigid.in_ode_at_flyby);
  CHECK(std::abs(rigid.min_m - d_star) < 1e-6);
  CHECK(std::abs(rigid.t_min_s - t_star) < 2e-3);
}
