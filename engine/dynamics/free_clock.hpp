#pragma once
// A free body on its own clock (issue 16): a free rigid body is propagated in absolute ECI
// (Cowell) from node to node of its own time grid, independently of how the run around it is
// cut into steps (separation windows of 1 ms, AOCS ticks, outputs, a host's calls), and
// answers "where is it at time t" between its nodes by dense output:
//  - translation: classical RK4 over the node step (at most kMaxNodeStep_s, on which the RK4
//    error of a LEO orbit is ~1e-10 m per step) under the gravity field and the force held
//    over the step; between nodes, quintic Hermite on position, velocity and acceleration at
//    both ends (error at most |x^(6)| h^6 / 46080: ~3e-16 m at 1 s in LEO), velocity its derivative;
//  - rotation: Euler's equations in RK4 substeps of at most max_rotation_rad each (as the
//    run's other free flight); between nodes, cubic Hermite on the quaternion (then
//    normalised) and on the body rate, from their derivatives at both ends; the node step is
//    shortened so that the body turns at most kMaxNodeTurn_rad per node step (interpolation
//    error ~(w h)^4 / 6144 rad: ~2e-8 rad).
// The node grid is the multiples of the node step h = coarse_dt_s / k (k chosen from the two
// bounds above), so that the nodes of every free body fall on the run's coast grid.

#include "dynamics/free_flight.hpp"
#include "environment/gravity.hpp"

namespace mast {

/// Absolute state of a free body at one time (ECI).
struct FreeNode {
  double t_s = 0.0;
  Vec3 pos_eci_m = Vec3::Zero();
  Vec3 vel_eci_mps = Vec3::Zero();
  Quat quat_body_to_eci = Quat::Identity();
  Vec3 rate_body_radps = Vec3::Zero();
};

/// One node step: its two ends and the derivatives there under the loads held over it.
struct FreeInterval {
  FreeNode n0, n1;
  Vec3 acc0_eci_mps2 = Vec3::Zero(), acc1_eci_mps2 = Vec3::Zero();
  Vec3 rate_dot0_radps2 = Vec3::Zero(), rate_dot1_radps2 = Vec3::Zero();
  /// The loads held over the step (force ECI at the CoG, torque body axes).
  ExternalLoads loads;
};

/// The clock of a free body: the node step in progress (cur: cur.n0.t_s <= t <= cur.n1.t_s
/// for the run's time t) and the one before (prev), for dense output over both.
struct FreeClock {
  bool on = false;
  bool have_prev = false;
  FreeInterval cur, prev;
};

/// The longest node step, s, and the largest turn of a body over one node step, rad.
constexpr double kMaxNodeStep_s = 1.0;
constexpr double kMaxNodeTurn_rad = 0.1;

/// The node step of a body turning at rate_radps on a grid of coarse_dt_s, s.
double free_node_step_s(double coarse_dt_s, double rate_radps);

/// Propagates one node step from `from` (its state at from.t_s) to t1_s under loads held over
/// the step: the interval with its end derivatives. Returns the rotation substeps taken.
int free_clock_propagate(const FreeNode& from, double t1_s, const InertialParams& ip,
                         const GravityField& g, const ExternalLoads& loads,
                         double max_rotation_rad, FreeInterval& out);

/// Dense output of an interval at t_s in [n0.t_s, n1.t_s] (the ends exactly at the ends).
FreeNode free_interval_state(const FreeInterval& iv, double t_s);

/// Whether the clock can give the state at t_s (within prev or cur).
bool free_clock_covers(const FreeClock& c, double t_s);
/// The state at t_s (free_clock_covers must hold).
FreeNode free_clock_state(const FreeClock& c, double t_s);

}  // namespace mast
