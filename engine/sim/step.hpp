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

}  // namespace mast
