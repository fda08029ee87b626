#include "dynamics/free_clock.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/dop853_table.hpp"
#include "dynamics/hermite.hpp"

namespace mast {

Vec3 trans_load_accel(const TransLoads& l, double t, const Vec3& r, const Vec3& v) {
  if (!(l.drag_k_m2pkg > 0.0)) return l.force_per_kg;
  const double dt = t - l.t_rho_s;
  const double rho =
      std::max(0.0, l.rho0_kgpm3 + dt * (l.rho_slope_kgpm3ps + l.rho_curv_kgpm3ps2 * dt));
  const Vec3 v_rel = v - Vec3(0.0, 0.0, l.earth_rate_radps).cross(r);
  return l.force_per_kg - (l.drag_k_m2pkg * rho * v_rel.norm()) * v_rel;
}

void fit_density(const double ts[3], const double rs[3], int n, TransLoads& l) {
  l.rho0_kgpm3 = rs[2];
  l.t_rho_s = ts[2];
  l.rho_slope_kgpm3ps = l.rho_curv_kgpm3ps2 = 0.0;
  if (n < 2) return;
  const double d12 = (rs[2] - rs[1]) / (ts[2] - ts[1]);
  l.rho_slope_kgpm3ps = d12;
  if (n < 3) return;
  const double d01 = (rs[1] - rs[0]) / (ts[1] - ts[0]);
  const double d012 = (d12 - d01) / (ts[2] - ts[0]);
  // p(t) = rho2 + d12 (t - t2) + d012 (t - t2)(t - t1), about t2
  l.rho_slope_kgpm3ps = d12 + d012 * (ts[2] - ts[1]);
  l.rho_curv_kgpm3ps2 = d012;
}

namespace {

Vec3 accel(double t, const Vec3& r, const Vec3& v, const GravityField& g, const TransLoads& l) {
  return gravity_accel(r, g) + trans_load_accel(l, t, r, v);
}

}  // namespace

double trans_try(double t0, const Vec3& r0, const Vec3& v0, const Vec3& a0, double h,
               const GravityField& g, const TransLoads& l, Vec3& r1, Vec3& v1) {
  using namespace dop853;
  Vec3 kr[kStages], kv[kStages];
  kr[0] = v0;
  kv[0] = a0;
  for (int i = 1; i <= kStages; ++i) {
    Vec3 dr = Vec3::Zero(), dv = Vec3::Zero();
    for (int j = 0; j < i; ++j) {
      const double a = kA[i][j];
      if (a == 0.0) continue;
      dr += a * kr[j];
      dv += a * kv[j];
    }
    const Vec3 r = r0 + h * dr, v = v0 + h * dv;
    if (i == kStages) {
      r1 = r;
      v1 = v;
      break;
    }
    kr[i] = v;
    kv[i] = accel(t0 + kC[i] * h, r, v, g, l);
  }
  Vec3 e5r = Vec3::Zero(), e5v = Vec3::Zero(), e3r = Vec3::Zero(), e3v = Vec3::Zero();
  for (int j = 0; j < kStages; ++j) {
    e5r += kE5[j] * kr[j];
    e5v += kE5[j] * kv[j];
    e3r += kE3[j] * kr[j];
    e3v += kE3[j] * kv[j];
  }
  const double n5 = (e5r / kTransTol_m).squaredNorm() + (e5v / kTransTol_mps).squaredNorm();
  const double n3 = (e3r / kTransTol_m).squaredNorm() + (e3v / kTransTol_mps).squaredNorm();
  if (n5 == 0.0 && n3 == 0.0) return 0.0;
  return std::abs(h) * n5 / std::sqrt(n5 + 0.01 * n3);
}

double trans_step(double t0, const Vec3& r0, const Vec3& v0, const Vec3& a0, double h_try,
                  double t_stop, const GravityField& g, const TransLoads& l, TransInterval& out,
                  int* evals) {
  constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 10.0;
  bool rejected = false;
  double h = h_try;
  Vec3 r1, v1;
  for (;;) {
    const bool cut = t0 + h >= t_stop;
    if (cut) h = t_stop - t0;
    double err = trans_try(t0, r0, v0, a0, h, g, l, r1, v1);
    if (evals != nullptr) *evals += dop853::kStages;
    // (a state that is not finite is taken as it is: the run's state checks stop there; so
    // is a step shortened to nothing)
    if (err <= 1.0 || !std::isfinite(err) || h <= 1e-9 * std::max(1.0, std::abs(t0))) {
      if (!(err <= 1.0)) err = 1.0;
      double f = err == 0.0 ? kMaxFactor : std::min(kMaxFactor, kSafety * std::pow(err, -0.125));
      if (rejected) f = std::min(1.0, f);
      out.t0_s = t0;
      out.t1_s = cut ? t_stop : t0 + h;
      out.r0 = r0;
      out.v0 = v0;
      out.a0 = a0;
      out.r1 = r1;
      out.v1 = v1;
      out.a1 = accel(out.t1_s, r1, v1, g, l);
      if (evals != nullptr) *evals += 1;
      // a step cut short by t_stop does not shorten the next
      return cut ? std::max(h * f, std::min(h_try, h * kMaxFactor)) : h * f;
    }
    rejected = true;
    h *= std::max(kMinFactor, kSafety * std::pow(err, -0.125));
  }
}

void trans_fixed_step(double t0, const Vec3& r0, const Vec3& v0, const Vec3& a0, double t1,
                      const GravityField& g, const TransLoads& l, TransInterval& out) {
  out.t0_s = t0;
  out.t1_s = t1;
  out.r0 = r0;
  out.v0 = v0;
  out.a0 = a0;
  trans_try(t0, r0, v0, a0, t1 - t0, g, l, out.r1, out.v1);
  out.a1 = accel(t1, out.r1, out.v1, g, l);
}

void trans_state(const TransInterval& iv, double t, Vec3& r, Vec3& v) {
  if (t <= iv.t0_s) {
    r = iv.r0;
    v = iv.v0;
    return;
  }
  if (t >= iv.t1_s) {
    r = iv.r1;
    v = iv.v1;
    return;
  }
  const double h = iv.t1_s - iv.t0_s;
  const double s = (t - iv.t0_s) / h;
  r = quintic_hermite(iv.r0, iv.v0, iv.a0, iv.r1, iv.v1, iv.a1, h, s);
  v = quintic_hermite_rate(iv.r0, iv.v0, iv.a0, iv.r1, iv.v1, iv.a1, h, s);
}

void free_clock_start(FreeClock& c, const FreeNode& n, const GravityField& g) {
  c = FreeClock{};
  c.on = true;
  c.tr.t0_s = c.tr.t1_s = n.t_s;
  c.tr.r0 = c.tr.r1 = n.pos_eci_m;
  c.tr.v0 = c.tr.v1 = n.vel_eci_mps;
  c.tr.a0 = c.tr.a1 = gravity_accel(n.pos_eci_m, g);
  c.rot.t0_s = c.rot.t1_s = n.t_s;
  c.rot.order = 0;
  const Quat& q = n.quat_body_to_eci;
  c.rot.q[0] = Vec4(q.w(), q.x(), q.y(), q.z());
  c.rot.w[0] = n.rate_body_radps;
}

void free_clock_restart(FreeClock& c, const FreeNode& n, const GravityField& g) {
  // degenerate steps at n become the current ones, pushed as the next steps are
  FreeClock at_n;
  free_clock_start(at_n, n, g);
  free_clock_push(c, at_n.tr);
  free_clock_push(c, at_n.rot);
}

namespace {

// the current step becomes past (unless degenerate); the past steps no longer wanted go
template <typename Interval>
void push_step(std::vector<Interval>& past, Interval& cur, const Interval& next, double keep_from) {
  if (cur.t1_s > cur.t0_s) past.push_back(cur);
  cur = next;
  // a past step is wanted while the one after it starts after keep_from
  size_t drop = 0;
  while (drop < past.size() &&
         (drop + 1 < past.size() ? past[drop + 1].t0_s : cur.t0_s) <= keep_from)
    ++drop;
  if (drop > 0) past.erase(past.begin(), past.begin() + static_cast<std::ptrdiff_t>(drop));
}

// the step of a track holding t (the current one from its start on, else the latest past one
// starting at or before t)
template <typename Interval>
const Interval& step_at(const std::vector<Interval>& past, const Interval& cur, double t) {
  if (t >= cur.t0_s) return cur;
  for (size_t i = past.size(); i-- > 0;)
    if (past[i].t0_s <= t) return past[i];
  return past.empty() ? cur : past.front();
}

}  // namespace

void free_clock_push(FreeClock& c, const TransInterval& next) {
  push_step(c.tr_past, c.tr, next, c.keep_from_s);
}

void free_clock_push(FreeClock& c, const RotInterval& next) {
  push_step(c.rot_past, c.rot, next, c.keep_from_s);
}

bool free_clock_covers(const FreeClock& c, double t) {
  if (!c.on) return false;
  const double lo_tr = c.tr_past.empty() ? c.tr.t0_s : c.tr_past.front().t0_s;
  const double lo_rot = c.rot_past.empty() ? c.rot.t0_s : c.rot_past.front().t0_s;
  return t >= std::max(lo_tr, lo_rot) && t <= std::min(c.tr.t1_s, c.rot.t1_s);
}

void free_clock_translation(const FreeClock& c, double t, Vec3& r, Vec3& v) {
  trans_state(step_at(c.tr_past, c.tr, t), t, r, v);
}

void free_clock_attitude(const FreeClock& c, double t, Quat& q, Vec3& w) {
  Vec4 qv;
  rot_state(step_at(c.rot_past, c.rot, t), t, qv, w);
  q = Quat(qv[0], qv[1], qv[2], qv[3]);
}

FreeNode free_clock_state(const FreeClock& c, double t) {
  FreeNode out;
  out.t_s = t;
  free_clock_translation(c, t, out.pos_eci_m, out.vel_eci_mps);
  free_clock_attitude(c, t, out.quat_body_to_eci, out.rate_body_radps);
  return out;
}

}  // namespace mast
