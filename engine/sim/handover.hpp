#pragma once
// The hand-overs of a payload's separation (sim_data.hpp: composite -> jointed -> released ->
// free) and the moves of bodies in and out of ODE. Each conserves linear and angular
// momentum.

#include "dynamics/ode_world.hpp"
#include "sim/sim_data.hpp"
#include "sim/sim_model.hpp"

namespace mast {

/// Whether this run's pre-separation windows are rigid (the payload rides in the composite
/// until its release, its joint loads from the composite's motion) rather than ODE's fixed
/// joints (SimulationOptions::ode_windows, brute force, host-driven mode).
bool rigid_windows(const SimModel& m);
/// The payload's pre-separation window starts: a rigid window (it stays in the composite), or
/// it leaves the upper composite for its own ODE body on a fixed joint.
void start_window(const SimModel& m, SimData& d, OdeWorld& w, int body);
/// The payload's fixed joint is destroyed now (out of a rigid window: it leaves the composite
/// for its own ODE body, the upper stage enters ODE); its actuators start, a CubeSat goes on its
/// rail (slider joint).
void release(const SimModel& m, SimData& d, OdeWorld& w, int body);
/// The released payload leaves ODE as a free body; its separation's outcome is recorded.
void to_free_flight(const SimModel& m, SimData& d, OdeWorld& w, int body);

/// Puts a group in ODE (a prescribed upper stage is kinematic there); no-op if it is.
void ensure_in_ode(const SimModel& m, SimData& d, OdeWorld& w, int group);

/// Brute force: the stack's mass (the upper stage and the payloads on their joints ahead of
/// their windows) and its state from the upper stage's at the step start.
void update_stack_mass(const SimModel& m, SimData& d);
void update_stack_state(SimData& d);

}  // namespace mast
