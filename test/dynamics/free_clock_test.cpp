#include "dynamics/free_clock.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>

#include "core/orbital_elements.hpp"

using namespace mast;

namespace {

GravityField point_mass() {
  GravityField g;
  g.model = GravityModel::kPointMass;
  return g;
}

// a clock stepped over [0, t_end] on nodes of step h (as the run's stage does)
struct Walk {
  std::vector<FreeInterval> intervals;
};
Walk walk(const FreeNode& n0, const InertialParams& ip, const GravityField& g, double h,
          double t_end) {
  Walk w;
  FreeNode n = n0;
  while (n.t_s < t_end - 1e-12) {
    FreeInterval iv;
    free_clock_propagate(n, n.t_s + h, ip, g, {}, 0.01, iv);
    w.intervals.push_back(iv);
    n = iv.n1;
  }
  return w;
}

}  // namespace

TEST_CASE("free clock: node grid from the coarse step and the turn rate") {
  CHECK(free_node_step_s(1.0, 0.0) == 1.0);
  CHECK(free_node_step_s(10.0, 0.0) == 1.0);   // at most kMaxNodeStep_s
  CHECK(free_node_step_s(0.5, 0.0) == 0.5);
  // 1 rad/s: at most 0.1 rad per node step
  CHECK(free_node_step_s(1.0, 1.0) == doctest::Approx(0.1));
  CHECK(free_node_step_s(1.0, 0.35) == doctest::Approx(0.25));  // ceil(3.5) = 4
  // the nodes of any rate fall on the coarse grid
  for (double w : {0.0, 0.05, 0.3, 2.0}) {
    const double k = 1.0 / free_node_step_s(1.0, w);
    CHECK(std::abs(k - std::round(k)) < 1e-12);
  }
}

TEST_CASE("free clock: nodes and dense output follow Kepler within 1e-5 m over an orbit") {
  // an eccentric LEO (e ~ 0.03, perigee ~520 km): nodes every 1 s against the closed-form
  // two-body solution, dense output at times between the nodes. RK4's local error at 1 s is
  // ~r (n h)^5 / 120 ~ 1e-10 m (measured: 1.1e-6 m after 6000 steps, the along-track drift of
  // the accumulated energy error); the quintic Hermite adds ~1e-15 m. 1e-5 m is a tenth of
  // the 0.1 mm the run's other errors are held to.
  const GravityField g = point_mass();
  const double mu = g.earth.mu_m3ps2;
  const CartesianState s0{Vec3(6.9e6, 0, 0), Vec3(0, 7750.0, 900.0)};
  FreeNode n0;
  n0.pos_eci_m = s0.pos_m;
  n0.vel_eci_mps = s0.vel_mps;
  const InertialParams ip = make_inertial_params({100.0, Vec3::Zero(), Mat3::Identity() * 10});
  const Walk w = walk(n0, ip, g, 1.0, 6000.0);
  REQUIRE(w.intervals.size() == 6000);
  double worst_node = 0, worst_dense = 0, worst_vel = 0;
  for (size_t i = 0; i < w.intervals.size(); ++i) {
    const FreeInterval& iv = w.intervals[i];
    const CartesianState k1 = kepler_propagate(s0, iv.n1.t_s, mu);
    worst_node = std::max(worst_node, (iv.n1.pos_eci_m - k1.pos_m).norm());
    if (i % 37 != 0) continue;
    for (double f : {0.13, 0.5, 0.91}) {
      const double t = iv.n0.t_s + f;
      const FreeNode d = free_interval_state(iv, t);
      const CartesianState k = kepler_propagate(s0, t, mu);
      worst_dense = std::max(worst_dense, (d.pos_eci_m - k.pos_m).norm());
      worst_vel = std::max(worst_vel, (d.vel_eci_mps - k.vel_mps).norm());
    }
  }
  MESSAGE("node error " << worst_node << " m, dense " << worst_dense << " m, velocity "
                        << worst_vel << " m/s");
  CHECK(worst_node < 1e-5);
  CHECK(worst_dense < 1e-5);
  CHECK(worst_vel < 1e-8);
  // the dense output adds (almost) nothing to the nodes' own error
  CHECK(worst_dense < worst_node + 1e-8);
}

TEST_CASE("free clock: torque-free axisymmetric spin against the closed form, between nodes") {
  // I = diag(It, It, I3): w3 constant, (w1 + i w2) = w_t e^{i lambda t} with
  // lambda = (It - I3) / It * w3 (body-frame precession); L_eci constant.
  const double it = 12.0, i3 = 20.0;
  const Mat3 inertia = Vec3(it, it, i3).asDiagonal();
  const InertialParams ip = make_inertial_params({50.0, Vec3::Zero(), inertia});
  FreeNode n0;
  n0.pos_eci_m = Vec3(7.0e6, 0, 0);
  n0.vel_eci_mps = Vec3(0, 7546.0, 0);
  n0.quat_body_to_eci = Quat(Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()));
  const double w3 = 0.6, wt = 0.25;
  n0.rate_body_radps = Vec3(wt, 0.0, w3);
  const double lambda = (it - i3) / it * w3;
  const Vec3 l0 = n0.quat_body_to_eci * (inertia * n0.rate_body_radps);
  // |w| h <= 0.1 rad per node step, as the run's clock chooses
  const double h = free_node_step_s(1.0, n0.rate_body_radps.norm());
  const Walk w = walk(n0, ip, point_mass(), h, 600.0);
  double worst_rate = 0, worst_l = 0;
  for (size_t i = 0; i < w.intervals.size(); i += 7) {
    const FreeInterval& iv = w.intervals[i];
    for (double f : {0.21, 0.5, 0.77}) {
      const double t = iv.n0.t_s + f * (iv.n1.t_s - iv.n0.t_s);
      const FreeNode d = free_interval_state(iv, t);
      const std::complex<double> wxy = std::complex<double>(wt, 0.0) *
                                        std::exp(std::complex<double>(0.0, -lambda * t));
      const Vec3 exact(wxy.real(), wxy.imag(), w3);
      worst_rate = std::max(worst_rate, (d.rate_body_radps - exact).norm());
      worst_l = std::max(worst_l,
                         (d.quat_body_to_eci * (inertia * d.rate_body_radps) - l0).norm() /
                             l0.norm());
    }
  }
  MESSAGE("rate error " << worst_rate << " rad/s, |dL|/|L| " << worst_l);
  // cubic Hermite between nodes of 0.1 rad: ~(w h)^4 / 384 x |w| ~ 2e-7 rad/s; the
  // quaternion's ~(w h)^4 / 6144 ~ 2e-8 rad turns L_eci by as much
  CHECK(worst_rate < 1e-6);
  CHECK(worst_l < 1e-6);
}

TEST_CASE("free clock: the ends of an interval are its nodes exactly; coverage") {
  const GravityField g = point_mass();
  const InertialParams ip = make_inertial_params({10.0, Vec3::Zero(), Mat3::Identity()});
  FreeNode n0;
  n0.t_s = 3.0;
  n0.pos_eci_m = Vec3(7.0e6, 1.0, 2.0);
  n0.vel_eci_mps = Vec3(0, 7546.0, 3.0);
  n0.rate_body_radps = Vec3(0.01, 0.02, 0.03);
  FreeClock c;
  c.on = true;
  free_clock_propagate(n0, 4.0, ip, g, {}, 0.01, c.cur);
  const FreeNode a = free_clock_state(c, 3.0), b = free_clock_state(c, 4.0);
  CHECK(a.pos_eci_m == n0.pos_eci_m);
  CHECK(b.pos_eci_m == c.cur.n1.pos_eci_m);
  CHECK(b.quat_body_to_eci.coeffs() == c.cur.n1.quat_body_to_eci.coeffs());
  CHECK(free_clock_covers(c, 3.5));
  CHECK_FALSE(free_clock_covers(c, 2.9));
  CHECK_FALSE(free_clock_covers(c, 4.1));
  c.prev = c.cur;
  c.have_prev = true;
  free_clock_propagate(c.prev.n1, 5.0, ip, g, {}, 0.01, c.cur);
  CHECK(free_clock_covers(c, 3.2));
  // a time in the previous interval comes from it
  CHECK(free_clock_state(c, 3.5).pos_eci_m == free_interval_state(c.prev, 3.5).pos_eci_m);
  // a held force: the acceleration at both ends includes it
  FreeInterval iv;
  ExternalLoads push;
  push.force_eci_n = Vec3(0, 0, 5.0);
  free_clock_propagate(n0, 4.0, ip, g, push, 0.01, iv);
  FreeInterval free_iv;
  free_clock_propagate(n0, 4.0, ip, g, {}, 0.01, free_iv);
  CHECK((iv.acc0_eci_mps2 - free_iv.acc0_eci_mps2 - Vec3(0, 0, 0.5)).norm() < 1e-12);
  // over 1 s, 1/2 a t^2 = 0.25 m more along z (the gravity gradient over 0.25 m: ~1e-7 of it)
  CHECK((iv.n1.pos_eci_m - free_iv.n1.pos_eci_m).z() == doctest::Approx(0.25).epsilon(1e-5));
}
