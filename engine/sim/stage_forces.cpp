// The forces stage: drag and the host's loads held over the step, and every held load (with
// relative gravity) applied to the bodies hosted in ODE.

#include <algorithm>
#include <utility>

#include "core/frames.hpp"
#include "environment/atmosphere.hpp"
#include "environment/gravity.hpp"
#include "sim/body_state.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

void add_force_at(OdeWorld& w, Group& g, const Vec3& f, const Vec3& p) {
  w.add_force_at(g.ode_body, f, p);
  g.ode_torque_eci += (p - g.state.pos_m).cross(f);
}

double sampled_density(const SimModel& m, DensitySamples& s, const Vec3& r, double t) {
  if (s.n == 0 || t >= s.t1_s + kDensitySample_s || t < s.t1_s) {
    const double rho = density_kgpm3(m.scenario.sim.atmosphere, r, t);
    if (s.n > 0 && t > s.t1_s) {
      s.t0_s = s.t1_s;
      s.rho0_kgpm3 = s.rho1_kgpm3;
      s.n = 2;
    } else {
      s.n = 1;
    }
    s.t1_s = t;
    s.rho1_kgpm3 = rho;
    return rho;
  }
  if (s.n == 1) return s.rho1_kgpm3;
  const double slope = (s.rho1_kgpm3 - s.rho0_kgpm3) / (s.t1_s - s.t0_s);
  return std::max(0.0, s.rho1_kgpm3 + slope * (t - s.t1_s));
}

}  // namespace

Vec3 drag_force_eci_n(const SimModel& m, const DragProperties& dp, DensitySamples& samples,
                      const Vec3& r, const Vec3& v, double t_s) {
  // F = -1/2 rho c_D S |v_rel| v_rel
  const Scenario& sc = m.scenario;
  const Vec3 v_rel = vel_wrt_atmosphere_eci_mps(r, v, sc.sim.gravity.earth.rotation_rate_radps);
  const double rho = sampled_density(m, samples, r, t_s);
  return -0.5 * rho * dp.cd * dp.area_m2 * v_rel.norm() * v_rel;
}

void drag_loads(const SimModel& m, SimData& d, double t_s) {
  // at the step start, held over the step; an attached payload's drag is the upper
  // composite's (its c_D S is the upper stage's)
  const Scenario& sc = m.scenario;
  if (!sc.sim.drag) return;
  const CartesianState ref = d.ref.state();
  const bool brute = m.options.brute_force;
  for (Group& g : d.groups) {
    if (g.members.empty()) continue;
    const int lead = g.members.front();
    // brute force: a payload in the stack has no drag of its own, the stack has the
    // composite's (at its CoG)
    if (brute && lead != 0 && d.payloads[lead].early) {
      g.drag_eci_n.setZero();
      continue;
    }
    // a free body on its own clock: the drag of its node step (free_flight)
    if (g.clock.on) {
      g.drag_eci_n = g.clock.drag_eci_n;
      continue;
    }
    const RigidState& gs = brute && lead == 0 ? d.stack.state : g.state;
    const DragProperties& dp = lead == 0 ? sc.upper_stage.drag : sc.payloads[lead - 1].drag;
    g.drag_eci_n =
        drag_force_eci_n(m, dp, g.density, ref.pos_m + gs.pos_m, ref.vel_mps + gs.vel_mps, t_s);
  }
}

void record_step_start(const SimModel& m, SimData& d, const OdeWorld& w, double t0) {
  (void)m;
  std::swap(d.step_record_before, d.step_record);
  StepRecord& rec = d.step_record;
  rec.t0_s = t0;
  rec.had_ode = w.body_count() > 0;
  rec.frame = d.rectifications;
  rec.start_states.resize(d.groups.size());
  rec.loads.resize(d.groups.size());
  for (size_t i = 0; i < d.groups.size(); ++i) {
    rec.start_states[i] = d.groups[i].state;
    rec.loads[i] = {d.groups[i].drag_eci_n, Vec3::Zero()};
  }
  rec.body_group.resize(d.bodies.size());
  for (size_t b = 0; b < d.bodies.size(); ++b) rec.body_group[b] = d.bodies[b].group;
  rec.loads[0].force_eci_n += d.aocs.thrust_eci_n;
  rec.loads[0].torque_body_nm = d.aocs.torque_body_nm;
  // host loads to their groups: force at the group's CoG and torque about it (ECI)
  d.host_group_loads.assign(d.groups.size(), ExternalLoads{});
  rec.body_host_loads.clear();
  for (int b = 0; b < static_cast<int>(d.bodies.size()); ++b) {
    const ExternalLoads& h = d.host_loads[b];
    if (h.force_eci_n.isZero(0.0) && h.torque_body_nm.isZero(0.0)) continue;
    if (rec.body_host_loads.empty()) rec.body_host_loads.assign(d.bodies.size(), ExternalLoads{});
    const int gi = d.bodies[b].group;
    const RigidState s = body_state_relative(d, b);
    rec.body_host_loads[b] = {h.force_eci_n, s.quat_body_to_eci * h.torque_body_nm};
    ExternalLoads& gl = d.host_group_loads[gi];
    gl.force_eci_n += h.force_eci_n;
    gl.torque_body_nm += s.quat_body_to_eci * h.torque_body_nm +
                         (s.pos_m - d.groups[gi].state.pos_m).cross(h.force_eci_n);
  }
  // (no host load: every entry is zero already)
  if (rec.body_host_loads.empty()) return;
  for (size_t i = 0; i < d.groups.size(); ++i) {
    const ExternalLoads& gl = d.host_group_loads[i];
    rec.loads[i].force_eci_n += gl.force_eci_n;
    if (!gl.torque_body_nm.isZero(0.0))
      rec.loads[i].torque_body_nm +=
          group_state(d, static_cast<int>(i)).quat_body_to_eci.conjugate() * gl.torque_body_nm;
  }
  d.host_loads.assign(d.host_loads.size(), ExternalLoads{});
}

void loads_to_ode(const SimModel& m, SimData& d, OdeWorld& w, double t0) {
  const GravityField& grav = m.scenario.sim.gravity;
  const Vec3 ref_pos = d.ref.position_at(t0);
  // relative gravity at the start of the step (it is ~n^2 x: tiny over a short window)
  const bool brute = m.options.brute_force;
  const Vec3 g_ref = gravity_accel(ref_pos, grav);
  // g(r_ref + x) - g(r_ref), with g(r_ref) evaluated once for all bodies
  auto relative_g = [&](const Vec3& x) {
    return x.isZero(0.0) ? Vec3::Zero() : Vec3(gravity_accel(ref_pos + x, grav) - g_ref);
  };
  // brute force: the stack's bodies all fall with the stack's CoG, as the composite does
  const Vec3 g_stack = brute ? relative_g(d.stack.state.pos_m) : Vec3::Zero();
  for (Group& g : d.groups) {
    if (g.ode_body == kNoOde) continue;
    const int lead = g.members.front();
    const bool in_stack = brute && (lead == 0 || d.payloads[lead].early);
    const Vec3 g_rel = in_stack ? g_stack : relative_g(g.state.pos_m);
    const Vec3 f = g.mass.mass_kg * g_rel + (brute && lead == 0 ? Vec3::Zero() : g.drag_eci_n);
    w.add_force(g.ode_body, f);
  }
  // the AOCS's loads on the upper stage
  Group& us = d.groups[0];
  if (us.ode_body == kNoOde) return;
  const Vec3 tq = us.state.quat_body_to_eci * d.aocs.torque_body_nm;
  w.add_torque(us.ode_body, tq);
  us.ode_torque_eci += tq;
  if (brute) {
    // the composite's loads act at its CoG
    add_force_at(w, us, d.aocs.thrust_eci_n + us.drag_eci_n, d.stack.state.pos_m);
  } else {
    w.add_force(us.ode_body, d.aocs.thrust_eci_n);
  }
}

void host_loads_to_ode(SimData& d, OdeWorld& w) {
  for (size_t i = 0; i < d.groups.size(); ++i) {
    Group& g = d.groups[i];
    const ExternalLoads& h = d.host_group_loads[i];
    if (g.ode_body == kNoOde) continue;
    w.add_force(g.ode_body, h.force_eci_n);
    w.add_torque(g.ode_body, h.torque_body_nm);
    g.ode_torque_eci += h.torque_body_nm;
  }
}

}  // namespace mast
