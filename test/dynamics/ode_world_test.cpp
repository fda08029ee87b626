#include "dynamics/ode_world.hpp"

#include <doctest/doctest.h>

using namespace mast;

TEST_CASE("ODE hand-over: a state goes in and comes back out unchanged") {
  OdeWorld world;
  RigidState s;
  s.pos_m = Vec3(1.5, -2.25, 3.125);
  s.vel_mps = Vec3(0.1, 0.2, -0.3);
  s.quat_body_to_eci = Quat(Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()));
  s.rate_body_radps = Vec3(0.087, 0.0017, 0.0035);
  const InertialParams ip =
      make_inertial_params({50.0, Vec3::Zero(), inertia_from_moi_poi({3, 3.2, 2.5}, {0.1, 0, 0.05})});
  const OdeBody b = world.add_body(s, ip);
  CHECK(world.body_count() == 1);
  const RigidState back = world.read_body(b);
  CHECK((back.pos_m - s.pos_m).norm() == 0.0);
  CHECK((back.vel_mps - s.vel_mps).norm() == 0.0);
  CHECK(back.quat_body_to_eci.angularDistance(s.quat_body_to_eci) < 1e-15);
  CHECK((back.rate_body_radps - s.rate_body_radps).norm() < 1e-17);
  world.remove_body(b);
  CHECK(world.body_count() == 0);
}

TEST_CASE("ODE: a free body under a constant force follows F/m (world gravity is off)") {
  OdeWorld world;
  const InertialParams ip = make_inertial_params({2.0, Vec3::Zero(), Mat3::Identity()});
  const OdeBody b = world.add_body(RigidState{}, ip);
  for (int i = 0; i < 100; ++i) {
    world.add_force(b, Vec3(1.0, 0.0, 0.0));
    world.step(0.01, 0.01);
  }
  const RigidState s = world.read_body(b);
  CHECK(s.vel_mps.x() == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(s.vel_mps.tail<2>().norm() == 0.0);
}
