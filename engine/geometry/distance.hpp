#pragma once
// Separation distance and closest points of convex shapes: GJK on the support functions of
// shape.hpp (geometry/gjk.hpp), refined on the shapes' own geometry where GJK stalls, and the
// least translation of overlapping shapes from libccd's MPR normal on.

#include <vector>

#include "core/types.hpp"
#include "geometry/shape.hpp"

namespace mast {

/// Signed distance between two placed convex shapes, with a point on each.
///
/// The sign convention is the same whether the shapes are apart or overlap:
/// point_b_m - point_a_m == distance_m * n, where n is the unit normal pointing from a to b.
struct DistanceResult {
  /// Separation, m: > 0 when the shapes are apart, 0 when they touch, and minus the
  /// penetration depth when they overlap.
  double distance_m = 0.0;
  /// When apart: the closest point of a, world, m. When overlapping: the contact position +
  /// depth / 2 along the normal (about the deepest point of a inside b).
  Vec3 point_a_m = Vec3::Zero();
  /// When apart: the closest point of b, world, m. When overlapping: the contact position -
  /// depth / 2 along the normal.
  Vec3 point_b_m = Vec3::Zero();
  /// True when the shapes share at least one point (touching or overlapping).
  bool intersecting = false;
  /// Support points of the Minkowski difference the first GJK run evaluated, including the
  /// first one (not those of the refinements):
  /// typically 2 to 6 between flat-faced shapes and spheres, 10 to 40 when a cylinder or cone
  /// is involved, up to about 80 for those near contact; at most 128.
  int iterations = 0;
};

/// Signed distance between two convex shapes (GJK with a signed-volumes sub-algorithm).
///
/// Separated shapes: GJK stops when its upper bound |v| and its lower bound v.w / |v| on the
/// distance agree within max(tolerance_m, 1e-12 |v|), so distance_m is within that of the
/// true distance even on curved shapes, where GJK converges only linearly. Where GJK stalls
/// before its bounds meet (a curved edge such as a cylinder's rim against a corner or a face,
/// whose support points jump across the normal: issue 16 d), alternating nearest points on
/// the shapes' own geometry (shape_closest_point_local) take over from GJK's pair until the
/// bounds meet; their points are then exact. The closest points otherwise lie within the
/// tolerance of the shapes' support planes normal to the separation; on a curved surface
/// their position along the surface is only known to about sqrt(2 radius tolerance_m), and
/// when distance_m is not much larger than tolerance_m the direction point_b_m - point_a_m
/// is not meaningful. A sphere enters GJK as its centre point and its radius is added
/// afterwards, so sphere contacts are as exact as flat ones.
/// Overlapping shapes: distance_m is minus the least translation of b that separates them,
/// found locally: from the best of libccd's MPR normal, GJK's last normals and the shapes' face
/// normals, b is moved out along the normal by the depth there plus 1e-6 m and the normal of
/// the moved pair's closest points is the next estimate (the depth along each normal is the
/// support gap, an upper bound on the least translation). Exact to 1e-9 m where one of the
/// two features in contact has a single normal there (a face, a cylinder's side, a sphere);
/// two curved edges crossing, or a corner on a rim, can leave it on a neighbouring local
/// minimum: measured up to 0.84 x the overlap deeper than the exact depth (a box corner on a
/// rim) and 0.09 x beyond the translation along the contact normal (a rim on a box edge;
/// test/geometry/touching_test.cpp).
/// Shapes whose poses are not finite give distance_m = NaN and intersecting = false.
/// Only the relative position a.pos_m - b.pos_m enters (formed once), so positions far from
/// the origin (an orbit) cost no accuracy beyond their own rounding.
/// @param tolerance_m Absolute distance tolerance, m. Usually 1e-9; it is never tighter than
/// the round-off of the shapes' coordinates (about 4e-15 times their size and distance).
DistanceResult shape_distance(const PlacedShape& a, const PlacedShape& b,
                              double tolerance_m = 1e-9);

/// Smallest signed distance between two compounds (lists) of placed convex shapes.
struct CompoundDistance {
  /// Smallest signed distance over all part pairs, m (see DistanceResult); +infinity when
  /// either compound is empty, NaN when a part's pose is not finite.
  double distance_m = 0.0;
  /// Indices of the closest parts in the two lists; -1 when either compound is empty.
  int part_a = -1;
  int part_b = -1;
  /// Closest (or deepest) points of those two parts, world, m.
  Vec3 point_a_m = Vec3::Zero();
  Vec3 point_b_m = Vec3::Zero();
};

/// Minimum of shape_distance (at its default tolerance) over every pair of a part of a and a
/// part of b.
///
/// Pairs are visited in increasing order of their bounding-sphere bound (centre distance
/// minus both shape_bounding_radius values), and the search stops once that bound exceeds
/// the best distance found; on a tie the pair visited first is kept.
CompoundDistance compound_distance(const std::vector<PlacedShape>& a,
                                   const std::vector<PlacedShape>& b);

}  // namespace mast
