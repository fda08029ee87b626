#pragma once
// Clearance monitoring and collision detection (paper §3.6): every payload against the upper
// stage once the payload is free, and every payload against every other once one of the two
// is free. A broad phase (bounding spheres, a bound on the closing speed) keeps GJK to the
// pairs that could be close; four kinds of collision are flagged.

#include <functional>
#include <limits>
#include <vector>

#include "geometry/shape.hpp"
#include "scenario/scenario.hpp"
#include "sim/reapproach.hpp"

namespace mast {

/// The kinds of collision (paper §3.6, Fig. 12), as bit flags; each has its identifier in the
/// outputs.
enum CollisionFlag : unsigned {
  /// Surface distance at or below the threshold.
  kFlagGeometry = 1u,
  /// CoG distance below the sum of the enclosing-sphere radii.
  kFlagConstantSpheres = 2u,
  /// CoG distance below the sum of the radii grown since separation.
  kFlagGrowingSpheres = 4u,
  /// The range rate turned from negative to positive below the fly-by distance.
  kFlagFlyby = 8u,
};
/// "geometry", "constant_spheres", "growing_spheres", "flyby".
const char* collision_flag_name(CollisionFlag f);
/// The flags' names joined by '+', or "none".
std::string collision_flags_string(unsigned flags);

/// A body's geometry for the clearance checks.
struct BodyGeometry {
  /// Shapes in the body frame.
  std::vector<Shape> shapes;
  /// CoG in the body frame, m.
  Vec3 cog_body_m = Vec3::Zero();
  /// Radius of the enclosing sphere about the CoG (the collision sphere), m.
  double radius_m = 0.0;
};

/// Where a body is, for the checks (relative frame).
struct BodyKinematics {
  Vec3 cog_m = Vec3::Zero();
  Vec3 vel_mps = Vec3::Zero();
  /// Body-frame origin and orientation body -> ECI.
  Vec3 origin_m = Vec3::Zero();
  Quat quat = Quat::Identity();
  /// Angular velocity, ECI axes, rad/s.
  Vec3 rate_eci_radps = Vec3::Zero();
  /// Free (separated, no joint, no actuator, off its rail); the upper stage never is.
  bool free = false;
  /// When it became free, s.
  double t_free_s = 0.0;
};

/// The state and history of one monitored pair.
struct PairState {
  int a = 0, b = 0;
  bool active = false;
  /// When monitoring started (the first of the two separated), s.
  double t_active_s = 0.0;
  /// Latest values (at the last step).
  double cog_distance_m = std::numeric_limits<double>::infinity();
  /// Latest surface distance, m; exact (GJK) when surface_exact, else the bounding-sphere gap.
  double surface_distance_m = std::numeric_limits<double>::infinity();
  bool surface_exact = false;
  double range_rate_mps = 0.0;
  /// Minima over the run.
  double min_surface_m = std::numeric_limits<double>::infinity();
  double t_min_surface_s = 0.0;
  double min_cog_m = std::numeric_limits<double>::infinity();
  double t_min_cog_s = 0.0;
  /// CollisionFlag bits raised, and the first time of each (index = bit position), s.
  unsigned flags = 0;
  double t_flag_s[4] = {0, 0, 0, 0};
  /// Fly-by: the minimum surface distance and its time from the refined re-simulation.
  double flyby_min_m = std::numeric_limits<double>::infinity();
  double t_flyby_s = 0.0;
  /// Geometric contact: the contact point (relative frame, and ECI at the contact) and the
  /// relative velocity of the CoGs, m/s.
  Vec3 contact_point_m = Vec3::Zero();
  Vec3 contact_point_eci_m = Vec3::Zero();
  Vec3 contact_rel_vel_mps = Vec3::Zero();
  /// Every local minimum of the surface distance below collision/report_distance_m, in time
  /// order (sim/reapproach.hpp); at most kMaxReapproaches are kept.
  std::vector<Reapproach> reapproaches;
  ReapproachTracker reapproach_tracker;
};

/// Re-approaches kept per pair (a pair oscillating within the report distance for days has
/// about two per orbit).
constexpr size_t kMaxReapproaches = 2000;

/// Re-simulates the last step for bodies a and b with a fine step; returns the minimum surface
/// distance and sets its time.
using FlybyRefiner = std::function<double(int a, int b, double& t_min_s)>;

class ClearanceMonitor {
 public:
  void reset(std::vector<BodyGeometry> geometry, const CollisionSpec& spec);
  /// Checks every pair at time t_s. Returns the pairs that touched geometrically in this call
  /// (newly flagged), in pair order.
  std::vector<int> update(double t_s, const std::vector<BodyKinematics>& k,
                          const FlybyRefiner& refine, const Vec3& ref_pos_eci_m = Vec3::Zero());
  /// With the broad phase off (the brute-force baseline), GJK runs on every monitored pair at
  /// every update. On by default; reset() keeps the setting.
  void set_broad_phase(bool on) { broad_phase_ = on; }
  /// No monitored pair can touch within this time (conservative advancement), s.
  double safe_step_s() const { return safe_step_s_; }
  const std::vector<PairState>& pairs() const { return pairs_; }
  const BodyGeometry& geometry(int body) const { return geometry_[static_cast<size_t>(body)]; }
  /// Surface distance of bodies a and b at these kinematics (GJK, or +inf without shapes).
  double surface_distance(int a, int b, const BodyKinematics& ka, const BodyKinematics& kb,
                          Vec3* point_a = nullptr, Vec3* point_b = nullptr) const;
  /// Narrow-phase (GJK) evaluations so far.
  long long narrow_checks() const { return narrow_checks_; }

 private:
  std::vector<BodyGeometry> geometry_;
  CollisionSpec spec_;
  std::vector<PairState> pairs_;
  double safe_step_s_ = std::numeric_limits<double>::infinity();
  bool broad_phase_ = true;
  mutable long long narrow_checks_ = 0;
  mutable std::vector<PlacedShape> scratch_a_, scratch_b_;
};

}  // namespace mast
