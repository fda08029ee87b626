// One step (sim/step.cpp): steps end exactly on every action, output time and the end time,
// return true exactly at output times and the end, fine steps while a body is in ODE, coast
// steps otherwise; and a look-ahead moves a scratch copy without touching the run.

#include <doctest/doctest.h>

#include <cmath>

#include "scenario/load_scenario.hpp"
#include "sim/assemble.hpp"
#include "sim/body_state.hpp"
#include "sim/step.hpp"

using namespace mast;

namespace {

struct Demo {
  std::shared_ptr<Scenario> sc;
  SimulationOptions options;
  SimData d;
  OdeWorld w;
  Demo() {
    const LoadResult r =
        load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/single_separation.json");
    REQUIRE(r.ok());
    sc = std::make_shared<Scenario>(*r.scenario);
    sc->sim.output_dt_s = 7.0;
    assemble(model(), d, w);
  }
  SimModel model() const { return {*sc, options}; }
};

}  // namespace

TEST_CASE("step: exact stops, the output flag, fine steps in ODE and coast steps outside") {
  Demo f;
  const SimModel m = f.model();
  const double t_end = f.sc->sim.t_end_s, dt_out = f.sc->sim.output_dt_s;
  const double fine = f.sc->sim.step.separation_dt_s, coast = f.sc->sim.step.coast_dt_s;
  int outputs = 0;
  double t_prev = 0.0;
  bool saw_fine = false, saw_coast = false, saw_long = false;
  while (!finished(m, f.d)) {
    const bool in_ode = f.w.body_count() > 0;
    // (every body moved by gravity alone: the step goes on to the next grid time a pair check
    // is due at, a whole number of coast steps)
    const bool drift_free = f.d.clearance.all_drift_free();
    const double due_check = f.d.clearance.next_due_s();
    const bool due = step(m, f.d, f.w, t_end);
    const double t = f.d.t_s, h = t - t_prev;
    REQUIRE(h > 0.0);
    if (in_ode) {
      // (near a stop: one step of up to 1.5 dt, or two equal ones)
      CHECK(h <= 1.5 * fine + 1e-12);
      saw_fine = true;
    } else if (h > coast + 1e-12) {
      // a longer step: only when no body is kicked and no check is due before its end, which
      // is a grid time (or a stop)
      CHECK(drift_free);
      CHECK(due_check >= t - coast);
      const bool on_grid = std::abs(t / coast - std::round(t / coast)) < 1e-9;
      const bool on_output = std::abs(t / dt_out - std::round(t / dt_out)) < 1e-9;
      CHECK((on_grid || on_output || t >= t_end));
      saw_long = true;
    } else {
      saw_coast = saw_coast || h > 10.0 * fine;
    }
    // an output time is never stepped over
    CHECK(std::floor(t_prev / dt_out + 1e-9) >= std::floor(t / dt_out - 1e-9) - 1.0);
    const bool on_output = std::abs(t / dt_out - std::round(t / dt_out)) < 1e-9 && t > 0.0;
    CHECK(due == (on_output || t >= t_end));
    outputs += due;
    t_prev = t;
  }
  CHECK(f.d.t_s == t_end);
  CHECK(saw_fine);
  CHECK(saw_coast);
  MESSAGE("steps longer than the coast step (every body moved by gravity alone): "
          << (saw_long ? "some" : "none"));
  CHECK(outputs == static_cast<int>(std::floor(t_end / dt_out)) + (std::fmod(t_end, dt_out) != 0.0));
  // a finished run takes no step
  CHECK_FALSE(step(m, f.d, f.w, t_end));
}

TEST_CASE("look_ahead: a scratch copy moves on, the run does not") {
  Demo f;
  const SimModel m = f.model();
  // to the coast after the separation (nothing in ODE)
  while (f.d.t_s < 30.0) step(m, f.d, f.w, 30.0);
  REQUIRE(f.w.body_count() == 0);
  const double t0 = f.d.t_s;
  const BodyStateEci before = body_state_eci(f.d, 1);
  SimData scratch = f.d;
  look_ahead(m, scratch, f.w, t0 + 0.4);
  CHECK(scratch.t_s == t0 + 0.4);
  const BodyStateEci ahead = body_state_eci(scratch, 1);
  // it moved by the mean of its velocities times dt (the trapezoid: error ~ jerk dt^3 / 12)
  const Vec3 mean_v = 0.5 * (before.vel_eci_mps + ahead.vel_eci_mps);
  CHECK((ahead.pos_eci_m - before.pos_eci_m - 0.4 * mean_v).norm() < 1e-4);
  CHECK((ahead.pos_eci_m - before.pos_eci_m).norm() > 1.0);
  // the run is where it was
  CHECK(f.d.t_s == t0);
  CHECK(body_state_eci(f.d, 1).pos_eci_m == before.pos_eci_m);
  // and taking the step for real lands where the look-ahead said (the free body's own clock)
  step(m, f.d, f.w, t0 + 0.4);
  CHECK(f.d.t_s == t0 + 0.4);
  CHECK((body_state_eci(f.d, 1).pos_eci_m - ahead.pos_eci_m).norm() < 1e-9);
}
