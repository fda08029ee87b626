#include "sim/handover.hpp"

#include <algorithm>
#include <iterator>
#include <string>

#include "scenario/assembly.hpp"
#include "sim/body_state.hpp"

namespace mast {

namespace {

// orthonormal attachment frame in the upper-stage frame: z = normal
Mat3 attachment_frame(const Vec3& normal) {
  const Vec3 z = normal.normalized();
  Vec3 x = Vec3::UnitX() - Vec3::UnitX().dot(z) * z;
  if (x.norm() < 1e-6) x = Vec3::UnitY() - Vec3::UnitY().dot(z) * z;
  x.normalize();
  Mat3 f;
  f.col(0) = x;
  f.col(1) = z.cross(x);
  f.col(2) = z;
  return f;
}

void rebuild_joints(const SimModel& m, SimData& d, OdeWorld& w) {
  const OdeBody us = d.groups[0].ode_body;
  for (int b = 1; b < static_cast<int>(d.bodies.size()); ++b) {
    PayloadRuntime& pr = d.payloads[b];
    const OdeBody pb = d.groups[d.bodies[b].group].ode_body;
    if (pr.fixed != kNoOde) pr.fixed = w.add_fixed_joint(us, pb);
    if (pr.slider != kNoOde) {
      const Vec3 axis =
          d.groups[0].state.quat_body_to_eci * m.scenario.payloads[b - 1].rail->axis_us;
      pr.slider = w.add_slider_joint(us, pb, axis);
    }
  }
}

void update_ode_body(const SimModel& m, SimData& d, OdeWorld& w, int gi) {
  // the composite's mass and CoG changed: move the ODE body to the new CoG and re-seat the
  // joints on it (ODE keeps joint anchors relative to the body origin, which is its CoG)
  for (int b = 1; b < static_cast<int>(d.bodies.size()); ++b) {
    const PayloadRuntime& pr = d.payloads[b];
    if (pr.fixed != kNoOde) w.remove_joint(pr.fixed);
    if (pr.slider != kNoOde) w.remove_joint(pr.slider);
  }
  Group& g = d.groups[gi];
  w.remove_body(g.ode_body);
  g.ode_body = kNoOde;
  ensure_in_ode(m, d, w, gi);
  rebuild_joints(m, d, w);
}

int split_from_group(const SimModel& m, SimData& d, OdeWorld& w, int b) {
  // the body leaves its group with the group's rigid motion at its CoG; the group's CoG moves
  // so that linear and angular momentum are unchanged
  const RigidState body_state = body_state_relative(d, b);
  const int gi = d.bodies[b].group;
  Group& from = d.groups[gi];
  const Vec3 old_cog = from.mass.cog_body_m;
  from.members.erase(std::find(from.members.begin(), from.members.end(), b));
  recompute_group_mass(d, from);
  const Vec3 arm = from.state.quat_body_to_eci * (from.mass.cog_body_m - old_cog);
  from.state.pos_m += arm;
  from.state.vel_mps += (from.state.quat_body_to_eci * from.state.rate_body_radps).cross(arm);
  if (from.ode_body != kNoOde) update_ode_body(m, d, w, gi);

  Group g;
  g.members.push_back(b);
  d.bodies[b].group = static_cast<int>(d.groups.size());
  set_placement(d.bodies[b], Placement{});
  d.bodies[b].alone = true;
  recompute_group_mass(d, g);
  // the group frame is the body frame; the group CoG is the body CoG
  g.state = body_state;
  d.groups.push_back(std::move(g));
  return d.bodies[b].group;
}

}  // namespace

void ensure_in_ode(const SimModel& m, SimData& d, OdeWorld& w, int gi) {
  Group& g = d.groups[gi];
  if (g.ode_body != kNoOde) return;
  g.ode_body = w.add_body(g.state, g.inertial);
  // a prescribed upper stage is kinematic in ODE: joints and forces do not move it
  if (m.options.host_driven && gi == 0) w.set_kinematic(g.ode_body);
}

bool rigid_windows(const SimModel& m) {
  return !m.options.ode_windows && !m.scenario.sim.step.ode_windows && !m.options.brute_force &&
         !m.options.host_driven;
}

namespace {

// the payload leaves the composite for its own ODE body (the upper stage enters ODE too)
int split_into_ode(const SimModel& m, SimData& d, OdeWorld& w, int b) {
  const bool us_was_in_ode = d.groups[0].ode_body != kNoOde;
  const int gi = split_from_group(m, d, w, b);
  if (!us_was_in_ode) ensure_in_ode(m, d, w, 0);
  ensure_in_ode(m, d, w, gi);
  return gi;
}

}  // namespace

void start_window(const SimModel& m, SimData& d, OdeWorld& w, int b) {
  PayloadRuntime& pr = d.payloads[b];
  pr.phase = PayloadPhase::kJointed;
  pr.t_window_s = d.t_s;
  pr.result.body = b;
  // a rigid window: the payload stays in the composite until its release
  if (rigid_windows(m)) return;
  // an ODE window: its own ODE body on a fixed joint
  const int gi = split_into_ode(m, d, w, b);
  pr.fixed = w.add_fixed_joint(d.groups[0].ode_body, d.groups[gi].ode_body);
}

void release(const SimModel& m, SimData& d, OdeWorld& w, int b) {
  const PayloadSpec& spec = m.scenario.payloads[b - 1];
  PayloadRuntime& pr = d.payloads[b];
  // out of a rigid window: the payload leaves the composite now, with its rigid motion
  if (d.bodies[b].group == 0) split_into_ode(m, d, w, b);
  Group& us = d.groups[0];
  Group& pg = d.groups[d.bodies[b].group];
  pr.result.t_command_s = spec.separation.t_sep_s;
  pr.result.t_release_s = d.t_s;
  pr.result.attachment_drift_m = (world_point(pg, spec.attachment->interface_payload_m) -
                                  world_point(us, spec.attachment->point_us_m))
                                     .norm();
  if (pr.fixed != kNoOde) w.remove_joint(pr.fixed);
  pr.fixed = kNoOde;
  pr.phase = PayloadPhase::kReleased;
  add_event(d, EventKind::kJointDestroyed, b, EventVariant::kNone, -1,
            {pr.result.attachment_drift_m});
  if (spec.rail) {
    const Vec3 axis = us.state.quat_body_to_eci * spec.rail->axis_us;
    pr.slider = w.add_slider_joint(us.ode_body, pg.ode_body, axis);
  }
  const auto& specs = spec.separation.actuators;
  pr.actuators.assign(specs.size(), ActuatorRuntime{});
  for (size_t k = 0; k < specs.size(); ++k) {
    ActuatorRuntime& ar = pr.actuators[k];
    ar.active = true;
    ar.t_start_s = d.t_s;
    ar.anchor_us_m = specs[k].pos_us_m;
    // the same physical point, fixed in the payload
    const Vec3 p = world_point(us, specs[k].pos_us_m);
    ar.anchor_pl_m =
        pg.mass.cog_body_m + pg.state.quat_body_to_eci.conjugate() * (p - pg.state.pos_m);
    if (specs[k].model == ActuatorModel::kCosine)
      add_event(d, EventKind::kActuatorStart, b, EventVariant::kCosine, static_cast<int>(k),
                {specs[k].f_max_n, specs[k].t_impulse_s});
    else
      add_event(d, EventKind::kActuatorStart, b, EventVariant::kStroke, static_cast<int>(k),
                {specs[k].f_k_n, specs[k].stroke_m});
    if (specs[k].model == ActuatorModel::kCosine)
      schedule_action(d, d.t_s + specs[k].t_impulse_s, ActionKind::kActuatorEnd, b,
                      static_cast<int>(k));
  }
}

void to_free_flight(const SimModel& m, SimData& d, OdeWorld& w, int b) {
  PayloadRuntime& pr = d.payloads[b];
  Group& pg = d.groups[d.bodies[b].group];
  pg.state = w.read_body(pg.ode_body);
  w.remove_body(pg.ode_body);
  pg.ode_body = kNoOde;
  pr.phase = PayloadPhase::kFree;

  // the separation's outcome
  const PayloadSpec& spec = m.scenario.payloads[b - 1];
  const RigidState us = body_state_relative(d, 0), pl = body_state_relative(d, b);
  SeparationResult& r = pr.result;
  r.t_free_s = d.t_s;
  r.rel_vel_eci_mps = pl.vel_mps - us.vel_mps;
  const Mat3 att_eci =
      us.quat_body_to_eci.toRotationMatrix() * attachment_frame(spec.attachment->normal_us);
  r.rel_vel_attachment_mps = att_eci.transpose() * r.rel_vel_eci_mps;
  r.rate_body_radps = pl.rate_body_radps;
  r.rate_rel_body_radps = pl.rate_body_radps - pl.quat_body_to_eci.conjugate() *
                                                   (us.quat_body_to_eci * us.rate_body_radps);
  d.separation_results.push_back(r);
  add_event(d, EventKind::kFreeFlight, b, EventVariant::kNone, -1,
            {r.rel_vel_eci_mps.norm(), r.rate_body_radps.norm() * kRadToDeg});
}

void update_stack_mass(const SimModel& m, SimData& d) {
  std::vector<MassProperties> parts{d.bodies[0].own_mass};
  for (int b = 1; b < static_cast<int>(d.bodies.size()); ++b) {
    if (!d.payloads[b].early) continue;
    parts.push_back(transform_mass_properties(
        d.bodies[b].own_mass, attached_placement(*m.scenario.payloads[b - 1].attachment)));
  }
  d.stack.mass = combine_mass_properties(parts);
  d.stack.inertial = make_inertial_params(d.stack.mass);
}

void update_stack_state(SimData& d) {
  // the stack moves with the upper stage (its frame is the upper stage's)
  const Group& us = d.groups[0];
  d.stack.state = us.state;
  d.stack.state.pos_m = world_point(us, d.stack.mass.cog_body_m);
  d.stack.state.vel_mps = world_point_velocity(us, d.stack.mass.cog_body_m);
}

}  // namespace mast
