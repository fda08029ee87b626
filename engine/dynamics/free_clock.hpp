#pragma once
// A free body on its own clock (issue 16): a free rigid body is propagated in absolute ECI
// (Cowell) independently of how the run around it is cut into steps (separation windows of
// 1 ms, AOCS ticks, outputs, a host's calls), in steps chosen from accuracy, and answers
// "where is it at time t" between its nodes by dense output. Translation and rotation are
// independent (a free body's loads are gravity and drag at its CoG, and a host's), so each has
// its own steps:
//  - translation: the Dormand-Prince 8(5,3) pair (dop853_table.hpp) with error control, under
//    the gravity field, the drag with the density extrapolated over the step on the quadratic
//    through the samples at the last three step starts, and a held host force; steps of at most
//    kTransMaxStep_s (kTransMaxStepDrag_s with drag); between nodes, quintic Hermite on
//    position, velocity and acceleration at both ends (error at most |x^(6)| h^6 / 46080:
//    ~1e-8 m at 20 s in LEO), velocity its derivative;
//  - rotation: Taylor series (free_rotation.hpp), the series itself being the dense output.

#include <limits>
#include <vector>

#include "dynamics/free_rotation.hpp"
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

/// One translation step: its two ends with the accelerations there.
struct TransInterval {
  double t0_s = 0.0, t1_s = 0.0;
  Vec3 r0 = Vec3::Zero(), v0 = Vec3::Zero(), a0 = Vec3::Zero();
  Vec3 r1 = Vec3::Zero(), v1 = Vec3::Zero(), a1 = Vec3::Zero();
};

/// The specific loads over a translation step: a held force and the drag
/// a = -k rho(t) |v_rel| v_rel, v_rel = v - (0, 0, earth_rate) x r,
/// rho(t) = max(0, rho0 + slope (t - t_rho)).
struct TransLoads {
  Vec3 force_per_kg = Vec3::Zero();
  double drag_k_m2pkg = 0.0;  // 1/2 c_D S / m (0: no drag)
  double rho0_kgpm3 = 0.0, t_rho_s = 0.0, rho_slope_kgpm3ps = 0.0;
  /// rho(t) += curvature (t - t_rho)^2 (the quadratic through the last three samples).
  double rho_curv_kgpm3ps2 = 0.0;
  double earth_rate_radps = 0.0;
};

/// Translation tolerances per step (the DOP853 error estimate, scaled): position, m, and
/// velocity, m/s; the longest step without drag, s.
constexpr double kTransTol_m = 1e-8;
constexpr double kTransTol_mps = 1e-11;
constexpr double kTransMaxStep_s = 20.0;
/// The longest step with drag, s: the density is sampled at each step start and extrapolated
/// over the step on the quadratic through the last three samples (relative error ~(h / tau)^3
/// for a density varying on a time scale tau: 2.5e-4 for 20 s steps and tau = 318 s, a third
/// harmonic of the orbit, against ~1e-3 for the line through two samples 10 s apart).
constexpr double kTransMaxStepDrag_s = 20.0;

/// The density over a step from the samples at the last n (1 to 3) step starts (t_s, rho; the
/// newest, the step's start, last): the quadratic through three (Newton's form about the
/// newest), the line through two, the constant; sets rho0, t_rho, slope and curvature of l.
void fit_density(const double t_s[3], const double rho_kgpm3[3], int n, TransLoads& l);

/// The specific force of `loads` at (t, r, v) but gravity, m/s^2.
Vec3 trans_load_accel(const TransLoads& loads, double t_s, const Vec3& r, const Vec3& v);

/// One accepted translation step from (t0, r0, v0) with a0 the acceleration there, trying
/// h_try first (shortened on a rejected try) and ending at t_stop_s at the latest (exactly
/// there when the step is cut by it). Returns the step proposed next; *evals counts the
/// acceleration evaluations.
double trans_step(double t0_s, const Vec3& r0, const Vec3& v0, const Vec3& a0, double h_try_s,
                  double t_stop_s, const GravityField& g, const TransLoads& loads,
                  TransInterval& out, int* evals);

/// One DOP853 try over h from (t0, r0, v0) with a0 the acceleration there: the 8th-order
/// end state; returns the scaled error estimate (the step is accepted when it is <= 1).
double trans_try(double t0_s, const Vec3& r0, const Vec3& v0, const Vec3& a0, double h_s,
                 const GravityField& g, const TransLoads& loads, Vec3& r1, Vec3& v1);

/// One step from t0_s to t1_s without error control (a host's load held over its step).
void trans_fixed_step(double t0_s, const Vec3& r0, const Vec3& v0, const Vec3& a0, double t1_s,
                      const GravityField& g, const TransLoads& loads, TransInterval& out);

/// Dense output: position and velocity at t_s in [t0_s, t1_s] (the ends exactly at the ends).
void trans_state(const TransInterval& iv, double t_s, Vec3& r, Vec3& v);

/// The clock of a free body: the translation and rotation steps in progress (cur: cur.t0_s <=
/// t <= cur.t1_s for the run's time t) and the ones before them back to keep_from_s (past,
/// oldest first: the run asks for states there to refine a fly-by over its last two steps and
/// to search its last step for a contact), for dense output over all of them; the step proposed
/// next; the density samples at the last two translation step starts; the drag at the current
/// translation step's start (for the outputs).
struct FreeClock {
  bool on = false;
  TransInterval tr;
  std::vector<TransInterval> tr_past;
  RotInterval rot;
  std::vector<RotInterval> rot_past;
  double keep_from_s = -std::numeric_limits<double>::infinity();
  double h_next_s = 1.0;
  int rho_n = 0;
  double rho_t_s[3] = {0.0, 0.0, 0.0}, rho_kgpm3[3] = {0.0, 0.0, 0.0};
  Vec3 drag_eci_n = Vec3::Zero();
};

/// Starts a clock at node n (degenerate steps there: covered only at n.t_s).
void free_clock_start(FreeClock& c, const FreeNode& n, const GravityField& g);
/// Restarts a running clock at node n (its state at n.t_s): the steps before n.t_s are kept
/// (for t < n.t_s, back to keep_from_s), the steps from n.t_s on are new; the step proposed
/// next and the density samples stay.
void free_clock_restart(FreeClock& c, const FreeNode& n, const GravityField& g);

/// The clock's next translation or rotation step: the current one becomes past (a degenerate
/// one is dropped), and the past steps that end before keep_from_s are dropped.
void free_clock_push(FreeClock& c, const TransInterval& next);
void free_clock_push(FreeClock& c, const RotInterval& next);

/// Whether the clock can give the state at t_s (within its past or current steps of both).
bool free_clock_covers(const FreeClock& c, double t_s);
/// The state at t_s (free_clock_covers must hold).
FreeNode free_clock_state(const FreeClock& c, double t_s);
/// The position and velocity at t_s (ECI), and the attitude (quaternion normalised, w x y z)
/// and body rate, each from its own track (covered at t_s).
void free_clock_translation(const FreeClock& c, double t_s, Vec3& pos_eci_m, Vec3& vel_eci_mps);
void free_clock_attitude(const FreeClock& c, double t_s, Quat& q, Vec3& rate_body_radps);

}  // namespace mast
