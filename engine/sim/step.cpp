#include "sim/step.hpp"

#include <algorithm>

#include "sim/handover.hpp"
#include "sim/host_driven.hpp"
#include "sim/stages.hpp"

namespace mast {

bool finished(const SimModel& m, const SimData& d) {
  return d.t_s >= m.scenario.sim.t_end_s || d.stopped;
}

bool step(const SimModel& m, SimData& d, OdeWorld& w, double t_limit) {
  if (finished(m, d)) return false;
  const bool host = m.options.host_driven;
  if (host) {
    // no step beyond the prescribed motion of the upper stage
    if (d.t_s >= d.host.t1_s) return false;
    t_limit = std::min(t_limit, d.host.t1_s);
  }
  // the first step: the bodies free from t = 0 are checked before it (and bound its length)
  if (d.steps == 0) {
    update_clearance(m, d);
    if (finished(m, d)) return true;
  }
  const double t0 = d.t_s;
  const double t1 = next_stop_time(m, d, w, t_limit);
  if (m.options.brute_force) update_stack_state(d);
  // the loads held over the step, from the state at its start (before the reference moves on)
  aocs_loads(m, d);
  drag_loads(m, d, t0);
  record_step_start(m, d, w, t0);
  d.ref.advance_to(t1);
  // a prescribed upper stage: its state at t1 (the ODE step moves it there)
  const RigidState host_t1 = host ? host_group_state(d, t1) : RigidState{};
  const bool ode = w.body_count() > 0;
  if (ode) {
    ode_begin_step(d);
    loads_to_ode(m, d, w, t0);
    actuators_to_ode(m, d, w, t0, t1);
    host_loads_to_ode(d, w);
    ode_step(m, d, w, t0, t1, host_t1);
  }
  free_flight(m, d, t0, t1);
  aocs_after_step(m, d, t0, t1);
  if (host) {
    record_host_reaction(d, w, t0, t1);
    set_upper_stage_from_host(d, w, host_t1);
  }
  d.t_s = t1;
  ++d.steps;
  check_state(m, d, t1);
  record_rigid_joint_loads(m, d, t0, t1);
  if (ode) {
    record_joint_loads(m, d, w, t1);
    rail_exits(m, d, w, t1);
  }
  run_due_actions(m, d, w);
  finish_separations(m, d, w);
  update_clearance(m, d);
  rectify_if_needed(m, d, w);
  // the AOCS's tick, when the step ends on one: its command for the coming hold
  if (m.options.brute_force) update_stack_state(d);
  aocs_tick(m, d);
  return output_due(m, d) || finished(m, d);
}

void look_ahead(const SimModel& m, SimData& d, const OdeWorld& w, double t1) {
  const double t0 = d.t_s;
  aocs_loads(m, d);
  drag_loads(m, d, t0);
  record_step_start(m, d, w, t0);
  d.ref.advance_to(t1);
  free_flight(m, d, t0, t1);
  aocs_after_step(m, d, t0, t1);
  d.t_s = t1;
}

}  // namespace mast
