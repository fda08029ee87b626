#include "geometry/distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geometry/gjk.hpp"

namespace mast {

namespace {

using gjk::Frame;

// the offset beyond the estimated depth by which an overlapping b is moved out along a trial
// normal, m: small against the radii of curvature met (cm and up), so that the normal of the
// moved pair is close to that of the least translation, large against round-off
constexpr double kOutsideM = 1e-6;
// alternating nearest points: steps at most (they finish at once where one of the closest
// features is a corner or flat; between two curved ones at a small gap they crawl, but there
// GJK has met its bounds already)
constexpr int kMaxRefineSteps = 64;

bool pose_finite(const PlacedShape& p) {
  return all_finite(p.pos_m) && p.quat.coeffs().allFinite();
}

// two placed shapes in a's origin frame: a at the origin, b's origin at -r
struct Pair {
  Frame fa;
  Frame fb;
  Vec3 r = Vec3::Zero();
  // both have closed-form nearest points (every kind but the convex hull)
  bool projects = false;

  // the gap along unit u (from a to b) between the support planes of the whole shapes
  // normal to u: a lower bound on the signed distance, equal to it at the best u
  double separation(const Vec3& u) const {
    const Vec3 w = gjk::support_relative(fa, u) - gjk::support_relative(fb, -u) + r;
    return -u.dot(w) - fa.margin_m - fb.margin_m;
  }
  // the nearest points of the cores (a sphere's is its centre), a's origin frame
  Vec3 nearest_a(const Vec3& p) const {
    if (fa.margin_m > 0.0) return Vec3::Zero();
    return fa.rot * shape_closest_point_local(*fa.shape, fa.rot.transpose() * p);
  }
  Vec3 nearest_b(const Vec3& p) const {
    if (fb.margin_m > 0.0) return -r;
    return fb.rot * shape_closest_point_local(*fb.shape, fb.rot.transpose() * (p + r)) - r;
  }
};

// Alternating nearest points on the shapes' own geometry from a pair pa (of a), pb (of b) of
// separated shapes' cores (a sphere's centre, the whole shape otherwise; lower_m a lower bound
// on the cores' distance), a's origin frame: each step keeps a pair of points of the cores
// (|pb - pa| an upper bound on their distance) and tests the gap along its direction (a lower
// bound), until they agree within tolerance_m. Where GJK stalls (a curved edge against a
// corner or a face, whose support points jump across the normal) this converges at once or
// linearly, and its points are exact.
void refine_apart(const Pair& p, Vec3& pa, Vec3& pb, double& lower_m, Vec3& lower_dir,
                  double tolerance_m) {
  double best = (pb - pa).norm();
  // the gap along the pair's own direction, which may be the better lower bound
  const double margin_m = p.fa.margin_m + p.fb.margin_m;
  auto test_direction = [&](const Vec3& qa, const Vec3& qb, double d) {
    const Vec3 u = (qb - qa) / d;
    const double sep_m = p.separation(u) + margin_m;
    if (sep_m > lower_m) {
      lower_m = sep_m;
      lower_dir = u;
    }
  };
  if (best > 0.0) test_direction(pa, pb, best);
  for (int k = 0; k < kMaxRefineSteps; ++k) {
    if (best - lower_m <= std::max(tolerance_m, 1e-12 * best)) return;
    const Vec3 qb = p.nearest_b(pa);
    const Vec3 qa = p.nearest_a(qb);
    const double d = (qb - qa).norm();
    if (d > 0.0) test_direction(qa, qb, d);
    if (!(d < best)) return;
    pa = qa;
    pb = qb;
    best = d;
    if (d == 0.0) return;
  }
}

// GJK's closest points of the cores, a's origin frame, and its lower bound on their
// distance; false when the cores are not apart by more than the margins
struct Apart {
  Vec3 pa;
  Vec3 pb;
  double lower_m;
  Vec3 lower_dir;
  int iterations;
};
bool closest_apart(const Pair& p, double tolerance_m, Apart* out) {
  const gjk::Result g = gjk::run(p.fa, p.fb, p.r, tolerance_m);
  out->iterations = g.iterations;
  const double core_m = g.v.norm();
  const double margin_m = p.fa.margin_m + p.fb.margin_m;
  if (g.touching || !(core_m > margin_m)) return false;
  out->pa = g.pa;
  out->pb = g.pb - p.r;
  out->lower_m = g.lower_m;
  out->lower_dir = g.lower_dir;
  return true;
}

// Overlapping shapes: the least translation of b that separates them, from the normal
// estimate u (from a to b): b moved out along u by the depth there plus kOutsideM, the
// normal of the moved pair's closest points is the next estimate; the depth along each,
// max over a - b (the support gap), is an upper bound on the least translation and equal to
// it at its normal. Converges to the least translation when the two features' normal cones
// share one direction (a face, a cylinder side or a sphere on anything; two rims or edges
// crossing), each step shrinking the normal's error by about (depth + kOutsideM) / (radius
// of curvature). Returns the depth, and sets u to its normal and c to the contact position.
double least_translation(const Pair& p, Vec3& u, Vec3& c, double tolerance_m) {
  double depth_m = -p.separation(u);
  for (int k = 0; k < 24; ++k) {
    const double t = depth_m + kOutsideM;
    Pair moved = p;
    moved.r = p.r - t * u;
    Apart q;
    if (!closest_apart(moved, 1e-3 * tolerance_m, &q)) break;
    if (p.projects) refine_apart(moved, q.pa, q.pb, q.lower_m, q.lower_dir, 1e-6 * tolerance_m);
    const double d = (q.pb - q.pa).norm();
    if (!(d > p.fa.margin_m + p.fb.margin_m) || !(q.lower_dir.norm() > 0.0)) break;
    // the normal of the best support planes or of the pair (whose points may slide along a
    // face), whichever overlaps less in place
    Vec3 nu = q.lower_dir;
    double depth_nu = -p.separation(nu);
    const Vec3 along = (q.pb - q.pa) / d;
    if (-p.separation(along) < depth_nu) {
      nu = along;
      depth_nu = -p.separation(along);
    }
    if (!(depth_nu < depth_m)) break;
    const double gain = depth_m - depth_nu;
    depth_m = depth_nu;
    // the moved b's point back in place, the cores' points moved out to the surfaces
    c = 0.5 * (q.pa + p.fa.margin_m * along + q.pb - p.fb.margin_m * along - t * u);
    u = nu;
    if (gain <= 1e-3 * tolerance_m) break;
  }
  return depth_m;
}

}  // namespace

DistanceResult shape_distance(const PlacedShape& a, const PlacedShape& b, double tolerance_m) {
  DistanceResult out;
  // a pose that is not finite has no distance
  if (!pose_finite(a) || !pose_finite(b)) {
    out.distance_m = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  Pair pair;
  pair.fa = gjk::make_frame(a);
  pair.fb = gjk::make_frame(b);
  // a - b is built from origin-relative support points, so that large positions cancel once
  pair.r = a.pos_m - b.pos_m;
  pair.projects = has_closest_point(*a.shape) && has_closest_point(*b.shape);
  const Frame& fa = pair.fa;
  const Frame& fb = pair.fb;
  const double margin_m = fa.margin_m + fb.margin_m;
  const gjk::Result g = gjk::run(fa, fb, pair.r, tolerance_m);
  out.iterations = g.iterations;
  const Vec3& v = g.v;
  const double core_m = v.norm();
  // the cores are apart by more than the margins: move the points out by them along v
  if (!g.touching && core_m > margin_m) {
    const Vec3 u = v / core_m;
    out.point_a_m = a.pos_m + g.pa - fa.margin_m * u;
    out.point_b_m = b.pos_m + g.pb + fb.margin_m * u;
    out.distance_m = core_m - margin_m;
    if (g.converged || !pair.projects) return out;
    // GJK stalled before its bounds met: the shapes' own nearest points from there
    Vec3 pa = g.pa;
    Vec3 pb = g.pb - pair.r;
    double lower_m = g.lower_m;
    Vec3 lower_dir = g.lower_dir;
    refine_apart(pair, pa, pb, lower_m, lower_dir, tolerance_m);
    const double d = (pb - pa).norm();
    if (d > margin_m) {
      const Vec3 n = (pb - pa) / d;
      out.point_a_m = a.pos_m + (pa + fa.margin_m * n);
      out.point_b_m = b.pos_m + (pb - fb.margin_m * n + pair.r);
      out.distance_m = d - margin_m;
      return out;
    }
    // a common point: touching
  }
  // touching or overlapping: the surface points along v as a fallback, when MPR sees no overlap
  const Vec3 u = core_m > 0.0 ? Vec3(v / core_m) : Vec3::Zero();
  out.point_a_m = a.pos_m + g.pa - fa.margin_m * u;
  out.point_b_m = b.pos_m + g.pb + fb.margin_m * u;
  out.distance_m = 0.0;
  out.intersecting = true;

  // overlapping: MPR's normal (from a to b), in a's origin frame, then the least translation
  const Penetration p = shapes_penetration(PlacedShape{a.shape, Vec3::Zero(), a.quat},
                                           PlacedShape{b.shape, -pair.r, b.quat});
  if (!p.intersecting || !(p.direction.norm() > 0.0)) {
    // touching within round-off, and MPR sees no overlap
    return out;
  }
  // the start: of MPR's normal, GJK's last ones and the shapes' face normals, the one along
  // which they overlap least
  Vec3 n = p.direction.normalized();
  std::array<Vec3, 14> starts;
  int count = 0;
  starts[count++] = core_m > 0.0 ? Vec3(-v / core_m) : Vec3::Zero();
  starts[count++] = g.lower_dir;
  for (const Frame* f : {&fa, &fb}) {
    const ShapeKind k = f->shape->kind;
    if (k == ShapeKind::kSphere || k == ShapeKind::kConvexHull) continue;
    // a box's three face normals, the axis of the others
    for (int axis = k == ShapeKind::kBox ? 0 : 2; axis < 3; ++axis)
      for (double sign : {1.0, -1.0}) starts[count++] = sign * f->rot.col(axis);
  }
  for (int k = 0; k < count; ++k)
    if (starts[k].norm() > 0.0 && pair.separation(starts[k]) > pair.separation(n)) n = starts[k];
  Vec3 c = p.position_m;
  const double depth_m = least_translation(pair, n, c, tolerance_m);
  // touching after all: within the tolerance, the points where GJK left them
  if (!(depth_m > 0.0)) return out;
  out.distance_m = -depth_m;
  out.point_a_m = a.pos_m + (c + 0.5 * depth_m * n);
  out.point_b_m = a.pos_m + (c - 0.5 * depth_m * n);
  return out;
}

CompoundDistance compound_distance(const std::vector<PlacedShape>& a,
                                   const std::vector<PlacedShape>& b) {
  struct Pair {
    double bound_m;
    int i;
    int j;
  };
  CompoundDistance best;
  best.distance_m = std::numeric_limits<double>::infinity();
  // a part whose pose is not finite leaves the distance undefined
  for (const auto* list : {&a, &b})
    for (const PlacedShape& p : *list)
      if (!pose_finite(p)) {
        best.distance_m = std::numeric_limits<double>::quiet_NaN();
        return best;
      }
  // parts i and j at distance d: the best so far when nearer
  const auto take = [&best](const DistanceResult& d, int i, int j) {
    if (!(d.distance_m < best.distance_m)) return;
    best.distance_m = d.distance_m;
    best.part_a = i;
    best.part_b = j;
    best.point_a_m = d.point_a_m;
    best.point_b_m = d.point_b_m;
  };
  // one part each (the usual body): the parts' distance, as the search below finds it
  if (a.size() == 1 && b.size() == 1) {
    take(shape_distance(a[0], b[0]), 0, 0);
    return best;
  }
  std::vector<double> ra(a.size());
  std::vector<double> rb(b.size());
  for (size_t i = 0; i < a.size(); ++i) ra[i] = shape_bounding_radius(*a[i].shape);
  for (size_t j = 0; j < b.size(); ++j) rb[j] = shape_bounding_radius(*b[j].shape);
  std::vector<Pair> pairs;
  pairs.reserve(a.size() * b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j)
      pairs.push_back({(a[i].pos_m - b[j].pos_m).norm() - ra[i] - rb[j], static_cast<int>(i),
                       static_cast<int>(j)});
  // nearest bounding spheres first, ties by index
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    if (x.bound_m != y.bound_m) return x.bound_m < y.bound_m;
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  });

  for (const Pair& p : pairs) {
    // no later pair can be closer than its bounding spheres
    if (p.bound_m > best.distance_m) break;
    take(shape_distance(a[p.i], b[p.j]), p.i, p.j);
  }
  return best;
}

}  // namespace mast
