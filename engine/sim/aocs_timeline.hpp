#pragma once
// The AOCS's timeline actions: an attitude command takes effect, an orbit manoeuvre (boost or
// delta-v burn) starts or ends.

#include "sim/sim_data.hpp"
#include "sim/sim_model.hpp"

namespace mast {

/// The attitude command of the scenario's AOCS timeline at index takes effect now.
void apply_attitude_command(const SimModel& m, SimData& d, int index);
/// The orbit command at index starts now (ending the one in progress).
void start_burn(const SimModel& m, SimData& d, int index);
/// The burn in progress ends now.
void end_burn(const SimModel& m, SimData& d);

}  // namespace mast
