#pragma once
// The scenario: plain, immutable data in SI units. Loaded and validated once (scenario/
// load_scenario.hpp), then only read; all time-varying state lives in a Simulation.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/orbital_elements.hpp"
#include "dynamics/mass_properties.hpp"
#include "environment/atmosphere.hpp"
#include "environment/gravity.hpp"
#include "geometry/shape.hpp"
#include "scenario/dispersion_spec.hpp"

namespace mast {

/// The frame an initial attitude is given in.
enum class AttitudeFrame { kEci, kLvlh };

/// Aerodynamic properties of a body (used when drag is on).
struct DragProperties {
  /// Drag coefficient (dimensionless). Typical 2.2.
  double cd = 2.2;
  /// Reference area projected along the motion, m^2.
  double area_m2 = 0.0;
};

/// Step policy of the multi-rate stepper.
struct StepPolicy {
  /// Step while every body flies free (coast), s. Typical 1.
  double coast_dt_s = 1.0;
  /// Largest RK4 step of the reference orbit, s. Typical 0.5.
  double reference_dt_s = 0.5;
  /// Largest rotation of a free body within one RK4 substep, rad. Typical 0.01.
  double max_rotation_per_substep_rad = 0.01;
  /// Re-centre the relative frame on the upper stage when it is farther than this from the
  /// reference point, m. Typical 10 km.
  double rectify_distance_m = 10000.0;
  /// Step while any body is in the ODE world (jointed window, actuation, rail travel), s.
  /// Typical 1e-3.
  double separation_dt_s = 1e-3;
  /// How long before its release a payload leaves the upper composite to sit on its own ODE
  /// fixed joint (so the joint loads are seen), s. Typical 1.
  double pre_separation_window_s = 1.0;
  /// /simulation/step/window_joint "ode": each payload's window on an ODE fixed joint stepped at
  /// separation_dt_s; "rigid" (the default, false): it rides in the composite, held exactly,
  /// and its joint loads follow from the composite's motion (sim/stage_rigid_window.cpp).
  bool ode_windows = false;
};

/// Simulation properties.
struct SimulationSpec {
  /// End time of the run, s after the epoch.
  double t_end_s = 0.0;
  /// Output (trajectory sampling) interval, s.
  double output_dt_s = 10.0;
  StepPolicy step;
  GravityField gravity;
  /// Aerodynamic drag on every body: F = -1/2 rho c_D S |v_rel| v_rel, v_rel relative to the
  /// co-rotating atmosphere.
  bool drag = false;
  /// Density model and the epoch (Julian date, TT) for the Sun direction.
  AtmosphereSpec atmosphere;
  /// Earth rotation angle at the epoch (ECEF x from ECI x), rad.
  double earth_angle_at_epoch_rad = 0.0;
};

/// Name, mass, drag properties and geometry common to every body.
struct BodySpec {
  std::string name;
  MassProperties mass;
  DragProperties drag;
  /// Geometry in the body frame (convex parts; may be empty for a point-like body).
  std::vector<Shape> shapes;
};

/// A predefined attachment point of an upper-stage module.
struct AttachmentPointSpec {
  std::string name;
  /// Position in the module frame, m.
  Vec3 pos_m = Vec3::Zero();
  /// Outward unit normal in the module frame.
  Vec3 normal = Vec3::UnitZ();
  /// Radius of the interface around the point, m.
  double interface_radius_m = 0.5;
};

/// A module of the upper stage (paper Fig. 6): adapter, HEX, plate, column, tower, ...
struct ModuleSpec {
  std::string name;
  /// adapter, hex, plate, column, tower or generic (for reports).
  std::string kind;
  /// Mass properties in the module frame.
  MassProperties mass;
  /// The module frame in the upper-stage body frame.
  Placement placement;
  /// Geometry in the module frame.
  std::vector<Shape> shapes;
  std::vector<AttachmentPointSpec> points;
};

/// The upper stage and its initial conditions.
struct UpperStageSpec : BodySpec {
  /// Initial ECI state of the upper composite's CoG (the upper stage with everything attached).
  CartesianState initial_eci;
  /// Initial orientation body -> frame.
  Quat initial_quat_body_to_frame = Quat::Identity();
  AttitudeFrame initial_attitude_frame = AttitudeFrame::kEci;
  /// Initial angular velocity wrt ECI, body axes, rad/s.
  Vec3 initial_rate_body_radps = Vec3::Zero();
  /// The upper stage's long axis, unit, body frame (longitudinal vs lateral separations).
  Vec3 longitudinal_axis_body = Vec3::UnitZ();
  /// Modules mounted on the core stage (mass and geometry are added to the upper stage's).
  std::vector<ModuleSpec> modules;
};

/// How a payload is fixed to the upper stage until its separation.
struct AttachmentSpec {
  /// Interface point on the upper stage, upper-stage body frame, m.
  Vec3 point_us_m = Vec3::Zero();
  /// Outward unit normal of the interface, upper-stage body frame.
  Vec3 normal_us = Vec3::UnitZ();
  /// The payload's own interface point, payload body frame, m.
  Vec3 interface_payload_m = Vec3::Zero();
  /// Orientation payload body -> upper-stage body.
  Quat quat_payload_to_us = Quat::Identity();
  /// Radius of the interface around point_us_m (actuators must sit inside it), m.
  double interface_radius_m = 0.5;
};

/// The force law of one separation actuator (paper eq. 9, or a displacement spring).
enum class ActuatorModel { kCosine, kStroke };

/// One actuator of a separation system. Its force acts equal and opposite on the payload
/// (+direction) and the upper stage (-direction) at the actuator's point.
struct ActuatorSpec {
  ActuatorModel model = ActuatorModel::kCosine;
  /// Actuator point on the interface, upper-stage body frame, m.
  Vec3 pos_us_m = Vec3::Zero();
  /// Unit push direction on the payload, upper-stage body frame (default: attachment normal).
  Vec3 direction_us = Vec3::UnitZ();
  /// cosine: peak force F_max, N.
  double f_max_n = 0.0;
  /// Spring constant k, N/m (cosine: sets the period; stroke: force drop per metre).
  double k_npm = 0.0;
  /// cosine: release mass m of eq. 9, kg (default: the payload's mass).
  double release_mass_kg = 0.0;
  /// cosine: impulse duration, s (default: a quarter period, pi/2 sqrt(m/k)).
  double t_impulse_s = 0.0;
  /// stroke: force at zero extension F_k, N.
  double f_k_n = 0.0;
  /// stroke: final stroke L_f, m; the force is F_k - k x for 0 <= x < L_f and zero beyond.
  double stroke_m = 0.0;
};

/// Longitudinal (along the upper stage's long axis) or lateral, from the attachment normal.
enum class SeparationType { kLongitudinal, kLateral };

/// A payload's separation system and timing.
struct SeparationSpec {
  /// Separation command time, s.
  double t_sep_s = 0.0;
  /// Delay from the command to the release (joint destroyed, actuators start), s.
  double t_act_s = 0.0;
  std::vector<ActuatorSpec> actuators;
  SeparationType type = SeparationType::kLongitudinal;
  /// The sequence that set t_sep_s, or "" for a single separation.
  std::string sequence;
};

/// A dispenser rail: after release the payload slides along it until it has travelled
/// length_m, then it is free.
struct RailSpec {
  /// Unit rail axis (outward), upper-stage body frame.
  Vec3 axis_us = Vec3::UnitZ();
  /// Rail length, m.
  double length_m = 0.0;
};

/// A CubeSat dispenser: part of the upper stage (its mass is added to the upper stage's),
/// holding CubeSats in slots that each have a rail.
struct DispenserSpec {
  std::string name;
  /// Mass properties in the dispenser's frame.
  MassProperties mass;
  /// The dispenser frame in the upper-stage body frame.
  Placement mount;
  /// Unit rail axis (outward), dispenser frame.
  Vec3 rail_axis = Vec3::UnitZ();
  double rail_length_m = 0.0;
  /// Rear point of each slot (where a CubeSat's interface point sits at t = 0), dispenser
  /// frame, m.
  std::vector<Vec3> slots_m;
  /// Geometry in the dispenser frame (walls: the slots must stay clear).
  std::vector<Shape> shapes;
  /// Routing: the module and attachment point it is mounted on ("" when mounted by pose).
  std::string route_module, route_point;
};

/// A payload that is already free at t = 0, given relative to the upper stage's CoG in the
/// upper stage's LVLH frame at t = 0.
struct FreeInitialSpec {
  /// Position relative to the upper stage's CoG, LVLH axes, m.
  Vec3 pos_lvlh_m = Vec3::Zero();
  /// Velocity relative to the upper stage's CoG as seen in the rotating LVLH frame, m/s.
  Vec3 vel_lvlh_mps = Vec3::Zero();
  /// Orientation payload body -> LVLH.
  Quat quat_body_to_lvlh = Quat::Identity();
  /// Angular velocity wrt ECI, body axes, rad/s.
  Vec3 rate_body_radps = Vec3::Zero();
};

/// A payload: attached (and separated) or free from the start.
struct PayloadSpec : BodySpec {
  /// How it is held (for a CubeSat: resolved from its dispenser slot).
  std::optional<AttachmentSpec> attachment;
  /// Its separation system (attached payloads only).
  SeparationSpec separation;
  /// A dispenser rail (CubeSats only).
  std::optional<RailSpec> rail;
  /// Dispenser name and slot (CubeSats only), for reports.
  std::string dispenser;
  int slot = -1;
  /// Routing: the module and attachment point it sits on ("" when given by position).
  std::string route_module, route_point;
  std::optional<FreeInitialSpec> free_initial;
};

/// Attitude modes of the upper stage's AOCS (paper Table 2).
enum class AttitudeMode {
  /// No torque.
  kCoast,
  /// Body rate damped to zero.
  kDetumble,
  /// Body rate tracks a commanded rate.
  kSpin,
  /// Attitude tracks a reference quaternion wrt ECI (identity: body axes = ECI axes).
  kEciHold,
  /// Attitude tracks a reference wrt LVLH (identity: body axes = LVLH axes).
  kLvlhHold,
};
const char* attitude_mode_name(AttitudeMode m);

/// One entry of the attitude timeline: from t_s on, this mode.
struct AttitudeCommand {
  double t_s = 0.0;
  AttitudeMode mode = AttitudeMode::kCoast;
  /// kEciHold: body -> ECI; kLvlhHold: body -> LVLH.
  Quat quat_ref = Quat::Identity();
  /// kSpin: commanded body rate, rad/s.
  Vec3 rate_body_radps = Vec3::Zero();
};

/// Orbit manoeuvres (the engine is off outside them).
enum class OrbitMode {
  /// Constant thrust along the engine axis for duration_s.
  kBoost,
  /// A finite burn along the commanded velocity change until it is reached.
  kDeltaV,
};
enum class DeltaVFrame { kEci, kLvlh };

struct OrbitCommand {
  double t_s = 0.0;
  OrbitMode mode = OrbitMode::kBoost;
  /// kBoost: burn duration, s.
  double duration_s = 0.0;
  /// kDeltaV: commanded velocity change, m/s, in dv_frame (LVLH at the burn start).
  Vec3 dv_mps = Vec3::Zero();
  DeltaVFrame dv_frame = DeltaVFrame::kLvlh;
};

/// The upper stage's attitude and orbit control system.
struct AocsSpec {
  bool enabled = false;
  /// Attitude hold and slews: natural frequency, rad/s, and damping ratio of the closed loop
  /// (per axis: torque = I (-wn^2 theta - 2 zeta wn (w - w_ref)) + w x I w).
  double natural_frequency_radps = 0.05;
  double damping_ratio = 0.9;
  /// Detumbling and spin: the rate error decays with this time constant, s.
  double rate_time_constant_s = 60.0;
  /// Torque limit per body axis, N m.
  Vec3 torque_limit_nm = Vec3(50.0, 50.0, 50.0);
  /// The controller's rate, Hz: it senses, computes its torque and holds it (zero-order hold)
  /// on ticks k / rate_hz (k = 0, 1, ...), whatever steps the run is cut into. Typical 1 (the
  /// default coast step), at most 1000.
  double rate_hz = 1.0;
  /// Main engine thrust, N, along engine_axis_body (unit).
  double thrust_n = 2450.0;
  Vec3 engine_axis_body = Vec3::UnitZ();
  /// Sensing noise (1 sigma): attitude, rad, and rate, rad/s; 0 = exact. Seeded.
  double attitude_noise_rad = 0.0;
  double rate_noise_radps = 0.0;
  std::uint64_t noise_seed = 1;
  /// Timelines, sorted by time.
  std::vector<AttitudeCommand> attitude;
  std::vector<OrbitCommand> orbit;
};

/// Collision detection and clearance monitoring (paper §3.6).
struct CollisionSpec {
  /// A geometric surface distance at or below this is a collision, m. Typical 1e-3.
  double threshold_m = 1e-3;
  /// Keep running after a geometric collision (for analysis) instead of stopping.
  bool continue_after_collision = false;
  /// The collision-sphere checks start this long after a pair's first separation, s.
  double sphere_grace_period_s = 25.0;
  /// Growth rate of the growing collision spheres' radii, per body since its separation, m/s.
  double sphere_growth_mps = 0.001;
  /// Age at which a body's growing sphere stops growing (its radius then stays r +
  /// sphere_growth_mps * cap), s. The loader's default is one period of the upper stage's
  /// initial orbit, so the first orbit is unchanged and a multi-day run does not flag every
  /// re-approach; infinity (this struct's default) never stops growing.
  double sphere_growth_cap_s = std::numeric_limits<double>::infinity();
  /// A range-rate sign change (approach then recession) below this CoG distance is a close
  /// fly-by, refined by re-simulating the step, m.
  double flyby_distance_m = 10.0;
  /// Sub-step of the fly-by re-simulation, s.
  double refine_dt_s = 1e-3;
  /// Surface distances are computed (GJK) when the bounding spheres are closer than this; above
  /// it the sphere gap stands in for the distance, m.
  double near_distance_m = 5.0;
  /// pairs.csv holds the pairs whose CoG distance is below this, m.
  double report_distance_m = 50.0;
  /// Shortest step of the close-approach stepping, s.
  double min_step_s = 1e-3;
};

/// Clearance requirements, each reported pass or fail with its margin (unset: not checked).
struct RequirementsSpec {
  /// Minimum surface distance between any two monitored bodies after separation, m.
  std::optional<double> min_clearance_m;
  /// Minimum separation velocity of every payload, m/s.
  std::optional<double> min_separation_velocity_mps;
  /// Maximum tip-off rate (relative to the upper stage) of every payload, deg/s.
  std::optional<double> max_tip_off_rate_dps;
};

/// A whole scenario (schema v1).
struct Scenario {
  int schema_version = 1;
  std::string name;
  std::string description;
  /// /epoch_utc as written (empty: none, the epoch is J2000); sim.atmosphere.epoch_julian_date
  /// holds it as a Julian date (TT).
  std::string epoch_utc;
  SimulationSpec sim;
  UpperStageSpec upper_stage;
  std::vector<DispenserSpec> dispensers;
  std::vector<PayloadSpec> payloads;
  AocsSpec aocs;
  CollisionSpec collision;
  RequirementsSpec requirements;
  /// Monte Carlo dispersions (empty: every run of a campaign is the nominal run).
  DispersionSpec dispersions;
};

}  // namespace mast
