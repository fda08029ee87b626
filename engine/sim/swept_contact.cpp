#include "sim/swept_contact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mast {

namespace {

// the rotation angle between two orientations (shorter arc), rad
double arc_rad(const Quat& q0, const Quat& q1) { return q0.angularDistance(q1); }

}  // namespace

BodyKinematics interpolate_kinematics(const BodyKinematics& k0, const BodyKinematics& k1,
                                      const Vec3& cog_body_m, double t0, double t1, double t) {
  const double h = t1 - t0;
  const double s = h > 0.0 ? std::clamp((t - t0) / h, 0.0, 1.0) : 1.0;
  const double s2 = s * s, s3 = s2 * s;
  // cubic Hermite basis and its derivative (per unit s)
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s,
               d11 = 3 * s2 - 2 * s;
  BodyKinematics k = s < 0.5 ? k0 : k1;
  k.cog_m = h00 * k0.cog_m + h10 * h * k0.vel_mps + h01 * k1.cog_m + h11 * h * k1.vel_mps;
  k.vel_mps = h > 0.0 ? Vec3((d00 * k0.cog_m + d01 * k1.cog_m) / h + d10 * k0.vel_mps +
                             d11 * k1.vel_mps)
                      : k1.vel_mps;
  k.quat = k0.quat.slerp(s, k1.quat).normalized();
  k.origin_m = k.cog_m - k.quat * cog_body_m;
  k.rate_eci_radps = (1.0 - s) * k0.rate_eci_radps + s * k1.rate_eci_radps;
  return k;
}

double swept_speed_bound(const BodyKinematics& a0, const BodyKinematics& a1,
                         const BodyKinematics& b0, const BodyKinematics& b1, double ra, double rb,
                         double t0, double t1) {
  const double h = t1 - t0;
  if (!(h > 0.0)) return 0.0;
  // the Hermite's derivative minus the chord velocity c is (1 - 4s + 3s^2)(v0 - c) +
  // (3s^2 - 2s)(v1 - c), both weights at most 1 in size on [0, 1]
  const Vec3 v0 = b0.vel_mps - a0.vel_mps, v1 = b1.vel_mps - a1.vel_mps;
  const Vec3 c = ((b1.cog_m - a1.cog_m) - (b0.cog_m - a0.cog_m)) / h;
  const double lin = c.norm() + (v0 - c).norm() + (v1 - c).norm();
  return lin + arc_rad(a0.quat, a1.quat) / h * ra + arc_rad(b0.quat, b1.quat) / h * rb;
}

SweptContact swept_contact(const BodyKinematics& a0, const BodyKinematics& a1,
                           const BodyKinematics& b0, const BodyKinematics& b1,
                           const BodyGeometry& ga, const BodyGeometry& gb, double t0, double t1,
                           double threshold_m, const PairDistance& distance,
                           int max_evaluations) {
  SweptContact out;
  const double bound = swept_speed_bound(a0, a1, b0, b1, ga.radius_m, gb.radius_m, t0, t1);
  if (!(t1 > t0) || !(bound > 0.0)) return out;
  // the step's start was checked already: advance from there
  double t = t0;
  double d = distance(a0, b0);
  ++out.evaluations;
  while (true) {
    if (!std::isfinite(d)) return out;
    const double dt = (d - 0.5 * threshold_m) / bound;
    if (t + dt >= t1) return out;
    t += std::max(dt, 0.0);
    out.a = interpolate_kinematics(a0, a1, ga.cog_body_m, t0, t1, t);
    out.b = interpolate_kinematics(b0, b1, gb.cog_body_m, t0, t1, t);
    d = distance(out.a, out.b);
    if (++out.evaluations > max_evaluations)
      throw std::runtime_error("the swept test took more than " +
                               std::to_string(max_evaluations) + " distance evaluations");
    if (d <= threshold_m) {
      out.hit = true;
      out.t_s = t;
      out.distance_m = d;
      return out;
    }
  }
}

}  // namespace mast
