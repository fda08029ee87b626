#include "dynamics/free_clock.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "core/orbital_elements.hpp"
#include "dynamics/dop853_table.hpp"

using namespace mast;

namespace {

GravityField point_mass() {
  GravityField g;
  g.model = GravityModel::kPointMass;
  return g;
}

// the translation stepped over [0, t_end] as the run's stage does (steps of at most cap)
struct TransWalk {
  std::vector<TransInterval> steps;
  int evals = 0;
};
TransWalk walk_translation(const CartesianState& s0, const GravityField& g, double t_end,
                           double cap = kTransMaxStep_s) {
  TransWalk w;
  double t = 0.0, h = 1.0;
  Vec3 r = s0.pos_m, v = s0.vel_mps, a = gravity_accel(r, g);
  while (t < t_end) {
    TransInterval iv;
    h = trans_step(t, r, v, a, std::min(h, cap), t + cap, g, {}, iv, &w.evals);
    w.steps.push_back(iv);
    t = iv.t1_s, r = iv.r1, v = iv.v1, a = iv.a1;
  }
  return w;
}

// the rotation stepped over [0, t_end] as the run's stage does
std::vector<RotInterval> walk_rotation(const Quat& q0, const Vec3& w0, const InertialParams& ip,
                                       double t_end) {
  std::vector<RotInterval> out;
  double t = 0.0;
  Vec4 q(q0.w(), q0.x(), q0.y(), q0.z());
  Vec3 w = w0;
  while (t < t_end) {
    RotInterval iv;
    rot_series(t, q, w, ip, Vec3::Zero(), kRotMaxStep_s, iv);
    out.push_back(iv);
    t = iv.t1_s;
    rot_state(iv, t, q, w);
  }
  return out;
}

Quat as_quat(const Vec4& q) { return Quat(q[0], q[1], q[2], q[3]); }

double angle_between(const Quat& a, const Quat& b) { return a.angularDistance(b); }

}  // namespace

TEST_CASE("free clock: translation nodes and dense output follow Kepler over a day") {
  // an eccentric LEO (e ~ 0.03, perigee ~520 km) for one day (~15 orbits): nodes against the
  // closed-form two-body solution, dense output at times between the nodes. Limits: 1e-5 m
  // after a day (a hundredth of the 1 mm the clearance is held to; the per-step tolerance
  // 1e-9 m over ~4,300 steps), the quintic Hermite between nodes of at most 20 s adding at
  // most 1e-7 m (|x^(6)| h^6 / 46080 ~ 1e-8 m in LEO).
  const GravityField g = point_mass();
  const double mu = g.earth.mu_m3ps2;
  const CartesianState s0{Vec3(6.9e6, 0, 0), Vec3(0, 7750.0, 900.0)};
  const TransWalk w = walk_translation(s0, g, 86400.0);
  double worst_node = 0, worst_dense = 0, worst_vel = 0, worst_dense_extra = 0;
  for (size_t i = 0; i < w.steps.size(); ++i) {
    const TransInterval& iv = w.steps[i];
    const CartesianState k1 = kepler_propagate(s0, iv.t1_s, mu);
    const double node_err = (iv.r1 - k1.pos_m).norm();
    worst_node = std::max(worst_node, node_err);
    if (i % 13 != 0) continue;
    const CartesianState k0 = kepler_propagate(s0, iv.t0_s, mu);
    const double node0_err = (iv.r0 - k0.pos_m).norm();
    for (double f : {0.13, 0.5, 0.91}) {
      const double t = iv.t0_s + f * (iv.t1_s - iv.t0_s);
      Vec3 r, v;
      trans_state(iv, t, r, v);
      const CartesianState k = kepler_propagate(s0, t, mu);
      const double e = (r - k.pos_m).norm();
      worst_dense = std::max(worst_dense, e);
      worst_dense_extra = std::max(worst_dense_extra, e - std::max(node0_err, node_err));
      worst_vel = std::max(worst_vel, (v - k.vel_mps).norm());
    }
  }
  MESSAGE(w.steps.size() << " steps, " << w.evals << " evaluations; node error " << worst_node
                         << " m, dense " << worst_dense << " m (beyond the nodes' "
                         << worst_dense_extra << " m), velocity " << worst_vel << " m/s");
  CHECK(worst_node < 1e-5);
  CHECK(worst_dense < 1e-5);
  CHECK(worst_dense_extra < 1e-7);
  CHECK(worst_vel < 1e-8);
  // the steps are the longest allowed (Kepler at 20 s is far inside the tolerance)
  CHECK(w.steps.size() <= 86400 / 20 + 2);
}

TEST_CASE("free clock: the translation's step control meets its tolerance") {
  // each accepted step started on the exact Kepler state: its local error at most kTransTol_m
  // (the DOP853 estimate is of the embedded 5th-order solution, so the 8th-order step is well
  // inside it); a first try far too long is rejected and shortened.
  const GravityField g = point_mass();
  const double mu = g.earth.mu_m3ps2;
  // e ~ 0.1 (perigee ~400 km, apogee ~1,900 km): the steps vary along the orbit
  const CartesianState s0{Vec3(6.78e6, 0, 0), Vec3(0, 7800.0, 1200.0)};
  double t = 0.0, h = 1.0, worst = 0.0, h_min = 1e9, h_max = 0.0;
  int evals = 0, steps = 0;
  const double far = 1e9;
  while (t < 12000.0) {
    const CartesianState k0 = kepler_propagate(s0, t, mu);
    TransInterval iv;
    h = trans_step(t, k0.pos_m, k0.vel_mps, gravity_accel(k0.pos_m, g), h, t + far, g, {}, iv,
                   &evals);
    // the reference: the step in 16 tries of h / 16 (local error ~16^-9 of the step's; the
    // closed form's own rounding, ~1e-8 m, is too coarse for it)
    Vec3 rr = k0.pos_m, vr = k0.vel_mps;
    const double hs = (iv.t1_s - iv.t0_s) / 16.0;
    for (int i = 0; i < 16; ++i) trans_try(0, rr, vr, gravity_accel(rr, g), hs, g, {}, rr, vr);
    const double e = (iv.r1 - rr).norm();
    worst = std::max(worst, e);
    h_min = std::min(h_min, iv.t1_s - iv.t0_s);
    h_max = std::max(h_max, iv.t1_s - iv.t0_s);
    t = iv.t1_s;
    ++steps;
  }
  MESSAGE(steps << " steps of " << h_min << " to " << h_max << " s; worst local error " << worst
                << " m");
  CHECK(worst < kTransTol_m);
  CHECK(h_max > 2.0 * h_min);  // the control follows the orbit (short at perigee)
  // a first try of 3000 s: rejected (at least one try more than the one step), then within
  // the tolerance
  TransInterval iv;
  int tries = 0;
  trans_step(0.0, s0.pos_m, s0.vel_mps, gravity_accel(s0.pos_m, g), 3000.0, far, g, {}, iv,
             &tries);
  CHECK(tries > 2 * (dop853::kStages + 1));
  CHECK((iv.r1 - kepler_propagate(s0, iv.t1_s, mu).pos_m).norm() < 3.0 * kTransTol_m);
  CHECK(iv.t1_s < 3000.0);
}

TEST_CASE("free clock: the translation's steps are of order 8 (the DOP853 table)") {
  // one cut step of h and of h / 2 from the same state: the local error falls by ~2^9
  const GravityField g = point_mass();
  const double mu = g.earth.mu_m3ps2;
  const CartesianState s0{Vec3(6.9e6, 0, 0), Vec3(0, 7750.0, 900.0)};
  double err[2];
  for (int i = 0; i < 2; ++i) {
    const double h = i == 0 ? 160.0 : 80.0;
    Vec3 r1, v1;
    trans_try(0.0, s0.pos_m, s0.vel_mps, gravity_accel(s0.pos_m, g), h, g, {}, r1, v1);
    err[i] = (r1 - kepler_propagate(s0, h, mu).pos_m).norm();
  }
  MESSAGE("local error at 160 s " << err[0] << " m, at 80 s " << err[1] << " m, ratio "
                                  << err[0] / err[1]);
  CHECK(err[0] / err[1] > 256.0);
  CHECK(err[0] / err[1] < 2048.0);
}

TEST_CASE("free clock: drag in a step; a held force") {
  const GravityField g = point_mass();
  const CartesianState s0{Vec3(6.9e6, 0, 0), Vec3(0, 7600.0, 0.0)};
  TransLoads drag;
  drag.drag_k_m2pkg = 0.5 * 2.2 * 0.01;
  drag.rho0_kgpm3 = 1e-12;
  drag.rho_slope_kgpm3ps = 1e-15;
  drag.earth_rate_radps = 7.292115e-5;
  // the specific drag: -k rho |v_rel| v_rel with the density of the linear model at t
  const Vec3 v_rel = s0.vel_mps - Vec3(0, 0, drag.earth_rate_radps).cross(s0.pos_m);
  const Vec3 a = trans_load_accel(drag, 10.0, s0.pos_m, s0.vel_mps);
  CHECK((a + drag.drag_k_m2pkg * 1.01e-12 * v_rel.norm() * v_rel).norm() < 1e-20);
  // over 10 s the drag slows the body by ~ |a(5 s)| 10 s along the relative velocity (the
  // density's mean over the step)
  const Vec3 a_mid = trans_load_accel(drag, 5.0, s0.pos_m, s0.vel_mps);
  TransInterval with, without;
  trans_step(0, s0.pos_m, s0.vel_mps,
             gravity_accel(s0.pos_m, g) + trans_load_accel(drag, 0.0, s0.pos_m, s0.vel_mps),
             10.0, 10.0, g, drag, with, nullptr);
  trans_step(0, s0.pos_m, s0.vel_mps, gravity_accel(s0.pos_m, g), 10.0, 10.0, g, {}, without,
             nullptr);
  const double dv = (with.v1 - without.v1).dot(v_rel.normalized());
  CHECK(dv == doctest::Approx(-a_mid.norm() * 10.0).epsilon(1e-3));
  // a held force: 1/2 f t^2 along it (the gravity gradient over 0.25 m: ~1e-7 of it)
  TransLoads push;
  push.force_per_kg = Vec3(0, 0, 0.5);
  TransInterval pushed;
  trans_step(0, s0.pos_m, s0.vel_mps, gravity_accel(s0.pos_m, g) + push.force_per_kg, 1.0, 1.0,
             g, push, pushed, nullptr);
  CHECK((pushed.a0 - without.a0 - Vec3(0, 0, 0.5)).norm() < 1e-12);
  TransInterval free1;
  trans_step(0, s0.pos_m, s0.vel_mps, gravity_accel(s0.pos_m, g), 1.0, 1.0, g, {}, free1,
             nullptr);
  CHECK((pushed.r1 - free1.r1).z() == doctest::Approx(0.25).epsilon(1e-5));
}

TEST_CASE("free clock: torque-free axisymmetric spin against the closed form, between steps") {
  // I = diag(It, It, I3): w_body = (|L| / It) l_body + lambda e3 with lambda = (It - I3) / It w3,
  // so R(t) = Rot(L_eci, |L| t / It) R0 Rot(e3, lambda t) exactly. Checked at the steps' ends
  // and between them over 6000 s; limits 1e-10 rad and 1e-12 rad/s (the series' tolerance
  // 1e-15 per step over ~2,000 steps, and rounding).
  const double it = 12.0, i3 = 20.0;
  const Mat3 inertia = Vec3(it, it, i3).asDiagonal();
  const InertialParams ip = make_inertial_params({50.0, Vec3::Zero(), inertia});
  const Quat q0(Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()));
  const double w3 = 0.6, wt = 0.25;
  const Vec3 w0(wt, 0.0, w3);
  const double lambda = (it - i3) / it * w3;
  const Vec3 l0 = q0 * (inertia * w0);
  const double wp = l0.norm() / it;
  const auto exact = [&](double t, Quat& q, Vec3& w) {
    q = Quat(Eigen::AngleAxisd(wp * t, l0.normalized())) * q0 *
        Quat(Eigen::AngleAxisd(lambda * t, Vec3::UnitZ()));
    w = wp * (q.conjugate() * l0.normalized()) + lambda * Vec3::UnitZ();
  };
  const std::vector<RotInterval> steps = walk_rotation(q0, w0, ip, 6000.0);
  double worst_q = 0, worst_w = 0, turn_min = 1e9;
  for (const RotInterval& iv : steps) {
    turn_min = std::min(turn_min, (iv.t1_s - iv.t0_s) * w0.norm());
    for (double f : {0.0, 0.21, 0.5, 0.77, 1.0}) {
      const double t = iv.t0_s + f * (iv.t1_s - iv.t0_s);
      Vec4 q;
      Vec3 w, we;
      Quat qe;
      rot_state(iv, t, q, w);
      exact(t, qe, we);
      worst_q = std::max(worst_q, angle_between(as_quat(q), qe));
      worst_w = std::max(worst_w, (w - we).norm());
    }
  }
  MESSAGE(steps.size() << " steps (at least " << turn_min << " rad each); attitude error "
                       << worst_q << " rad, rate " << worst_w << " rad/s");
  CHECK(worst_q < 1e-10);
  CHECK(worst_w < 1e-12);
  // the steps are long: at 0.65 rad/s, at least 0.5 rad each (the RK4 substeps of 0.01 rad
  // before: 50 times as many)
  CHECK(turn_min > 0.5);
}

TEST_CASE("free clock: triaxial tumbling conserves L and energy; a body at rest costs nothing") {
  const Mat3 inertia = (Mat3() << 10.0, 0.5, -0.3, 0.5, 14.0, 0.2, -0.3, 0.2, 19.0).finished();
  const InertialParams ip = make_inertial_params({80.0, Vec3::Zero(), inertia});
  // near the intermediate axis: the tumbling flips (the hardest torque-free case)
  const Vec3 w0 = Vec3(0.01, 0.5, 0.01) * (M_PI / 180.0) * 20.0;
  const Quat q0(Eigen::AngleAxisd(0.3, Vec3(0, 1, 1).normalized()));
  const std::vector<RotInterval> steps = walk_rotation(q0, w0, ip, 6000.0);
  const Vec3 l0 = q0 * (inertia * w0);
  const double e0 = 0.5 * w0.dot(inertia * w0);
  double worst_l = 0, worst_e = 0;
  for (const RotInterval& iv : steps) {
    for (double f : {0.3, 1.0}) {
      Vec4 q;
      Vec3 w;
      rot_state(iv, iv.t0_s + f * (iv.t1_s - iv.t0_s), q, w);
      worst_l = std::max(worst_l, (as_quat(q) * (inertia * w) - l0).norm() / l0.norm());
      worst_e = std::max(worst_e, std::abs(0.5 * w.dot(inertia * w) - e0) / e0);
    }
  }
  MESSAGE(steps.size() << " steps; |dL|/|L| " << worst_l << ", dE/E " << worst_e);
  CHECK(worst_l < 1e-11);
  CHECK(worst_e < 1e-11);
  // at rest: one step of kRotMaxStep_s, nothing but the constant term
  RotInterval rest;
  rot_series(5.0, Vec4(1, 0, 0, 0), Vec3::Zero(), ip, Vec3::Zero(), kRotMaxStep_s, rest);
  CHECK(rest.t1_s == 5.0 + kRotMaxStep_s);
  CHECK(rest.order == 0);
  // a held torque from rest over 2 s against RK4 in 20,000 steps (error ~1e-17)
  const Vec3 tq(0.0, 0.05, 0.19);
  double t = 0.0;
  Vec4 q(1, 0, 0, 0);
  Vec3 w = Vec3::Zero();
  while (t < 2.0) {
    RotInterval pushed;
    rot_series(t, q, w, ip, tq, 2.0 - t, pushed);
    t = std::min(2.0, pushed.t1_s);
    rot_state(pushed, t, q, w);
  }
  Vec4 qr(1, 0, 0, 0);
  Vec3 wr = Vec3::Zero();
  const auto wdot = [&](const Vec3& x) {
    return Vec3(ip.inv_inertia_per_kgm2 * (tq - x.cross(inertia * x)));
  };
  const double hs = 1e-4;
  for (int i = 0; i < 20000; ++i) {
    const Vec4 q1 = quat_rate(qr, wr);
    const Vec3 w1 = wdot(wr);
    const Vec4 q2 = quat_rate(qr + 0.5 * hs * q1, wr + 0.5 * hs * w1);
    const Vec3 w2 = wdot(wr + 0.5 * hs * w1);
    const Vec4 q3 = quat_rate(qr + 0.5 * hs * q2, wr + 0.5 * hs * w2);
    const Vec3 w3 = wdot(wr + 0.5 * hs * w2);
    const Vec4 q4 = quat_rate(qr + hs * q3, wr + hs * w3);
    const Vec3 w4 = wdot(wr + hs * w3);
    qr += hs / 6.0 * (q1 + 2.0 * q2 + 2.0 * q3 + q4);
    wr += hs / 6.0 * (w1 + 2.0 * w2 + 2.0 * w3 + w4);
  }
  qr.normalize();
  CHECK((w - wr).norm() < 1e-13);
  CHECK(angle_between(as_quat(q), as_quat(qr)) < 1e-12);
  CHECK(w.norm() > 0.02);  // (turned 0.02 rad/s by the torque: w x I w is not negligible)
}

TEST_CASE("free clock: ends of the steps exactly; coverage over both tracks") {
  const GravityField g = point_mass();
  FreeNode n0;
  n0.t_s = 3.0;
  n0.pos_eci_m = Vec3(7.0e6, 1.0, 2.0);
  n0.vel_eci_mps = Vec3(0, 7546.0, 3.0);
  n0.rate_body_radps = Vec3(0.01, 0.02, 0.03);
  FreeClock c;
  free_clock_start(c, n0, g);
  CHECK(free_clock_covers(c, 3.0));
  CHECK_FALSE(free_clock_covers(c, 3.1));
  const InertialParams ip = make_inertial_params({10.0, Vec3::Zero(), Mat3::Identity()});
  TransInterval tr;
  trans_step(3.0, c.tr.r1, c.tr.v1, c.tr.a1, 1.0, 4.0, g, {}, tr, nullptr);
  free_clock_push(c, tr);
  RotInterval rot;
  rot_series(3.0, c.rot.q[0], c.rot.w[0], ip, Vec3::Zero(), 2.0, rot);
  free_clock_push(c, rot);
  CHECK(free_clock_covers(c, 3.5));
  CHECK(free_clock_covers(c, 4.0));
  CHECK_FALSE(free_clock_covers(c, 4.1));  // the translation ends at 4 s
  CHECK_FALSE(free_clock_covers(c, 2.9));
  const FreeNode a = free_clock_state(c, 3.0), b = free_clock_state(c, 4.0);
  CHECK(a.pos_eci_m == n0.pos_eci_m);
  CHECK(b.pos_eci_m == tr.r1);
  CHECK(b.vel_eci_mps == tr.v1);
  CHECK(a.rate_body_radps == n0.rate_body_radps);
}

TEST_CASE("free clock: the density over a drag step, from the samples at the last step starts") {
  // three samples of a quadratic density (as along an orbit, over a minute): the fit gives it
  // back anywhere in the step ahead (to rounding); two samples give the line; one the constant
  const auto rho = [](double t) { return 3e-12 + 2e-15 * (t - 100.0) - 7e-18 * (t - 100.0) * (t - 100.0); };
  const double ts[3] = {103.0, 121.0, 140.5};
  const double rs[3] = {rho(ts[0]), rho(ts[1]), rho(ts[2])};
  TransLoads l;
  l.drag_k_m2pkg = 0.01;
  const Vec3 r(7.0e6, 0, 0), v(0, 7500.0, 0);
  // the density trans_load_accel used: its drag -k rho |v| v over k |v| v (no Earth rotation)
  const auto density_at = [&](double t) {
    return -trans_load_accel(l, t, r, v).y() / (l.drag_k_m2pkg * v.norm() * v.y());
  };
  fit_density(ts, rs, 3, l);
  for (double t : {140.5, 145.0, 150.25, 160.5})
    CHECK(density_at(t) == doctest::Approx(rho(t)).epsilon(1e-12));
  fit_density(ts, rs, 2, l);
  const double line = rs[2] + (rs[2] - rs[1]) / (ts[2] - ts[1]) * (150.0 - ts[2]);
  CHECK(density_at(150.0) == doctest::Approx(line).epsilon(1e-12));
  CHECK(std::abs(density_at(150.0) - rho(150.0)) > 1e-16);  // (the line is not the quadratic)
  fit_density(ts, rs, 1, l);
  CHECK(density_at(150.0) == doctest::Approx(rs[2]).epsilon(1e-14));
}
