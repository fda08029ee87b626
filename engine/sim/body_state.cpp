#include "sim/body_state.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace mast {

const char* payload_phase_name(PayloadPhase p) {
  switch (p) {
    case PayloadPhase::kComposite:
      return "composite";
    case PayloadPhase::kJointed:
      return "jointed";
    case PayloadPhase::kReleased:
      return "released";
    case PayloadPhase::kFree:
      return "free";
  }
  return "unknown";
}

const std::string& body_name(const Scenario& sc, int i) {
  return i == 0 ? sc.upper_stage.name : sc.payloads[static_cast<size_t>(i - 1)].name;
}

int body_index(const Scenario& sc, const std::string& name) {
  const int n = 1 + static_cast<int>(sc.payloads.size());
  for (int i = 0; i < n; ++i)
    if (body_name(sc, i) == name) return i;
  return -1;
}

void recompute_group_mass(const SimData& d, Group& g) {
  std::vector<MassProperties> parts;
  parts.reserve(g.members.size());
  for (int b : g.members)
    parts.push_back(transform_mass_properties(d.bodies[b].own_mass, d.bodies[b].in_group));
  g.mass = combine_mass_properties(parts);
  g.inertial = make_inertial_params(g.mass);
}

Vec3 world_point(const Group& g, const Vec3& p) {
  return g.state.pos_m + g.state.quat_body_to_eci * (p - g.mass.cog_body_m);
}

Vec3 world_point_velocity(const Group& g, const Vec3& p) {
  const Vec3 arm = g.state.quat_body_to_eci * (p - g.mass.cog_body_m);
  return g.state.vel_mps + (g.state.quat_body_to_eci * g.state.rate_body_radps).cross(arm);
}

namespace {

// a body riding in a group whose state is gs (angular velocity w_eci, ECI axes): its CoG's
// position and velocity
void riding_cog(const SimData& d, const BodySlot& slot, const RigidState& gs, const Vec3& w_eci,
                Vec3& pos_m, Vec3& vel_mps) {
  const Group& g = d.groups[slot.group];
  const Vec3 arm = gs.quat_body_to_eci * (slot.cog_in_group_m - g.mass.cog_body_m);
  pos_m = gs.pos_m + arm;
  vel_mps = gs.vel_mps + w_eci.cross(arm);
}

void riding_cog(const SimData& d, const BodySlot& slot, const RigidState& gs, Vec3& pos_m,
                Vec3& vel_mps) {
  riding_cog(d, slot, gs, gs.quat_body_to_eci * gs.rate_body_radps, pos_m, vel_mps);
}

// ... and its attitude, its frame turned by in_group from the group's
void riding_attitude(const Quat& in_group, const RigidState& gs, Quat& q, Vec3& rate_body_radps) {
  q = gs.quat_body_to_eci * in_group;
  rate_body_radps = in_group.conjugate() * gs.rate_body_radps;
}

}  // namespace

RigidState body_state_from(const SimData& d, int b, const RigidState& gs) {
  const BodySlot& slot = d.bodies[b];
  // a free body: its frame and CoG are its group's (the general case below gives the same to
  // the last bit or so: its CoG offset in the group is (m c) / m - c)
  if (slot.alone) return gs;
  RigidState s;
  riding_cog(d, slot, gs, s.pos_m, s.vel_mps);
  riding_attitude(slot.in_group.quat_child_to_parent, gs, s.quat_body_to_eci, s.rate_body_radps);
  return s;
}

const RigidState& group_state(const SimData& d, int gi) {
  const Group& g = d.groups[static_cast<size_t>(gi)];
  if (!std::isnan(g.attitude_due_s)) {
    free_clock_attitude(g.clock, g.attitude_due_s, g.state.quat_body_to_eci,
                        g.state.rate_body_radps);
    g.attitude_due_s = std::numeric_limits<double>::quiet_NaN();
  }
  return g.state;
}

void complete_group_states(const SimData& d) {
  for (size_t i = 0; i < d.groups.size(); ++i) group_state(d, static_cast<int>(i));
}

void set_placement(BodySlot& slot, const Placement& p) {
  slot.in_group = p;
  slot.cog_in_group_m = p.pos_m + p.quat_child_to_parent * slot.own_mass.cog_body_m;
}

namespace {

// (into k: the fields of the attitude, unread while k.attitude is false, are left as they are)
void translation_kinematics(const SimData& d, int b, const Vec3* group_rate_eci,
                            BodyKinematics& k) {
  const BodySlot& slot = d.bodies[b];
  const Group& g = d.groups[static_cast<size_t>(slot.group)];
  if (slot.alone && std::isnan(g.attitude_due_s)) {
    k = body_kinematics(d, b, g.state);
    return;
  }
  k.attitude = false;
  k.drift_free = false;
  k.free = b != 0 && d.payloads[b].phase == PayloadPhase::kFree;
  k.t_free_s = b == 0 ? 0.0 : d.payloads[b].result.t_free_s;
  if (!slot.alone) {
    // a body riding in a group (a payload on the upper composite): its CoG's motion with the
    // group's, as body_state_from has it; its attitude from the group's when asked for
    const RigidState& gs = group_state(d, slot.group);
    if (group_rate_eci != nullptr)
      riding_cog(d, slot, gs, *group_rate_eci, k.cog_m, k.vel_mps);
    else
      riding_cog(d, slot, gs, k.cog_m, k.vel_mps);
    k.group = slot.group;
    k.in_group_quat = slot.in_group.quat_child_to_parent;
    return;
  }
  // a free body alone in its group: its CoG is the group's, its attitude from its clock
  k.group = -1;
  k.cog_m = g.state.pos_m;
  k.vel_mps = g.state.vel_mps;
}

}  // namespace

void body_translation_kinematics(const SimData& d, int b, const Vec3& group_rate_eci,
                                 BodyKinematics& k) {
  translation_kinematics(d, b, &group_rate_eci, k);
}

void body_translation_kinematics(const SimData& d, int b, BodyKinematics& k) {
  translation_kinematics(d, b, nullptr, k);
}

void complete_kinematics(const SimData& d, int b, double t, BodyKinematics& k) {
  Vec3 rate_body;
  if (k.group >= 0) {
    // a riding body: its group's attitude at t, now or at the step's start (the update before;
    // the upper composite's frame is the upper stage's whatever rides in it, so a payload
    // commanded off it since still finds the attitude it rode with)
    const StepRecord& rec = d.step_record;
    const size_t gi = static_cast<size_t>(k.group);
    const bool recorded = t == rec.t0_s && gi < rec.start_states.size() &&
                          (k.group == 0 || (static_cast<size_t>(b) < rec.body_group.size() &&
                                            rec.body_group[b] == k.group));
    // (no other time is asked for: the updates are one per step; were one asked, the group's
    // attitude now is the nearest the run has)
    const RigidState* gs =
        t != d.t_s && recorded ? &rec.start_states[gi] : &group_state(d, k.group);
    riding_attitude(k.in_group_quat, *gs, k.quat, rate_body);
  } else {
    const Group& g = d.groups[static_cast<size_t>(d.bodies[b].group)];
    free_clock_attitude(g.clock, t, k.quat, rate_body);
  }
  k.origin_m = k.cog_m - k.quat * d.bodies[b].own_mass.cog_body_m;
  k.rate_eci_radps = k.quat * rate_body;
  k.attitude = true;
}

RigidState body_state_relative(const SimData& d, int b) {
  return body_state_from(d, b, group_state(d, d.bodies[b].group));
}

BodyStateEci body_state_eci(const SimData& d, int b) {
  const RigidState r = body_state_relative(d, b);
  const CartesianState ref = d.ref.state();
  return {ref.pos_m + r.pos_m, ref.vel_mps + r.vel_mps, r.quat_body_to_eci, r.rate_body_radps};
}

Vec3 body_point_eci(const SimData& d, int b, const Vec3& p) {
  const BodySlot& slot = d.bodies[b];
  group_state(d, slot.group);
  const Group& g = d.groups[slot.group];
  const Vec3 in_group = slot.in_group.pos_m + slot.in_group.quat_child_to_parent * p;
  return d.ref.state().pos_m + world_point(g, in_group);
}

BodyKinematics body_kinematics(const SimData& d, int b, const RigidState& gs) {
  const RigidState s = body_state_from(d, b, gs);
  BodyKinematics k;
  k.cog_m = s.pos_m;
  k.vel_mps = s.vel_mps;
  k.quat = s.quat_body_to_eci;
  k.origin_m = s.pos_m - s.quat_body_to_eci * d.bodies[b].own_mass.cog_body_m;
  k.rate_eci_radps = s.quat_body_to_eci * s.rate_body_radps;
  k.free = b != 0 && d.payloads[b].phase == PayloadPhase::kFree;
  k.t_free_s = b == 0 ? 0.0 : d.payloads[b].result.t_free_s;
  return k;
}

PayloadPhase payload_phase(const SimData& d, int b) {
  return b == 0 ? PayloadPhase::kFree : d.payloads[b].phase;
}

Momentum total_momentum(const SimData& d) {
  complete_group_states(d);
  Momentum m;
  for (const Group& g : d.groups) {
    if (g.members.empty()) continue;
    const Vec3 p = g.mass.mass_kg * g.state.vel_mps;
    m.linear_kgmps += p;
    m.angular_kgm2ps +=
        g.state.pos_m.cross(p) + spin_angular_momentum_eci(g.state, g.inertial.inertia_kgm2);
  }
  return m;
}

const RigidState& control_state(const SimModel& m, const SimData& d) {
  return m.options.brute_force ? d.stack.state : d.groups[0].state;
}

const InertialParams& control_inertial(const SimModel& m, const SimData& d) {
  return m.options.brute_force ? d.stack.inertial : d.groups[0].inertial;
}

void schedule_action(SimData& d, double t_s, ActionKind kind, int body, int index) {
  d.actions.insert({t_s, d.action_seq++, kind, body, index});
}

void add_event(SimData& d, EventKind kind, int b, EventVariant variant, int index,
               std::initializer_list<double> values) {
  Event e;
  e.t_s = d.t_s;
  e.kind = kind;
  e.variant = variant;
  e.body = b;
  e.other = 0;
  e.index = index;
  int k = 0;
  for (double v : values) e.value[k++] = v;
  d.events.push_back(e);
}

std::string event_number(double v, int precision) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

}  // namespace mast
