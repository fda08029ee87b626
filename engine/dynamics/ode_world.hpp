#pragma once
// The ODE world: hosts bodies while they are constrained (fixed joints, rails, actuators).
// Free bodies live in the free-flight propagator; the hand-over functions below move a body's
// state in and out of ODE exactly (positions relative to the reference orbit point).
//
// This wrapper is the only part of the engine that sees ODE's headers: bodies and joints are
// named by small integer handles (OdeBody, OdeJoint), so that a simulation's state is plain,
// copyable data.

#include <memory>
#include <string>

#include "dynamics/free_flight.hpp"
#include "dynamics/rigid_state.hpp"

namespace mast {

/// Handle of a body in an OdeWorld; negative for none.
using OdeBody = int;
/// Handle of a joint in an OdeWorld; negative for none.
using OdeJoint = int;
constexpr int kNoOde = -1;

/// What a joint applied over the last step (ODE's feedback), world axes: force (N) and torque
/// about the body's CoG (N m) on the first body and on the second.
struct JointFeedback {
  Vec3 force1_n = Vec3::Zero();
  Vec3 torque1_nm = Vec3::Zero();
  Vec3 force2_n = Vec3::Zero();
  Vec3 torque2_nm = Vec3::Zero();
};

/// Initialises ODE once per process and once per thread (dAllocateODEDataForThread), and
/// installs error handlers that throw OdeError instead of calling exit(). Safe to call often.
void ensure_ode_ready_for_this_thread();

/// One ODE world, owned by one Simulation, used by one thread at a time. Gravity is off in the
/// world: gravity, drag and actuators are applied as forces.
class OdeWorld {
 public:
  OdeWorld();
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  /// Creates an ODE body with a rigid state and mass properties (inertia about the CoG).
  OdeBody add_body(const RigidState& s, const InertialParams& ip);
  /// Sets a body's position, velocity, orientation and rates from a rigid state.
  void set_body_state(OdeBody b, const RigidState& s);
  /// Reads a body's state back in MAST's conventions.
  RigidState read_body(OdeBody b) const;
  /// Sets a body's velocities: linear (m/s) and angular (rad/s), world axes.
  void set_velocity(OdeBody b, const Vec3& vel_mps, const Vec3& rate_world_radps);
  /// Sets a body's angular velocity, world axes, rad/s.
  void set_angular_velocity(OdeBody b, const Vec3& rate_world_radps);
  /// Makes a body kinematic: joints and forces do not move it, it moves with its velocities.
  void set_kinematic(OdeBody b);
  /// Loads for the next step (they add up; ODE clears them after a step): a force through the
  /// CoG (N), a torque (N m), a force at a world point (m), all world axes.
  void add_force(OdeBody b, const Vec3& force_n);
  void add_torque(OdeBody b, const Vec3& torque_nm);
  void add_force_at(OdeBody b, const Vec3& force_n, const Vec3& point_m);
  /// Destroys a body (its joints must have been removed first).
  void remove_body(OdeBody b);
  /// A fixed joint between a and b at their present relative pose.
  OdeJoint add_fixed_joint(OdeBody a, OdeBody b);
  /// A slider joint between a and b along axis (world axes).
  OdeJoint add_slider_joint(OdeBody a, OdeBody b, const Vec3& axis);
  /// What a joint applied over the last step.
  JointFeedback feedback(OdeJoint j) const;
  /// Destroys a joint made by add_*_joint.
  void remove_joint(OdeJoint j);
  /// Destroys every joint and body: the world is as created (for reuse by the next run; a
  /// run's result does not depend on what the world held before, test "a reused world").
  void clear();
  /// Number of bodies in the world.
  int body_count() const;
  /// What of body b the next step could not take: the first of its mass, inertia, position,
  /// velocity, orientation, body rate, accumulated force and torque that is non-finite or
  /// absurd (mass <= 0 or > 1e12 kg, an inertia entry > 1e18 kg m^2, a force or torque above
  /// 1e20 N, N m), e.g. "force nan N"; empty when b can be stepped. (ODE reports a NaN from
  /// inside dWorldStep, where no exception can pass, so the step's inputs are checked first.)
  std::string step_input_fault(OdeBody b) const;
  /// Advances the world by dt_s with dWorldStep (deterministic; QuickStep is not used).
  /// The joints' error reduction is scaled by dt_s / nominal_dt_s (at most 1), so that a step
  /// shorter than the nominal one does not correct joint drift with a large velocity (ODE
  /// applies the world's ERP to a fixed joint's orientation rows; its position rows keep the
  /// nominal 0.2 set at its creation).
  void step(double dt_s, double nominal_dt_s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mast
