// The assembled upper stage (scenario/assembly.cpp): frames on attachment points, mass
// properties of the composite against a hand computation.

#include "scenario/assembly.hpp"

#include <doctest/doctest.h>

#include "test_support.hpp"

using namespace mast;

TEST_CASE("assembly: a frame on a point has z along the normal, y along the long axis") {
  // a side point: normal +x, long axis +z
  const Quat q = frame_on_point(Vec3::UnitX(), Vec3::UnitZ());
  CHECK(((q * Vec3::UnitZ()) - Vec3::UnitX()).norm() < 1e-15);
  CHECK(((q * Vec3::UnitY()) - Vec3::UnitZ()).norm() < 1e-15);
  CHECK(((q * Vec3::UnitX()) - Vec3::UnitY()).norm() < 1e-15);
  // a tilted normal: y is the long axis projected on the interface plane
  const Vec3 n = Vec3(1, 0, 1).normalized();
  const Quat t = frame_on_point(n, Vec3::UnitZ());
  CHECK(((t * Vec3::UnitZ()) - n).norm() < 1e-15);
  CHECK(((t * Vec3::UnitY()) - Vec3(-1, 0, 1).normalized()).norm() < 1e-15);
  // the normal along the long axis: y is the body y axis
  const Quat top = frame_on_point(Vec3::UnitZ(), Vec3::UnitZ());
  CHECK(((top * Vec3::UnitY()) - Vec3::UnitY()).norm() < 1e-15);
  CHECK(((top * Vec3::UnitX()) - Vec3::UnitX()).norm() < 1e-15);
}

TEST_CASE("assembly: the upper composite's mass and CoG with an attached payload") {
  auto sc = test::single_body_scenario(test::table4_elements(), GravityModel::kNone, 10.0);
  sc->upper_stage.mass.mass_kg = 1000.0;
  sc->upper_stage.mass.cog_body_m = Vec3(0, 0, 0.5);
  PayloadSpec p;
  p.name = "p";
  p.mass.mass_kg = 100.0;
  p.mass.cog_body_m = Vec3(0, 0, 0.25);
  p.mass.inertia_cog_kgm2 = Mat3(Vec3(10, 10, 10).asDiagonal());
  AttachmentSpec a;
  a.point_us_m = Vec3(0, 0, 2);
  a.normal_us = Vec3::UnitZ();
  p.attachment = a;
  sc->payloads.push_back(p);
  // no modules: the upper stage is its core
  const MassProperties us = upper_stage_mass(*sc);
  CHECK(us.mass_kg == 1000.0);
  CHECK((us.cog_body_m - Vec3(0, 0, 0.5)).norm() < 1e-15);
  const MassProperties c = upper_composite_mass(*sc);
  CHECK(c.mass_kg == doctest::Approx(1100.0).epsilon(1e-15));
  // the payload's CoG in the upper-stage frame, from its placement
  const Placement pl = attached_placement(a);
  const Vec3 cog_p = pl.pos_m + pl.quat_child_to_parent * p.mass.cog_body_m;
  CHECK((c.cog_body_m - (1000.0 * Vec3(0, 0, 0.5) + 100.0 * cog_p) / 1100.0).norm() < 1e-12);
  // parallel axes about the composite CoG: the transverse moment gains m d^2 for each part
  const double d_us = (Vec3(0, 0, 0.5) - c.cog_body_m).norm(), d_p = (cog_p - c.cog_body_m).norm();
  const double ixx = 800.0 + 1000.0 * d_us * d_us + 10.0 + 100.0 * d_p * d_p;
  CHECK(c.inertia_cog_kgm2(0, 0) == doctest::Approx(ixx).epsilon(1e-12));
  CHECK(c.inertia_cog_kgm2(2, 2) == doctest::Approx(1000.0 + 10.0).epsilon(1e-12));
}
