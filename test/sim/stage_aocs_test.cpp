// The AOCS stage (sim/stage_aocs.cpp): a discrete controller on its own clock
// (/aocs/controller/rate_hz): the torque changes only on its ticks, the steps end on them, and
// the results do not depend on how the run is cut into steps (issue 16's AOCS bullet).

#include <doctest/doctest.h>

#include <cmath>

#include "core/frames.hpp"
#include "sim/simulation.hpp"
#include "sim/stages.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

// an upper stage in LVLH hold from a tumble: the torque changes at every tick
std::shared_ptr<Scenario> held_stage(double rate_hz, double output_dt_s, double coast_dt_s) {
  auto sc = test::single_body_scenario(test::table4_elements(), GravityModel::kJ3, 300.0);
  sc->sim.output_dt_s = output_dt_s;
  sc->sim.step.coast_dt_s = coast_dt_s;
  sc->upper_stage.mass.mass_kg = 1700.0;
  sc->upper_stage.mass.inertia_cog_kgm2 = inertia_from_moi_poi({4800, 4850, 900}, {10, -20, 5});
  sc->upper_stage.initial_rate_body_radps = Vec3(0.5, -0.3, 0.2) * kDegToRad;
  sc->aocs.enabled = true;
  sc->aocs.rate_hz = rate_hz;
  sc->aocs.torque_limit_nm = Vec3(200, 200, 200);
  AttitudeCommand hold;
  hold.t_s = 0.0;
  hold.mode = AttitudeMode::kLvlhHold;
  hold.quat_ref = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  sc->aocs.attitude = {hold};
  return sc;
}

bool on_tick(double t_s, double rate_hz) {
  const double k = std::nearbyint(t_s * rate_hz);
  return std::abs(k / rate_hz - t_s) <= 1e-9 / rate_hz;
}

}  // namespace

TEST_CASE("AOCS clock: the torque changes only on ticks, and every tick ends a step") {
  // a 0.4 Hz controller (ticks every 2.5 s) on a 1 s coast grid with outputs every 0.7 s
  const double rate = 0.4;
  Simulation sim(held_stage(rate, 0.7, 1.0));
  Vec3 held = sim.aocs_torque_body_nm();
  CHECK(held.norm() > 0.0);  // the first tick at t = 0
  int changes = 0, ticks = 0;
  double last_tick = 0.0;
  while (!sim.finished()) {
    sim.step();
    const double t = sim.time_s();
    if (on_tick(t, rate)) {
      ++ticks;
      // no tick skipped: the previous one 2.5 s before
      CHECK(t - last_tick == doctest::Approx(1.0 / rate).epsilon(1e-12));
      last_tick = t;
    }
    if (!(sim.aocs_torque_body_nm() == held)) {
      ++changes;
      CHECK(on_tick(t, rate));
      held = sim.aocs_torque_body_nm();
    }
  }
  MESSAGE(ticks << " ticks, the torque changed on " << changes);
  CHECK(ticks == 120);
  CHECK(changes >= 100);
}

TEST_CASE("AOCS clock: outputs, coast steps and a host's cuts do not change the controlled run") {
  // the same controlled stage cut into steps three ways: the ticks and held torques are the
  // same, only the RK4 steps between them differ (by far less than before: the hold spanned
  // whatever step the run was cut into, and its mid-hold prediction used that step)
  auto run = [](double output_dt_s, double coast_dt_s, double host_cut_s) {
    Simulation sim(held_stage(1.0, output_dt_s, coast_dt_s));
    if (host_cut_s > 0.0) {
      for (int k = 1; k * host_cut_s < 300.0; ++k) sim.advance_to(k * host_cut_s);
    }
    sim.advance_to(300.0);
    return sim.body_state_eci(0);
  };
  const BodyStateEci a = run(10.0, 1.0, 0.0);
  const BodyStateEci b = run(0.7, 1.0, 0.0);
  const BodyStateEci c = run(10.0, 0.5, 0.0);
  const BodyStateEci d = run(10.0, 1.0, 0.37);
  const double ab = attitude_error_rad(a.quat_body_to_eci, b.quat_body_to_eci).norm();
  const double ac = attitude_error_rad(a.quat_body_to_eci, c.quat_body_to_eci).norm();
  MESSAGE("attitude after 300 s of LVLH hold: outputs every 0.7 s " << ab << " rad, 0.5 s coast "
          "steps " << ac << " rad from the 1 s steps");
  CHECK(ab < 1e-9);
  CHECK(ac < 1e-9);
  // a host's cuts are looked ahead to: the run itself is the same, bit for bit
  CHECK(d.pos_eci_m == a.pos_eci_m);
  CHECK(d.vel_eci_mps == a.vel_eci_mps);
  CHECK(d.quat_body_to_eci.coeffs() == a.quat_body_to_eci.coeffs());
  CHECK(d.rate_body_radps == a.rate_body_radps);
}

TEST_CASE("AOCS clock: the next tick, and none while coasting with no torque") {
  auto sc = held_stage(2.0, 10.0, 1.0);
  Simulation sim(sc);
  CHECK(sim.next_aocs_tick_s() == 0.5);
  sim.advance_to(0.5);
  CHECK(sim.next_aocs_tick_s() == 1.0);
  sim.advance_to(0.75);  // looked ahead to: the run is still at 0.5
  CHECK(sim.time_s() == 0.75);
  CHECK(sim.next_aocs_tick_s() == 1.0);
  auto coast = held_stage(2.0, 10.0, 1.0);
  coast->aocs.attitude.front().mode = AttitudeMode::kCoast;
  Simulation idle(coast);
  CHECK(idle.aocs_torque_body_nm().isZero(0.0));
  CHECK(std::isinf(idle.next_aocs_tick_s()));
}
