#include "dynamics/free_flight.hpp"

#include <cmath>

namespace mast {

InertialParams make_inertial_params(const MassProperties& mp) {
  return {mp.mass_kg, mp.inertia_cog_kgm2, mp.inertia_cog_kgm2.inverse()};
}

Vec3 relative_gravity(const Vec3& ref_pos, const Vec3& rel_pos, const GravityField& g) {
  if (rel_pos.isZero(0.0)) return Vec3::Zero();
  return gravity_accel(ref_pos + rel_pos, g) - gravity_accel(ref_pos, g);
}

Vec3 spin_angular_momentum_eci(const RigidState& s, const Mat3& inertia) {
  return s.quat_body_to_eci * (inertia * s.rate_body_radps);
}

namespace {

struct State {
  Vec3 x, v;
  Vec4 q;
  Vec3 w;
};

State derivative(const State& s, double t, const InertialParams& ip, const ReferenceOrbit& ref,
                 const ExternalLoads& loads) {
  State d;
  d.x = s.v;
  d.v = relative_gravity(ref.position_at(t), s.x, ref.gravity()) +
        loads.force_eci_n / ip.mass_kg;
  d.q = quat_rate(s.q, s.w);
  d.w = euler_rate(ip, s.w, loads.torque_body_nm);
  return d;
}

State axpy(const State& s, double h, const State& d) {
  return {s.x + h * d.x, s.v + h * d.v, s.q + h * d.q, s.w + h * d.w};
}

}  // namespace

int propagate_free_body(RigidState& rs, const InertialParams& ip, const ReferenceOrbit& ref,
                        double t0, double t1, const ExternalLoads& loads,
                        double max_rotation_rad, double max_substep_s) {
  const double span = t1 - t0;
  if (!(span > 0.0)) return 0;
  const double turn = rs.rate_body_radps.norm() * span;
  int n = std::max(1, static_cast<int>(std::ceil(turn / max_rotation_rad)));
  // (substeps of at most max_substep_s: a step's rounding of a whole number of them allowed)
  if (std::isfinite(max_substep_s) && span > max_substep_s * (1.0 + 1e-9))
    n = std::max(n, static_cast<int>(std::ceil(span / max_substep_s - 1e-9)));
  const double h = span / n;
  const Quat& q0 = rs.quat_body_to_eci;
  State s{rs.pos_m, rs.vel_mps, Vec4(q0.w(), q0.x(), q0.y(), q0.z()), rs.rate_body_radps};
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i * h;
    const State k1 = derivative(s, t, ip, ref, loads);
    const State k2 = derivative(axpy(s, 0.5 * h, k1), t + 0.5 * h, ip, ref, loads);
    const State k3 = derivative(axpy(s, 0.5 * h, k2), t + 0.5 * h, ip, ref, loads);
    const State k4 = derivative(axpy(s, h, k3), t + h, ip, ref, loads);
    s.x += h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    s.v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    s.q += h / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
    s.w += h / 6.0 * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
    s.q.normalize();
  }
  rs.pos_m = s.x;
  rs.vel_mps = s.v;
  rs.quat_body_to_eci = Quat(s.q[0], s.q[1], s.q[2], s.q[3]);
  rs.rate_body_radps = s.w;
  return n;
}

}  // namespace mast
