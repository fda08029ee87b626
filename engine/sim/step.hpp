#pragma once
// One step of a run: the list of stage calls (sim/stages.hpp).

#include "dynamics/ode_world.hpp"
#include "sim/sim_data.hpp"
#include "sim/sim_model.hpp"

namespace mast {

/// At the end time, or stopped by a collision.
bool finished(const SimModel& m, const SimData& d);
/// One step of the multi-rate policy, ending at or before t_limit_s (and exactly on actions,
/// outputs and t_end; host-driven: not beyond the prescribed motion). Returns true when the
/// step reached an output time or the end (the samplers are due).
bool step(const SimModel& m, SimData& d, OdeWorld& w, double t_limit_s);
/// The bodies' motion from now to t1_s (before the end of the step starting now), on a scratch
/// copy of a run's data with no body in ODE (a coast, free flight): the loads and the
/// integration of step() without its checks, hand-overs and records, so that the run itself
/// goes on as if this had not happened.
void look_ahead(const SimModel& m, SimData& scratch, const OdeWorld& w, double t1_s);

}  // namespace mast
