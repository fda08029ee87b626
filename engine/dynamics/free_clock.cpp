#include "dynamics/free_clock.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/hermite.hpp"

namespace mast {

namespace {

Vec4 as_vec4(const Quat& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }

// Euler's equations: I w' = T - w x I w
Vec3 rate_dot(const Vec3& w, const InertialParams& ip, const Vec3& torque_body) {
  return ip.inv_inertia_per_kgm2 * (torque_body - w.cross(ip.inertia_kgm2 * w));
}

Vec3 accel(const Vec3& r, const GravityField& g, const Vec3& force_per_kg) {
  return gravity_accel(r, g) + force_per_kg;
}

}  // namespace

double free_node_step_s(double coarse_dt_s, double rate_radps) {
  const double by_step = std::ceil(coarse_dt_s / kMaxNodeStep_s - 1e-9);
  const double by_turn = std::ceil(rate_radps * coarse_dt_s / kMaxNodeTurn_rad);
  const double k = std::max(1.0, std::max(by_step, by_turn));
  return coarse_dt_s / k;
}

int free_clock_propagate(const FreeNode& from, double t1, const InertialParams& ip,
                         const GravityField& g, const ExternalLoads& loads,
                         double max_rotation_rad, FreeInterval& out) {
  const double h = t1 - from.t_s;
  const Vec3 f = loads.force_eci_n / ip.mass_kg;
  out.n0 = from;
  out.loads = loads;
  out.acc0_eci_mps2 = accel(from.pos_eci_m, g, f);
  out.rate_dot0_radps2 = rate_dot(from.rate_body_radps, ip, loads.torque_body_nm);
  out.n1 = from;
  out.n1.t_s = t1;
  if (!(h > 0.0)) {
    out.acc1_eci_mps2 = out.acc0_eci_mps2;
    out.rate_dot1_radps2 = out.rate_dot0_radps2;
    return 0;
  }
  // translation: one classical RK4 step
  const Vec3 r = from.pos_eci_m, v = from.vel_eci_mps;
  const Vec3 k1r = v, k1v = out.acc0_eci_mps2;
  const Vec3 k2r = v + 0.5 * h * k1v, k2v = accel(r + 0.5 * h * k1r, g, f);
  const Vec3 k3r = v + 0.5 * h * k2v, k3v = accel(r + 0.5 * h * k2r, g, f);
  const Vec3 k4r = v + h * k3v, k4v = accel(r + h * k3r, g, f);
  out.n1.pos_eci_m = r + h / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
  out.n1.vel_eci_mps = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  out.acc1_eci_mps2 = accel(out.n1.pos_eci_m, g, f);
  // rotation: RK4 substeps of at most max_rotation_rad
  const Vec3& tq = loads.torque_body_nm;
  const double turn = from.rate_body_radps.norm() * h;
  const int n = std::max(1, static_cast<int>(std::ceil(turn / max_rotation_rad)));
  const double hs = h / n;
  Vec4 q = as_vec4(from.quat_body_to_eci);
  Vec3 w = from.rate_body_radps;
  for (int i = 0; i < n; ++i) {
    const Vec4 q1 = quat_rate(q, w);
    const Vec3 w1 = rate_dot(w, ip, tq);
    const Vec4 qa = q + 0.5 * hs * q1;
    const Vec3 wa = w + 0.5 * hs * w1;
    const Vec4 q2 = quat_rate(qa, wa);
    const Vec3 w2 = rate_dot(wa, ip, tq);
    const Vec4 qb = q + 0.5 * hs * q2;
    const Vec3 wb = w + 0.5 * hs * w2;
    const Vec4 q3 = quat_rate(qb, wb);
    const Vec3 w3 = rate_dot(wb, ip, tq);
    const Vec4 qc = q + hs * q3;
    const Vec3 wc = w + hs * w3;
    const Vec4 q4 = quat_rate(qc, wc);
    const Vec3 w4 = rate_dot(wc, ip, tq);
    q += hs / 6.0 * (q1 + 2.0 * q2 + 2.0 * q3 + q4);
    w += hs / 6.0 * (w1 + 2.0 * w2 + 2.0 * w3 + w4);
    q.normalize();
  }
  out.n1.quat_body_to_eci = Quat(q[0], q[1], q[2], q[3]);
  out.n1.rate_body_radps = w;
  out.rate_dot1_radps2 = rate_dot(w, ip, tq);
  return n;
}

FreeNode free_interval_state(const FreeInterval& iv, double t) {
  if (t <= iv.n0.t_s) return iv.n0;
  if (t >= iv.n1.t_s) return iv.n1;
  const double h = iv.n1.t_s - iv.n0.t_s;
  const double s = (t - iv.n0.t_s) / h;
  FreeNode out;
  out.t_s = t;
  out.pos_eci_m = quintic_hermite(iv.n0.pos_eci_m, iv.n0.vel_eci_mps, iv.acc0_eci_mps2,
                                  iv.n1.pos_eci_m, iv.n1.vel_eci_mps, iv.acc1_eci_mps2, h, s);
  out.vel_eci_mps =
      quintic_hermite_rate(iv.n0.pos_eci_m, iv.n0.vel_eci_mps, iv.acc0_eci_mps2,
                           iv.n1.pos_eci_m, iv.n1.vel_eci_mps, iv.acc1_eci_mps2, h, s);
  const Vec4 q0 = as_vec4(iv.n0.quat_body_to_eci);
  Vec4 q1 = as_vec4(iv.n1.quat_body_to_eci);
  // (the same rotation: q and -q; the nodes come from one continuous integration)
  if (q0.dot(q1) < 0.0) q1 = -q1;
  Vec4 q = cubic_hermite(q0, quat_rate(q0, iv.n0.rate_body_radps), q1,
                         quat_rate(q1, iv.n1.rate_body_radps), h, s);
  q.normalize();
  out.quat_body_to_eci = Quat(q[0], q[1], q[2], q[3]);
  out.rate_body_radps = cubic_hermite(iv.n0.rate_body_radps, iv.rate_dot0_radps2,
                                      iv.n1.rate_body_radps, iv.rate_dot1_radps2, h, s);
  return out;
}

bool free_clock_covers(const FreeClock& c, double t) {
  if (!c.on) return false;
  const double lo = c.have_prev ? c.prev.n0.t_s : c.cur.n0.t_s;
  return t >= lo && t <= c.cur.n1.t_s;
}

FreeNode free_clock_state(const FreeClock& c, double t) {
  if (c.have_prev && t < c.cur.n0.t_s) return free_interval_state(c.prev, t);
  return free_interval_state(c.cur, t);
}

}  // namespace mast
