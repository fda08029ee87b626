#include "geometry/shape.hpp"

#include <ccd/ccd.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mast {

const char* shape_kind_name(ShapeKind k) {
  switch (k) {
    case ShapeKind::kBox:
      return "box";
    case ShapeKind::kCylinder:
      return "cylinder";
    case ShapeKind::kHexPrism:
      return "hex_prism";
    case ShapeKind::kConeFrustum:
      return "cone_frustum";
    case ShapeKind::kSphere:
      return "sphere";
    case ShapeKind::kConvexHull:
      return "convex_hull";
  }
  return "unknown";
}

namespace {

// unit direction of the xy part of d, or +x when d is along z
Vec3 radial_dir(const Vec3& d) {
  const double n = std::hypot(d.x(), d.y());
  return n > 0.0 ? Vec3(d.x() / n, d.y() / n, 0.0) : Vec3::UnitX();
}

double sgn(double v) {
  return v >= 0.0 ? 1.0 : -1.0;
}

}  // namespace

Vec3 shape_support_local(const Shape& s, const Vec3& d) {
  switch (s.kind) {
    case ShapeKind::kBox:
      return Vec3(sgn(d.x()) * 0.5 * s.size_m.x(), sgn(d.y()) * 0.5 * s.size_m.y(),
                  sgn(d.z()) * 0.5 * s.size_m.z());
    case ShapeKind::kSphere: {
      const double n = d.norm();
      return n > 0.0 ? Vec3(s.radius_m * d / n) : Vec3(s.radius_m, 0, 0);
    }
    case ShapeKind::kCylinder:
      return s.radius_m * radial_dir(d) + Vec3(0, 0, sgn(d.z()) * 0.5 * s.height_m);
    case ShapeKind::kConeFrustum: {
      const Vec3 r = radial_dir(d);
      const Vec3 bottom = s.radius_bottom_m * r + Vec3(0, 0, -0.5 * s.height_m);
      const Vec3 top = s.radius_top_m * r + Vec3(0, 0, 0.5 * s.height_m);
      return top.dot(d) >= bottom.dot(d) ? top : bottom;
    }
    case ShapeKind::kHexPrism: {
      // the vertex of the hexagon farthest along d's xy part
      double best = -1e300;
      Vec3 v = Vec3::Zero();
      for (int k = 0; k < 6; ++k) {
        const double a = k * kPi / 3.0;
        const Vec3 p(s.radius_m * std::cos(a), s.radius_m * std::sin(a), 0.0);
        const double dot = p.x() * d.x() + p.y() * d.y();
        if (dot > best) {
          best = dot;
          v = p;
        }
      }
      v.z() = sgn(d.z()) * 0.5 * s.height_m;
      return v;
    }
    case ShapeKind::kConvexHull: {
      double best = -1e300;
      Vec3 v = Vec3::Zero();
      for (const Vec3& p : s.points_m) {
        const double dot = p.dot(d);
        if (dot > best) {
          best = dot;
          v = p;
        }
      }
      return v;
    }
  }
  return Vec3::Zero();
}

namespace {

// the point of the convex polygon q[0..n) (counter-clockwise) nearest to p, in 2D
Eigen::Vector2d closest_in_polygon(const Eigen::Vector2d* q, int n, const Eigen::Vector2d& p) {
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d out = p;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = q[k];
    const Eigen::Vector2d e = q[(k + 1) % n] - a;
    const Eigen::Vector2d ap = p - a;
    // a degenerate edge (a frustum's apex) is one of its end points
    if (!(e.squaredNorm() > 0.0)) continue;
    // outside this edge's line
    if (e.x() * ap.y() - e.y() * ap.x() < 0.0) inside = false;
    const double t = std::clamp(ap.dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d c = a + t * e;
    const double d = (p - c).squaredNorm();
    if (d < best) {
      best = d;
      out = c;
    }
  }
  return inside ? p : out;
}

}  // namespace

Vec3 shape_closest_point_local(const Shape& s, const Vec3& p) {
  switch (s.kind) {
    case ShapeKind::kBox:
      return p.cwiseMax(-0.5 * s.size_m).cwiseMin(0.5 * s.size_m);
    case ShapeKind::kSphere: {
      const double n = p.norm();
      return n > s.radius_m ? Vec3(p * (s.radius_m / n)) : p;
    }
    case ShapeKind::kCylinder: {
      // a disc times a segment: the nearest point of each
      const double rho = std::hypot(p.x(), p.y());
      const double k = rho > s.radius_m ? s.radius_m / rho : 1.0;
      return Vec3(k * p.x(), k * p.y(), std::clamp(p.z(), -0.5 * s.height_m, 0.5 * s.height_m));
    }
    case ShapeKind::kHexPrism: {
      // a hexagon times a segment
      Eigen::Vector2d q[6];
      for (int k = 0; k < 6; ++k)
        q[k] = s.radius_m * Eigen::Vector2d(std::cos(k * kPi / 3.0), std::sin(k * kPi / 3.0));
      const Eigen::Vector2d c = closest_in_polygon(q, 6, Eigen::Vector2d(p.x(), p.y()));
      return Vec3(c.x(), c.y(), std::clamp(p.z(), -0.5 * s.height_m, 0.5 * s.height_m));
    }
    case ShapeKind::kConeFrustum: {
      // a solid of revolution: the nearest point of its meridian section (a trapezoid in
      // radius and height), turned back to p's meridian
      const double rho = std::hypot(p.x(), p.y());
      const double hh = 0.5 * s.height_m;
      const Eigen::Vector2d q[4] = {
          {0.0, -hh}, {s.radius_bottom_m, -hh}, {s.radius_top_m, hh}, {0.0, hh}};
      const Eigen::Vector2d c = closest_in_polygon(q, 4, Eigen::Vector2d(rho, p.z()));
      const Vec3 dir = rho > 0.0 ? Vec3(p.x() / rho, p.y() / rho, 0.0) : Vec3::UnitX();
      return c.x() * dir + Vec3(0, 0, c.y());
    }
    case ShapeKind::kConvexHull:
      return p;
  }
  return p;
}

Vec3 shape_support_world(const PlacedShape& p, const Vec3& d) {
  const Vec3 local = p.quat.conjugate() * d;
  return p.pos_m + p.quat * shape_support_local(*p.shape, local);
}

double shape_bounding_radius(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kBox:
      return 0.5 * s.size_m.norm();
    case ShapeKind::kSphere:
      return s.radius_m;
    case ShapeKind::kCylinder:
    case ShapeKind::kHexPrism:
      return std::hypot(s.radius_m, 0.5 * s.height_m);
    case ShapeKind::kConeFrustum:
      return std::hypot(std::max(s.radius_bottom_m, s.radius_top_m), 0.5 * s.height_m);
    case ShapeKind::kConvexHull: {
      double r = 0.0;
      for (const Vec3& p : s.points_m) r = std::max(r, p.norm());
      return r;
    }
  }
  return 0.0;
}

double enclosing_radius(const std::vector<Shape>& shapes, const Vec3& c) {
  double r = 0.0;
  for (const Shape& s : shapes)
    r = std::max(r, (s.placement.pos_m - c).norm() + shape_bounding_radius(s));
  return r;
}

PlacedShape place_shape(const Shape& s, const Vec3& origin, const Quat& q) {
  return {&s, origin + q * s.placement.pos_m, q * s.placement.quat_child_to_parent};
}

namespace {

void ccd_support(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* p = static_cast<const PlacedShape*>(obj);
  const Vec3 v = shape_support_world(*p, Vec3(dir->v[0], dir->v[1], dir->v[2]));
  ccdVec3Set(out, v.x(), v.y(), v.z());
}

void ccd_center(const void* obj, ccd_vec3_t* out) {
  const auto* p = static_cast<const PlacedShape*>(obj);
  const Vec3 v = shape_center_world(*p);
  ccdVec3Set(out, v.x(), v.y(), v.z());
}

ccd_t make_ccd() {
  ccd_t c;
  CCD_INIT(&c);
  c.support1 = ccd_support;
  c.support2 = ccd_support;
  c.center1 = ccd_center;
  c.center2 = ccd_center;
  c.max_iterations = 200;
  c.mpr_tolerance = 1e-9;
  c.epa_tolerance = 1e-9;
  return c;
}

}  // namespace

bool shapes_intersect(const PlacedShape& a, const PlacedShape& b) {
  ccd_t c = make_ccd();
  return ccdGJKIntersect(&a, &b, &c) != 0;
}

Penetration shapes_penetration(const PlacedShape& a, const PlacedShape& b) {
  ccd_t c = make_ccd();
  ccd_real_t depth;
  ccd_vec3_t dir, pos;
  Penetration p;
  if (ccdMPRPenetration(&a, &b, &c, &depth, &dir, &pos) == 0) {
    p.intersecting = true;
    p.depth_m = depth;
    p.direction = Vec3(dir.v[0], dir.v[1], dir.v[2]);
    p.position_m = Vec3(pos.v[0], pos.v[1], pos.v[2]);
  }
  return p;
}

std::string shape_violation(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kBox:
      if (!(s.size_m.minCoeff() > 0.0)) return "every box size must be > 0";
      return {};
    case ShapeKind::kSphere:
      return s.radius_m > 0.0 ? "" : "radius_m must be > 0";
    case ShapeKind::kCylinder:
    case ShapeKind::kHexPrism:
      if (!(s.radius_m > 0.0)) return "radius_m must be > 0";
      return s.height_m > 0.0 ? "" : "height_m must be > 0";
    case ShapeKind::kConeFrustum:
      if (!(s.radius_bottom_m >= 0.0) || !(s.radius_top_m >= 0.0)) return "radii must be >= 0";
      if (!(s.radius_bottom_m + s.radius_top_m > 0.0)) return "one radius must be > 0";
      return s.height_m > 0.0 ? "" : "height_m must be > 0";
    case ShapeKind::kConvexHull:
      if (s.points_m.size() < 4) return "a convex hull needs at least 4 points";
      return {};
  }
  return {};
}

}  // namespace mast
