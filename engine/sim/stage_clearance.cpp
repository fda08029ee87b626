// The clearance stage: the monitored pairs are checked at the step's end; a pair that flew by
// is refined by re-simulating the step's free flight from the step record with a fine step.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "sim/body_state.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

// the pair's sample at these kinematics (the flags are the monitor's)
void fill_sample(PairSample* s, double t, double dist, const BodyKinematics& ka,
                 const BodyKinematics& kb) {
  if (s == nullptr) return;
  const Vec3 dr = kb.cog_m - ka.cog_m, dv = kb.vel_mps - ka.vel_mps;
  s->t_s = t;
  s->surface_m = dist;
  s->exact = true;
  s->cog_m = dr.norm();
  s->rel_speed_mps = dv.norm();
  s->range_rate_mps = s->cog_m > 0.0 ? dr.dot(dv) / s->cog_m : 0.0;
}

// re-simulates one recorded step for bodies a and b from its start to t_end_s with a fine step
// (both outside ODE then, in the same groups as now); lowers best and sets t_min (and *at) on a
// smaller surface distance. False when the step cannot be re-simulated.
bool refine_step(const SimModel& m, const SimData& d, const StepRecord& rec, double t_end, int a,
                 int b, double& best, double& t_min, PairSample* at) {
  const int ga = d.bodies[a].group, gb = d.bodies[b].group;
  const double t0 = rec.t0_s, span = t_end - t0;
  if (!(span > 0.0)) return false;
  // the frame re-centred since the record: its states and the reference point's nodes then are
  // gone (the reference point keeps the nodes of the last two steps within one frame)
  if (rec.frame != d.rectifications) return false;
  // a free body on its own clock is where its dense output says (whatever else was in ODE);
  // another group is re-simulated from the step record
  const auto clocked = [&](int gi) {
    return on_own_clock(m, d, gi) && free_clock_covers(d.groups[gi].clock, t0);
  };
  const bool ca = clocked(ga), cb = clocked(gb);
  const auto replayable = [&](int gi) {
    // (a prescribed upper stage is not re-propagated: the step's end value stands)
    if (rec.had_ode || (m.options.host_driven && gi == 0) ||
        gi >= static_cast<int>(rec.start_states.size()) ||
        rec.body_group.size() != d.bodies.size())
      return false;
    // the group holds the same bodies as then (a hand-over since changes a group's mass
    // properties, hence where its bodies are)
    for (size_t body = 0; body < d.bodies.size(); ++body) {
      const int then = rec.body_group[body], now = d.bodies[body].group;
      if ((then == gi || now == gi) && then != now) return false;
    }
    return true;
  };
  if ((!ca && !replayable(ga)) || (!cb && !replayable(gb))) return false;
  const int n = std::max(1, static_cast<int>(std::ceil(span / m.scenario.collision.refine_dt_s)));
  const double h = span / n;
  const double max_rot = m.scenario.sim.step.max_rotation_per_substep_rad;
  RigidState sa = ca ? RigidState{} : rec.start_states[static_cast<size_t>(ga)];
  RigidState sb = cb ? RigidState{} : rec.start_states[static_cast<size_t>(gb)];
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + i * h;
    if (ca)
      own_clock_state(d, ga, t, sa);
    else if (i > 0)
      propagate_free_body(sa, d.groups[ga].inertial, d.ref, t - h, t, rec.loads[ga], max_rot);
    if (gb == ga)
      sb = sa;
    else if (cb)
      own_clock_state(d, gb, t, sb);
    else if (i > 0)
      propagate_free_body(sb, d.groups[gb].inertial, d.ref, t - h, t, rec.loads[gb], max_rot);
    const BodyKinematics ka = body_kinematics(d, a, sa), kb = body_kinematics(d, b, sb);
    const double dist = d.clearance.surface_distance(a, b, ka, kb);
    if (dist < best) best = dist, t_min = t, fill_sample(at, t, dist, ka, kb);
  }
  return true;
}

double refine_flyby(const SimModel& m, const SimData& d, int a, int b, double t_from, double& t_min,
                    PairSample* at) {
  // the distance now, then the last step re-simulated, and the step before it when the search
  // starts there
  t_min = d.t_s;
  const auto current = [&](int body) {
    return body_kinematics(d, body, group_state(d, d.bodies[body].group));
  };
  double best = d.clearance.surface_distance(a, b, current(a), current(b));
  fill_sample(at, t_min, best, current(a), current(b));
  const StepRecord& rec = d.step_record;
  const StepRecord& before = d.step_record_before;
  refine_step(m, d, rec, d.t_s, a, b, best, t_min, at);
  if (t_from < rec.t0_s && before.t0_s == t_from && !before.start_states.empty())
    refine_step(m, d, before, rec.t0_s, a, b, best, t_min, at);
  return best;
}

// the bodies' kinematics for the monitor's update (refilled before each call: the monitor keeps
// the bodies it is given for the swept test of its next call, giving back those of its last)
void fill_bodies(const SimModel& m, const SimData& d, std::vector<BodyKinematics>& k) {
  const int n = static_cast<int>(d.bodies.size());
  k.resize(d.bodies.size());
  // (a free body on its own clock without its attitude: filled in from its clock by the checks
  // that need it, at this update or, for the swept test, at the one before)
  // (a free body moved by gravity alone: on its own clock, no drag, no host load this step)
  const bool gravity_only = !m.scenario.sim.drag && !m.options.host_driven;
  // (the angular velocity of the group the riding bodies ride in, once per group in a row)
  int rate_group = -1;
  Vec3 group_rate = Vec3::Zero();
  for (int b = 0; b < n; ++b) {
    const BodySlot& slot = d.bodies[static_cast<size_t>(b)];
    if (slot.alone) {
      body_translation_kinematics(d, b, k[b]);
    } else {
      if (slot.group != rate_group) {
        const RigidState& gs = group_state(d, slot.group);
        group_rate = gs.quat_body_to_eci * gs.rate_body_radps;
        rate_group = slot.group;
      }
      body_translation_kinematics(d, b, group_rate, k[b]);
    }
    if (!gravity_only || !(k[b].free || b == 0)) continue;
    const size_t gi = static_cast<size_t>(d.bodies[b].group);
    const bool host = gi < d.host_group_loads.size() &&
                      (!d.host_group_loads[gi].force_eci_n.isZero(0.0) ||
                       !d.host_group_loads[gi].torque_body_nm.isZero(0.0));
    if (host) continue;
    if (b == 0) {
      // the upper stage alone in its composite, outside ODE, without an AOCS (no thrust): its
      // CoG too is moved by gravity alone (RK4 over the run's steps)
      const Group& g = d.groups[gi];
      k[b].drift_free = !m.scenario.aocs.enabled && !m.options.brute_force &&
                        g.members.size() == 1 && g.ode_body == kNoOde;
      continue;
    }
    k[b].drift_free = on_own_clock(m, d, static_cast<int>(gi)) && d.groups[gi].clock.on;
  }
}

}  // namespace

void update_clearance(const SimModel& m, SimData& d) {
  // no pair is monitored before a payload is free: nothing to do (the coast before the first
  // separation stays cheap however many payloads ride on the stage)
  const int n = static_cast<int>(d.bodies.size());
  bool any_free = false;
  for (int b = 1; b < n && !any_free; ++b) any_free = d.payloads[b].phase == PayloadPhase::kFree;
  if (!any_free) return;
  d.clearance.set_record_samples(m.options.record_pair_samples);
  d.clearance.set_frame(d.rectifications);
  std::vector<BodyKinematics>& k = d.kinematics_buf;
  fill_bodies(m, d, k);
  const SimData& cd = d;
  const AttitudeFill fill = [&cd](int b, double t, BodyKinematics& kb) {
    complete_kinematics(cd, b, t, kb);
  };
  // an output time (as output_due will find): pairs.csv's rows are current
  const bool output_time =
      d.t_s >= static_cast<double>(d.next_output_index) * m.scenario.sim.output_dt_s;
  std::vector<int> touched;
  try {
    touched = d.clearance.update(
        d.t_s, k, fill,
        [&](int a, int b, double t_from, double& t_min, PairSample* at) {
          return refine_flyby(m, cd, a, b, t_from, t_min, at);
        },
        d.ref.state().pos_m, d.t_s >= m.scenario.sim.t_end_s, output_time);
  } catch (const PairCheckFailure& e) {
    const std::string who = body_name(m.scenario, e.body_a) + "/" + body_name(m.scenario, e.body_b);
    throw NumericalFailure(who, d.t_s, "pair " + who + ": " + e.what());
  }
  for (int i : touched) {
    const PairState& p = d.clearance.pairs()[static_cast<size_t>(i)];
    const Vec3& c = p.contact_point_eci_m;
    Event e;
    e.t_s = d.t_s;
    e.kind = EventKind::kCollision;
    e.body = p.b;
    e.other = p.a;
    const double values[5] = {c.x(), c.y(), c.z(), p.contact_distance_m,
                              p.contact_rel_vel_mps.norm()};
    for (int v = 0; v < 5; ++v) e.value[v] = values[v];
    d.events.push_back(e);
    if (!m.scenario.collision.continue_after_collision) d.stopped = true;
  }
  // a run stopped by a contact: every pair's latest values are current (pairs.csv's last rows)
  if (d.stopped) {
    fill_bodies(m, d, k);
    d.clearance.update(d.t_s, k, fill, nullptr, d.ref.state().pos_m, true, false);
  }
}

}  // namespace mast
