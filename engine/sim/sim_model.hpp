#pragma once
// What the stages of a run read and never change (MuJoCo's mjModel): the scenario (the
// physical model, const after validation) and the options that select stage variants.

#include "scenario/scenario.hpp"

namespace mast {

/// How a Simulation runs; not part of the scenario (the physical models are the same).
struct SimulationOptions {
  /// Record joint loads and actuator forces (joint_loads(), actuator_forces()); a campaign
  /// switches them off.
  bool record_joint_loads = true;
  /// Keep the clearance monitor's samples of each pair around its events (pair_samples.csv,
  /// sim/pair_samples.hpp); a campaign switches them off.
  bool record_pair_samples = true;
  /// The brute-force baseline (mast run --brute-force, issue 10): a fixed step of
  /// brute_force_dt_s throughout (no coast steps, no conservative advancement), every attached
  /// payload its own ODE body on its fixed joint from t = 0 (no composite), and every
  /// monitored pair checked by GJK at every step (no broad phase). The models are the same:
  /// gravity, drag, thrust and the AOCS act on the stack of the upper stage and the payloads
  /// that would ride in its composite exactly as on the composite (its CoG, mass and inertia).
  /// Joint loads are recorded from each payload's pre-separation window on, as normally.
  bool brute_force = false;
  double brute_force_dt_s = 1e-3;
  /// Host-driven mode (Simulation::set_host_driven): the host prescribes the upper stage's
  /// motion; not with brute_force.
  bool host_driven = false;
  /// Every monitored pair checked at every update, as before the pairs' calendar
  /// (sim/pair_schedule.hpp): the reference its tests and benchmarks compare with. The broad
  /// phase (GJK only for pairs within collision/near_distance_m) stays on.
  bool all_pairs_every_update = false;
  /// Every free body propagated over every step of the run (RK4 in the relative frame, as
  /// before the free bodies' own clocks, dynamics/free_clock.hpp): the reference that their
  /// tests and benchmarks compare with. Brute force implies it.
  bool free_bodies_on_global_clock = false;
  /// Each payload's pre-separation window in ODE, on a fixed joint stepped at separation_dt_s
  /// (as before the rigid windows, sim/stage_rigid_window.cpp): the reference that their tests
  /// compare the joint loads with. Brute force and host-driven mode imply it.
  bool ode_windows = false;
};

/// The model of a run as the stages see it.
struct SimModel {
  const Scenario& scenario;
  const SimulationOptions& options;
};

}  // namespace mast
