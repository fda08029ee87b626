#include "sim/assemble.hpp"

#include <algorithm>
#include <limits>

#include "core/frames.hpp"
#include "scenario/assembly.hpp"
#include "sim/body_state.hpp"
#include "sim/handover.hpp"
#include "sim/host_driven.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

Quat quat_from_dcm(const Mat3& r) {
  return Quat(r).normalized();
}

}  // namespace

void assemble(const SimModel& m, SimData& d, OdeWorld& w) {
  const Scenario& sc = m.scenario;
  const size_t n_bodies = 1 + sc.payloads.size();
  d.groups.clear();
  d.bodies.assign(n_bodies, BodySlot{});
  d.payloads.clear();
  d.payloads.resize(n_bodies);
  d.actions.clear();
  d.action_seq = 0;
  d.events.clear();
  d.separation_results.clear();
  d.joint_loads.clear();
  d.actuator_forces.clear();
  d.host_loads.assign(n_bodies, ExternalLoads{});
  d.next_output_index = 1;
  d.t_s = 0.0;
  d.steps = d.ode_steps = d.substeps = 0;
  d.rectifications = 0;

  // the upper stage's own mass includes its modules and dispensers
  d.bodies[0].own_mass = upper_stage_mass(sc);
  for (size_t i = 0; i < sc.payloads.size(); ++i) d.bodies[i + 1].own_mass = sc.payloads[i].mass;
  for (BodySlot& slot : d.bodies) set_placement(slot, slot.in_group);

  // the reference point starts on the upper composite's CoG
  const CartesianState& us0 = sc.upper_stage.initial_eci;
  d.ref = ReferenceOrbit(sc.sim.gravity, sc.sim.step.reference_dt_s);
  d.ref.reset(0.0, us0);
  const Mat3 lvlh_to_eci = dcm_lvlh_to_eci(us0.pos_m, us0.vel_mps);
  const Vec3 lvlh_rate = lvlh_rate_eci_radps(us0.pos_m, us0.vel_mps);

  // the upper composite: the upper stage and everything attached to it
  Group composite;
  composite.members.push_back(0);
  const double window = sc.sim.step.pre_separation_window_s;
  for (size_t i = 0; i < sc.payloads.size(); ++i) {
    const PayloadSpec& p = sc.payloads[i];
    if (!p.attachment) continue;
    const int b = static_cast<int>(i) + 1;
    set_placement(d.bodies[b], attached_placement(*p.attachment));
    composite.members.push_back(b);
    d.payloads[b].phase = PayloadPhase::kComposite;
    const double t_sep = p.separation.t_sep_s;
    schedule_action(d, std::max(0.0, t_sep - window), ActionKind::kWindowStart, b);
    schedule_action(d, t_sep, ActionKind::kCommand, b);
    schedule_action(d, t_sep + p.separation.t_act_s, ActionKind::kRelease, b);
  }
  recompute_group_mass(d, composite);
  const Quat q_us = sc.upper_stage.initial_attitude_frame == AttitudeFrame::kLvlh
                        ? quat_from_dcm(lvlh_to_eci) * sc.upper_stage.initial_quat_body_to_frame
                        : sc.upper_stage.initial_quat_body_to_frame;
  composite.state.quat_body_to_eci = q_us.normalized();
  composite.state.rate_body_radps = sc.upper_stage.initial_rate_body_radps;
  d.groups.push_back(composite);

  // payloads free from the start, relative to the composite's CoG in its LVLH frame
  for (size_t i = 0; i < sc.payloads.size(); ++i) {
    const PayloadSpec& p = sc.payloads[i];
    if (!p.free_initial) continue;
    const int b = static_cast<int>(i) + 1;
    const FreeInitialSpec& f = *p.free_initial;
    Group g;
    g.members.push_back(b);
    d.bodies[b].group = static_cast<int>(d.groups.size());
    d.bodies[b].alone = true;
    recompute_group_mass(d, g);
    const Vec3 rel_pos = lvlh_to_eci * f.pos_lvlh_m;
    g.state.pos_m = rel_pos;
    g.state.vel_mps = lvlh_to_eci * f.vel_lvlh_mps + lvlh_rate.cross(rel_pos);
    g.state.quat_body_to_eci = (quat_from_dcm(lvlh_to_eci) * f.quat_body_to_lvlh).normalized();
    g.state.rate_body_radps = f.rate_body_radps;
    d.groups.push_back(g);
  }
  // collision geometry of every body, about its own CoG
  d.stopped = false;
  std::vector<BodyGeometry> geometry(d.bodies.size());
  geometry[0].shapes = upper_stage_shapes(sc);
  for (size_t i = 0; i < sc.payloads.size(); ++i) geometry[i + 1].shapes = sc.payloads[i].shapes;
  for (size_t b = 0; b < geometry.size(); ++b) {
    geometry[b].cog_body_m = d.bodies[b].own_mass.cog_body_m;
    geometry[b].radius_m = enclosing_radius(geometry[b].shapes, geometry[b].cog_body_m);
  }
  d.clearance.reset(std::move(geometry), sc.collision);
  d.clearance.set_broad_phase(!m.options.brute_force);
  // the longest step between two checks (the coast grid; a fine step near a stop is up to 1.5
  // of separation_dt_s): the margin of the pairs' calendar
  // and the gravity gradient's scale, 3 mu / r^3 at the start (it sizes the slacks only)
  const double r0_m = d.ref.state().pos_m.norm();
  const double tidal = sc.sim.gravity.model == GravityModel::kNone || !(r0_m > 0.0)
                           ? 0.0
                           : 3.0 * sc.sim.gravity.earth.mu_m3ps2 / (r0_m * r0_m * r0_m);
  d.clearance.set_schedule(m.options.all_pairs_every_update
                               ? std::numeric_limits<double>::infinity()
                               : std::max(sc.sim.step.coast_dt_s, 1.5 * sc.sim.step.separation_dt_s),
                           tidal);
  d.clearance.set_gravity(
      sc.sim.gravity.model == GravityModel::kNone ? 0.0 : sc.sim.gravity.earth.mu_m3ps2,
      sc.sim.gravity.earth.radius_m);

  // the AOCS timelines
  d.aocs = AocsState{};
  d.aocs.noise = DrawEngine(sc.aocs.noise_seed);
  // (in host-driven mode too: the AOCS commands the prescribed stage, and the host applies
  // its torque and thrust to its own model of the stage)
  if (sc.aocs.enabled) {
    for (size_t i = 0; i < sc.aocs.attitude.size(); ++i)
      schedule_action(d, sc.aocs.attitude[i].t_s, ActionKind::kAttitudeCommand, 0,
                      static_cast<int>(i));
    for (size_t i = 0; i < sc.aocs.orbit.size(); ++i)
      schedule_action(d, sc.aocs.orbit[i].t_s, ActionKind::kBurnStart, 0, static_cast<int>(i));
  }
  // brute force: every attached payload on its fixed joint from t = 0 (no composite)
  if (m.options.brute_force) {
    for (int b = 1; b < static_cast<int>(n_bodies); ++b)
      if (d.payloads[b].phase == PayloadPhase::kComposite) {
        start_window(m, d, w, b);
        d.payloads[b].early = true;
      }
    update_stack_mass(m, d);
  }
  check_state(m, d, 0.0);
  run_due_actions(m, d, w);
  finish_separations(m, d, w);
  // the AOCS's first tick (t = 0)
  if (m.options.brute_force) update_stack_state(d);
  aocs_tick(m, d);
  d.host = HostSegment{};
  d.host_reaction = HostReaction{};
  d.host.s0 = d.host.s1 = body_state_eci(d, 0);
}

}  // namespace mast
