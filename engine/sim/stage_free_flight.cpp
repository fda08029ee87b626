// The free-flight stage: every group outside ODE. The upper composite in a coast is propagated
// with RK4 in the relative frame over the step, under relative gravity and the loads held over
// it. Each free payload is on its own clock (dynamics/free_clock.hpp): its nodes fall on its own
// grid whatever the run's steps are (1 ms in a separation window elsewhere, AOCS ticks,
// outputs, a host's calls), so a crowd of free bodies costs one node step each per node, and
// the state at the step's end comes from the dense output.

#include <cmath>

#include "sim/stages.hpp"

namespace mast {

namespace {

// the node after t on the grid of step h (never a sliver: a node within 1e-9 h is skipped)
double next_node_time(double t, double h) {
  double k = std::floor(t / h) + 1.0;
  if (k * h - t < 1e-9 * h) k += 1.0;
  return k * h;
}

RigidState relative_state(const FreeNode& n, const Vec3& ref_pos, const Vec3& ref_vel) {
  RigidState s;
  s.pos_m = n.pos_eci_m - ref_pos;
  s.vel_mps = n.vel_eci_mps - ref_vel;
  s.quat_body_to_eci = n.quat_body_to_eci;
  s.rate_body_radps = n.rate_body_radps;
  return s;
}

ExternalLoads node_loads(const SimModel& m, Group& g, const FreeNode& n) {
  ExternalLoads l;
  if (m.scenario.sim.drag)
    l.force_eci_n = drag_force_eci_n(m, m.scenario.payloads[g.members.front() - 1].drag,
                                     g.density, n.pos_eci_m, n.vel_eci_mps, n.t_s);
  return l;
}

// one node step of the clock from its latest node to t_next under loads
void clock_step(const SimModel& m, SimData& d, Group& g, double t_next,
                const ExternalLoads& loads) {
  FreeClock& c = g.clock;
  const FreeNode from = c.cur.n1;
  FreeInterval next;
  d.substeps += free_clock_propagate(from, t_next, g.inertial, m.scenario.sim.gravity, loads,
                                     m.scenario.sim.step.max_rotation_per_substep_rad, next);
  c.prev = c.cur;
  c.have_prev = c.cur.n1.t_s > c.cur.n0.t_s;
  c.cur = next;
}

void advance_own_clock(const SimModel& m, SimData& d, int gi, double t0, double t1) {
  Group& g = d.groups[static_cast<size_t>(gi)];
  FreeClock& c = g.clock;
  if (!c.on) {
    // the clock starts where the body is at the step's start: a degenerate interval there
    FreeNode n;
    n.t_s = t0;
    n.pos_eci_m = d.ref.position_at(t0) + g.state.pos_m;
    n.vel_eci_mps = d.ref.velocity_at(t0) + g.state.vel_mps;
    n.quat_body_to_eci = g.state.quat_body_to_eci;
    n.rate_body_radps = g.state.rate_body_radps;
    c = FreeClock{};
    c.on = true;
    free_clock_propagate(n, t0, g.inertial, m.scenario.sim.gravity, node_loads(m, g, n),
                         m.scenario.sim.step.max_rotation_per_substep_rad, c.cur);
  }
  const ExternalLoads& host = d.host_group_loads[static_cast<size_t>(gi)];
  if (!host.force_eci_n.isZero(0.0) || !host.torque_body_nm.isZero(0.0)) {
    // a host's load over this step: the clock restarts at t0 with one node step over the step
    FreeNode n = free_clock_state(c, t0);
    c.cur.n1 = n;
    c.cur.n0 = n;
    ExternalLoads l = node_loads(m, g, n);
    l.force_eci_n += host.force_eci_n;
    l.torque_body_nm += n.quat_body_to_eci.conjugate() * host.torque_body_nm;
    clock_step(m, d, g, t1, l);
    c.have_prev = false;
  }
  const double coarse = m.scenario.sim.step.coast_dt_s;
  while (c.cur.n1.t_s < t1) {
    const FreeNode& n = c.cur.n1;
    const double h = free_node_step_s(coarse, n.rate_body_radps.norm());
    clock_step(m, d, g, next_node_time(n.t_s, h), node_loads(m, g, n));
  }
  const CartesianState ref = d.ref.state();
  g.state = relative_state(free_clock_state(c, t1), ref.pos_m, ref.vel_mps);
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
        propagate_free_body(g.state, g.inertial, d.ref, t0, t1, d.step_record.loads[i], max_rot);
  }
}

}  // namespace mast
