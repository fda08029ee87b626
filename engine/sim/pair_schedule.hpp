#pragma once
// The clearance checks' calendar (not all pairs at every step): each monitored pair has a
// next-check time from a conservative bound, and only the pairs that are due are checked.
//
// A body's slack is how far its velocity may drift from its velocity at its reference time
// before the body is "kicked": every pair of it is then checked at once and its reference
// taken again (springs, thrust, gravity differences, the relative frame's re-centring all
// show up that way). Until a kick, each body's velocity stays within 2 slack of its velocity at
// any of its pairs' checks, so a pair's relative velocity within E = 2 (slack_a + slack_b) of
// the one checked. The slack is kSlackMin_mps plus the gravity-gradient drift over
// kSlackHorizon_s at the body's distance from the reference point (tidal rate x distance x
// horizon): near bodies keep a tight bound, far ones do not kick every second. A body kicked
// again within kSlackGrow_s (its springs pushing it, step after step of its separation; the
// composite's recoil at each separation for the payloads still attached) takes
// twice its last slack (at most kSlackMax_mps), so that a separation costs a few kicks and not
// one per step; once it has kept within its slack for kSlackHorizon_s, a larger slack than its
// own is given back (a kick: every pair of it is checked and its reference taken again).
//
// A free body moved by gravity alone (on its own clock, no drag, no host load: kDriftFree) has
// no slack and is never kicked for its velocity (only when it becomes such, or no longer is):
// the bounds of its pairs are of their own. Two such bodies change their relative velocity by
// the gravity difference between them only,
// |dv_rel'| <= G |r_b - r_a|, G a bound on the gravity gradient's norm (2 mu / r^3 for a point
// mass; G = 3 mu / (0.9 R)^3 with R the Earth's radius holds anywhere on a segment up to 0.87 R
// long between two points above the ground, J2 and J3 included). Their pair does not depend on
// the bodies' slacks: over a horizon T from a check (G T^2 <= 1/4), the pair stays within
// D = (d + c0 T) / (1 - G T^2) of each other (c0 = |v_rel| + 2 growth rate), so its relative
// velocity drifts by at most E = G D T; each of a few horizons (10, 30, 100, 190 s) gives E, and
// the latest next check any of them allows, at most T ahead, is taken (beyond 0.87 R apart: E =
// 2 mu / R^2 T, each body's own gravity). With one such body f and another o, o's velocity
// stays within 2 slack_o of the checked one until o is kicked, and f's, relative to the
// reference point (which falls freely too), drifts by at most G D_f T over a horizon T, D_f =
// (|x_f| + |v_f| T) / (1 - G T^2) bounding f's distance x_f from the reference point (the same
// bound with the reference point as the other body): E = 2 slack_o + G D_f T, over the same
// horizons. A re-centred relative frame brings every pair (restart), since slack_o is measured
// in the frame of the run and f's bound in the frame of the check.
//
// A pair is in its zone while its CoG distance is within Z (the largest CoG distance at which
// any of its checks can fire: the report distance, the fly-by distance, the GJK distance, the
// growing spheres, each with the bounding radii). Three cases at a check at t:
//  - far (d > Z + M, M = 2 c h_max, c = |v_rel| + E + 2 growth rate, h_max the longest step):
//    next due when it could have come to Z + M, t + (d - Z - M) / c; every update at which
//    the pair is in its zone, and the two before it, check it;
//  - receding in the zone beyond the GJK distance (sphere gap >= near_distance_m, range rate
//    r' > E + 2 growth rate, the last two samples rising): its CoG distance keeps rising, faster
//    than the growing spheres, for tau = d (r' - E - 2 g) / ((E + 2 g)(|v_rel| + E)) (from
//    |r0 + v0 s| >= d + r' s and r'(s) >= d r' / (d + (|v_rel| + E) s) - E); next due 2 h_max
//    before that (so that the sample before any turn is taken), never past the end of the
//    sphere checks' grace period, and at every output time (pairs.csv's rows);
//  - otherwise at the next update.
// A skipped sample can then hold no flag, no minimum and no fly-by: they come out as with all
// pairs checked at every update (the minimum of a pair never nearer than its zone is the
// smallest at its checks). The checks are found in O(N) per update (the bodies' velocities)
// plus O(k log P) for the k pairs due.

#include <cstdint>
#include <limits>
#include <vector>

#include "core/types.hpp"

namespace mast {

class PairSchedule {
 public:
  /// A body's slack: kSlackMin_mps plus tidal rate x its distance from the reference point x
  /// kSlackHorizon_s.
  static constexpr double kSlackMin_mps = 0.01;
  static constexpr double kSlackHorizon_s = 60.0;
  /// A kick within this long of the body's last one doubles its slack, up to kSlackMax_mps.
  static constexpr double kSlackGrow_s = 60.0;
  static constexpr double kSlackMax_mps = 10.0;

  /// n bodies, pairs (a, b) with a < b in the monitor's order.
  void reset(int bodies);
  /// The gravity gradient's scale, 1/s^2 (about 3 mu / r^3): sizes the slacks.
  void set_tidal_rate(double per_s2) { tidal_per_s2_ = per_s2; }
  /// Index of pair (a, b), a < b.
  int pair_index(int a, int b) const {
    return a * n_ - a * (a + 1) / 2 + (b - a - 1);
  }
  /// A body's entry in collect_due's `free`: not free (0), free (1), free and moved by gravity
  /// alone (kDriftFree: on its own clock, no drag, no host load).
  static constexpr char kDriftFree = 2;
  /// Starts the update at t_s: the pairs due (sorted by index, each once) are put in due_out;
  /// a body that became free (or kDriftFree, or no longer), or whose velocity left its slack
  /// (not a kDriftFree body: it has none), brings every pair of it.
  /// Pairs that are not active are included; the caller skips them. At an output time, the
  /// pairs skipped inside their zones are due too.
  void collect_due(double t_s, const std::vector<Vec3>& pos_m, const std::vector<Vec3>& vel_mps,
                   const std::vector<char>& free, bool output_time, std::vector<int>& due_out);
  /// Every body is kicked at the next collect_due (every pair due; the slacks start again).
  void restart();
  /// The earliest time a pair is due: -infinity when one is due at the next update (a near
  /// pair, or before the first update), +infinity when none is scheduled. (The pairs skipped
  /// inside their zones are also due at output times.)
  double next_due_s() const {
    if (!started_ || !near_.empty()) return -std::numeric_limits<double>::infinity();
    return far_.empty() ? std::numeric_limits<double>::infinity() : far_.front().t_s;
  }
  /// A pair was checked at t_s and is next due at t_next_s (t_s: at the next update);
  /// in_zone: skipped inside its zone (due at output times too).
  void schedule(int pair, double t_s, double t_next_s, bool in_zone);
  /// The slack of a body now, m/s.
  double slack_mps(int body) const { return slack_[static_cast<size_t>(body)]; }
  /// Bodies kicked (references retaken) so far.
  long long kicks() const { return kicks_; }

 private:
  int n_ = 0;
  std::vector<Vec3> v_ref_;
  std::vector<double> slack_;
  std::vector<double> t_kick_;
  std::vector<char> free_prev_;
  double tidal_per_s2_ = 0.0;
  // pairs skipped inside their zones since the last output time
  std::vector<int> in_zone_;
  bool started_ = false;
  // pairs checked at every update
  std::vector<int> near_, near_next_;
  // the far pairs, a binary min-heap on (t_next_, pair) with each pair's place in it (-1: not
  // in it), so that a pair rescheduled before it is due moves in place: the heap holds at most
  // one entry per pair (no stale entries to sift past)
  // (each entry holds its time, so that sifting reads the heap's own memory)
  struct FarEntry {
    double t_s;
    int pair;
  };
  std::vector<FarEntry> far_;
  std::vector<int> far_at_;
  std::vector<double> t_next_;
  static bool far_less(const FarEntry& x, const FarEntry& y) {
    return x.t_s < y.t_s || (x.t_s == y.t_s && x.pair < y.pair);
  }
  void far_place(size_t i, const FarEntry& e);
  void far_up(size_t i);
  void far_down(size_t i);
  void far_remove(int pair);
  std::vector<double> t_marked_;
  long long kicks_ = 0;
};

}  // namespace mast
