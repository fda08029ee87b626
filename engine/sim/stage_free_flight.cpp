// The free-flight stage: every group outside ODE (the upper composite in a coast, each free
// payload) is propagated with RK4 under relative gravity and the loads held over the step.

#include "sim/stages.hpp"

namespace mast {

void free_flight(const SimModel& m, SimData& d, double t0, double t1) {
  const double max_rot = m.scenario.sim.step.max_rotation_per_substep_rad;
  for (size_t i = 0; i < d.groups.size(); ++i) {
    Group& g = d.groups[i];
    // (a prescribed upper stage is moved by the host, not propagated)
    if (g.members.empty() || g.ode_body != kNoOde || (m.options.host_driven && i == 0)) continue;
    d.substeps +=
        propagate_free_body(g.state, g.inertial, d.ref, t0, t1, d.step_record.loads[i], max_rot);
  }
}

}  // namespace mast
