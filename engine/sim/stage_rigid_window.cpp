// The rigid windows' joint loads. A payload in its pre-separation window rides in the upper
// composite, held exactly by its fixed joint, until its release: no ODE body, no 1 ms steps.
// The joint's force and torque on it are what make it follow the composite's rigid motion, its
// inertial load less its external loads (Newton-Euler for the payload alone):
//   F_J = m (a_G + alpha x rho + w x (w x rho) - g(r_G + rho)) - F_host
//   T_J = I_p alpha + w x (I_p w) - T_host                       (about the payload's CoG)
// with a_G = g(r_G) + F / M and alpha = I^-1 (T - w x I w) the composite's, under the loads
// (F, T) it is propagated with over the step (the AOCS's, drag, a host's). The composite's
// attitude and rate between the step's ends are their cubic Hermite interpolants (from the
// ends' derivatives), the tidal term g(r_G) - g(r_G + rho) is -G rho with the gravity gradient G
// at its CoG (linear between the ends), so the samples fall on the window's grid of separation_dt_s as an ODE window's
// would, whatever cuts the run's steps.

#include <cmath>
#include <vector>

#include "dynamics/free_flight.hpp"
#include "dynamics/hermite.hpp"
#include "environment/gravity.hpp"
#include "sim/handover.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

// the composite at one time of the step: attitude, body rate and angular acceleration, the
// gravity gradient at its CoG
struct CompositeAt {
  Quat q;
  Vec3 w_body;
  Vec3 wdot_body;
  Mat3 grad;
  double lagrange[3];
};

Vec4 quat_vec(const Quat& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }

// the gravity gradient dg/dr at r (central differences over 10 m: truncation ~(10 m / r)^2,
// round-off ~1e-16 g / 10 m, both below 1e-9 of it in orbit)
Mat3 gravity_gradient(const Vec3& r, const GravityField& grav) {
  constexpr double h = 10.0;
  Mat3 m;
  for (int i = 0; i < 3; ++i) {
    Vec3 d = Vec3::Zero();
    d[i] = h;
    m.col(i) = (gravity_accel(r + d, grav) - gravity_accel(r - d, grav)) / (2.0 * h);
  }
  return m;
}

}  // namespace

void record_rigid_joint_loads(const SimModel& m, SimData& d, double t0, double t1) {
  if (!m.options.record_joint_loads || !rigid_windows(m) || !(t1 > t0)) return;
  const int n = static_cast<int>(d.bodies.size());
  bool any = false;
  for (int b = 1; b < n && !any; ++b)
    any = d.payloads[b].phase == PayloadPhase::kJointed && d.bodies[b].group == 0;
  if (!any) return;

  const Group& g = d.groups[0];
  const RigidState& s0 = d.step_record.start_states[0];
  const RigidState& s1 = g.state;
  const ExternalLoads& loads = d.step_record.loads[0];
  const Vec3 w0 = s0.rate_body_radps, w1 = s1.rate_body_radps;
  const Vec3 wd0 = euler_rate(g.inertial, w0, loads.torque_body_nm);
  const Vec3 wd1 = euler_rate(g.inertial, w1, loads.torque_body_nm);
  const Vec4 q0 = quat_vec(s0.quat_body_to_eci);
  Vec4 q1 = quat_vec(s1.quat_body_to_eci);
  if (q0.dot(q1) < 0.0) q1 = -q1;
  const Vec4 qd0 = quat_rate(q0, w0), qd1 = quat_rate(q1, w1);
  const GravityField& grav = m.scenario.sim.gravity;
  const Vec3 accel_loads = loads.force_eci_n / g.mass.mass_kg;

  // the tidal acceleration of a point rho from the composite's CoG, g(r_G) - g(r_G + rho): -G rho
  // with the gravity gradient G at the CoG, plus the rest (~1.5 rho / r of it, 1e-6 for a
  // payload metres away) computed exactly at the step's ends and middle; both quadratic in time
  // between those three nodes (they turn with the orbit: the error is then ~(n h)^3 / 70 of
  // them, 1e-12 over a 10 s step)
  const double h = t1 - t0;
  const double t_node[3] = {t0, t0 + 0.5 * h, t1};
  Vec3 r_node[3];
  Quat q_node[3];
  Mat3 grad_node[3];
  for (int k = 0; k < 3; ++k) {
    const double s = 0.5 * k;
    r_node[k] = d.ref.position_at(t_node[k]) +
                cubic_hermite(s0.pos_m, s0.vel_mps, s1.pos_m, s1.vel_mps, h, s);
    const Vec4 qv = cubic_hermite(q0, qd0, q1, qd1, h, s).normalized();
    q_node[k] = Quat(qv[0], qv[1], qv[2], qv[3]);
    grad_node[k] = gravity_gradient(r_node[k], grav);
  }
  // Lagrange's quadratic through s = 0, 1/2, 1
  auto quadratic = [](double s, double l[3]) {
    l[0] = 2.0 * (s - 0.5) * (s - 1.0);
    l[1] = -4.0 * s * (s - 1.0);
    l[2] = 2.0 * s * (s - 0.5);
  };

  auto composite_at = [&](double t) {
    const double s = (t - t0) / h;
    CompositeAt c;
    quadratic(s, c.lagrange);
    c.grad = c.lagrange[0] * grad_node[0] + c.lagrange[1] * grad_node[1] +
             c.lagrange[2] * grad_node[2];
    const Vec4 qv = cubic_hermite(q0, qd0, q1, qd1, h, s).normalized();
    c.q = Quat(qv[0], qv[1], qv[2], qv[3]);
    c.w_body = cubic_hermite(w0, wd0, w1, wd1, h, s);
    c.wdot_body = euler_rate(g.inertial, c.w_body, loads.torque_body_nm);
    return c;
  };

  const double dt = m.scenario.sim.step.separation_dt_s;
  for (int b = 1; b < n; ++b) {
    const PayloadRuntime& pr = d.payloads[b];
    if (pr.phase != PayloadPhase::kJointed || d.bodies[b].group != 0) continue;
    const BodySlot& slot = d.bodies[b];
    // the payload in the composite's frame: its CoG from the composite's, its inertia
    const MassProperties in_g = transform_mass_properties(slot.own_mass, slot.in_group);
    const Vec3 rho_b = in_g.cog_body_m - g.mass.cog_body_m;
    const Mat3& ip_b = in_g.inertia_cog_kgm2;
    const double mp = slot.own_mass.mass_kg;
    const Vec3 arm_b =
        slot.own_mass.cog_body_m - m.scenario.payloads[b - 1].attachment->interface_payload_m;
    const std::vector<ExternalLoads>& hosts = d.step_record.body_host_loads;
    const ExternalLoads host = hosts.empty() ? ExternalLoads{} : hosts[static_cast<size_t>(b)];
    // the tidal term beyond -G rho at the three nodes
    Vec3 rest[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 rho = q_node[k] * rho_b;
      rest[k] = gravity_accel(r_node[k], grav) - gravity_accel(r_node[k] + rho, grav) +
                grad_node[k] * rho;
    }

    auto sample = [&](double t) {
      const CompositeAt c = composite_at(t);
      const Vec3& w = c.w_body;
      const Vec3& wd = c.wdot_body;
      // in the composite's axes
      const Vec3 kin_b = wd.cross(rho_b) + w.cross(w.cross(rho_b));
      const Vec3 rho = c.q * rho_b;
      const Vec3 tidal = -(c.grad * rho) + c.lagrange[0] * rest[0] + c.lagrange[1] * rest[1] +
                         c.lagrange[2] * rest[2];
      const Vec3 f_eci = mp * (c.q * kin_b + tidal + accel_loads) - host.force_eci_n;
      const Vec3 t_eci = c.q * (ip_b * wd + w.cross(ip_b * w)) - host.torque_body_nm;  // (ECI)
      // in the payload's axes; the torque about its interface point
      const Quat q_inv = (c.q * slot.in_group.quat_child_to_parent).conjugate();
      JointLoadSample js;
      js.t_s = t;
      js.body = b;
      js.joint_active = true;
      js.force_body_n = q_inv * f_eci;
      js.torque_interface_body_nm = q_inv * t_eci + arm_b.cross(js.force_body_n);
      d.joint_loads.push_back(js);
    };
    // the window's grid of separation_dt_s within the step, then the step's end (no sliver of
    // less than half a step before it)
    for (double k = std::floor((t0 - pr.t_window_s) / dt) + 1.0;; k += 1.0) {
      const double t = pr.t_window_s + k * dt;
      if (t > t1 - 0.5 * dt) break;
      if (t > t0) sample(t);
    }
    sample(t1);
  }
}

}  // namespace mast
