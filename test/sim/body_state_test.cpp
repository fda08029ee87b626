// Where a body is (sim/body_state.cpp): an attached payload from the composite's state and its
// placement (rigid, velocity from the composite's rotation), a free body alone in its group
// (the fast path equals the general transform), names and momentum.

#include <doctest/doctest.h>

#include <cmath>

#include "sim/body_state.hpp"

#include "sim_fixture.hpp"

using namespace mast;

namespace {

struct Demo : test::AssembledRun {
  Demo() : AssembledRun(test::load_shipped("separation_demo.json")) {}
};

}  // namespace

TEST_CASE("an attached payload moves rigidly with the composite") {
  Demo f;
  const int b = body_index(*f.sc, "mini_sat");
  REQUIRE(b > 0);
  const Group& g = f.d.groups[f.d.bodies[b].group];
  REQUIRE(f.d.bodies[b].group == 0);
  CHECK_FALSE(f.d.bodies[b].alone);
  const RigidState s = body_state_relative(f.d, b);
  // its CoG: the composite's CoG plus the rotated offset of the payload's CoG in the group
  const BodySlot& slot = f.d.bodies[b];
  const Vec3 cog_in_group =
      slot.in_group.pos_m + slot.in_group.quat_child_to_parent * slot.own_mass.cog_body_m;
  const Vec3 arm = g.state.quat_body_to_eci * (cog_in_group - g.mass.cog_body_m);
  CHECK((s.pos_m - (g.state.pos_m + arm)).norm() < 1e-12);
  // velocity of a point of a rotating body: v + w x r (w in ECI)
  const Vec3 w_eci = g.state.quat_body_to_eci * g.state.rate_body_radps;
  CHECK((s.vel_mps - (g.state.vel_mps + w_eci.cross(arm))).norm() < 1e-12);
  // the same angular velocity, in the payload's axes
  CHECK((s.quat_body_to_eci * s.rate_body_radps - w_eci).norm() < 1e-12);
}

TEST_CASE("a free body alone in its group: its state is the group's, as the general transform") {
  Demo f;
  const int b = body_index(*f.sc, "free_flier_along_track");
  REQUIRE(b > 0);
  REQUIRE(f.d.bodies[b].alone);
  const RigidState& gs = f.d.groups[f.d.bodies[b].group].state;
  const RigidState fast = body_state_from(f.d, b, gs);
  f.d.bodies[b].alone = false;
  const RigidState general = body_state_from(f.d, b, gs);
  CHECK((fast.pos_m - general.pos_m).norm() < 1e-12);
  CHECK((fast.vel_mps - general.vel_mps).norm() < 1e-12);
  CHECK(fast.quat_body_to_eci.angularDistance(general.quat_body_to_eci) < 1e-12);
  CHECK((fast.rate_body_radps - general.rate_body_radps).norm() < 1e-12);
  // its own kinematics: free, from t = 0
  const BodyKinematics k = body_kinematics(f.d, b, gs);
  CHECK(k.free);
  CHECK(k.t_free_s == 0.0);
  CHECK((k.origin_m - (k.cog_m - k.quat * f.d.bodies[b].own_mass.cog_body_m)).norm() < 1e-12);
}

TEST_CASE("names, indices and the total momentum") {
  Demo f;
  CHECK(body_name(*f.sc, 0) == f.sc->upper_stage.name);
  for (int b = 0; b <= static_cast<int>(f.sc->payloads.size()); ++b)
    CHECK(body_index(*f.sc, body_name(*f.sc, b)) == b);
  CHECK(body_index(*f.sc, "no such body") == -1);
  // linear momentum: the sum of m v over the groups
  Vec3 p = Vec3::Zero();
  for (const Group& g : f.d.groups)
    if (!g.members.empty()) p += g.mass.mass_kg * g.state.vel_mps;
  CHECK((total_momentum(f.d).linear_kgmps - p).norm() < 1e-9);
  // the free flier's 1 m/s along-track shows in it (5 kg)
  CHECK(total_momentum(f.d).linear_kgmps.norm() > 4.0);
}
