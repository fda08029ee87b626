#include "sim/host_driven.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/body_state.hpp"
#include "sim/stages.hpp"

namespace mast {

void prescribe_upper_stage(const SimModel& m, SimData& d, OdeWorld& w, double t_s,
                           const BodyStateEci& s) {
  if (!std::isfinite(t_s) || !s.pos_eci_m.allFinite() || !s.vel_eci_mps.allFinite() ||
      !s.quat_body_to_eci.coeffs().allFinite() || !s.rate_body_radps.allFinite())
    throw std::invalid_argument("the upper stage's state is not finite");
  const double qn = s.quat_body_to_eci.norm();
  if (std::abs(qn - 1.0) > 1e-6)
    throw std::invalid_argument("the quaternion is not a unit quaternion (norm " +
                                event_number(qn, 12) + ", must be 1 within 1e-6)");
  if (t_s < d.t_s)
    throw std::invalid_argument("t_s = " + event_number(t_s, 12) +
                                " s is before the current time " + event_number(d.t_s, 12) + " s");
  d.host_reaction = HostReaction{};
  d.host_reaction.t0_s = d.t_s;
  HostSegment& h = d.host;
  h.t0_s = d.t_s;
  h.s0 = body_state_eci(d, 0);
  h.t1_s = t_s;
  h.s1 = s;
  h.s1.quat_body_to_eci.normalize();
  if (t_s == d.t_s) {
    // a jump: the upper stage (and what rides on it) is put there now
    set_upper_stage_from_host(d, w, host_group_state(d, d.t_s));
    h.s0 = h.s1;
    h.theta_rad.setZero();
    check_state(m, d, d.t_s);
    // on a tick, the AOCS senses the stage where it now is
    aocs_tick(m, d);
    return;
  }
  const Eigen::AngleAxisd aa(h.s0.quat_body_to_eci.conjugate() * h.s1.quat_body_to_eci);
  h.theta_rad = aa.angle() * aa.axis();
}

BodyStateEci host_state_at(const SimData& d, double t_s) {
  const HostSegment& g = d.host;
  if (t_s >= g.t1_s || !(g.t1_s > g.t0_s)) return g.s1;
  if (t_s <= g.t0_s) return g.s0;
  // cubic Hermite through both ends and their derivatives, about the start (exact offsets)
  const double h = g.t1_s - g.t0_s, u = (t_s - g.t0_s) / h;
  const double u2 = u * u, u3 = u2 * u;
  const double h10 = u3 - 2.0 * u2 + u, h01 = -2.0 * u3 + 3.0 * u2, h11 = u3 - u2;
  const double d10 = 3.0 * u2 - 4.0 * u + 1.0, d01 = -6.0 * u2 + 6.0 * u, d11 = 3.0 * u2 - 2.0 * u;
  const Vec3 dp = g.s1.pos_eci_m - g.s0.pos_eci_m;
  BodyStateEci s;
  s.pos_eci_m =
      g.s0.pos_eci_m + (h10 * h) * g.s0.vel_eci_mps + h01 * dp + (h11 * h) * g.s1.vel_eci_mps;
  s.vel_eci_mps = d10 * g.s0.vel_eci_mps + (d01 / h) * dp + d11 * g.s1.vel_eci_mps;
  // attitude q0 exp(theta(u)): theta a cubic Hermite of the rotation vector (axes of q0) with
  // theta' = the rates at both ends (exact for a constant spin about a fixed axis)
  const Vec3 w0 = g.s0.rate_body_radps;
  const Vec3 w1 =
      (g.s0.quat_body_to_eci.conjugate() * g.s1.quat_body_to_eci) * g.s1.rate_body_radps;
  const Vec3 th = (h10 * h) * w0 + h01 * g.theta_rad + (h11 * h) * w1;
  const Vec3 th_dot = d10 * w0 + (d01 / h) * g.theta_rad + d11 * w1;
  const Quat dq =
      th.norm() > 0.0 ? Quat(Eigen::AngleAxisd(th.norm(), th.normalized())) : Quat::Identity();
  s.quat_body_to_eci = (g.s0.quat_body_to_eci * dq).normalized();
  s.rate_body_radps = dq.conjugate() * th_dot;
  return s;
}

RigidState host_group_state(const SimData& d, double t_s) {
  // the upper composite's group state from the upper stage's own CoG state (the group frame is
  // the upper stage's body frame), relative to the reference point (already at t_s)
  const BodyStateEci st = host_state_at(d, t_s);
  const Group& g = d.groups[0];
  const CartesianState ref = d.ref.state();
  const Vec3 arm = st.quat_body_to_eci * (g.mass.cog_body_m - d.bodies[0].own_mass.cog_body_m);
  RigidState gs;
  gs.pos_m = (st.pos_eci_m - ref.pos_m) + arm;
  gs.vel_mps =
      (st.vel_eci_mps - ref.vel_mps) + (st.quat_body_to_eci * st.rate_body_radps).cross(arm);
  gs.quat_body_to_eci = st.quat_body_to_eci;
  gs.rate_body_radps = st.rate_body_radps;
  return gs;
}

void set_upper_stage_from_host(SimData& d, OdeWorld& w, const RigidState& gs) {
  Group& g = d.groups[0];
  g.state = gs;
  if (g.ode_body != kNoOde) w.set_body_state(g.ode_body, gs);
}

void record_host_reaction(SimData& d, const OdeWorld& w, double t0_s, double t1_s) {
  const double h = t1_s - t0_s;
  HostReaction& r = d.host_reaction;
  const Group& us = d.groups[0];
  r.drag_impulse_ns += h * us.drag_eci_n;
  Vec3 f = Vec3::Zero(), tq = Vec3::Zero();  // tq about the upper composite's CoG
  if (us.ode_body != kNoOde) {
    // the rails (slider joints) act on the upper stage as their first body: force, torque
    // about its CoG. A payload on its fixed joint is held rigidly: a host counts it in its
    // model of the composite (its joint's load is internal to it, and fed back with a step's
    // delay it would make the host's stage unstable: a payload's inertia about the stage's
    // CoG is comparable to the stage's)
    for (size_t b = 1; b < d.payloads.size(); ++b) {
      const PayloadRuntime& pr = d.payloads[b];
      if (pr.slider == kNoOde) continue;
      const JointFeedback fb = w.feedback(pr.slider);
      f += fb.force1_n;
      tq += fb.torque1_nm;
    }
    f += us.kick_force_eci_n;
    tq += us.kick_torque_eci_nm;
  }
  // about the upper stage's own CoG (at the step start, where the loads were applied)
  const Vec3 cog_us = body_state_relative(d, 0).pos_m;
  tq += (us.state.pos_m - cog_us).cross(f);
  r.impulse_ns += h * f;
  r.angular_impulse_nms += h * tq;
  r.last_dt_s = h;
  r.last_force_n = f;
  r.last_torque_nm = tq;
}

void prepare_kinematic_stage(SimData& d, OdeWorld& w, double t0_s, double t1_s,
                             const RigidState& gs1) {
  // over the ODE step the kinematic upper stage moves on the chord from its state at t0 to
  // the prescribed one at t1 (ODE moves a kinematic body with its velocities); the joints and
  // springs see that motion and cannot change it
  Group& g = d.groups[0];
  if (g.ode_body == kNoOde) return;
  const double h = t1_s - t0_s;
  const Vec3 v = (gs1.pos_m - g.state.pos_m) / h;
  const Eigen::AngleAxisd aa(gs1.quat_body_to_eci * g.state.quat_body_to_eci.conjugate());
  const Vec3 rate = aa.angle() * aa.axis() / h;
  w.set_velocity(g.ode_body, v, rate);
}

}  // namespace mast
