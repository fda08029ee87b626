// The hand-overs stage: CubeSats leave their rails, the calendar's due actions run (windows,
// commands, releases, actuator ends, AOCS commands), and payloads whose separation is done
// become free bodies.

#include <iterator>
#include <string>

#include "sim/actuators.hpp"
#include "sim/aocs_timeline.hpp"
#include "sim/body_state.hpp"
#include "sim/handover.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

void actuator_end(const SimModel& m, SimData& d, int b, int index) {
  ActuatorRuntime& ar = d.payloads[b].actuators[static_cast<size_t>(index)];
  const ActuatorSpec& spec =
      m.scenario.payloads[b - 1].separation.actuators[static_cast<size_t>(index)];
  if (ar.active && !ar.done && ar.kicked_to_s < spec.t_impulse_s) {
    // the last half kick is still to come: one more step
    schedule_action(d, d.t_s + m.scenario.sim.step.separation_dt_s, ActionKind::kActuatorEnd, b,
                    index);
  } else if (ar.active && !ar.done) {
    ar.done = true;
    add_event(d, EventKind::kActuatorEnd, b, EventVariant::kCosine, index,
              {cosine_total_impulse_ns(spec)});
  }
}

}  // namespace

void rail_exits(const SimModel& m, SimData& d, OdeWorld& w, double t1) {
  // free once the interface point has travelled the rail length
  const Group& us = d.groups[0];
  for (int b = 1; b < static_cast<int>(d.bodies.size()); ++b) {
    PayloadRuntime& pr = d.payloads[b];
    if (pr.phase != PayloadPhase::kReleased || pr.slider == kNoOde) continue;
    const PayloadSpec& spec = m.scenario.payloads[b - 1];
    const Group& pg = d.groups[d.bodies[b].group];
    const Vec3 axis = us.state.quat_body_to_eci * spec.rail->axis_us;
    const double travel = (world_point(pg, spec.attachment->interface_payload_m) -
                           world_point(us, spec.attachment->point_us_m))
                              .dot(axis);
    if (travel <= spec.rail->length_m) continue;
    w.remove_joint(pr.slider);
    pr.slider = kNoOde;
    const double speed = (world_point_velocity(pg, spec.attachment->interface_payload_m) -
                          world_point_velocity(us, spec.attachment->point_us_m))
                             .dot(axis);
    pr.result.t_rail_exit_s = speed > 0.0 ? t1 - (travel - spec.rail->length_m) / speed : t1;
    add_event(d, EventKind::kRailExit, b, EventVariant::kNone, -1,
              {pr.result.t_rail_exit_s, speed});
  }
}

void run_due_actions(const SimModel& m, SimData& d, OdeWorld& w) {
  while (!d.actions.empty() && d.actions.begin()->t_s <= d.t_s) {
    const Action a = *d.actions.begin();
    d.actions.erase(d.actions.begin());
    PayloadRuntime& pr = d.payloads[a.body];
    switch (a.kind) {
      case ActionKind::kWindowStart:
        if (pr.phase == PayloadPhase::kComposite) {
          start_window(m, d, w, a.body);
        } else if (pr.early) {
          // brute force: already on its joint; it leaves the stack
          pr.early = false;
          update_stack_mass(m, d);
        }
        break;
      case ActionKind::kCommand:
        if (pr.phase == PayloadPhase::kJointed)
          add_event(d, EventKind::kSeparationCommand, a.body, EventVariant::kTimeline, -1,
                    {m.scenario.payloads[a.body - 1].separation.t_act_s});
        break;
      case ActionKind::kRelease:
        if (pr.phase == PayloadPhase::kJointed) release(m, d, w, a.body);
        break;
      case ActionKind::kAttitudeCommand:
        apply_attitude_command(m, d, a.index);
        break;
      case ActionKind::kBurnStart:
        start_burn(m, d, a.index);
        break;
      case ActionKind::kBurnEnd:
        if (d.aocs.burn == a.index) end_burn(m, d);
        break;
      case ActionKind::kActuatorEnd:
        actuator_end(m, d, a.body, a.index);
        break;
    }
  }
}

void finish_separations(const SimModel& m, SimData& d, OdeWorld& w) {
  const int n = static_cast<int>(d.bodies.size());
  for (int b = 1; b < n; ++b) {
    const PayloadRuntime& pr = d.payloads[b];
    if (pr.phase != PayloadPhase::kReleased || pr.slider != kNoOde) continue;
    bool done = true;
    for (const ActuatorRuntime& ar : pr.actuators) done = done && ar.done;
    if (done) to_free_flight(m, d, w, b);
  }
  // the upper stage leaves ODE when nothing is jointed or released any more
  Group& us = d.groups[0];
  if (us.ode_body == kNoOde) return;
  for (int b = 1; b < n; ++b)
    if (d.payloads[b].fixed != kNoOde || d.payloads[b].phase == PayloadPhase::kReleased) return;
  if (!m.options.host_driven) us.state = w.read_body(us.ode_body);
  w.remove_body(us.ode_body);
  us.ode_body = kNoOde;
}

bool command_separation(const SimModel& m, SimData& d, OdeWorld& w, int b) {
  if (b <= 0 || b >= static_cast<int>(d.bodies.size())) return false;
  if (d.payloads[b].phase == PayloadPhase::kComposite) start_window(m, d, w, b);
  PayloadRuntime& pr = d.payloads[b];
  if (pr.phase != PayloadPhase::kJointed) return false;
  if (pr.early) {
    pr.early = false;
    update_stack_mass(m, d);
  }
  // the scheduled actions of this payload are void
  for (auto it = d.actions.begin(); it != d.actions.end();)
    it = (it->body == b && it->kind != ActionKind::kActuatorEnd) ? d.actions.erase(it)
                                                                 : std::next(it);
  add_event(d, EventKind::kSeparationCommand, b, EventVariant::kHost);
  release(m, d, w, b);
  d.payloads[b].result.t_command_s = d.t_s;
  finish_separations(m, d, w);
  return true;
}

}  // namespace mast
