// The ODE stage (sim/stage_ode.cpp): a composite spinning about a principal axis, gravity off,
// hands a side payload to ODE on its fixed joint for its window: the two ODE bodies keep the
// spin (the spin correction conserves the angular momentum) and the joint holds the payload on
// its circle, with the centripetal force m w^2 d (joint_loads, sampled every ODE step).

#include <doctest/doctest.h>

#include <cmath>

#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

#include "sim_fixture.hpp"

using namespace mast;

TEST_CASE("a spinning composite's window in ODE: spin kept, joint force m w^2 d") {
  const LoadResult r = load_scenario_text(test::side_payload_scenario(10.0));
  for (const Diagnostic& e : r.errors) MESSAGE(e.path << ": " << e.message);
  REQUIRE(r.ok());
  SimulationOptions o;
  o.ode_windows = true;  // (the default window is rigid: stage_rigid_window_test.cpp)
  Simulation sim(r.scenario, o);
  const double w = 10.0 * kDegToRad;
  // the payload's CoG is 0.8 + 0.3 m out along x; the composite's CoG is m d_p / (M + m) out
  const double m = 60.0, big_m = 900.0, x_p = 1.1;
  const double x_c = m * x_p / (m + big_m);
  const double d = x_p - x_c;
  sim.advance_to(0.25);
  const Vec3 l0 = sim.body_state_eci(0).quat_body_to_eci * sim.body_state_eci(0).rate_body_radps;
  sim.advance_to(2.4);  // in the window (0.5 s .. 2.5 s), before the command
  REQUIRE(sim.body_in_ode(0));
  REQUIRE(sim.body_in_ode(1));
  // both bodies still turn at w about ECI z (after ~1,900 ODE steps with the joint's
  // constraint correction: measured 2.7e-8 of w)
  for (int b = 0; b < 2; ++b) {
    const BodyStateEci s = sim.body_state_eci(b);
    CHECK((s.quat_body_to_eci * s.rate_body_radps - Vec3(0, 0, w)).norm() < 1e-7 * w);
  }
  CHECK((l0 - Vec3(0, 0, w)).norm() < 1e-12);
  // the joint's force on the payload: toward the axis, m w^2 d
  int samples = 0;
  double worst = 0.0;
  for (const JointLoadSample& j : sim.joint_loads()) {
    if (!j.joint_active || j.t_s < 1.0) continue;
    ++samples;
    worst = std::max(worst, std::abs(j.force_body_n.norm() - m * w * w * d));
  }
  MESSAGE(samples << " samples; |F| - m w^2 d = " << worst << " N at most (m w^2 d = "
                  << m * w * w * d << " N)");
  CHECK(samples > 1000);
  CHECK(worst < 1e-3 * m * w * w * d);
}
