// The swept test: pose interpolation between two checks, its speed bound, and the
// conservative advancement that finds a contact inside one step.

#include "sim/swept_contact.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace mast;

namespace {

BodyKinematics at(const Vec3& pos, const Vec3& vel, const Quat& q = Quat::Identity()) {
  BodyKinematics k;
  k.cog_m = pos;
  k.vel_mps = vel;
  k.quat = q;
  k.origin_m = pos;
  k.free = true;
  return k;
}

// a ball of radius r: its geometry for the bound and the distance of two such balls
BodyGeometry ball(double r) {
  BodyGeometry g;
  g.radius_m = r;
  return g;
}

}  // namespace

TEST_CASE("interpolation: exact for a cubic path, slerp for the attitude") {
  // p(t) = a + b t + c t^2 + d t^3 is reproduced by the cubic Hermite of its ends
  const Vec3 a(1, 2, 3), b(0.5, -1, 2), c(0.1, 0.2, -0.3), dd(0.01, -0.02, 0.03);
  auto p = [&](double t) { return Vec3(a + b * t + c * t * t + dd * t * t * t); };
  auto v = [&](double t) { return Vec3(b + 2 * c * t + 3 * dd * t * t); };
  const double t0 = 2.0, t1 = 5.0;
  const Quat q0 = Quat::Identity();
  const Quat q1(Eigen::AngleAxisd(0.8, Vec3::UnitZ()));
  const BodyKinematics k0 = at(p(t0), v(t0), q0), k1 = at(p(t1), v(t1), q1);
  const Vec3 cog_body(0.1, 0.0, 0.0);
  for (double t : {2.0, 2.7, 3.5, 4.9, 5.0}) {
    const BodyKinematics k = interpolate_kinematics(k0, k1, cog_body, t0, t1, t);
    CHECK((k.cog_m - p(t)).norm() < 1e-12);
    CHECK((k.vel_mps - v(t)).norm() < 1e-12);
    const double angle = 0.8 * (t - t0) / (t1 - t0);
    CHECK(k.quat.angularDistance(q0) == doctest::Approx(angle).epsilon(1e-12));
    CHECK((k.origin_m - (k.cog_m - k.quat * cog_body)).norm() < 1e-12);
  }
}

TEST_CASE("the speed bound holds along the interpolated poses (randomised)") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rnd = [&](double s) { return Vec3(u(rng), u(rng), u(rng)) * s; };
  int cases = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double t0 = 0.0, t1 = 0.5 + u(rng) * 0.4;
    const BodyKinematics a0 = at(rnd(2), rnd(3)), a1 = at(rnd(2), rnd(3));
    const BodyKinematics b0 = at(rnd(2), rnd(3)), b1 = at(rnd(2), rnd(3));
    const double bound = swept_speed_bound(a0, a1, b0, b1, 0.0, 0.0, t0, t1);
    // the relative CoG speed at many times never exceeds the bound
    double worst = 0.0;
    for (int i = 0; i <= 200; ++i) {
      const double t = t0 + (t1 - t0) * i / 200.0;
      const BodyKinematics a = interpolate_kinematics(a0, a1, Vec3::Zero(), t0, t1, t);
      const BodyKinematics b = interpolate_kinematics(b0, b1, Vec3::Zero(), t0, t1, t);
      worst = std::max(worst, (b.vel_mps - a.vel_mps).norm());
    }
    CHECK(worst <= bound * (1 + 1e-12));
    ++cases;
  }
  CHECK(cases == 200);
  // rotation adds the slerp rate times the radius
  const Quat q1(Eigen::AngleAxisd(0.5, Vec3::UnitX()));
  const BodyKinematics s0 = at(Vec3::Zero(), Vec3::Zero()), s1 = at(Vec3::Zero(), Vec3::Zero(), q1);
  CHECK(swept_speed_bound(s0, s1, s0, s0, 2.0, 0.0, 0.0, 0.25) == doctest::Approx(0.5 / 0.25 * 2));
}

TEST_CASE("conservative advancement finds a contact inside one step, and no false one") {
  // two 0.1 m balls: b passes a at 1000 m/s within one 1 ms step (1 m of travel)
  const BodyGeometry g = ball(0.1);
  const PairDistance dist = [](const BodyKinematics& x, const BodyKinematics& y) {
    return (y.cog_m - x.cog_m).norm() - 0.2;
  };
  const BodyKinematics a = at(Vec3::Zero(), Vec3::Zero());
  for (double offset : {0.0, 0.15, 0.1995, 0.25}) {
    const BodyKinematics b0 = at(Vec3(-0.5, offset, 0), Vec3(1000, 0, 0));
    const BodyKinematics b1 = at(Vec3(0.5, offset, 0), Vec3(1000, 0, 0));
    const SweptContact c = swept_contact(a, a, b0, b1, g, g, 0.0, 1e-3, 1e-3, dist);
    // it touches when the track passes within 0.2 + 1 mm of a's centre
    const bool touches = offset <= 0.2 + 1e-3;
    CHECK(c.hit == touches);
    if (touches) {
      // contact where |x| = sqrt((0.201)^2 - offset^2) before the centre (within 0.5 mm)
      const double x = -std::sqrt(0.201 * 0.201 - offset * offset);
      const double t_contact = (x + 0.5) / 1000.0;
      MESSAGE("offset " << offset << ": contact at " << c.t_s << " s (" << t_contact
                        << " s), distance " << c.distance_m << " m, " << c.evaluations
                        << " evaluations");
      CHECK(c.distance_m <= 1e-3);
      CHECK(c.distance_m >= 0.5e-3 - 1e-12);
      CHECK(c.t_s >= t_contact - 1e-12);
      // and no later than where the distance is threshold_m / 2
      const double t_half = (0.5 - std::sqrt(0.2005 * 0.2005 - offset * offset)) / 1000.0;
      CHECK(c.t_s <= t_half + 1e-12);
    }
  }
}
