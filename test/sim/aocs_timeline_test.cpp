// The AOCS's timeline (sim/aocs_timeline.cpp): an attitude command puts its mode in force with
// an event; a delta-v burn lasts |dv| m / F along the commanded change (LVLH at its start) and
// schedules its end; a boost lasts its duration; a burn started while one runs ends the first;
// the end of a burn turns the thrust off with the velocity change achieved.

#include <doctest/doctest.h>

#include <cmath>

#include "core/frames.hpp"
#include "sim/aocs_timeline.hpp"
#include "sim/body_state.hpp"
#include "sim_fixture.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

std::shared_ptr<Scenario> aocs_scenario() {
  auto sc = test::single_body_scenario(test::table4_elements(), GravityModel::kPointMass, 1000.0);
  sc->aocs.enabled = true;
  sc->aocs.thrust_n = 2000.0;
  AttitudeCommand hold;
  hold.t_s = 500.0;  // (not reached: the test applies it by hand)
  hold.mode = AttitudeMode::kLvlhHold;
  sc->aocs.attitude.push_back(hold);
  OrbitCommand dv;
  dv.t_s = 600.0;
  dv.mode = OrbitMode::kDeltaV;
  dv.dv_mps = Vec3(3.0, 0.0, 4.0);  // 5 m/s, LVLH
  dv.dv_frame = DeltaVFrame::kLvlh;
  sc->aocs.orbit.push_back(dv);
  OrbitCommand boost;
  boost.t_s = 700.0;
  boost.mode = OrbitMode::kBoost;
  boost.duration_s = 12.5;
  sc->aocs.orbit.push_back(boost);
  return sc;
}

struct Fixture : test::AssembledRun {
  Fixture() : AssembledRun(aocs_scenario()) { d.events.clear(); }
  int count(ActionKind k) const {
    int n = 0;
    for (const Action& a : d.actions) n += a.kind == k;
    return n;
  }
};

}  // namespace

TEST_CASE("attitude command: its mode in force, an attitude_mode event") {
  Fixture f;
  apply_attitude_command(f.model(), f.d, 0);
  CHECK(f.d.aocs.attitude_cmd.mode == AttitudeMode::kLvlhHold);
  REQUIRE(f.d.events.size() == 1);
  CHECK(f.d.events[0].kind == EventKind::kAttitudeMode);
  CHECK(f.d.events[0].index == static_cast<int>(AttitudeMode::kLvlhHold));
}

TEST_CASE("delta-v burn: |dv| m / F long, along the LVLH change; boost; a new burn ends the first") {
  Fixture f;
  const SimModel m = f.model();
  const int ends_before = f.count(ActionKind::kBurnEnd);
  f.d.t_s = 100.0;
  start_burn(m, f.d, 0);
  const double mass = f.d.groups[0].mass.mass_kg;
  CHECK(f.d.aocs.burn == 0);
  CHECK(f.d.aocs.burn_end_s == doctest::Approx(100.0 + 5.0 * mass / 2000.0).epsilon(1e-14));
  const BodyStateEci us = body_state_eci(f.d, 0);
  const Vec3 dir = dcm_lvlh_to_eci(us.pos_eci_m, us.vel_eci_mps) * Vec3(0.6, 0.0, 0.8);
  CHECK((f.d.aocs.burn_dir_eci - dir).norm() < 1e-12);
  CHECK(f.count(ActionKind::kBurnEnd) == ends_before + 1);
  REQUIRE(!f.d.events.empty());
  CHECK(f.d.events.back().kind == EventKind::kManoeuvreStart);
  CHECK(f.d.events.back().value[0] == doctest::Approx(5.0));
  // a boost started during it: the delta-v burn ends first (with what it achieved)
  f.d.aocs.burn_dv_achieved_eci_mps = Vec3(0.1, 0.2, 0.2);
  f.d.t_s = 101.0;
  start_burn(m, f.d, 1);
  REQUIRE(f.d.events.size() >= 3);
  const Event& end = f.d.events[f.d.events.size() - 2];
  CHECK(end.kind == EventKind::kManoeuvreEnd);
  CHECK(end.index == 0);
  CHECK(end.value[0] == doctest::Approx(0.3));
  CHECK(f.d.aocs.burn == 1);
  CHECK(f.d.aocs.burn_end_s == 101.0 + 12.5);
  CHECK(f.d.aocs.burn_dv_achieved_eci_mps.isZero(0.0));
  // its end: no burn, no thrust
  f.d.aocs.thrust_eci_n = Vec3(0, 0, 2000.0);
  end_burn(m, f.d);
  CHECK(f.d.aocs.burn == -1);
  CHECK(f.d.aocs.thrust_eci_n.isZero(0.0));
  CHECK(f.d.events.back().kind == EventKind::kManoeuvreEnd);
  CHECK(f.d.events.back().index == 1);
}
