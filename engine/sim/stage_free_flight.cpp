// The free-flight stage: every group outside ODE. The upper composite in a coast is propagated
// with RK4 in the relative frame over the step, under relative gravity and the loads held over
// it. Each free payload is on its own clock (dynamics/free_clock.hpp): its nodes fall on its own
// grid whatever the run's steps are (1 ms in a separation window elsewhere, AOCS ticks,
// outputs, a host's calls), so a crowd of free bodies costs one node step each per node, and
// the state at the step's end comes from the dense output.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "environment/atmosphere.hpp"
#include "sim/body_state.hpp"

#include "sim/stages.hpp"

namespace mast {

namespace {

RigidState relative_state(const FreeNode& n, const Vec3& ref_pos, const Vec3& ref_vel) {
  RigidState s;
  s.pos_m = n.pos_eci_m - ref_pos;
  s.vel_mps = n.vel_eci_mps - ref_vel;
  s.quat_body_to_eci = n.quat_body_to_eci;
  s.rate_body_radps = n.rate_body_radps;
  return s;
}

// the loads of the translation step from (t, r, v): the host's force per kg and the drag with
// a new density sample there, extrapolated over the step on the quadratic through it and the
// samples at the two step starts before
TransLoads trans_loads(const SimModel& m, Group& g, double t, const Vec3& r, const Vec3& v,
                       const Vec3& host_force_eci_n) {
  FreeClock& c = g.clock;
  TransLoads l;
  l.force_per_kg = host_force_eci_n / g.inertial.mass_kg;
  c.drag_eci_n.setZero();
  const Scenario& sc = m.scenario;
  if (!sc.sim.drag) return l;
  const double rho = density_kgpm3(sc.sim.atmosphere, r, t);
  // (the samples at the last three step starts, the newest last; a step taken again from the
  // same start replaces its sample)
  if (c.rho_n == 0 || t > c.rho_t_s[2]) {
    for (int k = 0; k < 2; ++k) c.rho_t_s[k] = c.rho_t_s[k + 1], c.rho_kgpm3[k] = c.rho_kgpm3[k + 1];
    c.rho_n = std::min(c.rho_n + 1, 3);
  }
  c.rho_t_s[2] = t;
  c.rho_kgpm3[2] = rho;
  const DragProperties& dp = sc.payloads[static_cast<size_t>(g.members.front() - 1)].drag;
  l.drag_k_m2pkg = 0.5 * dp.cd * dp.area_m2 / g.inertial.mass_kg;
  fit_density(c.rho_t_s, c.rho_kgpm3, c.rho_n, l);
  l.earth_rate_radps = sc.sim.gravity.earth.rotation_rate_radps;
  c.drag_eci_n = g.inertial.mass_kg * (trans_load_accel(l, t, r, v) - l.force_per_kg);
  return l;
}

// translation steps of the clock until its current step covers t1 (ending there at the latest
// when t_stop_s is t1: a host's load)
void translation_steps(const SimModel& m, SimData& d, Group& g, double t1, double t_stop,
                       const Vec3& host_force_eci_n) {
  FreeClock& c = g.clock;
  const GravityField& grav = m.scenario.sim.gravity;
  const bool drag = m.scenario.sim.drag;
  const bool held = !host_force_eci_n.isZero(0.0);
  const double cap = drag ? kTransMaxStepDrag_s : kTransMaxStep_s;
  while (c.tr.t1_s < t1) {
    const TransInterval& e = c.tr;
    const TransLoads l = trans_loads(m, g, e.t1_s, e.r1, e.v1, host_force_eci_n);
    // (the loads changed: the acceleration at the start under the step's own)
    const Vec3 a0 = drag || held || c.tr.t1_s == c.tr.t0_s
                        ? Vec3(gravity_accel(e.r1, grav) + trans_load_accel(l, e.t1_s, e.r1, e.v1))
                        : e.a1;
    TransInterval next;
    if (held) {
      // a host's load: equal steps of at most cap to t1, without error control (a held force
      // is integrated exactly; an absurd one must not shorten the steps to nothing)
      const double n = std::max(1.0, std::ceil((t_stop - e.t1_s) / cap - 1e-9));
      const double t_next = n == 1.0 ? t_stop : e.t1_s + (t_stop - e.t1_s) / n;
      trans_fixed_step(e.t1_s, e.r1, e.v1, a0, t_next, grav, l, next);
    } else {
      c.h_next_s = trans_step(e.t1_s, e.r1, e.v1, a0, std::min(c.h_next_s, cap),
                              std::min(t_stop, e.t1_s + cap), grav, l, next, nullptr);
    }
    d.substeps += 1;
    free_clock_push(c, next);
  }
}

// rotation steps of the clock until its current step covers t1 under a body-axes torque
// (ending there at the latest when t_stop_s is t1: a host's load)
void rotation_steps(const SimModel& m, SimData& d, Group& g, double t1, double t_stop,
                    const Vec3& torque_body) {
  FreeClock& c = g.clock;
  const double t_from = c.rot.t1_s;
  while (c.rot.t1_s < t1) {
    Vec4 q;
    Vec3 w;
    rot_state(c.rot, c.rot.t1_s, q, w);
    // a non-finite or runaway rotation is caught at the clock's nodes (its attitude between
    // them is computed only when asked for)
    check_rotation(body_name(m.scenario, g.members.front()), c.rot.t1_s, q.allFinite(), w);
    RotInterval next;
    rot_series(c.rot.t1_s, q, w, g.inertial, torque_body,
               std::min(kRotMaxStep_s, t_stop - c.rot.t1_s), next);
    // (a host's torque: at most 1000 steps over its step, however absurd the torque)
    if (std::isfinite(t_stop))
      next.t1_s = std::max(next.t1_s, next.t0_s + (t_stop - t_from) / 1000.0);
    if (next.t1_s > t_stop) next.t1_s = t_stop;
    if (next.order < kRotOrder && std::isfinite(t_stop)) next.order = kRotOrder;
    d.substeps += 1;
    free_clock_push(c, next);
  }
}

void advance_own_clock(const SimModel& m, SimData& d, int gi, double t0, double t1) {
  Group& g = d.groups[static_cast<size_t>(gi)];
  FreeClock& c = g.clock;
  // the states back to the start of the step before stay at hand (the fly-by refinement over
  // the last two steps, the swept test over the last)
  const StepRecord& before = d.step_record_before;
  c.keep_from_s = before.start_states.empty() ? t0 : std::min(t0, before.t0_s);
  if (!c.on) {
    // the clock starts where the body is at the step's start
    FreeNode n;
    n.t_s = t0;
    n.pos_eci_m = d.ref.position_at(t0) + g.state.pos_m;
    n.vel_eci_mps = d.ref.velocity_at(t0) + g.state.vel_mps;
    n.quat_body_to_eci = g.state.quat_body_to_eci;
    n.rate_body_radps = g.state.rate_body_radps;
    free_clock_start(c, n, m.scenario.sim.gravity);
  }
  const ExternalLoads& host = d.host_group_loads[static_cast<size_t>(gi)];
  if (!host.force_eci_n.isZero(0.0) || !host.torque_body_nm.isZero(0.0)) {
    // a host's load over this step: the clock restarts at t0 with steps ending at t1
    const FreeNode n = free_clock_state(c, t0);
    free_clock_restart(c, n, m.scenario.sim.gravity);
    translation_steps(m, d, g, t1, t1, host.force_eci_n);
    rotation_steps(m, d, g, t1, t1, n.quat_body_to_eci.conjugate() * host.torque_body_nm);
  }
  const double far = std::numeric_limits<double>::infinity();
  translation_steps(m, d, g, t1, far, Vec3::Zero());
  rotation_steps(m, d, g, t1, far, Vec3::Zero());
  // the translation at t1; the attitude when asked for (group_state)
  const CartesianState ref = d.ref.state();
  Vec3 r, v;
  free_clock_translation(c, t1, r, v);
  g.state.pos_m = r - ref.pos_m;
  g.state.vel_mps = v - ref.vel_mps;
  g.attitude_due_s = t1;
}

}  // namespace

bool on_own_clock(const SimModel& m, const SimData& d, int gi) {
  if (gi == 0 || m.options.brute_force || m.options.free_bodies_on_global_clock) return false;
  const Group& g = d.groups[static_cast<size_t>(gi)];
  return !g.members.empty() && g.ode_body == kNoOde;
}

bool own_clock_state(const SimData& d, int gi, double t, RigidState& out) {
  const FreeClock& c = d.groups[static_cast<size_t>(gi)].clock;
  if (!free_clock_covers(c, t)) return false;
  out = relative_state(free_clock_state(c, t), d.ref.position_at(t), d.ref.velocity_at(t));
  return true;
}

void free_flight(const SimModel& m, SimData& d, double t0, double t1) {
  const double max_rot = m.scenario.sim.step.max_rotation_per_substep_rad;
  for (size_t i = 0; i < d.groups.size(); ++i) {
    Group& g = d.groups[i];
    if (g.members.empty() || g.ode_body != kNoOde) {
      if (g.clock.on) group_state(d, static_cast<int>(i));
      g.clock.on = false;
      continue;
    }
    if (on_own_clock(m, d, static_cast<int>(i))) {
      advance_own_clock(m, d, static_cast<int>(i), t0, t1);
      continue;
    }
    // (a prescribed upper stage is moved by the host, not propagated)
    if (m.options.host_driven && i == 0) continue;
    d.substeps +=
        propagate_free_body(g.state, g.inertial, d.ref, t0, t1, d.step_record.loads[i], max_rot,
                            m.scenario.sim.step.coast_dt_s);
  }
}

}  // namespace mast
