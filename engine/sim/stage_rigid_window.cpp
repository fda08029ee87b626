// The rigid windows' joint loads. A payload in its pre-separation window rides in the upper
// composite, held exactly by its fixed joint, until its release: no ODE body, no 1 ms steps.
// The joint's force and torque on it are what make it follow the composite's rigid motion, its
// inertial load less its external loads (Newton-Euler for the payload alone):
//   F_J = m (a_G + alpha x rho + w x (w x rho) - g(r_G + rho)) - F_host
//   T_J = I_p alpha + w x (I_p w) - T_host                       (about the payload's CoG)
// with a_G = g(r_G) + F / M and alpha = I^-1 (T - w x I w) the composite's, under the loads
// (F, T) it is propagated with over the step (the AOCS's, drag, a host's). The composite's
// state between the step's ends is its cubic Hermite interpolant (rates from the ends'
// derivatives), so the samples fall on the window's grid of separation_dt_s as an ODE window's
// would, whatever cuts the run's steps.

#include <cmath>

#include "dynamics/free_flight.hpp"
#include "dynamics/hermite.hpp"
#include "environment/gravity.hpp"
#include "sim/handover.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

// the composite at one time of the step: ECI position of its CoG, attitude, body rate and
// angular acceleration
struct CompositeAt {
  Vec3 pos_eci_m;
  Quat q;
  Vec3 w_body;
  Vec3 wdot_body;
};

Vec3 euler_rate(const InertialParams& ip, const Vec3& w, const Vec3& torque_body) {
  return ip.inv_inertia_per_kgm2 * (torque_body - w.cross(ip.inertia_kgm2 * w));
}

Vec4 quat_vec(const Quat& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }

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
  const double h = t1 - t0;
  const GravityField& grav = m.scenario.sim.gravity;
  const Vec3 accel_loads = loads.force_eci_n / g.mass.mass_kg;

  auto composite_at = [&](double t) {
    const double s = (t - t0) / h;
    CompositeAt c;
    c.pos_eci_m = d.ref.position_at(t) +
                  cubic_hermite(s0.pos_m, s0.vel_mps, s1.pos_m, s1.vel_mps, h, s);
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
    const ExternalLoads& host = d.step_record.body_host_loads[static_cast<size_t>(b)];

    auto sample = [&](double t) {
      const CompositeAt c = composite_at(t);
      const Vec3& w = c.w_body;
      const Vec3& wd = c.wdot_body;
      // in the composite's axes
      const Vec3 kin_b = wd.cross(rho_b) + w.cross(w.cross(rho_b));
      const Vec3 rho = c.q * rho_b;
      const Vec3 tidal = gravity_accel(c.pos_eci_m, grav) - gravity_accel(c.pos_eci_m + rho, grav);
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
