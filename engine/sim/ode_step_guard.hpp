#pragma once
// The ODE step, guarded: ODE reports a NaN or an overflow through its error handler from inside
// dWorldStep, where no exception may pass (a throw through its C frames left the world corrupt
// and aborted the process: --t-end 1e-200, a drag force of 1e600 N). So everything the step
// would read is checked before it, and a fault ends the run as a NumericalFailure instead.

#include <string>
#include <utility>
#include <vector>

#include "dynamics/ode_world.hpp"

namespace mast {

/// Shortest ODE step, s. Measured: dWorldStep fails inside (an assertion, through the error
/// handler) for a step between 1e-160 and 1e-170 s (single_separation's jointed payload at
/// t = 0, a host's mast_advance_to(1e-170)); 1e-100 s keeps 60 orders of magnitude from it
/// and lies far below the shortest steps a run takes itself (rounding remnants next to an
/// action time, ~1e-14 s).
constexpr double kMinOdeStep_s = 1e-100;

/// Checks the ODE step of dt_s that starts at t0_s: the step is finite and at least
/// kMinOdeStep_s, and each of bodies (a handle in w and the body's name) can be stepped
/// (OdeWorld::step_input_fault). Throws NumericalFailure naming the body, the quantity and the
/// time otherwise, before ODE sees any of it; the world is left as it was.
void check_ode_step_inputs(const OdeWorld& w,
                           const std::vector<std::pair<OdeBody, const std::string*>>& bodies,
                           double t0_s, double dt_s);

}  // namespace mast
