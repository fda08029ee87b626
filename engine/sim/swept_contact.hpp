#pragma once
// The swept test of one pair over one step: when a step is longer than the time the pair's
// conservative bound guaranteed at its start (the min_step_s floor, or the fixed fine steps
// while bodies are in ODE), the contact is searched between the two checks on the bodies'
// interpolated poses by conservative advancement, so that a fast pair cannot pass through
// each other unseen.

#include <functional>

#include "sim/clearance.hpp"

namespace mast {

/// A body's pose at t_s between two checks at t0_s and t1_s: the CoG on the cubic Hermite of
/// its positions and velocities at both ends, the attitude on the shorter arc between the two
/// orientations at a constant rate (slerp); cog_body_m places the body-frame origin.
BodyKinematics interpolate_kinematics(const BodyKinematics& k0, const BodyKinematics& k1,
                                      const Vec3& cog_body_m, double t0_s, double t1_s,
                                      double t_s);

/// A bound on how fast the surface distance of bodies a and b can change along their
/// interpolated poses over [t0_s, t1_s], m/s: the Hermite's relative CoG speed bound
/// |c| + |v0 - c| + |v1 - c| (c the chord velocity) plus each body's slerp rate times its
/// enclosing radius.
double swept_speed_bound(const BodyKinematics& a0, const BodyKinematics& a1,
                         const BodyKinematics& b0, const BodyKinematics& b1, double radius_a_m,
                         double radius_b_m, double t0_s, double t1_s);

/// What the swept test found.
struct SweptContact {
  /// The surface distance came to threshold_m or below at t_s.
  bool hit = false;
  double t_s = 0.0;
  double distance_m = 0.0;
  /// The interpolated poses at t_s.
  BodyKinematics a, b;
  /// Distance evaluations made.
  int evaluations = 0;
};

/// Surface distance of the pair at these poses, m.
using PairDistance = std::function<double(const BodyKinematics& a, const BodyKinematics& b)>;

/// Conservative advancement over (t0_s, t1_s] on the interpolated poses: from each distance
/// d the next evaluation is (d - threshold_m / 2) / speed bound later, so that no approach to
/// threshold_m / 2 or below is stepped over. Throws std::runtime_error when it would take
/// more than max_evaluations (a pair grazing the threshold for the whole step).
SweptContact swept_contact(const BodyKinematics& a0, const BodyKinematics& a1,
                           const BodyKinematics& b0, const BodyKinematics& b1,
                           const BodyGeometry& ga, const BodyGeometry& gb, double t0_s,
                           double t1_s, double threshold_m, const PairDistance& distance,
                           int max_evaluations = 100000);

}  // namespace mast
