// Issue 16 (d): shapes that touch exactly, or are a known small gap apart, or overlap by a
// known small depth, built from the contact itself so that the answer is known exactly:
// a point P on a feature of shape a (a rim, a flat face, a cylinder side, a box face, edge or
// vertex, a sphere) with an outward normal n in that feature's normal cone, and a feature of
// b placed at P with -n in its normal cone (turned about n at random). Both shapes then lie
// on either side of the plane through P normal to n: they touch. b moved by s along n is s
// apart (s > 0) or overlaps by -s (s < 0).
//
// Exactly (for |s| well below the features' sizes, which hold here): the signed distance of
// the shapes moved by x from touching is max over u in C of u.x, C being the normal cone of
// a - b at the contact (the directions in a's normal cone at P whose opposite is in b's).
// That is s when C is the single direction n (every family here but the box vertex on a
// rim, whose C is an arc, sampled). Poses far from the origin (7e6 m, an orbit) round the
// positions by up to 5e-10 m per coordinate; x then includes that rounding (computed from
// the rounded positions), so the expected value is that of the shapes as placed.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/distance.hpp"
#include "test_support.hpp"

using namespace mast;
using mast::test::box;
using mast::test::revolved;
using mast::test::sphere;

namespace {

struct Rng : test::Rng {
  Rng() : test::Rng(16016) {}
  double sign() { return (gen() & 1) ? 1.0 : -1.0; }
  // an angle in [0, pi/2], the ends themselves one time in ten each
  double quarter() {
    const double c = uniform();
    if (c < 0.1) return 0.0;
    if (c < 0.2) return kPi / 2;
    return uniform(0.0, kPi / 2);
  }
};

// a point of a shape's surface and an outward normal there, shape frame
struct Feature {
  Vec3 p = Vec3::Zero();
  Vec3 n = Vec3::UnitZ();
  // the normal cone at p: 0 the single direction n; 1 the quarter arc from e0 to e1 (a rim,
  // a box edge); 2 a box vertex's octant, signs
  int cone = 0;
  Vec3 e0 = Vec3::Zero();
  Vec3 e1 = Vec3::Zero();
  Vec3 signs = Vec3::Zero();
};

enum class Where { kRim, kFace, kSide, kEdge, kVertex, kBall };

Vec3 radial(double phi) {
  return Vec3(std::cos(phi), std::sin(phi), 0.0);
}

Feature feature(const Shape& s, Where w, Rng& rng) {
  Feature f;
  if (s.kind == ShapeKind::kCylinder) {
    const double phi = rng.uniform(0, 2 * kPi);
    const double side = rng.sign();
    const double r = s.radius_m, hh = 0.5 * s.height_m;
    if (w == Where::kRim) {
      f.p = r * radial(phi) + Vec3(0, 0, side * hh);
      f.cone = 1;
      f.e0 = radial(phi);
      f.e1 = Vec3(0, 0, side);
      const double t = rng.quarter();
      f.n = std::cos(t) * f.e0 + std::sin(t) * f.e1;
    } else if (w == Where::kFace) {
      f.p = 0.9 * r * std::sqrt(rng.uniform()) * radial(phi) + Vec3(0, 0, side * hh);
      f.n = Vec3(0, 0, side);
    } else {
      f.p = r * radial(phi) + Vec3(0, 0, rng.uniform(-0.9, 0.9) * hh);
      f.n = radial(phi);
    }
  } else if (s.kind == ShapeKind::kBox) {
    const Vec3 half = 0.5 * s.size_m;
    const int k = static_cast<int>(rng.gen() % 3);
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    Vec3 p;
    for (int c = 0; c < 3; ++c) p[c] = rng.uniform(-0.9, 0.9) * half[c];
    if (w == Where::kFace) {
      const double sk = rng.sign();
      p[k] = sk * half[k];
      f.n = Vec3::Zero();
      f.n[k] = sk;
    } else if (w == Where::kEdge) {
      // the edge along axis k
      const double si = rng.sign(), sj = rng.sign();
      p[i] = si * half[i];
      p[j] = sj * half[j];
      f.cone = 1;
      f.e0 = Vec3::Zero();
      f.e0[i] = si;
      f.e1 = Vec3::Zero();
      f.e1[j] = sj;
      const double t = rng.quarter();
      f.n = std::cos(t) * f.e0 + std::sin(t) * f.e1;
    } else {
      f.cone = 2;
      f.signs = Vec3(rng.sign(), rng.sign(), rng.sign());
      p = f.signs.cwiseProduct(half);
      // a direction strictly inside the octant
      f.n =
          f.signs
              .cwiseProduct(Vec3(rng.uniform(0.05, 1), rng.uniform(0.05, 1), rng.uniform(0.05, 1)))
              .normalized();
    }
    f.p = p;
  } else {
    f.n = rng.unit();
    f.p = s.radius_m * f.n;
  }
  return f;
}

// a feature's normal cone in world axes, for membership tests
bool in_cone(const Feature& f, const Mat3& rot, const Vec3& u_world) {
  const Vec3 u = rot.transpose() * u_world;
  if (f.cone == 0) return (u - f.n).norm() <= 1e-12;
  if (f.cone == 2) return (f.signs.cwiseProduct(u).array() >= -1e-15).all();
  // the arc: in the plane of e0 and e1, between them
  const Vec3 axis = f.e0.cross(f.e1);
  return std::abs(u.dot(axis)) <= 1e-12 && u.dot(f.e0) >= -1e-15 && u.dot(f.e1) >= -1e-15;
}

// one configuration: the two placed shapes (rounded, as the engine sees them), and the
// normal cone C of a - b at the contact, sampled (one direction when it is a single one)
struct Config {
  PlacedShape a;
  PlacedShape b;
  Vec3 n = Vec3::Zero();
  std::vector<Vec3> cone;
  // the rounding of the positions: b's minus a's, m
  Vec3 rounding_m = Vec3::Zero();
  // b moved into a along n by d (small) overlaps by exactly d: one feature has the single
  // normal n, with its neighbourhood curving away at radii (cm and up) far above d
  bool exact_overlap = false;
};

enum class Spin { kRandom, kParallelAxes };

Config make_config(const Shape& sa, const Feature& fa, const Shape& sb, const Feature& fb,
                   Spin spin, double s_m, const Vec3& far_m, double spread_m, Rng& rng) {
  Config c;
  const Quat qa = rng.rotation();
  const Mat3 ra = qa.toRotationMatrix();
  const Vec3 pos_a = spread_m * rng.uniform() * rng.unit();
  const Vec3 n = ra * fa.n;
  const Vec3 contact = pos_a + ra * fa.p;
  // b's feature normal onto -n, then turned about n
  Mat3 r0 = Quat::FromTwoVectors(fb.n, -n).toRotationMatrix();
  double beta = rng.uniform(0, 2 * kPi);
  if (spin == Spin::kParallelAxes) {
    const Vec3 axis_b = r0 * Vec3::UnitZ();
    const Vec3 axis_a = ra * Vec3::UnitZ();
    beta = std::atan2(n.dot(axis_b.cross(axis_a)), axis_b.dot(axis_a));
  }
  const Quat qb = (Quat(Eigen::AngleAxisd(beta, n)) * Quat(r0)).normalized();
  const Mat3 rb = qb.toRotationMatrix();
  const Vec3 pos_b = contact - rb * fb.p + s_m * n;
  c.a = PlacedShape{&sa, far_m + pos_a, qa};
  c.b = PlacedShape{&sb, far_m + pos_b, qb};
  c.rounding_m = ((c.b.pos_m - far_m) - pos_b) - ((c.a.pos_m - far_m) - pos_a);
  c.n = n;
  c.exact_overlap = fa.cone == 0 || fb.cone == 0;
  if (fa.cone == 0 || fb.cone == 0 || (fa.cone == 1 && fb.cone == 1)) {
    c.cone = {n};
  } else {
    // an arc against a box vertex: the arc's directions whose opposite is in the vertex's cone
    const bool arc_a = fa.cone == 1;
    const Feature& arc = arc_a ? fa : fb;
    const Mat3& r_arc = arc_a ? ra : rb;
    const double sgn = arc_a ? 1.0 : -1.0;
    for (int k = 0; k <= 4096; ++k) {
      const double t = 0.5 * kPi * k / 4096;
      const Vec3 u = sgn * (r_arc * (std::cos(t) * arc.e0 + std::sin(t) * arc.e1));
      if (in_cone(fa, ra, u) && in_cone(fb, rb, -u)) c.cone.push_back(u);
    }
    c.cone.push_back(n);
  }
  return c;
}

// the exact signed distance of the configuration as placed (see the file comment)
double expected_distance(const Config& c, double s_m) {
  const Vec3 x = s_m * c.n + c.rounding_m;
  double best = -1e300;
  for (const Vec3& u : c.cone) best = std::max(best, u.dot(x));
  return best;
}

struct Family {
  const char* name;
  ShapeKind kind_a;
  Where where_a;
  ShapeKind kind_b;
  Where where_b;
  Spin spin = Spin::kRandom;
};

Shape random_shape(ShapeKind k, Rng& rng) {
  if (k == ShapeKind::kCylinder)
    return revolved(ShapeKind::kCylinder, rng.uniform(0.1, 1.0), rng.uniform(0.1, 2.0));
  if (k == ShapeKind::kBox)
    return box(Vec3(rng.uniform(0.1, 2), rng.uniform(0.1, 2), rng.uniform(0.1, 2)));
  return sphere(rng.uniform(0.05, 1.0));
}

int samples_per_case() {
  const char* env = std::getenv("MAST_TOUCH_SAMPLES");
  return env != nullptr ? std::max(1, std::atoi(env)) : 300;
}

}  // namespace

TEST_CASE("distance: touching, slightly apart and slightly overlapping cylinders (issue 16 d)") {
  using K = ShapeKind;
  const Family families[] = {
      {"cyl rim - cyl rim", K::kCylinder, Where::kRim, K::kCylinder, Where::kRim},
      {"cyl rim - cyl face", K::kCylinder, Where::kRim, K::kCylinder, Where::kFace},
      {"cyl rim - cyl side", K::kCylinder, Where::kRim, K::kCylinder, Where::kSide},
      {"cyl face - cyl face", K::kCylinder, Where::kFace, K::kCylinder, Where::kFace},
      {"cyl face - cyl side", K::kCylinder, Where::kFace, K::kCylinder, Where::kSide},
      {"cyl side - cyl side, parallel", K::kCylinder, Where::kSide, K::kCylinder, Where::kSide,
       Spin::kParallelAxes},
      {"cyl side - cyl side, skew", K::kCylinder, Where::kSide, K::kCylinder, Where::kSide},
      {"cyl rim - box face", K::kCylinder, Where::kRim, K::kBox, Where::kFace},
      {"cyl rim - box edge", K::kCylinder, Where::kRim, K::kBox, Where::kEdge},
      {"cyl rim - box vertex", K::kCylinder, Where::kRim, K::kBox, Where::kVertex},
      {"cyl face - box face", K::kCylinder, Where::kFace, K::kBox, Where::kFace},
      {"cyl face - box edge", K::kCylinder, Where::kFace, K::kBox, Where::kEdge},
      {"cyl face - box vertex", K::kCylinder, Where::kFace, K::kBox, Where::kVertex},
      {"cyl side - box face", K::kCylinder, Where::kSide, K::kBox, Where::kFace},
      {"cyl side - box edge", K::kCylinder, Where::kSide, K::kBox, Where::kEdge},
      {"cyl side - box vertex", K::kCylinder, Where::kSide, K::kBox, Where::kVertex},
      {"cyl rim - sphere", K::kCylinder, Where::kRim, K::kSphere, Where::kBall},
      {"cyl face - sphere", K::kCylinder, Where::kFace, K::kSphere, Where::kBall},
      {"cyl side - sphere", K::kCylinder, Where::kSide, K::kSphere, Where::kBall},
  };
  // offsets along n: touching, apart, overlapping
  const double offsets[] = {0.0, 1e-6, 1e-3, -1e-6, -1e-3};
  struct Frame {
    const char* name;
    Vec3 far_m;
    double spread_m;
  };
  // the clearance monitor's relative frame (metres to a km), and ECI-like positions
  const Frame frames[] = {{"relative", Vec3::Zero(), 1000.0},
                          {"orbit", Vec3(4.1e6, -5.2e6, 2.3e6), 5.0}};
  const int n = samples_per_case();
  Rng rng;
  std::ostringstream report;
  report << "worst |distance - exact| over " << n
         << " poses x 2 orders, m (offsets 0, 1e-6, 1e-3, -1e-6, -1e-3 m)";
  // touching, apart, overlapping where the least translation is known; and where it is only
  // bounded (two arcs, an arc and a corner): the largest depth beyond the exact one (the
  // arc's directions sampled at a corner, the translation back along n for two arcs)
  double worst_touch_m = 0.0, worst_apart_m = 0.0, worst_overlap_m = 0.0, worst_bounded_m = 0.0;
  int over_limit = 0, total = 0, not_flagged = 0;
  for (const Family& fam : families) {
    report << "\n  " << fam.name << ":";
    for (const Frame& fr : frames) {
      report << " " << fr.name << " [";
      for (double s : offsets) {
        double worst = 0.0;
        bool bounded = false;
        for (int k = 0; k < n; ++k) {
          const Shape sa = random_shape(fam.kind_a, rng);
          const Shape sb = random_shape(fam.kind_b, rng);
          const Feature fa = feature(sa, fam.where_a, rng);
          const Feature fb = feature(sb, fam.where_b, rng);
          const Config c = make_config(sa, fa, sb, fb, fam.spin, s, fr.far_m, fr.spread_m, rng);
          const double exact = expected_distance(c, s);
          bounded = s < 0.0 && !c.exact_overlap;
          for (int order = 0; order < 2; ++order) {
            const DistanceResult r =
                order == 0 ? shape_distance(c.a, c.b) : shape_distance(c.b, c.a);
            const double e =
                bounded ? std::max(0.0, exact - r.distance_m) : std::abs(r.distance_m - exact);
            ++total;
            if (!(e <= 1e-9)) ++over_limit;
            if (s < 0.0 && c.exact_overlap && !r.intersecting) ++not_flagged;
            worst = std::max(worst, std::isnan(e) ? 1e300 : e);
          }
        }
        report << " " << worst;
        if (s == 0.0)
          worst_touch_m = std::max(worst_touch_m, worst);
        else if (s > 0.0)
          worst_apart_m = std::max(worst_apart_m, worst);
        else if (bounded)
          worst_bounded_m = std::max(worst_bounded_m, worst / -s);
        else
          worst_overlap_m = std::max(worst_overlap_m, worst);
      }
      report << " ]";
    }
  }
  report << "\n"
         << over_limit << " of " << total << " over 1e-9 m; worst touching " << worst_touch_m
         << " m, apart " << worst_apart_m << " m, overlapping " << worst_overlap_m
         << " m; arcs and corners overlapping: depth up to " << worst_bounded_m
         << " x the overlap beyond the exact one";
  MESSAGE(report.str());
  CHECK(worst_touch_m <= 1e-9);
  CHECK(worst_apart_m <= 1e-9);
  CHECK(worst_overlap_m <= 1e-9);
  CHECK(not_flagged == 0);
  // two arcs or an arc and a corner: the local search can settle on the wrong side of the
  // ridge, never more than the overlap itself beyond the exact depth (measured 0.75; 0.84
  // with MAST_TOUCH_SAMPLES=2000)
  CHECK(worst_bounded_m <= 1.0);
}
