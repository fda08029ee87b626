// The checks stage (sim/stage_checks.cpp): a non-finite, runaway or underground state stops the
// run with a NumericalFailure naming the body; re-centring the relative frame keeps every
// absolute state.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "sim/body_state.hpp"
#include "sim/stages.hpp"
#include "sim_fixture.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

struct Fixture : test::AssembledRun {
  Fixture()
      : AssembledRun(test::single_body_scenario(test::table4_elements(),
                                                GravityModel::kPointMass, 100.0)) {}
};

std::string failure(const Fixture& f) {
  try {
    check_state(f.model(), f.d, 12.5);
  } catch (const NumericalFailure& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("check_state: a sound state passes; each bad one fails naming the body") {
  Fixture f;
  CHECK(failure(f).empty());
  {
    Fixture g;
    g.d.groups[0].state.vel_mps.x() = std::numeric_limits<double>::quiet_NaN();
    const std::string e = failure(g);
    CHECK(e.find("non-finite state of upper_stage") != std::string::npos);
    CHECK(e.find("12.5") != std::string::npos);
  }
  {
    Fixture g;
    g.d.groups[0].state.pos_m = Vec3(2e9, 0, 0);
    CHECK(failure(g).find("runaway position of upper_stage") != std::string::npos);
  }
  {
    Fixture g;
    g.d.groups[0].state.vel_mps = Vec3(0, 2e5, 0);
    CHECK(failure(g).find("runaway velocity") != std::string::npos);
  }
  {
    Fixture g;
    g.d.groups[0].state.rate_body_radps = Vec3(0, 0, 2e4);
    CHECK(failure(g).find("runaway body rate") != std::string::npos);
  }
  {
    // 1000 km down from an 800 km orbit: below the ellipsoid
    Fixture g;
    const Vec3 r = g.d.ref.state().pos_m;
    g.d.groups[0].state.pos_m = -r.normalized() * 1000e3;
    CHECK(failure(g).find("below the Earth's surface") != std::string::npos);
  }
}

TEST_CASE("rectify_if_needed: re-centres on the upper composite, absolute states unchanged") {
  Fixture f;
  const SimModel m = f.model();
  const double limit = f.sc->sim.step.rectify_distance_m;
  // within the limit: nothing moves
  f.d.groups[0].state.pos_m = Vec3(0.5 * limit, 0, 0);
  rectify_if_needed(m, f.d, f.w);
  CHECK(f.d.rectifications == 0);
  // beyond it: the reference point moves onto the composite
  f.d.groups[0].state.pos_m = Vec3(1.5 * limit, 20.0, -30.0);
  f.d.groups[0].state.vel_mps = Vec3(0.3, -0.2, 0.1);
  const BodyStateEci before = body_state_eci(f.d, 0);
  rectify_if_needed(m, f.d, f.w);
  CHECK(f.d.rectifications == 1);
  CHECK(f.d.groups[0].state.pos_m.norm() == 0.0);
  CHECK(f.d.groups[0].state.vel_mps.norm() == 0.0);
  const BodyStateEci after = body_state_eci(f.d, 0);
  CHECK((after.pos_eci_m - before.pos_eci_m).norm() < 1e-8);
  CHECK((after.vel_eci_mps - before.vel_eci_mps).norm() < 1e-12);
}
