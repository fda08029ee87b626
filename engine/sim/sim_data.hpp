#pragma once
// The run-time state of one run (MuJoCo's mjData): everything that changes while a Scenario
// (the const model) is simulated lives in one plain, copyable SimData. The stages of the step
// (sim/stages.hpp) are free functions over (model, data).
//
// Life of an attached payload (DESIGN.md, "composite until needed"):
//   composite  -- rides in the upper composite's mass properties (exactly rigid)
//   jointed    -- from t_sep - pre_separation_window_s: held by its fixed joint. The joint is
//                 exactly rigid: the payload still rides in the composite, and the joint's
//                 loads follow from the composite's motion (sim/stage_rigid_window.cpp). With
//                 SimulationOptions::ode_windows (brute force, host-driven mode): its own ODE
//                 body on an ODE fixed joint.
//   released   -- from t_sep + t_act: joint destroyed, actuators push, a CubeSat slides on
//                 its rail (ODE slider joint)
//   free       -- actuators done and rail left: a free rigid body on its own clock (absolute
//                 RK4 from node to node of its own grid, dense output between them)
// The upper stage is in ODE only while some payload is jointed or released. Each hand-over
// conserves linear and angular momentum.
//
// Saving a state is a copy of the SimData. The bodies hosted in ODE are named by handles into
// the run's OdeWorld, which is not part of the data: a copy restores a run exactly when no
// body is in ODE (OdeWorld::body_count() == 0), e.g. in a coast or free flight.

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "core/draw_engine.hpp"
#include "dynamics/free_clock.hpp"
#include "dynamics/free_flight.hpp"
#include "dynamics/ode_world.hpp"
#include "dynamics/reference_orbit.hpp"
#include "scenario/scenario.hpp"
#include "sim/clearance.hpp"
#include "sim/events.hpp"

namespace mast {

/// The absolute state of one body's CoG.
struct BodyStateEci {
  Vec3 pos_eci_m = Vec3::Zero();
  Vec3 vel_eci_mps = Vec3::Zero();
  Quat quat_body_to_eci = Quat::Identity();
  /// Angular velocity wrt ECI, body axes, rad/s.
  Vec3 rate_body_radps = Vec3::Zero();
};

/// Where an attached payload is in its separation.
enum class PayloadPhase { kComposite, kJointed, kReleased, kFree };
const char* payload_phase_name(PayloadPhase p);

/// Loads the fixed joint applies to a payload, sampled every ODE step while the payload is in
/// ODE (zero once the joint is destroyed).
struct JointLoadSample {
  double t_s = 0.0;
  int body = 0;
  bool joint_active = false;
  /// Force on the payload, payload body axes, N.
  Vec3 force_body_n = Vec3::Zero();
  /// Torque on the payload about its interface point, payload body axes, N m.
  Vec3 torque_interface_body_nm = Vec3::Zero();
};

/// The force of one separation actuator over one kick window (ODE step) of its payload's
/// separation, recorded with the joint loads.
struct ActuatorForceSample {
  /// The middle of the kick window, s.
  double t_s = 0.0;
  int body = 0;
  /// Index of the actuator in the payload's separation/actuators.
  int actuator = 0;
  /// The force law's mean over the window (its value at the window's middle for a stroke
  /// spring), along the actuator's push direction, on the payload, N.
  double force_n = 0.0;
  /// Impulse the actuator has delivered up to the end of the window, N s.
  double impulse_ns = 0.0;
};

/// The outcome of one payload's separation, fixed when the payload becomes free.
struct SeparationResult {
  int body = 0;
  double t_command_s = 0.0;
  double t_release_s = 0.0;
  double t_free_s = 0.0;
  /// Rail exit time, interpolated within the step, s (CubeSats; 0 otherwise).
  double t_rail_exit_s = 0.0;
  /// Velocity of the payload's CoG relative to the upper stage's CoG, ECI axes, m/s.
  Vec3 rel_vel_eci_mps = Vec3::Zero();
  /// The same in the attachment frame (z = outward normal, x = the upper stage's x axis
  /// projected on the interface plane, or y if x is normal to it), m/s.
  Vec3 rel_vel_attachment_mps = Vec3::Zero();
  /// Payload body rates wrt ECI, body axes, rad/s (tip-off rates).
  Vec3 rate_body_radps = Vec3::Zero();
  /// Payload body rates relative to the upper stage's, payload body axes, rad/s.
  Vec3 rate_rel_body_radps = Vec3::Zero();
  /// Distance between the payload's interface point and the attachment point at release, m.
  double attachment_drift_m = 0.0;
};

/// The atmosphere's density along a group's path (drag, sim/stage_forces.cpp): sampled from the
/// model at most every kDensitySample_s and extrapolated linearly from the last two samples in
/// between (the density varies over minutes along an orbit; the model costs ~1 us a call).
struct DensitySamples {
  int n = 0;
  double t0_s = 0.0, rho0_kgpm3 = 0.0, t1_s = 0.0, rho1_kgpm3 = 0.0;
};
constexpr double kDensitySample_s = 10.0;

/// A set of bodies moving as one rigid body (the upper composite, or one free body).
struct Group {
  /// members[0] is the lead: its body frame is the group frame.
  std::vector<int> members;
  /// In the group frame: CoG from the lead's origin, inertia.
  MassProperties mass;
  InertialParams inertial;
  /// Of the group's CoG, orientation of the group frame (relative frame). A free body on its
  /// own clock has its translation here after every step but its attitude (quaternion, body
  /// rate) only once asked for (group_state in sim/body_state.hpp): while attitude_due_s is not
  /// NaN, the attitude here is stale and the clock's at attitude_due_s is the body's. A step
  /// then costs nothing for the attitude of a body nobody looks at (mutable: filled in on a
  /// const query).
  mutable RigidState state;
  mutable double attitude_due_s = std::numeric_limits<double>::quiet_NaN();
  /// Set while the group is hosted in ODE.
  OdeBody ode_body = kNoOde;
  /// Torque about the CoG applied this ODE step, and the spin angular momentum at the step's
  /// start, ECI axes.
  Vec3 ode_torque_eci = Vec3::Zero();
  Vec3 ode_spin_eci = Vec3::Zero();
  /// Aerodynamic drag held over the step, ECI, N, and the density samples it comes from.
  Vec3 drag_eci_n = Vec3::Zero();
  DensitySamples density;
  /// The separation springs' forces on the group this ODE step, ECI, N, and their torque
  /// about its CoG, ECI, N m.
  Vec3 kick_force_eci_n = Vec3::Zero();
  Vec3 kick_torque_eci_nm = Vec3::Zero();
  /// A free body's own clock (dynamics/free_clock.hpp): its absolute state at its nodes and
  /// the dense output between them; `state` is then its value at the run's time. Off for the
  /// upper composite, for a group in ODE and on the global clock (brute force, or
  /// SimulationOptions::free_bodies_on_global_clock).
  FreeClock clock;
};

/// A body's place: its group and its frame in the group's frame, and its own mass.
struct BodySlot {
  int group = 0;
  /// Set with set_placement (sim/body_state.hpp), which keeps cog_in_group_m with it.
  Placement in_group;
  MassProperties own_mass;
  /// The body's CoG in its group's frame (in_group applied to own_mass's CoG), m.
  Vec3 cog_in_group_m = Vec3::Zero();
  /// Alone in its group with the group's frame (a free body): the body's state is the
  /// group's.
  bool alone = false;
};

/// One separation actuator of a released payload.
struct ActuatorRuntime {
  bool active = false, done = false;
  double t_start_s = 0.0;
  /// The force has been delivered up to this time after the start, s (ODE's symplectic Euler
  /// is made second order by kicking over [t_n - h/2, t_n + h/2], a leapfrog).
  double kicked_to_s = 0.0;
  /// Impulse delivered so far, N s.
  double impulse_ns = 0.0;
  /// The pushing point in the upper stage's body frame and in the payload's, m.
  Vec3 anchor_us_m = Vec3::Zero();
  Vec3 anchor_pl_m = Vec3::Zero();
};

/// A payload's separation state (index = body index; entry 0 unused).
struct PayloadRuntime {
  PayloadPhase phase = PayloadPhase::kFree;
  OdeJoint fixed = kNoOde;
  OdeJoint slider = kNoOde;
  std::vector<ActuatorRuntime> actuators;
  SeparationResult result;
  /// Brute force: on its joint ahead of its window (it belongs to the stack).
  bool early = false;
  /// The start of its pre-separation window, s (the grid of its joint-load samples).
  double t_window_s = 0.0;
};

/// Brute force: the upper stage and the payloads that would ride in its composite (a payload
/// is on its joint ahead of its window), as one rigid body for the loads the composite
/// carries; mass in the upper stage's frame, state derived from the upper stage's ODE body at
/// the step start.
struct Stack {
  MassProperties mass;
  InertialParams inertial;
  RigidState state;
};

/// What the calendar of actions holds.
enum class ActionKind {
  kWindowStart,
  kCommand,
  kRelease,
  kActuatorEnd,
  kAttitudeCommand,
  kBurnStart,
  kBurnEnd
};
/// A scheduled action: at t_s, in the order scheduled (seq) among equal times.
struct Action {
  double t_s;
  std::int64_t seq;
  ActionKind kind;
  int body;
  int index;
  bool operator<(const Action& o) const { return t_s != o.t_s ? t_s < o.t_s : seq < o.seq; }
};

/// The AOCS's state: the attitude mode in force, the burn in progress, the loads it holds
/// over the step, the sensing noise's generator.
struct AocsState {
  AttitudeCommand attitude_cmd;
  /// Index of the orbit command in progress, or -1.
  int burn = -1;
  Vec3 burn_dir_eci = Vec3::Zero();
  double burn_end_s = 0.0;
  Vec3 burn_dv_achieved_eci_mps = Vec3::Zero();
  /// Torque (body axes, N m) and thrust (ECI axes, N) held over the step.
  Vec3 torque_body_nm = Vec3::Zero();
  Vec3 thrust_eci_n = Vec3::Zero();
  /// The sensing noise's generator (the project's portable normals), seeded with
  /// /aocs/sensing/seed (a campaign's run: from the run's seed).
  DrawEngine noise;
};

/// Host-driven mode: the prescribed segment of the upper stage's motion (ECI, its own CoG).
struct HostSegment {
  double t0_s = 0.0, t1_s = 0.0;
  BodyStateEci s0, s1;
  /// Rotation vector q0^-1 q1, body axes of q0.
  Vec3 theta_rad = Vec3::Zero();
};

/// Host-driven mode: what MAST computed for the prescribed upper composite over the steps since
/// the last prescription (from t0_s on), for the host to apply to its own model of it: the
/// reaction of the released payloads' springs and rails (the recoil), and the drag. ECI axes; angular
/// impulses about the upper stage's own CoG.
struct HostReaction {
  double t0_s = 0.0;
  Vec3 impulse_ns = Vec3::Zero();
  Vec3 angular_impulse_nms = Vec3::Zero();
  Vec3 drag_impulse_ns = Vec3::Zero();
  /// The last step's: duration, mean force and torque of the reaction.
  double last_dt_s = 0.0;
  Vec3 last_force_n = Vec3::Zero();
  Vec3 last_torque_nm = Vec3::Zero();
};

/// What a fly-by refinement needs to re-simulate the last step: its start time, whether ODE
/// stepped, the groups' states at its start and the loads they were held under.
struct StepRecord {
  double t0_s = 0.0;
  bool had_ode = false;
  /// The relative frame of the record (SimData::rectifications when it was made): states of
  /// another frame cannot be replayed against the reference point's nodes of this one.
  int frame = 0;
  std::vector<RigidState> start_states;
  std::vector<ExternalLoads> loads;
  /// Each body's group during the step.
  std::vector<int> body_group;
  /// The host's loads on each body over the step: force at its CoG and torque about it, ECI
  /// (empty when the host gave none).
  std::vector<ExternalLoads> body_host_loads;
};

/// All run-time state of a run.
struct SimData {
  double t_s = 0.0;
  std::int64_t steps = 0, ode_steps = 0, substeps = 0;
  int rectifications = 0;
  /// The next output time is next_output_index * output_dt_s.
  std::int64_t next_output_index = 1;
  /// A geometric collision stopped the run.
  bool stopped = false;

  /// The reference point of the relative frame.
  ReferenceOrbit ref{GravityField{}, 1.0};
  std::vector<Group> groups;
  /// Index = body index: 0 the upper stage, then the payloads in scenario order.
  std::vector<BodySlot> bodies;
  std::vector<PayloadRuntime> payloads;
  Stack stack;
  /// The calendar of actions.
  std::set<Action> actions;
  std::int64_t action_seq = 0;
  AocsState aocs;
  ClearanceMonitor clearance;
  HostSegment host;
  HostReaction host_reaction;
  /// Host loads for the next step, per body as given, and per group (torque in ECI about the
  /// CoG) for the step in progress.
  std::vector<ExternalLoads> host_loads;
  std::vector<ExternalLoads> host_group_loads;
  StepRecord step_record;
  /// The record of the step before it (the fly-by refinement re-simulates both around a local
  /// minimum of a pair's surface distance).
  StepRecord step_record_before;

  /// What the run records.
  std::vector<Event> events;
  std::vector<SeparationResult> separation_results;
  std::vector<JointLoadSample> joint_loads;
  std::vector<ActuatorForceSample> actuator_forces;

  /// Scratch for the clearance stage (no allocation in the step loop).
  std::vector<BodyKinematics> kinematics_buf;
};

}  // namespace mast
