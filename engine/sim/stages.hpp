#pragma once
// The stages of a step (sim/step.cpp calls them in this order), each a free function over the
// model (const) and the run's data, in a file of its own:
//
//   stage_schedule.cpp     where the step ends: actions, outputs, t_end, the step policy
//   stage_aocs.cpp         the AOCS on its own clock: torque on ticks (zero-order hold), thrust
//   stage_forces.cpp       drag, host loads; the held loads and gravity onto the ODE bodies
//   stage_actuators.cpp    the separation springs' kicks
//   stage_ode.cpp          one ODE step of the constrained bodies; joint loads
//   stage_rigid_window.cpp the joint loads of payloads in rigid windows (in the composite)
//   stage_free_flight.cpp  the groups outside ODE: the composite (RK4 over the step), each
//                          free body on its own clock (nodes of its own grid, dense output)
//   stage_handovers.cpp    rail exits, due actions, releases, bodies leaving ODE
//   stage_clearance.cpp    pair distances, collision flags, fly-by refinement
//   stage_checks.cpp       runaway and non-finite states; re-centring the relative frame
//
// A stage calls only downward: the queries of sim/body_state.hpp, the hand-overs of
// sim/handover.hpp, the host's prescribed motion of sim/host_driven.hpp, the dynamics and the
// force laws. The options of the model (brute force, host-driven) select stage variants.

#include "dynamics/ode_world.hpp"
#include "sim/sim_data.hpp"
#include "sim/sim_model.hpp"

namespace mast {

// --- schedule ----------------------------------------------------------------------------
/// The end of the step starting now: the next action, output time or t_end (at most
/// t_limit_s), fine steps while bodies are in ODE (brute force: throughout), else the coast
/// grid cut by conservative advancement.
double next_stop_time(const SimModel& m, const SimData& d, const OdeWorld& w, double t_limit_s);
/// True when the step just taken reached an output time (and moves the next one on).
bool output_due(const SimModel& m, SimData& d);

// --- AOCS --------------------------------------------------------------------------------
/// At a tick of the AOCS's clock (k / rate_hz; else nothing): the torque from the state sensed
/// now, held until the next tick. Called when a step (or the assembly) ends on the tick, after
/// its actions and hand-overs, so that the command for the coming hold is known now.
void aocs_tick(const SimModel& m, SimData& d);
/// The AOCS's thrust over the coming step (the burn in progress, from the state at its start);
/// the torque is the one held since the last tick.
void aocs_loads(const SimModel& m, SimData& d);
/// The AOCS's next tick after now, where a step must end (+inf while no tick is needed: no
/// AOCS, or the coast mode with its torque zero).
double aocs_next_tick_s(const SimModel& m, const SimData& d);
/// After the step over [t0_s, t1_s]: the velocity change of the burn in progress.
void aocs_after_step(const SimModel& m, SimData& d, double t0_s, double t1_s);

// --- forces ------------------------------------------------------------------------------
/// Drag on every group at the step start, held over the step (a free body on its own clock:
/// the drag held over its node step, computed at the node).
void drag_loads(const SimModel& m, SimData& d, double t_s);
/// The drag force at an absolute position and velocity (ECI) at t_s on a body with dp, N,
/// with the density from the group's samples (a new sample when the last is kDensitySample_s
/// old, else extrapolated from the last two).
Vec3 drag_force_eci_n(const SimModel& m, const DragProperties& dp, DensitySamples& samples,
                      const Vec3& pos_eci_m, const Vec3& vel_eci_mps, double t_s);
/// The host's loads passed to the groups, and the step record (for the fly-by refinement):
/// the groups' states at the step start and the loads held over the step. Clears the host's
/// loads.
void record_step_start(const SimModel& m, SimData& d, const OdeWorld& w, double t0_s);
/// Gravity (relative, at the step start), drag and the AOCS's loads onto the ODE bodies.
void loads_to_ode(const SimModel& m, SimData& d, OdeWorld& w, double t0_s);
/// The host's loads onto the ODE bodies.
void host_loads_to_ode(SimData& d, OdeWorld& w);

// --- actuators ---------------------------------------------------------------------------
/// The separation actuators' kicks over the step [t0_s, t1_s] onto the ODE bodies.
void actuators_to_ode(const SimModel& m, SimData& d, OdeWorld& w, double t0_s, double t1_s);

// --- ODE ---------------------------------------------------------------------------------
/// Before any load is applied: the ODE bodies' spin angular momentum at the step start.
void ode_begin_step(SimData& d);
/// One ODE step over [t0_s, t1_s] (a prescribed upper stage moves to host_t1), then the
/// spin correction of the ODE bodies.
void ode_step(const SimModel& m, SimData& d, OdeWorld& w, double t0_s, double t1_s,
              const RigidState& host_t1);
/// Samples the joint loads of the payloads in ODE at t_s.
void record_joint_loads(const SimModel& m, SimData& d, const OdeWorld& w, double t_s);

// --- rigid windows (stage_rigid_window.cpp) ------------------------------------------------
/// After the step over [t0_s, t1_s]: the joint loads of the payloads in their rigid windows
/// (riding in the composite), on each window's grid of separation_dt_s and at t1_s.
void record_rigid_joint_loads(const SimModel& m, SimData& d, double t0_s, double t1_s);

// --- free flight -------------------------------------------------------------------------
/// Propagates every group outside ODE over [t0_s, t1_s] (the reference already advanced): the
/// upper composite by RK4 over the step; a free body's clock on to t1_s (whole node steps of
/// its own grid) and its state at t1_s from the dense output.
void free_flight(const SimModel& m, SimData& d, double t0_s, double t1_s);
/// Whether group gi is a free body on its own clock in this run.
bool on_own_clock(const SimModel& m, const SimData& d, int gi);
/// A free body's state at t_s (relative frame) from its clock; false when the clock does not
/// cover t_s.
bool own_clock_state(const SimData& d, int gi, double t_s, RigidState& out);

// --- hand-overs --------------------------------------------------------------------------
/// CubeSats that have travelled their rail leave the slider joint (exit time interpolated).
void rail_exits(const SimModel& m, SimData& d, OdeWorld& w, double t_s);
/// Runs the actions due now, in calendar order.
void run_due_actions(const SimModel& m, SimData& d, OdeWorld& w);
/// Released payloads whose actuators are done and rail is left become free; the upper stage
/// leaves ODE when nothing is jointed or released any more.
void finish_separations(const SimModel& m, SimData& d, OdeWorld& w);
/// Commands an attached payload's separation now (its scheduled actions are void): it is
/// released with its actuators at once. Returns false if it is not attached (composite or
/// jointed).
bool command_separation(const SimModel& m, SimData& d, OdeWorld& w, int body);

// --- clearance ---------------------------------------------------------------------------
/// Checks the monitored pairs now (with the fly-by refinement over the last step); a
/// geometric contact raises an event and stops the run unless told to continue.
void update_clearance(const SimModel& m, SimData& d);

// --- checks ------------------------------------------------------------------------------
/// A state is a runaway when it leaves any plausible range for a separation analysis: position
/// from the reference point, m, velocity relative to it, m/s, body rate, rad/s.
constexpr double kRunawayPos_m = 1e9;
constexpr double kRunawayVel_mps = 1e5;
constexpr double kRunawayRate_radps = 1e4;
/// Throws NumericalFailure for a non-finite attitude (quat_finite false, or the rate) or a
/// runaway body rate of body `who` at t_s.
void check_rotation(const std::string& who, double t_s, bool quat_finite,
                    const Vec3& rate_body_radps);
/// Throws NumericalFailure for a non-finite or runaway state at t_s.
void check_state(const SimModel& m, const SimData& d, double t_s);
/// Re-centres the relative frame on the upper composite when it has drifted far (not while
/// bodies are in ODE); absolute states are unchanged.
void rectify_if_needed(const SimModel& m, SimData& d, const OdeWorld& w);

}  // namespace mast
