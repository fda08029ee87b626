#pragma once
// The GJK iteration behind shape_distance (geometry/distance.hpp), for the refinements there:
// the core distance of two placed convex shapes given their relative position.

#include "core/types.hpp"
#include "geometry/shape.hpp"

namespace mast::gjk {

/// A placed shape with its rotation as a matrix; a sphere is its centre point (the core)
/// plus a margin, so that GJK meets no curved surface there and sphere contacts come out
/// exact.
struct Frame {
  const Shape* shape = nullptr;
  Mat3 rot = Mat3::Identity();
  double margin_m = 0.0;
};
Frame make_frame(const PlacedShape& p);

/// Support point of the core relative to the shape's origin, world axes.
Vec3 support_relative(const Frame& f, const Vec3& d);

/// What GJK found for the cores of a and b, a's origin at r_m from b's (a.pos - b.pos).
struct Result {
  /// The closest point of the Minkowski difference of the cores to the origin (core a
  /// minus core b), m; its norm is an upper bound on the core distance.
  Vec3 v = Vec3::Zero();
  /// The points of the cores it combines: a's relative to a's origin, b's to b's.
  Vec3 pa = Vec3::Zero();
  Vec3 pb = Vec3::Zero();
  /// The origin is within round-off of the simplex: the cores touch or overlap.
  bool touching = false;
  /// Stopped because the bounds met (or touching); false when it stalled (a repeated
  /// support point, no decrease, the iteration cap) with the bounds further apart.
  bool converged = false;
  /// The largest lower bound on the core distance seen, m, and the unit normal (from a to b)
  /// of the support planes that gave it.
  double lower_m = 0.0;
  Vec3 lower_dir = Vec3::Zero();
  int iterations = 0;
};
Result run(const Frame& fa, const Frame& fb, const Vec3& r_m, double tolerance_m);

}  // namespace mast::gjk
