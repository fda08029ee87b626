#pragma once
// Clearance monitoring and collision detection (paper §3.6): every payload against the upper
// stage once the payload is free, and every payload against every other once one of the two
// is free. A broad phase (bounding spheres, a bound on the closing speed) keeps GJK to the
// pairs that could be close; four kinds of collision are flagged.

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/shape.hpp"
#include "scenario/scenario.hpp"
#include "sim/pair_samples.hpp"
#include "sim/pair_schedule.hpp"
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
  /// Moved by gravity alone (free, on its own clock, no drag, no host load): its pairs with the
  /// others such are scheduled from the gravity gradient between them (sim/pair_schedule.hpp).
  bool drift_free = false;
  /// A body riding in a group (the upper composite's payloads) whose attitude is left out: the
  /// group and the body's orientation in it (else -1).
  int group = -1;
  Quat in_group_quat = Quat::Identity();
  /// quat, origin_m and rate_eci_radps are filled in (a free body's are filled in by the
  /// monitor's AttitudeFill when a check needs them).
  bool attitude = true;
  /// When it became free, s.
  double t_free_s = 0.0;
};

/// The state and history of one monitored pair.
struct PairState {
  int a = 0, b = 0;
  bool active = false;
  /// When monitoring started (the first of the two separated), s.
  double t_active_s = 0.0;
  /// Latest values, at the pair's last check (t_checked_s): every update while the pair is
  /// near, and the run's last update; a far pair's stay as they were when last checked.
  double t_checked_s = 0.0;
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
  /// Fly-by: the smallest surface distance of the encounters (from the range rate turning
  /// negative to leaving flyby_distance_m or approaching again, CoG distance below
  /// flyby_distance_m) and its time: every sampled local minimum of the surface distance in
  /// one is refined by re-simulating the two steps around it, and the step of the CoG minimum
  /// too; never above a sample of the encounter.
  double flyby_min_m = std::numeric_limits<double>::infinity();
  double t_flyby_s = 0.0;
  /// The smallest surface distance (sampled or refined) of the encounter in progress
  /// (infinity outside one), and its time; in_flyby once its CoG minimum was passed.
  double encounter_min_m = std::numeric_limits<double>::infinity();
  double t_encounter_min_s = 0.0;
  bool in_flyby = false;
  /// The two samples before this one (time, surface distance, exact, CoG distance below
  /// flyby_distance_m), for the local minima of the surface distance; n_samples of them valid.
  double sample_t_s[2] = {0, 0}, sample_m[2] = {0, 0};
  bool sample_exact[2] = {false, false}, sample_close[2] = {false, false};
  int n_samples = 0;
  /// No contact before this time, by the conservative bound at the last check, s; a step
  /// beyond it is searched by the swept test (sim/swept_contact.hpp).
  double safe_until_s = std::numeric_limits<double>::infinity();
  /// Geometric contact: the contact point (relative frame, and ECI at the contact) and the
  /// relative velocity of the CoGs, m/s.
  Vec3 contact_point_m = Vec3::Zero();
  Vec3 contact_point_eci_m = Vec3::Zero();
  Vec3 contact_rel_vel_mps = Vec3::Zero();
  /// Geometric contact: the surface distance at the contact, m (at most threshold_m).
  double contact_distance_m = 0.0;
  /// Every local minimum of the surface distance below collision/report_distance_m, in time
  /// order (sim/reapproach.hpp); at most kMaxReapproaches are kept.
  std::vector<Reapproach> reapproaches;
  ReapproachTracker reapproach_tracker;
  /// The monitor's samples while the CoG distance is below collision/report_distance_m (the
  /// checks, and the located, refined and swept minima), kept within +-kPairSampleWindowS of
  /// every local minimum below the report distance and every flag rise, and the smallest
  /// with the checks either side of it (sim/pair_samples.hpp): every value that set
  /// min_surface_m within the report distance is one of them.
  PairSampleLog samples;
};

/// Re-approaches kept per pair (a pair oscillating within the report distance for days has
/// about two per orbit).
constexpr size_t kMaxReapproaches = 2000;

/// Re-simulates bodies a and b from t_from_s (the start of the last step or of the step before
/// it) to now with a fine step; returns the minimum surface distance and sets its time (when
/// it cannot, the distance now and its time), and fills at_min (when not null) with the pair's
/// sample there (distances, relative speed and range rate; the flags are the caller's).
using FlybyRefiner =
    std::function<double(int a, int b, double t_from_s, double& t_min_s, PairSample* at_min)>;

/// Fills in a body's attitude (BodyKinematics::attitude false: quat, origin_m, rate_eci_radps)
/// at t_s, the time of the update it was given at.
using AttitudeFill = std::function<void(int body, double t_s, BodyKinematics& k)>;

/// A pair the checks cannot decide (the swept test would not end): the run must stop.
class PairCheckFailure : public std::runtime_error {
 public:
  PairCheckFailure(int a, int b, const std::string& what)
      : std::runtime_error(what), body_a(a), body_b(b) {}
  int body_a, body_b;
};

class ClearanceMonitor {
 public:
  void reset(std::vector<BodyGeometry> geometry, const CollisionSpec& spec);
  /// Checks every pair at time t_s. Returns the pairs that touched geometrically in this call
  /// (newly flagged), in pair order. A pair whose step since the last call was longer than its
  /// conservative bound allowed is searched for a contact between the two calls (swept test);
  /// the contact time is then the flag's time.
  /// With all_pairs, every pair is checked (the run's last update: the latest values of every
  /// pair are then current); at an output_time, every pair within the report distance.
  std::vector<int> update(double t_s, const std::vector<BodyKinematics>& k,
                          const FlybyRefiner& refine, const Vec3& ref_pos_eci_m = Vec3::Zero(),
                          bool all_pairs = false, bool output_time = false);
  /// The same with bodies whose attitude is left out (BodyKinematics::attitude false): fill
  /// gives it when a check needs it (in k, and in the bodies kept for the next call's swept
  /// test). k is kept for the next call's swept test by exchange: on return it holds the
  /// bodies of the call before (or nothing), for the caller to refill.
  std::vector<int> update(double t_s, std::vector<BodyKinematics>& k, const AttitudeFill& fill,
                          const FlybyRefiner& refine, const Vec3& ref_pos_eci_m, bool all_pairs,
                          bool output_time);
  /// With the broad phase off (the brute-force baseline), GJK runs on every monitored pair at
  /// every update. On by default; reset() keeps the setting.
  void set_broad_phase(bool on) { broad_phase_ = on; }
  /// The longest step the run takes between two updates, s, and the gravity gradient's scale
  /// (about 3 mu / r^3), 1/s^2: with them (and the broad phase on), each pair is checked on its
  /// own calendar (sim/pair_schedule.hpp) instead of at every update. An infinite step (the
  /// default): every pair at every update. reset() keeps the setting.
  void set_schedule(double max_step_s, double tidal_per_s2) {
    max_step_s_ = max_step_s;
    tidal_per_s2_ = tidal_per_s2;
  }
  /// The gravity field's bound for the pairs of bodies moved by gravity alone
  /// (sim/pair_schedule.hpp): mu, m^3/s^2 (0: no gravity), and a radius no body goes below
  /// (the Earth's: a body below it stops the run), m. reset() keeps the setting.
  void set_gravity(double mu_m3ps2, double min_radius_m) {
    // the gradient's norm is at most 2 mu / r^3 (point mass; J2 and J3 add ~0.5 % in LEO) at
    // any point of the segment between the two bodies; a segment between two points above
    // radius R and at most 2 R sqrt(1 - 0.9^2) = 0.87 R long stays above 0.9 R
    const double r = 0.9 * min_radius_m;
    gradient_per_s2_ = mu_m3ps2 > 0.0 && r > 0.0 ? 3.0 * mu_m3ps2 / (r * r * r) : 0.0;
    drift_free_span_m_ = mu_m3ps2 > 0.0 ? 0.87 * min_radius_m
                                        : std::numeric_limits<double>::infinity();
    // and any body's acceleration is at most mu / R^2 (+1 % for J2, J3)
    gravity_mps2_ = mu_m3ps2 > 0.0 && min_radius_m > 0.0
                        ? 1.01 * mu_m3ps2 / (min_radius_m * min_radius_m)
                        : 0.0;
  }
  /// The relative frame the kinematics are given in (the run's count of re-centrings): a new
  /// one brings every pair at the next update (sim/pair_schedule.hpp).
  void set_frame(int frame) {
    if (frame != frame_) schedule_.restart();
    frame_ = frame;
  }
  /// Keep each pair's samples (PairState::samples); on by default, reset() keeps the setting.
  void set_record_samples(bool on) { record_samples_ = on; }
  /// Pair checks made so far (the narrow phase runs in some of them).
  long long pair_checks() const { return pair_checks_; }
  /// Bodies whose velocity left its slack (every pair of theirs checked at once) so far.
  long long schedule_kicks() const { return schedule_.kicks(); }
  /// No monitored pair can touch within this time (conservative advancement), s.
  double safe_step_s() const { return safe_step_s_; }
  /// At the last update, every body was moved by gravity alone (BodyKinematics::drift_free)
  /// and the pairs are on their calendar: no body is kicked, so no update is needed before
  /// next_due_s().
  bool all_drift_free() const { return all_drift_free_; }
  /// The earliest time a pair is due on the calendar (sim/pair_schedule.hpp; -infinity: at
  /// the next update).
  double next_due_s() const {
    return scheduled() ? schedule_.next_due_s() : -std::numeric_limits<double>::infinity();
  }
  const std::vector<PairState>& pairs() const { return pairs_; }
  const BodyGeometry& geometry(int body) const { return geometry_[static_cast<size_t>(body)]; }
  /// Surface distance of bodies a and b at these kinematics (GJK, or +inf without shapes).
  double surface_distance(int a, int b, const BodyKinematics& ka, const BodyKinematics& kb,
                          Vec3* point_a = nullptr, Vec3* point_b = nullptr) const;
  /// Narrow-phase (GJK) evaluations so far.
  long long narrow_checks() const { return narrow_checks_; }
  /// Swept tests run so far.
  long long swept_tests() const { return swept_tests_; }

 private:
  std::vector<BodyGeometry> geometry_;
  CollisionSpec spec_;
  std::vector<PairState> pairs_;
  bool scheduled() const { return broad_phase_ && std::isfinite(max_step_s_); }
  // the CoG distance below which a pair's samples are kept (none when not recording)
  double sample_limit_m() const {
    return record_samples_ ? spec_.report_distance_m : -std::numeric_limits<double>::infinity();
  }
  bool record_samples_ = true;
  // one pair's check at t_s; a new geometric contact is appended to touched
  void check_pair(int pair, double t_s, std::vector<BodyKinematics>& k,
                  const FlybyRefiner& refine, const Vec3& ref_pos, bool swept_ok,
                  std::vector<int>& touched);
  // the pair's next check after one at t_s
  void schedule_pair(int pair, double t_s, const std::vector<BodyKinematics>& k);
  // the fly-by bookkeeping of one pair's sample at t_s
  void track_flyby(PairState& p, double t_s, double d_m, double dc_m, double rdot_prev_mps,
                   double rdot_mps, const FlybyRefiner& refine);
  // the swept test of one pair over the step since the last call; true on a new contact
  bool swept_check(PairState& p, std::vector<BodyKinematics>& k, double t_s,
                   const Vec3& ref_pos);
  double safe_step_s_ = std::numeric_limits<double>::infinity();
  bool all_drift_free_ = false;
  bool broad_phase_ = true;
  mutable long long narrow_checks_ = 0;
  long long swept_tests_ = 0;
  long long pair_checks_ = 0;
  double max_step_s_ = std::numeric_limits<double>::infinity();
  double tidal_per_s2_ = 0.0;
  // the gravity gradient's bound, 1/s^2, and the pair's span it holds within, m
  double gradient_per_s2_ = 0.0;
  double drift_free_span_m_ = std::numeric_limits<double>::infinity();
  double gravity_mps2_ = 0.0;
  PairSchedule schedule_;
  int frame_ = 0;
  std::vector<int> due_;
  std::vector<Vec3> pos_buf_, vel_buf_;
  std::vector<char> free_buf_;
  // a body's attitude at t_s in k (from fill_ when left out)
  void need_attitude(std::vector<BodyKinematics>& k, int body, double t_s) const;
  const AttitudeFill* fill_ = nullptr;
  /// The bodies at the last call and its time (the swept test's start).
  std::vector<BodyKinematics> k_prev_;
  double t_prev_s_ = 0.0;
  bool have_prev_ = false;
  mutable std::vector<PlacedShape> scratch_a_, scratch_b_;
};

}  // namespace mast
