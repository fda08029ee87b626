#pragma once
// Host-driven mode: the host prescribes the upper stage's motion, segment by segment; the
// upper stage is kinematic (in ODE, a kinematic body) and moves along the prescribed segment.

#include "dynamics/ode_world.hpp"
#include "sim/sim_data.hpp"
#include "sim/sim_model.hpp"

namespace mast {

/// Prescribes the upper stage's own CoG state at t_s >= now (Simulation::prescribe_upper_stage
/// documents the motion between). Throws std::invalid_argument for a non-finite state, a
/// quaternion whose norm is not 1 within 1e-6 and a time before now.
void prescribe_upper_stage(const SimModel& m, SimData& d, OdeWorld& w, double t_s,
                           const BodyStateEci& s);
/// The prescribed state of the upper stage's CoG at t_s (ECI).
BodyStateEci host_state_at(const SimData& d, double t_s);
/// The upper composite's group state from the prescribed upper stage at t_s, relative to the
/// reference point (already at t_s).
RigidState host_group_state(const SimData& d, double t_s);
/// Puts the upper composite (and its ODE body) in a group state.
void set_upper_stage_from_host(SimData& d, OdeWorld& w, const RigidState& group_state);
/// After the step over [t0_s, t1_s] (before the upper stage moves to its state at t1_s): adds
/// the step's reaction of the released payloads' springs and rails (ODE's feedback of the
/// slider joints) on the kinematic upper stage, and the drag on the upper composite, to
/// d.host_reaction. (A payload on its fixed joint belongs to the host's rigid composite.)
void record_host_reaction(SimData& d, const OdeWorld& w, double t0_s, double t1_s);
/// Over the ODE step [t0_s, t1_s] the kinematic upper stage moves on the chord to
/// group_state_t1 (ODE moves a kinematic body with its velocities).
void prepare_kinematic_stage(SimData& d, OdeWorld& w, double t0_s, double t1_s,
                             const RigidState& group_state_t1);

}  // namespace mast
