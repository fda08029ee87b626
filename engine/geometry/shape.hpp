#pragma once
// Convex shapes in a body frame (paper §3.6): box, cylinder, hexagonal prism, cone frustum,
// sphere, convex hull. Each is described in its own frame (axis of revolution or prism axis
// along z, centred on the origin) and placed in the body frame.

#include <string>
#include <vector>

#include "core/types.hpp"
#include "dynamics/mass_properties.hpp"

namespace mast {

enum class ShapeKind { kBox, kCylinder, kHexPrism, kConeFrustum, kSphere, kConvexHull };
const char* shape_kind_name(ShapeKind k);

/// One convex primitive. Sizes are full lengths, m.
struct Shape {
  ShapeKind kind = ShapeKind::kBox;
  /// Box: edge lengths along x, y, z, m.
  Vec3 size_m = Vec3::Ones();
  /// Cylinder, sphere, hexagonal prism (circumradius: centre to a vertex, a vertex on +x), m.
  double radius_m = 0.5;
  /// Cone frustum: radius at z = -height/2 and at z = +height/2, m.
  double radius_bottom_m = 0.5;
  double radius_top_m = 0.25;
  /// Cylinder, hexagonal prism, cone frustum: length along z, m.
  double height_m = 1.0;
  /// Convex hull: its points in the shape frame, m.
  std::vector<Vec3> points_m;
  /// The shape frame in the body frame.
  Placement placement;
};

/// The support point of a shape in direction d (shape frame): the farthest point along d.
Vec3 shape_support_local(const Shape& s, const Vec3& d);

/// The point of a shape nearest to p (shape frame), p itself when inside. Closed-form for
/// every kind but the convex hull (has_closest_point false), for which it returns p.
Vec3 shape_closest_point_local(const Shape& s, const Vec3& p);
inline bool has_closest_point(const Shape& s) {
  return s.kind != ShapeKind::kConvexHull;
}

/// A shape placed in the world: body pose (relative-frame position of the body-frame origin
/// and orientation body -> ECI) composed with the shape's placement.
struct PlacedShape {
  const Shape* shape = nullptr;
  Vec3 pos_m = Vec3::Zero();
  Quat quat = Quat::Identity();
};

/// Support point in world coordinates.
Vec3 shape_support_world(const PlacedShape& p, const Vec3& d);
/// Centre (origin of the shape frame) in world coordinates.
inline Vec3 shape_center_world(const PlacedShape& p) {
  return p.pos_m;
}

/// Radius of the smallest sphere about the shape-frame origin that encloses the shape, m.
double shape_bounding_radius(const Shape& s);
/// Radius of a sphere about a body-frame point that encloses every shape, m.
double enclosing_radius(const std::vector<Shape>& shapes, const Vec3& center_body_m);

/// Places a body's shape: body-frame origin at body_origin_m with orientation q_body.
PlacedShape place_shape(const Shape& s, const Vec3& body_origin_m, const Quat& q_body);

/// True when two placed shapes intersect (libccd's GJK intersection test).
bool shapes_intersect(const PlacedShape& a, const PlacedShape& b);

/// Penetration of two intersecting shapes (libccd MPR): depth, m, and direction from a to b.
struct Penetration {
  bool intersecting = false;
  double depth_m = 0.0;
  Vec3 direction = Vec3::Zero();
  Vec3 position_m = Vec3::Zero();
};
Penetration shapes_penetration(const PlacedShape& a, const PlacedShape& b);

/// An empty string when the shape's sizes are physical, else the rule that fails.
std::string shape_violation(const Shape& s);

}  // namespace mast
