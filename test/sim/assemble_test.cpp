// The data at t = 0 (sim/assemble.cpp) from separation_demo: the composite holds the upper
// stage and every attached payload with their total mass, each free flier sits at its LVLH
// offset with its LVLH velocity (plus the frame's rotation), the calendar holds each payload's
// window, command and release, and the reference point starts on the composite's CoG.

#include <doctest/doctest.h>

#include <cmath>

#include "core/frames.hpp"
#include "scenario/assembly.hpp"
#include "sim/body_state.hpp"

#include "sim_fixture.hpp"

using namespace mast;

namespace {

struct Demo : test::AssembledRun {
  Demo() : AssembledRun(test::load_shipped("separation_demo.json")) {}
};

}  // namespace

TEST_CASE("assemble: the composite, its mass and the reference point") {
  Demo f;
  const Group& c = f.d.groups[0];
  double mass = upper_stage_mass(*f.sc).mass_kg;
  int attached = 0;
  for (const PayloadSpec& p : f.sc->payloads)
    if (p.attachment) mass += p.mass.mass_kg, ++attached;
  CHECK(static_cast<int>(c.members.size()) == 1 + attached);
  CHECK(c.mass.mass_kg == doctest::Approx(mass).epsilon(1e-14));
  CHECK(c.ode_body == kNoOde);
  // the reference point is on the composite's CoG, at the upper stage's initial state
  CHECK(c.state.pos_m.norm() == 0.0);
  CHECK(c.state.vel_mps.norm() == 0.0);
  CHECK((f.d.ref.state().pos_m - f.sc->upper_stage.initial_eci.pos_m).norm() == 0.0);
  CHECK(f.d.t_s == 0.0);
}

TEST_CASE("assemble: free fliers at their LVLH offsets, attached payloads on the calendar") {
  Demo f;
  const CartesianState& us0 = f.sc->upper_stage.initial_eci;
  const Mat3 lvlh = dcm_lvlh_to_eci(us0.pos_m, us0.vel_mps);
  const Vec3 w_lvlh = lvlh_rate_eci_radps(us0.pos_m, us0.vel_mps);
  int fliers = 0;
  for (size_t i = 0; i < f.sc->payloads.size(); ++i) {
    const PayloadSpec& p = f.sc->payloads[i];
    const int b = static_cast<int>(i) + 1;
    CAPTURE(p.name);
    if (p.free_initial) {
      ++fliers;
      CHECK(f.d.payloads[b].phase == PayloadPhase::kFree);
      CHECK(f.d.bodies[b].alone);
      const RigidState s = body_state_relative(f.d, b);
      const Vec3 x = lvlh * p.free_initial->pos_lvlh_m;
      CHECK((s.pos_m - x).norm() < 1e-9);
      CHECK((s.vel_mps - (lvlh * p.free_initial->vel_lvlh_mps + w_lvlh.cross(x))).norm() < 1e-12);
      continue;
    }
    REQUIRE(p.attachment);
    CHECK(f.d.payloads[b].phase == PayloadPhase::kComposite);
    CHECK(f.d.bodies[b].group == 0);
    // its window start, command and release, in time order among the calendar's actions
    const double t_sep = p.separation.t_sep_s;
    const double window = f.sc->sim.step.pre_separation_window_s;
    int found = 0;
    for (const Action& a : f.d.actions) {
      if (a.body != b) continue;
      if (a.kind == ActionKind::kWindowStart) {
        CHECK(a.t_s == std::max(0.0, t_sep - window));
        ++found;
      }
      if (a.kind == ActionKind::kCommand) {
        CHECK(a.t_s == t_sep);
        ++found;
      }
      if (a.kind == ActionKind::kRelease) {
        CHECK(a.t_s == t_sep + p.separation.t_act_s);
        ++found;
      }
    }
    CHECK(found == 3);
  }
  CHECK(fliers == 2);
  // the calendar is ordered by time
  double t = -1.0;
  for (const Action& a : f.d.actions) {
    CHECK(a.t_s >= t);
    t = a.t_s;
  }
}
