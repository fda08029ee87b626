#include "sim/reapproach.hpp"

#include <algorithm>
#include <cmath>

namespace mast {

double parabola_minimum(double t0, double d0, double t1, double d1, double t2, double d2,
                        double* d_min) {
  // divided differences: d(t) = d1 + s (t - t1) + c (t - t1)^2 through the three samples
  const double h0 = t0 - t1, h2 = t2 - t1;
  const double c = ((d0 - d1) / h0 - (d2 - d1) / h2) / (h0 - h2);
  const double s = (d0 - d1) / h0 - c * h0;
  if (!(c > 0.0)) {
    *d_min = d1;
    return t1;
  }
  const double t = std::clamp(t1 - s / (2.0 * c), t0, t2);
  *d_min = std::min(d1, d1 + s * (t - t1) + c * (t - t1) * (t - t1));
  return t;
}

bool ReapproachTracker::add(double t_s, double distance_m, bool exact, double rel_speed_mps,
                            double limit_m, Reapproach* out) {
  const Sample now{t_s, distance_m, rel_speed_mps, exact};
  if (!std::isfinite(distance_m)) {
    have_last_ = descending_ = false;
    return false;
  }
  if (!have_last_ || exact != last_.exact) {
    last_ = now;
    have_last_ = true;
    descending_ = false;
    return false;
  }
  if (distance_m == last_.d_m) return false;
  bool found = false;
  if (distance_m < last_.d_m) {
    before_ = last_;
    descending_ = true;
  } else if (descending_) {
    descending_ = false;
    if (last_.d_m < limit_m) {
      out->exact = exact;
      out->rel_speed_mps = last_.speed_mps;
      out->t_s = parabola_minimum(before_.t_s, before_.d_m, last_.t_s, last_.d_m, t_s, distance_m,
                                  &out->distance_m);
      found = true;
    }
  }
  last_ = now;
  return found;
}

}  // namespace mast
