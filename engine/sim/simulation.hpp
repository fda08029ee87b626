#pragma once
// A Simulation runs one Scenario: it owns the run's data (sim/sim_data.hpp: every time-varying
// state), its ODE world and its sampler, and steps the data through the stages of sim/step.cpp.
// It never modifies the Scenario. The life of a payload and the layout of the state are
// described in sim/sim_data.hpp.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynamics/free_flight.hpp"
#include "dynamics/ode_world.hpp"
#include "dynamics/reference_orbit.hpp"
#include "scenario/scenario.hpp"
#include "sim/aocs.hpp"
#include "sim/clearance.hpp"
#include "sim/events.hpp"
#include "sim/sim_data.hpp"
#include "sim/sim_model.hpp"
#include "sim/stages.hpp"

namespace mast {

class Simulation {
 public:
  /// Assembles the scenario at t = 0. Throws std::invalid_argument, naming every broken rule,
  /// when the scenario breaks a rule of validate() (scenario/validate.hpp).
  explicit Simulation(std::shared_ptr<const Scenario> scenario, SimulationOptions options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Back to t = 0, as just assembled.
  void reset();
  /// Back to t = 0 with another scenario, e.g. a campaign's next run: the ODE world and the
  /// buffers are reused; the result equals a new Simulation's bit for bit. Throws like the
  /// constructor (the Simulation is unchanged then).
  void reset(std::shared_ptr<const Scenario> scenario);
  const SimulationOptions& options() const { return options_; }
  /// One step of the multi-rate policy (stops exactly on events, outputs and t_end).
  void step();
  /// Advances to t_s (clamped to t_end). The run takes its own steps (those of advance_to(t_end)
  /// in one call) up to the last one ending at or before t_s; a t_s between two of them is
  /// looked ahead to: time_s() and body_state_eci() then give the state at t_s, and the run
  /// goes on from its own steps, so the results do not depend on how a run is cut into calls
  /// (bit for bit). With no body in ODE the look ahead integrates a scratch copy to t_s (the
  /// records are those of the run's last step); with bodies in ODE the run's own step across
  /// t_s is taken and the states interpolated within it (cubic Hermite, slerp; the records
  /// then include that step, at most 1.5 separation_dt_s ahead). A command or a host load at
  /// such a time acts at t_s (out of ODE: the step to t_s is taken for real first, and the run
  /// then depends on it, as physics says) or at the end of the ODE step taken ahead.
  /// Host-driven mode steps to t_s (its prescribed motion is cut there anyway).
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
  bool host_driven() const { return options_.host_driven; }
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
  double prescribed_until_s() const { return data_.host.t1_s; }
  /// Host-driven mode: the reaction of the payloads' joints and springs on the upper stage and
  /// the drag on the upper composite over the steps since the last prescription.
  const HostReaction& host_reaction() const { return data_.host_reaction; }
  /// The thrust of the burn in progress as it acts from now (the upper stage's attitude now
  /// for a boost), ECI, N; zero outside a burn. The end of the burn in progress, s (or -1).
  Vec3 thrust_from_now_eci_n() const;
  double burn_end_s() const { return data_.aocs.burn >= 0 ? data_.aocs.burn_end_s : -1.0; }
  /// The AOCS's next tick after now (+inf while none is due: no AOCS, or coast with no torque).
  double next_aocs_tick_s() const { return aocs_next_tick_s(model(), data_); }

  /// The time: of the run's data, or the looked-ahead time (advance_to).
  double time_s() const { return ahead_ ? ahead_t_s_ : data_.t_s; }
  /// At the end time, or stopped by a collision.
  bool finished() const { return time_s() >= scenario_->sim.t_end_s || data_.stopped; }
  /// True when a geometric collision stopped the run.
  bool stopped_by_collision() const { return data_.stopped; }
  std::int64_t steps_taken() const { return data_.steps; }
  /// Steps taken with bodies in ODE.
  std::int64_t ode_steps_taken() const { return data_.ode_steps; }
  std::int64_t substeps_taken() const { return data_.substeps; }
  int rectifications() const { return data_.rectifications; }
  const Scenario& scenario() const { return *scenario_; }

  /// Bodies: index 0 is the upper stage (with its dispensers), then the payloads in scenario
  /// order.
  int body_count() const { return static_cast<int>(data_.bodies.size()); }
  const std::string& body_name(int i) const;
  /// Index of a body by name, or -1.
  int body_index(const std::string& name) const;
  /// Mass properties of a body on its own (the upper stage includes its dispensers).
  const MassProperties& body_mass(int i) const { return data_.bodies[i].own_mass; }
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
  CartesianState reference_state() const { return data_.ref.state(); }

  /// Total linear and angular momentum of all bodies about the reference point.
  Momentum total_momentum() const;

  const std::vector<Event>& events() const { return data_.events; }
  const std::vector<SeparationResult>& separations() const { return data_.separation_results; }
  /// Joint load samples (recorded unless switched off).
  const std::vector<JointLoadSample>& joint_loads() const { return data_.joint_loads; }
  /// Each separation actuator's force at every ODE step of its payload's actuation (recorded
  /// with the joint loads).
  const std::vector<ActuatorForceSample>& actuator_forces() const { return data_.actuator_forces; }
  /// The AOCS loads on the upper stage over the last step: torque (body axes, N m) and
  /// thrust (ECI axes, N).
  const Vec3& aocs_torque_body_nm() const { return data_.aocs.torque_body_nm; }
  const Vec3& thrust_eci_n() const { return data_.aocs.thrust_eci_n; }
  /// The AOCS attitude mode in force, and the velocity change of the burn in progress or last
  /// ended, m/s (ECI).
  AttitudeMode attitude_mode() const { return data_.aocs.attitude_cmd.mode; }
  const Vec3& burn_dv_achieved_eci_mps() const { return data_.aocs.burn_dv_achieved_eci_mps; }

  /// The monitored pairs (clearance, collision flags), the bodies' collision geometry.
  const ClearanceMonitor& clearance() const { return data_.clearance; }

  /// The run's state (a copy saves it; see sim/sim_data.hpp).
  const SimData& data() const { return data_; }
  /// Puts the run back in a saved state (a copy of data() taken from this Simulation, with
  /// the same scenario). The ODE world is not part of the data: both the saved state and the
  /// present one must have no body in ODE (a coast, free flight), else std::logic_error.
  void restore(const SimData& saved);

  /// True while the body queries give a looked-ahead state (advance_to between two steps).
  bool looking_ahead() const { return ahead_; }

  /// Whether to record joint loads (default true; a campaign switches them off).
  void set_record_joint_loads(bool on) { options_.record_joint_loads = on; }

  /// Called at every output time and at the end. Set at t = 0, it is also called at once, so
  /// that the samples include the initial state; reset() calls it again at t = 0.
  void set_sampler(std::function<void(const Simulation&)> f);

 private:
  SimModel model() const { return {*scenario_, options_}; }
  void assemble();
  // the state at t_s (between the run's step ends) on scratch_, the run's data untouched
  void look_ahead_to(double t_s);
  // the state at t_s within the step just taken (from ahead_from_), interpolated
  void present_within_step(double t_s);
  // a command at a looked-ahead time: the step to it taken for real first
  void commit_look_ahead();
  // at the end of every call that steps: the free bodies' attitudes are computed (a free body
  // on its own clock has them only when asked for), so that a query (const) writes nothing and
  // any number of threads may query at once
  void settle();
  // the data body_state_relative and body_point_eci read (the scratch of a look ahead that
  // integrated to its time)
  const SimData& bodies_data() const { return ahead_ && ahead_direct_ ? scratch_ : data_; }

  std::shared_ptr<const Scenario> scenario_;
  SimulationOptions options_;
  std::unique_ptr<OdeWorld> world_;
  // set while a step or hand-over runs: if an exception left it set, the world may hold
  // anything and the next assembly starts a new one instead of clearing it
  bool world_busy_ = false;
  SimData data_;
  // advance_to between two step ends: the looked-ahead time and data (bodies only; no logs)
  bool ahead_ = false, ahead_direct_ = false;
  double ahead_t_s_ = 0.0;
  SimData scratch_;
  std::vector<BodyStateEci> ahead_states_;
  // in ODE: the bodies' states at the start of the step taken ahead
  std::vector<BodyStateEci> ahead_from_;
  double ahead_from_t_s_ = 0.0;
  std::function<void(const Simulation&)> sampler_;
};

}  // namespace mast
