// The clearance stage: the monitored pairs are checked at the step's end; a pair that flew by
// is refined by re-simulating the step's free flight from the step record with a fine step.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/body_state.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

double refine_flyby(const SimModel& m, const SimData& d, int a, int b, double& t_min) {
  // re-simulate the last step for the two bodies' groups with a fine step (both in free
  // flight then; otherwise the step's end value stands)
  const int ga = d.bodies[a].group, gb = d.bodies[b].group;
  const StepRecord& rec = d.step_record;
  t_min = d.t_s;
  const auto current = [&](int body) {
    return body_kinematics(d, body, d.groups[d.bodies[body].group].state);
  };
  double best = d.clearance.surface_distance(a, b, current(a), current(b));
  // (a prescribed upper stage is not re-propagated: the step's end value stands)
  if (rec.had_ode || (m.options.host_driven && (ga == 0 || gb == 0)) ||
      ga >= static_cast<int>(rec.start_states.size()) ||
      gb >= static_cast<int>(rec.start_states.size()))
    return best;
  const double t0 = rec.t0_s, span = d.t_s - t0;
  if (!(span > 0.0)) return best;
  const int n = std::max(1, static_cast<int>(std::ceil(span / m.scenario.collision.refine_dt_s)));
  const double h = span / n;
  const double max_rot = m.scenario.sim.step.max_rotation_per_substep_rad;
  RigidState sa = rec.start_states[static_cast<size_t>(ga)];
  RigidState sb = rec.start_states[static_cast<size_t>(gb)];
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + i * h;
    if (i > 0) {
      propagate_free_body(sa, d.groups[ga].inertial, d.ref, t - h, t, rec.loads[ga], max_rot);
      if (gb != ga)
        propagate_free_body(sb, d.groups[gb].inertial, d.ref, t - h, t, rec.loads[gb], max_rot);
      else
        sb = sa;
    }
    const double dist =
        d.clearance.surface_distance(a, b, body_kinematics(d, a, sa), body_kinematics(d, b, sb));
    if (dist < best) best = dist, t_min = t;
  }
  return best;
}

}  // namespace

void update_clearance(const SimModel& m, SimData& d) {
  // no pair is monitored before a payload is free: nothing to do (the coast before the first
  // separation stays cheap however many payloads ride on the stage)
  const int n = static_cast<int>(d.bodies.size());
  bool any_free = false;
  for (int b = 1; b < n && !any_free; ++b) any_free = d.payloads[b].phase == PayloadPhase::kFree;
  if (!any_free) return;
  std::vector<BodyKinematics>& k = d.kinematics_buf;
  k.resize(d.bodies.size());
  for (int b = 0; b < n; ++b) k[b] = body_kinematics(d, b, d.groups[d.bodies[b].group].state);
  const SimData& cd = d;
  const std::vector<int> touched = d.clearance.update(
      d.t_s, k, [&](int a, int b, double& t_min) { return refine_flyby(m, cd, a, b, t_min); },
      d.ref.state().pos_m);
  for (int i : touched) {
    const PairState& p = d.clearance.pairs()[static_cast<size_t>(i)];
    const Vec3& c = p.contact_point_eci_m;
    Event e;
    e.t_s = d.t_s;
    e.kind = EventKind::kCollision;
    e.body = p.b;
    e.other = p.a;
    const double values[5] = {c.x(), c.y(), c.z(), p.surface_distance_m,
                              p.contact_rel_vel_mps.norm()};
    for (int v = 0; v < 5; ++v) e.value[v] = values[v];
    d.events.push_back(e);
    if (!m.scenario.collision.continue_after_collision) d.stopped = true;
  }
}

}  // namespace mast
