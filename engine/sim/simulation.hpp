#pragma once
// A Simulation owns all time-varying state of one run of a Scenario: the reference orbit, the
// rigid groups (the upper composite, free bodies, bodies hosted in ODE), the joints and
// actuators of separations in progress, the event log. It never modifies the Scenario.
//
// Life of an attached payload (DESIGN.md, "composite until needed"):
//   composite  -- rides in the upper composite's mass properties (exactly rigid)
//   jointed    -- from t_sep - pre_separation_window_s: its own ODE body on a fixed joint
//   released   -- from t_sep + t_act: joint destroyed, actuators push, a CubeSat slides on
//                 its rail (ODE slider joint)
//   free       -- actuators done and rail left: a free rigid body propagated with RK4
// The upper stage is in ODE only while some payload is jointed or released. Each hand-over
// conserves linear and angular momentum.

#include <ode/ode.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "dynamics/free_flight.hpp"
#include "dynamics/ode_world.hpp"
#include "dynamics/reference_orbit.hpp"
#include "scenario/scenario.hpp"
#include "sim/aocs.hpp"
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

/// How a Simulation runs; not part of the scenario (the physical models are the same).
struct SimulationOptions {
  /// Record joint loads (joint_loads()); a campaign switches them off.
  bool record_joint_loads = true;
  /// The brute-force baseline (mast run --brute-force, issue 10): a fixed step of
  /// brute_force_dt_s throughout (no coast steps, no conservative advancement), every attached
  /// payload its own ODE body on its fixed joint from t = 0 (no composite), and every
  /// monitored pair checked by GJK at every step (no broad phase). The models are the same:
  /// gravity, drag, thrust and the AOCS act on the stack of the upper stage and the payloads
  /// that would ride in its composite exactly as on the composite (its CoG, mass and inertia).
  /// Joint loads are recorded from each payload's pre-separation window on, as normally.
  bool brute_force = false;
  double brute_force_dt_s = 1e-3;
};

class Simulation {
 public:
  /// Assembles the scenario at t = 0. The scenario must have passed the loader's validation.
  explicit Simulation(std::shared_ptr<const Scenario> scenario, SimulationOptions options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Back to t = 0, as just assembled.
  void reset();
  /// Back to t = 0 with another (valid) scenario, e.g. a campaign's next run: the ODE world
  /// and the buffers are reused; the result equals a new Simulation's bit for bit.
  void reset(std::shared_ptr<const Scenario> scenario);
  const SimulationOptions& options() const { return options_; }
  /// One step of the multi-rate policy (stops exactly on events, outputs and t_end).
  void step();
  /// Steps until t_s (clamped to t_end), landing exactly on it.
  void advance_to(double t_s);
  /// Commands an attached payload's separation now (instead of at its scheduled time): it is
  /// released with its actuators at once. Returns false if it is not attached (composite or
  /// jointed).
  bool command_separation(int body);
  /// A host's load on a body over the next step only (then cleared): a force through the
  /// body's CoG (ECI axes, N) and a torque (the body's axes, N m). A body riding in a group
  /// (attached to the upper composite) passes it to the group at its CoG. Loads add up.
  void add_host_load(int body, const Vec3& force_eci_n, const Vec3& torque_body_nm);
  /// Steps to the scenario's end time.
  void run_to_end() { advance_to(scenario_->sim.t_end_s); }

  /// Host-driven mode: the host prescribes the upper stage's state (its own propagation) and
  /// the Simulation computes the payloads relative to it. The upper stage is kinematic: the
  /// separation springs' and joints' reactions, drag, host loads and the scenario's AOCS do not
  /// move it; attached payloads ride with it, released ones are pushed by the springs against
  /// it, free ones propagate under the scenario's gravity and drag. Switched on or off at
  /// t = 0 before the first step (re-assembles the scenario; reset() keeps the mode). Throws
  /// std::logic_error after the first step, and with SimulationOptions::brute_force.
  void set_host_driven(bool on);
  bool host_driven() const { return host_driven_; }
  /// Prescribes the upper stage's own CoG state (as body_state_eci(0) gives it) at t_s, with
  /// t_s >= time_s(). At t_s == time_s() the upper stage (and what rides on it) is put there
  /// now. Later, the steps up to t_s follow the motion between the current state and this one
  /// (cubic Hermite in position through both velocities; attitude q0 exp(theta(s)) with theta a
  /// cubic Hermite of the rotation vector through both rates), landing on it exactly; the
  /// stepping stops at t_s until the next prescription. Throws std::invalid_argument for a
  /// non-finite state, a quaternion whose norm is not 1 within 1e-6 (it is normalised), a time
  /// before now, and std::logic_error outside host-driven mode.
  void prescribe_upper_stage(double t_s, const BodyStateEci& s);
  /// The time up to which the upper stage's motion is prescribed (host-driven mode).
  double prescribed_until_s() const { return host_.t1_s; }

  double time_s() const { return t_s_; }
  /// At the end time, or stopped by a collision.
  bool finished() const { return t_s_ >= scenario_->sim.t_end_s || stopped_; }
  /// True when a geometric collision stopped the run.
  bool stopped_by_collision() const { return stopped_; }
  std::int64_t steps_taken() const { return steps_; }
  /// Steps taken with bodies in ODE.
  std::int64_t ode_steps_taken() const { return ode_steps_; }
  std::int64_t substeps_taken() const { return substeps_; }
  int rectifications() const { return rectifications_; }
  const Scenario& scenario() const { return *scenario_; }

  /// Bodies: index 0 is the upper stage (with its dispensers), then the payloads in scenario
  /// order.
  int body_count() const { return static_cast<int>(bodies_.size()); }
  const std::string& body_name(int i) const;
  /// Index of a body by name, or -1.
  int body_index(const std::string& name) const;
  /// Mass properties of a body on its own (the upper stage includes its dispensers).
  const MassProperties& body_mass(int i) const { return bodies_[i].own_mass; }
  /// True while the body rides in the upper composite or sits on its fixed joint.
  bool body_attached(int i) const;
  /// Separation phase of a payload (kFree for the upper stage and free fliers).
  PayloadPhase payload_phase(int i) const;
  /// True while the body is hosted in the ODE world.
  bool body_in_ode(int i) const;
  /// Absolute ECI state of a body's CoG now.
  BodyStateEci body_state_eci(int i) const;
  /// State of a body's CoG relative to the reference point (ECI axes).
  RigidState body_state_relative(int i) const;
  /// ECI position of a point fixed in a body, given in that body's frame, m.
  Vec3 body_point_eci(int i, const Vec3& point_body_m) const;
  /// ECI state of the reference point of the relative frame.
  CartesianState reference_state() const { return ref_.state(); }

  /// Total linear and angular momentum of all bodies about the reference point.
  Momentum total_momentum() const;

  const std::vector<Event>& events() const { return events_; }
  const std::vector<SeparationResult>& separations() const { return separation_results_; }
  /// Joint load samples (recorded unless switched off).
  const std::vector<JointLoadSample>& joint_loads() const { return joint_loads_; }
  /// The AOCS loads on the upper stage over the last step: torque (body axes, N m) and
  /// thrust (ECI axes, N).
  const Vec3& aocs_torque_body_nm() const { return aocs_torque_body_nm_; }
  const Vec3& thrust_eci_n() const { return thrust_eci_n_; }
  /// The AOCS attitude mode in force, and the velocity change of the burn in progress or last
  /// ended, m/s (ECI).
  AttitudeMode attitude_mode() const { return attitude_cmd_.mode; }
  const Vec3& burn_dv_achieved_eci_mps() const { return burn_dv_achieved_; }

  /// The monitored pairs (clearance, collision flags), the bodies' collision geometry.
  const ClearanceMonitor& clearance() const { return clearance_; }

  /// Whether to record joint loads (default true; a campaign switches them off).
  void set_record_joint_loads(bool on) { options_.record_joint_loads = on; }

  /// Called at every output time and at the end. Set at t = 0, it is also called at once, so
  /// that the samples include the initial state; reset() calls it again at t = 0.
  void set_sampler(std::function<void(const Simulation&)> f);

 private:
  // a set of bodies moving as one rigid body (the upper composite, or one free body)
  struct Group {
    std::vector<int> members;  // members[0] is the lead: its body frame is the group frame
    MassProperties mass;       // in the group frame: CoG from the lead's origin, inertia
    InertialParams inertial;
    RigidState state;  // of the group's CoG, orientation of the group frame
    dBodyID ode_body = nullptr;  // set while the group is hosted in ODE
    Vec3 ode_torque_eci = Vec3::Zero();  // torque about the CoG applied this ODE step
    Vec3 ode_spin_eci = Vec3::Zero();    // spin angular momentum at the start of the step
    Vec3 drag_eci_n = Vec3::Zero();      // aerodynamic drag held over the step
  };
  struct BodySlot {
    int group = 0;
    Placement in_group;  // the body frame in its group's frame
    MassProperties own_mass;
  };
  struct ActuatorRuntime {
    bool active = false, done = false;
    double t_start_s = 0.0;
    // the force has been delivered up to this time after the start, s (ODE's symplectic
    // Euler is made second order by kicking over [t_n - h/2, t_n + h/2], a leapfrog)
    double kicked_to_s = 0.0;
    Vec3 anchor_us_m = Vec3::Zero();  // upper-stage body frame
    Vec3 anchor_pl_m = Vec3::Zero();  // payload body frame
  };
  struct PayloadRuntime {
    PayloadPhase phase = PayloadPhase::kFree;
    dJointID fixed = nullptr;
    dJointID slider = nullptr;
    dJointFeedback feedback{};
    dJointFeedback slider_feedback{};
    std::vector<ActuatorRuntime> actuators;
    SeparationResult result;
    // brute force: on its joint ahead of its window (it belongs to the stack, see stack_)
    bool early = false;
  };
  // brute force: the upper stage and the payloads that would ride in its composite (a
  // payload is on its joint ahead of its window), as one rigid body for the loads the
  // composite carries; mass in the upper stage's frame, state derived from
  // the upper stage's ODE body at the step start
  struct Stack {
    MassProperties mass;
    InertialParams inertial;
    RigidState state;
  };
  enum class ActionKind {
    kWindowStart,
    kCommand,
    kRelease,
    kActuatorEnd,
    kAttitudeCommand,
    kBurnStart,
    kBurnEnd
  };
  struct Action {
    double t_s;
    std::int64_t seq;
    ActionKind kind;
    int body;
    int index;
    bool operator<(const Action& o) const { return t_s != o.t_s ? t_s < o.t_s : seq < o.seq; }
  };

  void assemble();
  void update_stack_mass();
  void update_stack_state();
  // the rigid body the AOCS controls and thrust, drag and dv act on: the upper composite
  // (group 0), or in brute force the stack
  const RigidState& control_state() const;
  const InertialParams& control_inertial() const;
  double next_stop_time(double t_limit) const;
  void step_with_limit(double t_limit);
  void schedule(double t_s, ActionKind kind, int body, int index = 0);
  void run_due_actions();
  void start_window(int body);
  void release(int body);
  void apply_ode_forces(double t0_s, double t1_s);
  void after_ode_step(double t0_s, double t1_s);
  void correct_ode_spin(double dt_s);
  void add_ode_force_at(Group& g, const Vec3& force, const Vec3& point);
  void finish_separations();
  void to_free_flight(int body);
  int split_from_group(int body);
  void ensure_in_ode(Group& g);
  void update_ode_body(Group& g);
  void rebuild_joints();
  void check_state(double t_s) const;
  void rectify_if_needed();
  void recompute_group_mass(Group& g);
  bool ode_active() const { return world_->body_count() > 0; }
  Vec3 world_point(const Group& g, const Vec3& point_group_m) const;
  Vec3 world_point_velocity(const Group& g, const Vec3& point_group_m) const;
  void add_event(EventKind kind, int body, const std::string& detail);
  void compute_aocs_loads(double hold_s);
  void compute_drag(double t_s);
  void update_clearance();
  double refine_flyby(int a, int b, double& t_min_s) const;
  BodyKinematics kinematics(int body, const RigidState& group_state) const;
  RigidState body_state_from(int body, const RigidState& group_state) const;
  void start_burn(int index);
  void end_burn();
  SensedState sense();

  std::shared_ptr<const Scenario> scenario_;
  SimulationOptions options_;
  ReferenceOrbit ref_;
  std::unique_ptr<OdeWorld> world_;
  // set while a step or hand-over runs: if an exception left it set, the world may hold
  // anything and the next assembly starts a new one instead of clearing it
  bool world_busy_ = false;
  Stack stack_;
  std::vector<Group> groups_;
  std::vector<BodySlot> bodies_;
  std::vector<PayloadRuntime> payloads_;  // index = body index (0 unused)
  std::set<Action> actions_;
  std::int64_t action_seq_ = 0;
  std::int64_t next_output_index_ = 1;
  double t_s_ = 0.0;
  std::int64_t steps_ = 0, ode_steps_ = 0, substeps_ = 0;
  int rectifications_ = 0;
  std::vector<Event> events_;
  std::vector<SeparationResult> separation_results_;
  std::vector<JointLoadSample> joint_loads_;
  std::function<void(const Simulation&)> sampler_;
  // AOCS
  AttitudeCommand attitude_cmd_;
  int burn_ = -1;              // orbit command in progress
  Vec3 burn_dir_eci_ = Vec3::Zero();
  double burn_end_s_ = 0.0;
  Vec3 burn_dv_achieved_ = Vec3::Zero();
  Vec3 aocs_torque_body_nm_ = Vec3::Zero();
  Vec3 thrust_eci_n_ = Vec3::Zero();
  std::mt19937_64 noise_rng_;
  // clearance
  ClearanceMonitor clearance_;
  std::vector<BodyKinematics> kinematics_buf_;
  bool stopped_ = false;
  double step_t0_s_ = 0.0;
  bool step_had_ode_ = false;
  std::vector<RigidState> step_start_states_;
  std::vector<ExternalLoads> step_loads_;
  // host-driven mode: the prescribed segment of the upper stage's motion (ECI, its own CoG)
  struct HostSegment {
    double t0_s = 0.0, t1_s = 0.0;
    BodyStateEci s0, s1;
    Vec3 theta_rad = Vec3::Zero();  // rotation vector q0^-1 q1, body axes of q0
  };
  bool host_driven_ = false;
  HostSegment host_;
  BodyStateEci host_state_at(double t_s) const;
  RigidState host_group_state(double t_s) const;
  void set_upper_stage_from_host(const RigidState& group_state);
  void prepare_kinematic_stage(double t0_s, double t1_s, const RigidState& group_state_t1);
  // host loads: per body as given, per group (torque in ECI about the CoG) for this step
  std::vector<ExternalLoads> host_loads_;
  std::vector<ExternalLoads> host_group_loads_;
};

}  // namespace mast
