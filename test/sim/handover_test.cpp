// The hand-overs (sim/handover.cpp): a payload leaving the composite for its window, its
// release and its way into free flight each conserve the linear and angular momentum of the
// whole, and keep every body where it was.

#include <doctest/doctest.h>

#include <cmath>

#include "sim/body_state.hpp"
#include "sim/handover.hpp"

#include "sim_fixture.hpp"

using namespace mast;

namespace {

struct Demo : test::AssembledRun {
  Demo() : AssembledRun(test::load_shipped("separation_demo.json")) {}
};

// momentum of the groups (those in ODE read from the world, as the run does)
Momentum momentum(Demo& f) {
  for (Group& g : f.d.groups)
    if (g.ode_body != kNoOde) g.state = f.w.read_body(g.ode_body);
  return total_momentum(f.d);
}

}  // namespace

namespace {

void handover_chain(bool ode_window) {
  CAPTURE(ode_window);
  Demo f;
  f.options.ode_windows = ode_window;
  const SimModel m = f.model();
  const int b = body_index(*f.sc, "mini_sat");
  REQUIRE(f.d.payloads[b].phase == PayloadPhase::kComposite);
  const Momentum p0 = momentum(f);
  std::vector<BodyStateEci> s0;  // every body, before
  for (int i = 0; i < static_cast<int>(f.d.bodies.size()); ++i) s0.push_back(body_state_eci(f.d, i));
  const double scale_l = std::max(1.0, p0.linear_kgmps.norm());
  const double scale_a = std::max(1.0, p0.angular_kgm2ps.norm());

  start_window(m, f.d, f.w, b);
  CHECK(f.d.payloads[b].phase == PayloadPhase::kJointed);
  CHECK(rigid_windows(m) == !ode_window);
  if (ode_window) {
    CHECK(f.d.bodies[b].group != 0);
    CHECK(f.d.groups[f.d.bodies[b].group].ode_body != kNoOde);
    CHECK(f.d.groups[0].ode_body != kNoOde);  // the composite is in ODE with it
  } else {
    CHECK(f.d.bodies[b].group == 0);  // still in the composite
    CHECK(f.d.groups[0].ode_body == kNoOde);
    CHECK(f.w.body_count() == 0);
  }
  const Momentum p1 = momentum(f);
  CHECK((p1.linear_kgmps - p0.linear_kgmps).norm() < 1e-9 * scale_l);
  CHECK((p1.angular_kgm2ps - p0.angular_kgm2ps).norm() < 1e-9 * scale_a);
  for (int i = 0; i < static_cast<int>(f.d.bodies.size()); ++i) {
    CAPTURE(i);
    const BodyStateEci s = body_state_eci(f.d, i);
    CHECK((s.pos_eci_m - s0[i].pos_eci_m).norm() < 1e-9);
    CHECK((s.vel_eci_mps - s0[i].vel_eci_mps).norm() < 1e-9);
  }

  release(m, f.d, f.w, b);
  CHECK(f.d.payloads[b].phase == PayloadPhase::kReleased);
  CHECK(f.d.payloads[b].fixed == kNoOde);
  // out of either window: the payload and the composite in ODE, the payload where it was
  CHECK(f.d.bodies[b].group != 0);
  CHECK(f.d.groups[f.d.bodies[b].group].ode_body != kNoOde);
  CHECK(f.d.groups[0].ode_body != kNoOde);
  CHECK(f.d.payloads[b].result.attachment_drift_m < 1e-12);
  const Momentum p2 = momentum(f);
  CHECK((p2.linear_kgmps - p0.linear_kgmps).norm() < 1e-9 * scale_l);
  CHECK((p2.angular_kgm2ps - p0.angular_kgm2ps).norm() < 1e-9 * scale_a);

  to_free_flight(m, f.d, f.w, b);
  CHECK(f.d.payloads[b].phase == PayloadPhase::kFree);
  CHECK(f.d.groups[f.d.bodies[b].group].ode_body == kNoOde);
  CHECK(f.d.bodies[b].alone);
  const Momentum p3 = momentum(f);
  CHECK((p3.linear_kgmps - p0.linear_kgmps).norm() < 1e-9 * scale_l);
  CHECK((p3.angular_kgm2ps - p0.angular_kgm2ps).norm() < 1e-9 * scale_a);
  // the separation's outcome: no spring acted, so the payload moves with the stage's rigid motion
  REQUIRE(f.d.separation_results.size() == 1);
  const SeparationResult& r = f.d.separation_results.back();
  CHECK(r.body == b);
  const RigidState us = body_state_relative(f.d, 0), pl = body_state_relative(f.d, b);
  const Vec3 w_us = us.quat_body_to_eci * us.rate_body_radps;
  CHECK((r.rel_vel_eci_mps - w_us.cross(pl.pos_m - us.pos_m)).norm() < 1e-9);
}

}  // namespace

TEST_CASE("start_window, release, to_free_flight: momentum and positions unchanged") {
  // an ODE window (the payload on ODE's fixed joint from its window on) and a rigid one (it
  // rides in the composite until its release)
  SUBCASE("ODE window") { handover_chain(true); }
  SUBCASE("rigid window") { handover_chain(false); }
}
