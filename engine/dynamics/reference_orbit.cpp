#include "dynamics/reference_orbit.hpp"

#include <cmath>
#include <stdexcept>

#include "dynamics/hermite.hpp"

namespace mast {

ReferenceOrbit::ReferenceOrbit(GravityField gravity, double max_dt_s)
    : gravity_(gravity), max_dt_s_(max_dt_s) {
  nodes_.reserve(64);
  nodes_.push_back(make_node(0.0, Vec3(gravity.earth.radius_m, 0, 0), Vec3::Zero()));
}

ReferenceOrbit::Node ReferenceOrbit::make_node(double t, const Vec3& r, const Vec3& v) const {
  return {t, r, v, gravity_accel(r, gravity_)};
}

void ReferenceOrbit::reset(double t_s, const CartesianState& eci) {
  nodes_.clear();
  nodes_.push_back(make_node(t_s, eci.pos_m, eci.vel_mps));
  last_start_ = 0;
}

void ReferenceOrbit::shift(const Vec3& dpos_m, const Vec3& dvel_mps) {
  const Node now = nodes_.back();
  reset(now.t_s, {now.pos_m + dpos_m, now.vel_mps + dvel_mps});
}

void ReferenceOrbit::advance_to(double t_end) {
  // the interval that ends now stays (position_at over the step before the new one), the one
  // before it goes
  nodes_.erase(nodes_.begin(), nodes_.begin() + static_cast<std::ptrdiff_t>(last_start_));
  last_start_ = nodes_.size() - 1;
  const Node start = nodes_.back();
  const double span = t_end - start.t_s;
  if (!(span > 0.0)) return;
  const int n = std::max(1, static_cast<int>(std::ceil(span / max_dt_s_ - 1e-9)));
  const double h = span / n;
  Vec3 r = start.pos_m, v = start.vel_mps, a = start.acc_mps2;
  for (int i = 1; i <= n; ++i) {
    // classical RK4 on (r, v)
    const Vec3 k1r = v, k1v = a;
    const Vec3 k2r = v + 0.5 * h * k1v, k2v = gravity_accel(r + 0.5 * h * k1r, gravity_);
    const Vec3 k3r = v + 0.5 * h * k2v, k3v = gravity_accel(r + 0.5 * h * k2r, gravity_);
    const Vec3 k4r = v + h * k3v, k4v = gravity_accel(r + h * k3r, gravity_);
    r += h / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    const double t = (i == n) ? t_end : start.t_s + i * h;
    nodes_.push_back(make_node(t, r, v));
    a = nodes_.back().acc_mps2;
  }
}

size_t ReferenceOrbit::segment_end(double t) const {
  size_t i = 1;
  while (i + 1 < nodes_.size() && nodes_[i].t_s < t) ++i;
  return i;
}

Vec3 ReferenceOrbit::position_at(double t) const {
  if (nodes_.size() == 1 || t >= nodes_.back().t_s) return nodes_.back().pos_m;
  const size_t i = segment_end(t);
  const Node& n0 = nodes_[i - 1];
  const Node& n1 = nodes_[i];
  const double h = n1.t_s - n0.t_s;
  return quintic_hermite(n0.pos_m, n0.vel_mps, n0.acc_mps2, n1.pos_m, n1.vel_mps, n1.acc_mps2,
                         h, (t - n0.t_s) / h);
}

Vec3 ReferenceOrbit::velocity_at(double t) const {
  if (nodes_.size() == 1 || t >= nodes_.back().t_s) return nodes_.back().vel_mps;
  const size_t i = segment_end(t);
  const Node& n0 = nodes_[i - 1];
  const Node& n1 = nodes_[i];
  const double h = n1.t_s - n0.t_s;
  return quintic_hermite_rate(n0.pos_m, n0.vel_mps, n0.acc_mps2, n1.pos_m, n1.vel_mps,
                              n1.acc_mps2, h, (t - n0.t_s) / h);
}

}  // namespace mast
