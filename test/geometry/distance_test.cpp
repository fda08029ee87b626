#include "geometry/distance.hpp"

#include <doctest/doctest.h>

#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace mast;
using mast::test::box;
using mast::test::revolved;
using mast::test::sphere;

namespace {

Shape frustum(double r_bottom, double r_top, double h) {
  Shape s;
  s.kind = ShapeKind::kConeFrustum;
  s.radius_bottom_m = r_bottom;
  s.radius_top_m = r_top;
  s.height_m = h;
  return s;
}

// the corner tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1), scaled
Shape tetrahedron(double edge) {
  Shape s;
  s.kind = ShapeKind::kConvexHull;
  s.points_m = {Vec3::Zero(), edge * Vec3::UnitX(), edge * Vec3::UnitY(), edge * Vec3::UnitZ()};
  return s;
}

PlacedShape at(const Shape& s, const Vec3& pos, const Quat& q = Quat::Identity()) {
  return place_shape(s, pos, q);
}

Quat about(const Vec3& axis, double angle_rad) {
  return Quat(Eigen::AngleAxisd(angle_rad, axis.normalized()));
}

// a rigid motion of the whole scene
struct Motion {
  Quat q = Quat::Identity();
  Vec3 t = Vec3::Zero();
  PlacedShape operator()(const PlacedShape& p) const {
    return {p.shape, q * p.pos_m + t, (q * p.quat).normalized()};
  }
  Vec3 point(const Vec3& p) const { return q * p + t; }
};

// support value h(d) = max over the shape of d.x, written from each primitive's definition
// (not through shape_support_local), shape frame
double support_value_local(const Shape& s, const Vec3& d) {
  const double dxy = std::hypot(d.x(), d.y());
  switch (s.kind) {
    case ShapeKind::kBox:
      return 0.5 * d.cwiseAbs().dot(s.size_m);
    case ShapeKind::kSphere:
      return s.radius_m * d.norm();
    case ShapeKind::kCylinder:
      return s.radius_m * dxy + 0.5 * s.height_m * std::abs(d.z());
    case ShapeKind::kConeFrustum:
      return std::max(s.radius_bottom_m * dxy - 0.5 * s.height_m * d.z(),
                      s.radius_top_m * dxy + 0.5 * s.height_m * d.z());
    case ShapeKind::kHexPrism: {
      double best = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < 6; ++k)
        best = std::max(
            best, s.radius_m * (std::cos(k * kPi / 3) * d.x() + std::sin(k * kPi / 3) * d.y()));
      return best + 0.5 * s.height_m * std::abs(d.z());
    }
    case ShapeKind::kConvexHull: {
      double best = -std::numeric_limits<double>::infinity();
      for (const Vec3& p : s.points_m) best = std::max(best, p.dot(d));
      return best;
    }
  }
  return 0.0;
}

double support_value(const PlacedShape& p, const Vec3& d) {
  return d.dot(p.pos_m) + support_value_local(*p.shape, p.quat.conjugate() * d);
}

// gap along unit u from a to b: min over b of u.x minus max over a of u.x; the distance is
// the maximum of this over all u, so every u gives a lower bound
double separation_along(const PlacedShape& a, const PlacedShape& b, const Vec3& u) {
  return -support_value(b, -u) - support_value(a, u);
}

// point-in-shape test from each primitive's definition, shape frame
bool contains_local(const Shape& s, const Vec3& p, double tol) {
  const double rxy = std::hypot(p.x(), p.y());
  switch (s.kind) {
    case ShapeKind::kBox:
      return ((p.cwiseAbs() - 0.5 * s.size_m).array() <= tol).all();
    case ShapeKind::kSphere:
      return p.norm() <= s.radius_m + tol;
    case ShapeKind::kCylinder:
      return rxy <= s.radius_m + tol && std::abs(p.z()) <= 0.5 * s.height_m + tol;
    case ShapeKind::kConeFrustum: {
      const double f = p.z() / s.height_m + 0.5;
      const double r = s.radius_bottom_m + f * (s.radius_top_m - s.radius_bottom_m);
      // distance outside the slanted side, measured along its normal
      const double slope = (s.radius_top_m - s.radius_bottom_m) / s.height_m;
      return std::abs(p.z()) <= 0.5 * s.height_m + tol &&
             (rxy - r) / std::sqrt(1.0 + slope * slope) <= tol;
    }
    case ShapeKind::kHexPrism: {
      // the six faces have normals at 30 + 60 k deg, at the apothem
      for (int k = 0; k < 6; ++k) {
        const double a = kPi / 6 + k * kPi / 3;
        if (std::cos(a) * p.x() + std::sin(a) * p.y() > s.radius_m * std::cos(kPi / 6) + tol)
          return false;
      }
      return std::abs(p.z()) <= 0.5 * s.height_m + tol;
    }
    case ShapeKind::kConvexHull: {
      // barycentric coordinates in a four-point hull (a tetrahedron)
      const std::vector<Vec3>& q = s.points_m;
      Mat3 m;
      m << q[1] - q[0], q[2] - q[0], q[3] - q[0];
      const Vec3 l = m.inverse() * (p - q[0]);
      const double scale = m.colwise().norm().maxCoeff();
      return (l.array() >= -tol / scale).all() && l.sum() <= 1.0 + tol / scale;
    }
  }
  return false;
}

bool contains(const PlacedShape& s, const Vec3& p_world, double tol) {
  return contains_local(*s.shape, s.quat.conjugate() * (p_world - s.pos_m), tol);
}

// distance tolerance the tests ask shape_distance for, and hold it to
constexpr double kTol = 1e-9;

// errors of each analytic case, for the report message
struct CaseErrors {
  const char* name;
  double distance_m = 0.0;
  double point_m = 0.0;
  int iterations = 0;
};
std::vector<CaseErrors> g_cases;

// checks one separated analytic case, swapped, and moved rigidly: the distance within kTol,
// the normal from a to b within normal_tol, and the closest points (when pa, pb are given,
// i.e. unique) within point_tol. Achieved: every distance within 1e-9 m (the tolerance asked
// for; measured worst 1.8e-10 m, on the tilted cylinder rim; 1e-13 m or better elsewhere).
// Flat contacts and spheres (a point core plus a margin) give points exact to 1e-12 m; on a
// curved surface of radius R, a distance tolerance of 1e-9 m places the point only within
// about sqrt(2 R 1e-9) ~ 3e-5 m along the surface, so those cases allow 1e-4 m.
void check_pair(const char* name, const PlacedShape& a, const PlacedShape& b, double d_exact,
                const Vec3& n_exact, const Vec3* pa, const Vec3* pb, double normal_tol,
                double point_tol) {
  CAPTURE(name);
  CaseErrors errors{name};
  const Motion motions[2] = {
      Motion{}, Motion{about(Vec3(0.3, -0.7, 0.2), 1.234).normalized(), Vec3(12.3, -4.5, 6.7)}};
  for (const Motion& m : motions) {
    const PlacedShape ma = m(a);
    const PlacedShape mb = m(b);
    const DistanceResult r = shape_distance(ma, mb, kTol);
    const DistanceResult s = shape_distance(mb, ma, kTol);
    CHECK(!r.intersecting);
    CHECK(std::abs(r.distance_m - d_exact) <= kTol);
    errors.distance_m = std::max(errors.distance_m, std::abs(r.distance_m - d_exact));
    errors.iterations = std::max(errors.iterations, r.iterations);
    // the points are on the shapes, |pa - pb| is the distance, and each point is on its
    // shape's support plane normal to the separation
    CHECK(contains(ma, r.point_a_m, 1e-12));
    CHECK(contains(mb, r.point_b_m, 1e-12));
    const Vec3 ab = r.point_b_m - r.point_a_m;
    CHECK(std::abs(ab.norm() - r.distance_m) <= 1e-12);
    const Vec3 u = ab / ab.norm();
    CHECK(support_value(ma, u) - u.dot(r.point_a_m) <= kTol);
    CHECK(support_value(mb, -u) + u.dot(r.point_b_m) <= kTol);
    CHECK((u - m.q * n_exact).norm() <= normal_tol);
    if (pa != nullptr) {
      const double e =
          std::max((r.point_a_m - m.point(*pa)).norm(), (r.point_b_m - m.point(*pb)).norm());
      CHECK(e <= point_tol);
      errors.point_m = std::max(errors.point_m, e);
    }
    // symmetry: the same distance, the points swap
    CHECK(std::abs(s.distance_m - r.distance_m) <= 1e-12);
    CHECK((s.point_a_m - r.point_b_m).norm() <= std::max(point_tol, 1e-12));
    CHECK((s.point_b_m - r.point_a_m).norm() <= std::max(point_tol, 1e-12));
  }
  g_cases.push_back(errors);
}

// a deterministic uniform number in [0, 1)
struct Rng : test::Rng {
  Rng() : test::Rng(20240611) {}
  Shape primitive() {
    switch (gen() % 6) {
      case 0:
        return box(Vec3(uniform(0.1, 2), uniform(0.1, 2), uniform(0.1, 2)));
      case 1:
        return revolved(ShapeKind::kCylinder, uniform(0.1, 1), uniform(0.1, 2));
      case 2:
        return revolved(ShapeKind::kHexPrism, uniform(0.1, 1), uniform(0.1, 2));
      case 3:
        return frustum(uniform(0.0, 1), uniform(0.05, 1), uniform(0.1, 2));
      case 4:
        return sphere(uniform(0.1, 1));
      default:
        return tetrahedron(uniform(0.2, 2));
    }
  }
};

}  // namespace

TEST_CASE("distance: analytic separated cases") {
  g_cases.clear();
  const double s2 = std::sqrt(2.0);
  const double s3 = std::sqrt(3.0);
  const Shape cube = box(Vec3(1, 1, 1));

  {  // sphere-sphere
    const Shape a = sphere(0.5);
    const Shape b = sphere(0.3);
    const Vec3 c(1, 2, 2);  // |c| = 3
    const Vec3 pa = 0.5 * c / 3, pb = c - 0.3 * c / 3;
    check_pair("sphere-sphere", at(a, Vec3::Zero()), at(b, c, about(Vec3(1, 1, 0), 0.4)), 2.2,
               c / 3, &pa, &pb, 1e-12, 1e-12);
  }
  {  // box-box face-face
    // faces x = 0.5 and x = 2.5 overlap in y and z: the points are not unique
    const Shape a = box(Vec3(1, 2, 3));
    check_pair("box face-face", at(a, Vec3::Zero()), at(cube, Vec3(3, 0.2, 0.1)), 2.0,
               Vec3::UnitX(), nullptr, nullptr, 1e-12, 0);
  }
  {  // box-box edge-edge
    // a, turned 45 deg about z, has an edge along z at y = sqrt2/2; b, turned 45 deg about x,
    // has an edge along x at y = 2 - sqrt2/2: crossed edges, one pair of closest points
    const PlacedShape a = at(cube, Vec3::Zero(), about(Vec3::UnitZ(), kPi / 4));
    const PlacedShape b = at(cube, Vec3(0.1, 2, 0.2), about(Vec3::UnitX(), kPi / 4));
    const Vec3 pa(0, s2 / 2, 0.2), pb(0, 2 - s2 / 2, 0.2);
    check_pair("box edge-edge", a, b, 2 - s2, Vec3::UnitY(), &pa, &pb, 1e-12, 1e-12);
  }
  {  // box-box vertex-face
    // b's vertex (1,1,1)/2 turned to point along -x, at sqrt3/2 from b's centre
    const Quat q = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitX());
    const Vec3 cb(3, 0.1, -0.2);
    const Vec3 pb = cb - Vec3(s3 / 2, 0, 0), pa(0.5, 0.1, -0.2);
    check_pair("box vertex-face", at(cube, Vec3::Zero()), at(cube, cb, q), 2.5 - s3 / 2,
               Vec3::UnitX(), &pa, &pb, 1e-12, 1e-12);
  }
  {  // cylinder side to box face
    // the side line x = 0.5, y = 0 faces the box face x = 1.5 over z in [-0.2, 0.8]
    const Shape c = revolved(ShapeKind::kCylinder, 0.5, 2.0);
    check_pair("cylinder side-box face", at(c, Vec3::Zero()), at(cube, Vec3(2, 0, 0.3)), 1.0,
               Vec3::UnitX(), nullptr, nullptr, 1e-5, 0);
  }
  {  // cylinder rim to box face and edge
    // a cylinder tilted 30 deg about y reaches 0.5 (sin 30 + cos 30) down along -z, at one
    // point of its bottom rim
    const double t = kPi / 6;
    const Shape c = revolved(ShapeKind::kCylinder, 0.5, 1.0);
    const PlacedShape pc = at(c, Vec3::Zero(), about(Vec3::UnitY(), t));
    const Vec3 rim(0.5 * (std::cos(t) - std::sin(t)), 0, -0.5 * (std::cos(t) + std::sin(t)));
    // a wide box face at z = -1.5
    const Shape slab = box(Vec3(4, 4, 1));
    const Vec3 pf(rim.x(), 0, -1.5);
    check_pair("cylinder rim-box face", pc, at(slab, Vec3(0.1, 0.2, -2)), rim.z() + 1.5,
               -Vec3::UnitZ(), &rim, &pf, 1e-4, 1e-4);
    // a bar turned 45 deg about x: its top edge runs along x at y = 0, z = -2 + sqrt2/2
    const Shape bar = box(Vec3(4, 1, 1));
    const Vec3 pe(rim.x(), 0, -2 + s2 / 2);
    check_pair("cylinder rim-box edge", pc,
               at(bar, Vec3(0.3, 0, -2), about(Vec3::UnitX(), kPi / 4)), rim.z() - pe.z(),
               -Vec3::UnitZ(), &rim, &pe, 1e-4, 1e-4);
  }
  {  // hexagonal prism to box across a face and a vertex
    // vertices at 0, 60, ... deg, so +y crosses a flat face (apothem R cos 30) and +x a vertex
    const Shape h = revolved(ShapeKind::kHexPrism, 1.0, 1.0);
    check_pair("hex face-box", at(h, Vec3::Zero()), at(cube, Vec3(0.1, 3, 0)),
               2.5 - std::cos(kPi / 6), Vec3::UnitY(), nullptr, nullptr, 1e-12, 0);
    check_pair("hex vertex-box", at(h, Vec3::Zero()), at(cube, Vec3(3, 0.05, 0.1)), 1.5,
               Vec3::UnitX(), nullptr, nullptr, 1e-12, 0);
    // a bar along y turned 45 deg about y: its edge along y at x = 2 crosses the prism's
    // vertical edge at x = 1, one pair of closest points
    const Shape bar = box(Vec3(0.2, 1, 0.2));
    const Vec3 pa(1, 0, 0.1), pb(2, 0, 0.1);
    check_pair("hex vertex-box edge", at(h, Vec3::Zero()),
               at(bar, Vec3(2 + 0.1 * s2, 0.05, 0.1), about(Vec3::UnitY(), kPi / 4)), 1.0,
               Vec3::UnitX(), &pa, &pb, 1e-12, 1e-12);
  }
  {  // cone frustum to sphere
    const Shape f = frustum(1.0, 0.5, 1.0);
    const Shape s = sphere(0.3);
    // above the top disc
    check_pair("frustum top-sphere", at(f, Vec3::Zero()), at(s, Vec3(0.1, -0.2, 3)), 2.2,
               Vec3::UnitZ(), nullptr, nullptr, 1e-12, 0);
    // beside the slanted side, off the middle of the generator (1,0,-0.5)-(0.5,0,0.5)
    const Vec3 mid(0.75, 0, 0), n = Vec3(2, 0, 1).normalized();
    const Vec3 pb = mid + 0.7 * n;
    check_pair("frustum side-sphere", at(f, Vec3::Zero()), at(s, mid + 1.0 * n), 0.7, n, &mid, &pb,
               1e-12, 1e-12);
  }
  {  // convex hull (tetrahedron) to sphere
    const Shape t = tetrahedron(1.0);
    const Shape s = sphere(0.2);
    // off the slanted face x + y + z = 1, closest at its centroid
    const Vec3 pa = Vec3::Ones() / 3, n = Vec3::Ones() / s3;
    const Vec3 pb = Vec3::Ones() - 0.2 * n;
    check_pair("hull face-sphere", at(t, Vec3::Zero()), at(s, Vec3::Ones()), 2 / s3 - 0.2, n, &pa,
               &pb, 1e-12, 1e-12);
    // off the corner at the origin
    const Vec3 c(-1, -2, -2);
    const Vec3 o = Vec3::Zero(), pc = c - 0.2 * c / 3;
    check_pair("hull vertex-sphere", at(t, Vec3::Zero()), at(s, c), 2.8, c / 3, &o, &pc, 1e-12,
               1e-12);
  }

  // the errors of every case above
  std::ostringstream report;
  report << "analytic cases (distance error, closest-point error, max iterations):";
  double worst_m = 0.0;
  for (const CaseErrors& e : g_cases) {
    report << "\n  " << e.name << ": " << e.distance_m << " m, " << e.point_m << " m, "
           << e.iterations;
    worst_m = std::max(worst_m, e.distance_m);
  }
  MESSAGE(report.str());
  CHECK(g_cases.size() == 14);
  CHECK(worst_m <= kTol);
}

TEST_CASE("distance: overlapping boxes give minus the penetration depth") {
  const Shape cube = box(Vec3(1, 1, 1));
  const Shape wide = box(Vec3(2, 1, 1));
  struct Case {
    const Shape* a;
    const Shape* b;
    Vec3 pos_b;
    double depth_m;
    Vec3 normal;
  };
  // least overlap along x (0.2 m) and along y (0.05 m)
  const Case cases[] = {{&cube, &cube, Vec3(0.8, 0.1, 0.05), 0.2, Vec3::UnitX()},
                        {&wide, &cube, Vec3(0.3, 0.95, 0), 0.05, Vec3::UnitY()}};
  const Motion m{about(Vec3(1, 2, 3), 0.7), Vec3(-3, 5, 1)};
  for (const Case& c : cases) {
    const PlacedShape a = m(at(*c.a, Vec3::Zero()));
    const PlacedShape b = m(at(*c.b, c.pos_b));
    const DistanceResult r = shape_distance(a, b);
    CHECK(r.intersecting);
    CHECK(std::abs(r.distance_m + c.depth_m) <= 1e-6);
    // the signed convention: point_b - point_a == distance * (normal from a to b)
    CHECK((r.point_b_m - r.point_a_m - r.distance_m * (m.q * c.normal)).norm() <= 1e-6);
    // moving b out by the depth and 1 mm more leaves 1 mm between them
    const Vec3 out = -(r.distance_m - 1e-3) * (m.q * c.normal);
    const DistanceResult apart = shape_distance(a, PlacedShape{b.shape, b.pos_m + out, b.quat});
    CHECK(!apart.intersecting);
    CHECK(std::abs(apart.distance_m - 1e-3) <= 1e-6);
  }
  // touching faces count as intersecting, at distance 0
  const DistanceResult t = shape_distance(at(cube, Vec3::Zero()), at(cube, Vec3(1.0, 0.3, 0.2)));
  CHECK(std::abs(t.distance_m) <= 1e-12);
}

TEST_CASE("distance: random primitive pairs against support-function bounds") {
  // For each random pair that GJK reports apart, two independent facts pin the true distance:
  // its points lie in their shapes (tested from each primitive's definition), so the true
  // distance is <= |pa - pb|; and the gap of the support functions along u = (pb - pa)/|..|
  // is a lower bound on it. Both must agree with distance_m within 1e-9 m. Also no sampled
  // direction may show a gap larger than distance_m (2000 directions per pose).
  Rng rng;
  std::vector<Vec3> dirs(2000);
  for (Vec3& d : dirs) d = rng.unit();
  int apart = 0, overlapping = 0, iterations_sum = 0, iterations_max = 0, near_sum = 0,
      near_max = 0;
  double worst_gap_m = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const Shape sa = rng.primitive();
    const Shape sb = rng.primitive();
    const Vec3 ca(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec3 cb = ca + rng.uniform(0.0, 4.0) * rng.unit();
    const PlacedShape a = at(sa, ca, rng.rotation());
    const PlacedShape b = at(sb, cb, rng.rotation());
    const DistanceResult r = shape_distance(a, b, kTol);
    const std::string kinds =
        std::string(shape_kind_name(sa.kind)) + " to " + shape_kind_name(sb.kind);
    CAPTURE(i);
    CAPTURE(kinds);
    double sampled_m = -std::numeric_limits<double>::infinity();
    for (const Vec3& d : dirs) sampled_m = std::max(sampled_m, separation_along(a, b, d));
    iterations_sum += r.iterations;
    iterations_max = std::max(iterations_max, r.iterations);
    if (r.intersecting) {
      ++overlapping;
      CHECK(r.distance_m <= 0.0);
      CHECK(shapes_intersect(a, b));
      CHECK(sampled_m <= kTol);
      continue;
    }
    ++apart;
    CHECK(r.distance_m > 0.0);
    CHECK(contains(a, r.point_a_m, 1e-12));
    CHECK(contains(b, r.point_b_m, 1e-12));
    const Vec3 ab = r.point_b_m - r.point_a_m;
    CHECK(std::abs(ab.norm() - r.distance_m) <= 1e-12);
    const double lower_m = separation_along(a, b, ab / ab.norm());
    CHECK(lower_m >= r.distance_m - kTol);
    worst_gap_m = std::max(worst_gap_m, r.distance_m - lower_m);
    CHECK(sampled_m <= r.distance_m + 1e-12);
    CHECK(!shapes_intersect(a, b));

    // near contact: b moved towards a along n = (pb - pa) / distance to leave target_m. The
    // true distance fell by exactly the move, from at least distance - 1e-9 m, so it is now
    // at least target - 1e-9 m; and the moved points are target apart, so it is at most
    // target. (The direction certificate above is ill-conditioned this close.)
    const double target_m = std::pow(10.0, -rng.uniform(3.0, 9.0));
    const PlacedShape near_b{b.shape, b.pos_m - (r.distance_m - target_m) * (ab / r.distance_m),
                             b.quat};
    const DistanceResult q = shape_distance(a, near_b, kTol);
    CHECK(!q.intersecting);
    CHECK(q.distance_m >= target_m - kTol);
    CHECK(q.distance_m <= target_m + kTol);
    CHECK(contains(a, q.point_a_m, 1e-12));
    CHECK(contains(near_b, q.point_b_m, 1e-12));
    near_sum += q.iterations;
    near_max = std::max(near_max, q.iterations);
  }
  MESSAGE("random pairs: " << apart << " apart, " << overlapping << " overlapping; worst "
                           << "upper - lower bound " << worst_gap_m << " m; iterations mean "
                           << static_cast<double>(iterations_sum) / 1000 << ", max "
                           << iterations_max << "; near contact: mean "
                           << static_cast<double>(near_sum) / apart << ", max " << near_max);
  CHECK(apart > 300);
  CHECK(overlapping > 100);
}

TEST_CASE("compound distance: the minimum over part pairs") {
  Rng rng;
  const std::vector<Shape> shapes_a = {box(Vec3(1, 0.2, 0.3)), box(Vec3(0.5, 0.5, 0.5)),
                                       box(Vec3(0.1, 2, 0.1))};
  const std::vector<Shape> shapes_b = {box(Vec3(0.3, 0.3, 0.3)), box(Vec3(2, 0.1, 0.4)),
                                       box(Vec3(0.6, 0.7, 0.2)), box(Vec3(0.2, 0.2, 1.5))};
  for (int trial = 0; trial < 50; ++trial) {
    // parts scattered around each compound's centre, the centres 1 to 5 m apart
    const Vec3 center_b = rng.uniform(1.0, 5.0) * rng.unit();
    std::vector<PlacedShape> a, b;
    for (const Shape& s : shapes_a) a.push_back(at(s, 1.2 * rng.unit(), rng.rotation()));
    for (const Shape& s : shapes_b) b.push_back(at(s, center_b + 1.2 * rng.unit(), rng.rotation()));
    double best = std::numeric_limits<double>::infinity();
    int best_i = -1, best_j = -1;
    for (size_t i = 0; i < a.size(); ++i)
      for (size_t j = 0; j < b.size(); ++j) {
        const double d = shape_distance(a[i], b[j]).distance_m;
        if (d < best) {
          best = d;
          best_i = static_cast<int>(i);
          best_j = static_cast<int>(j);
        }
      }
    const CompoundDistance c = compound_distance(a, b);
    CAPTURE(trial);
    CHECK(c.distance_m == best);
    CHECK(c.part_a == best_i);
    CHECK(c.part_b == best_j);
    const DistanceResult r = shape_distance(a[c.part_a], b[c.part_b]);
    CHECK(c.point_a_m == r.point_a_m);
    CHECK(c.point_b_m == r.point_b_m);
  }
  const CompoundDistance none = compound_distance({}, {});
  CHECK(std::isinf(none.distance_m));
  CHECK(none.part_a == -1);
}

TEST_CASE("distance: a pose that is not finite gives NaN") {
  const Shape cube = box(Vec3(1, 1, 1));
  const PlacedShape ok = at(cube, Vec3::Zero());
  const PlacedShape bad = at(cube, Vec3(std::nan(""), 0, 0));
  const DistanceResult r = shape_distance(ok, bad);
  CHECK(std::isnan(r.distance_m));
  CHECK(!r.intersecting);
  CHECK(std::isnan(compound_distance({ok}, {ok, bad}).distance_m));
}
