#pragma once
// The ODE world: hosts bodies while they are constrained (fixed joints, rails, actuators).
// Free bodies live in the free-flight propagator; the hand-over functions below move a body's
// state in and out of ODE exactly (positions relative to the reference orbit point).

#include <ode/ode.h>

#include <vector>

#include "dynamics/free_flight.hpp"
#include "dynamics/rigid_state.hpp"

namespace mast {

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
  dBodyID add_body(const RigidState& s, const InertialParams& ip);
  /// Sets a body's position, velocity, orientation and rates from a rigid state.
  static void set_body_state(dBodyID b, const RigidState& s);
  /// Reads a body's state back in MAST's conventions.
  static RigidState read_body(dBodyID b);
  /// Destroys a body (its joints must have been removed first).
  void remove_body(dBodyID b);
  /// A fixed joint between a and b at their present relative pose, with its feedback.
  dJointID add_fixed_joint(dBodyID a, dBodyID b, dJointFeedback* feedback);
  /// A slider joint between a and b along axis (world axes), with its feedback.
  dJointID add_slider_joint(dBodyID a, dBodyID b, const Vec3& axis, dJointFeedback* feedback);
  /// Destroys a joint made by add_*_joint.
  void remove_joint(dJointID j);
  /// Destroys every joint and body: the world is as created (for reuse by the next run; a
  /// run's result does not depend on what the world held before, test "a reused world").
  void clear();
  /// Number of bodies in the world.
  int body_count() const { return static_cast<int>(bodies_.size()); }
  /// Advances the world by dt_s with dWorldStep (deterministic; QuickStep is not used).
  /// The joints' error reduction is scaled by dt_s / nominal_dt_s (at most 1), so that a step
  /// shorter than the nominal one does not correct joint drift with a large velocity (ODE
  /// applies the world's ERP to a fixed joint's orientation rows; its position rows keep the
  /// nominal 0.2 set at its creation).
  void step(double dt_s, double nominal_dt_s);
  dWorldID id() const { return world_; }

 private:
  dWorldID world_ = nullptr;
  // each world steps with its own (self-threaded) threading implementation: ODE's default one
  // is shared by all worlds and is not safe when two worlds step on two threads at once
  dThreadingImplementationID threading_ = nullptr;
  // what the world holds, in creation order (so that clear() leaves nothing behind)
  std::vector<dBodyID> bodies_;
  std::vector<dJointID> joints_;
};

}  // namespace mast
