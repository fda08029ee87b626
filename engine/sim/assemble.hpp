#pragma once
// Assembly: the data of a run at t = 0 from its model (the upper composite with everything
// attached, the payloads free from the start, the calendar, the clearance monitor).

#include "dynamics/ode_world.hpp"
#include "sim/sim_data.hpp"
#include "sim/sim_model.hpp"

namespace mast {

/// Fills d with the run at t = 0 (everything it held before is replaced; the world must be
/// empty). The scenario must be valid.
void assemble(const SimModel& m, SimData& d, OdeWorld& w);

}  // namespace mast
