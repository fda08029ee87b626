#pragma once
// Re-approaches: every local minimum of a monitored pair's surface distance below the report
// distance, over a run of any length (days after the separation, one per orbit or more), each
// located between the samples of the step by the parabola through the three samples around it.

#include <vector>

namespace mast {

/// One local minimum of a pair's surface distance.
struct Reapproach {
  /// Time of the minimum, s (parabolic interpolation between the step's samples).
  double t_s = 0.0;
  /// Surface distance at the minimum, m: exact (GJK) when exact, else the bounding spheres' gap
  /// (a lower bound of it: the pair was beyond collision/near_distance_m).
  double distance_m = 0.0;
  bool exact = false;
  /// Relative speed of the two CoGs at the sample nearest the minimum, m/s.
  double rel_speed_mps = 0.0;
};

/// Finds the local minima in a pair's stream of samples. A minimum is the last sample of a
/// strict descent followed by a strict rise (equal samples are skipped); a change between exact
/// and bounding-sphere distances restarts the search, since the two differ by the bodies' shapes.
class ReapproachTracker {
 public:
  /// Feeds the sample at t_s. Returns true and fills *out when the previous sample was a local
  /// minimum below limit_m.
  bool add(double t_s, double distance_m, bool exact, double rel_speed_mps, double limit_m,
           Reapproach* out);

 private:
  struct Sample {
    double t_s, d_m, speed_mps;
    bool exact;
  };
  Sample before_{}, last_{};
  bool have_last_ = false, descending_ = false;
};

/// The vertex of the parabola through (t0, d0), (t1, d1), (t2, d2), with t0 < t1 < t2 and d1 at
/// or below d0 and d2; returns its time (within [t0, t2]) and sets *d_min (at most d1).
double parabola_minimum(double t0, double d0, double t1, double d1, double t2, double d2,
                        double* d_min);

}  // namespace mast
