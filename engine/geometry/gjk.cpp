#include "geometry/gjk.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mast::gjk {

namespace {

// gjk iteration cap, support points per query: flat contacts need under 15, curved ones near
// contact (cylinder rim to rim) up to about 80 for 1e-9 m
constexpr int kMaxIterations = 128;
// relative part of the stopping tolerance
constexpr double kRelTolerance = 1e-12;
// round-off of a support-point coordinate, relative to the largest one seen
constexpr double kRoundOff = 16.0 * std::numeric_limits<double>::epsilon();

// one vertex of the simplex: a point of the Minkowski difference a - b and the two support
// points it came from (a's relative to a's origin, b's relative to b's origin)
struct Vertex {
  Vec3 w;
  Vec3 a;
  Vec3 b;
};

// the closest point of a simplex to the origin: the vertices it uses and their weights
struct Closest {
  int n = 0;
  std::array<int, 4> idx{};
  std::array<double, 4> lambda{};
  Vec3 v = Vec3::Zero();
  double vv = std::numeric_limits<double>::infinity();
};

Closest closest_vertex(const Vec3* s, int i) {
  Closest c;
  c.n = 1;
  c.idx[0] = i;
  c.lambda[0] = 1.0;
  c.v = s[i];
  c.vv = c.v.squaredNorm();
  return c;
}

// closest point of the segment s[i0] s[i1]
Closest closest_segment(const Vec3* s, int i0, int i1) {
  // measured from the end nearer the origin, so that round-off scales with its distance
  if (s[i1].squaredNorm() < s[i0].squaredNorm()) std::swap(i0, i1);
  const Vec3 t = s[i1] - s[i0];
  const double tt = t.squaredNorm();
  // weight of s[i1] times tt
  const double l1 = -s[i0].dot(t);
  if (!(tt > 0.0) || l1 <= 0.0) return closest_vertex(s, i0);
  if (l1 >= tt) return closest_vertex(s, i1);
  Closest c;
  c.n = 2;
  c.idx = {i0, i1, 0, 0};
  c.lambda[1] = l1 / tt;
  c.lambda[0] = 1.0 - c.lambda[1];
  c.v = s[i0] + c.lambda[1] * t;
  c.vv = c.v.squaredNorm();
  return c;
}

// closest point of the triangle s[i0] s[i1] s[i2]
Closest closest_triangle(const Vec3* s, int i0, int i1, int i2) {
  const std::array<int, 3> i = {i0, i1, i2};
  // the normal from the two shorter edges, at the vertex o opposite the longest: accurate in
  // direction even for a sliver, which near contact is what the next search direction needs
  std::array<double, 3> len2;
  for (int k = 0; k < 3; ++k) len2[k] = (s[i[(k + 2) % 3]] - s[i[(k + 1) % 3]]).squaredNorm();
  const int o = static_cast<int>(std::max_element(len2.begin(), len2.end()) - len2.begin());
  const Vec3& so = s[i[o]];
  const Vec3 n = (s[i[(o + 1) % 3]] - so).cross(s[i[(o + 2) % 3]] - so);
  const double nn = n.squaredNorm();
  const double ee = len2[o];
  std::array<double, 3> c = {0.0, 0.0, 0.0};
  // a degenerate triangle (sine of its angles below 1e-10) is handled by its edges
  const bool flat = !(nn > 1e-20 * ee * ee);
  if (!flat) {
    // the origin's projection onto the plane, and the signed areas opposite each vertex
    // (the plane's offset from the vertex nearest the origin, for the same reason)
    int near = 0;
    for (int k = 1; k < 3; ++k)
      if (s[i[k]].squaredNorm() < s[i[near]].squaredNorm()) near = k;
    const Vec3 p = n * (n.dot(s[i[near]]) / nn);
    for (int k = 0; k < 3; ++k) c[k] = n.dot((s[i[(k + 1) % 3]] - p).cross(s[i[(k + 2) % 3]] - p));
    if (c[0] > 0.0 && c[1] > 0.0 && c[2] > 0.0) {
      Closest r;
      r.n = 3;
      const double sum = c[0] + c[1] + c[2];
      for (int k = 0; k < 3; ++k) {
        r.idx[k] = i[k];
        r.lambda[k] = c[k] / sum;
      }
      // the projection itself, not sum lambda s: its direction is the accurate normal
      r.v = p;
      r.vv = p.squaredNorm();
      return r;
    }
  }
  // outside: the closest point is on an edge facing the origin
  Closest best;
  for (int k = 0; k < 3; ++k) {
    if (!flat && c[k] > 0.0) continue;
    const Closest e = closest_segment(s, i[(k + 1) % 3], i[(k + 2) % 3]);
    if (e.vv < best.vv) best = e;
  }
  return best;
}

// signed volume (times 6) of the tetrahedron p0 p1 p2 p3
double signed_volume(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  return (p1 - p0).dot((p2 - p0).cross(p3 - p0));
}

// closest point of the tetrahedron s[0..3]; n == 4 when the origin is inside
Closest closest_tetrahedron(const Vec3* s) {
  const double det = signed_volume(s[0], s[1], s[2], s[3]);
  const Vec3 o = Vec3::Zero();
  // signed volumes with the origin in place of each vertex
  const std::array<double, 4> c = {
      signed_volume(o, s[1], s[2], s[3]), signed_volume(s[0], o, s[2], s[3]),
      signed_volume(s[0], s[1], o, s[3]), signed_volume(s[0], s[1], s[2], o)};
  double ee = 0.0;
  for (int k = 1; k < 4; ++k) ee = std::max(ee, (s[k] - s[0]).squaredNorm());
  const bool flat = !(std::abs(det) > 1e-10 * ee * std::sqrt(ee));
  if (!flat) {
    bool inside = true;
    for (double ck : c) inside = inside && ck * det > 0.0;
    if (inside) {
      Closest r;
      r.n = 4;
      for (int k = 0; k < 4; ++k) {
        r.idx[k] = k;
        r.lambda[k] = c[k] / det;
      }
      r.vv = 0.0;
      return r;
    }
  }
  // outside: the closest point is on a face facing the origin
  Closest best;
  for (int k = 0; k < 4; ++k) {
    if (!flat && c[k] * det > 0.0) continue;
    const Closest f = closest_triangle(s, (k + 1) % 4, (k + 2) % 4, (k + 3) % 4);
    if (f.vv < best.vv) best = f;
  }
  return best;
}

Closest closest_simplex(const Vec3* s, int n) {
  switch (n) {
    case 1:
      return closest_vertex(s, 0);
    case 2:
      return closest_segment(s, 0, 1);
    case 3:
      return closest_triangle(s, 0, 1, 2);
    default:
      return closest_tetrahedron(s);
  }
}

}  // namespace

Frame make_frame(const PlacedShape& p) {
  const bool ball = p.shape->kind == ShapeKind::kSphere;
  return {p.shape, p.quat.toRotationMatrix(), ball ? p.shape->radius_m : 0.0};
}

Vec3 support_relative(const Frame& f, const Vec3& d) {
  if (f.margin_m > 0.0) return Vec3::Zero();
  return f.rot * shape_support_local(*f.shape, f.rot.transpose() * d);
}

Result run(const Frame& fa, const Frame& fb, const Vec3& r, double tolerance_m) {
  Result out;
  // a - b is built from origin-relative support points, so that large positions cancel once
  auto support = [&](const Vec3& d) {
    Vertex x;
    x.a = support_relative(fa, d);
    x.b = support_relative(fb, -d);
    x.w = (x.a - x.b) + r;
    return x;
  };

  std::array<Vertex, 4> simplex;
  std::array<double, 4> lambda = {1.0, 0.0, 0.0, 0.0};
  int n = 1;
  simplex[0] = support(r.squaredNorm() > 0.0 ? Vec3(-r) : Vec3(-Vec3::UnitX()));
  out.iterations = 1;
  Vec3 v = simplex[0].w;
  double w_max = std::max(simplex[0].w.norm(), r.norm());
  out.lower_m = -std::numeric_limits<double>::infinity();

  while (true) {
    const double vv = v.squaredNorm();
    const double v_norm = std::sqrt(vv);
    const double floor_m = kRoundOff * w_max;
    // the origin is within round-off of the simplex: the shapes touch or overlap
    if (v_norm <= floor_m) {
      out.touching = true;
      break;
    }
    if (out.iterations >= kMaxIterations) break;
    const Vertex x = support(-v);
    ++out.iterations;
    w_max = std::max(w_max, x.w.norm());
    // upper bound |v| minus lower bound v.w / |v|: both points then lie within it of their
    // support planes normal to v
    const double lower_m = v.dot(x.w) / v_norm;
    if (lower_m > out.lower_m) {
      out.lower_m = lower_m;
      out.lower_dir = -v / v_norm;
    }
    const double gap_m = (vv - v.dot(x.w)) / v_norm;
    if (gap_m <= std::max({tolerance_m, kRelTolerance * v_norm, kRoundOff * w_max})) {
      out.converged = true;
      break;
    }
    // a repeated support point cannot improve the simplex
    bool repeated = false;
    for (int k = 0; k < n; ++k)
      repeated = repeated || (x.w - simplex[k].w).squaredNorm() <= floor_m * floor_m;
    if (repeated) break;

    // the simplex with the new point, then its closest point to the origin
    std::array<Vec3, 4> w;
    for (int k = 0; k < n; ++k) w[k] = simplex[k].w;
    w[n] = x.w;
    const Closest c = closest_simplex(w.data(), n + 1);
    if (c.n == 4) {
      out.touching = true;
      break;
    }
    // no decrease (round-off or cycling): keep the previous, better simplex
    if (!(c.vv < vv)) break;
    std::array<Vertex, 4> kept;
    for (int k = 0; k < c.n; ++k) {
      kept[k] = c.idx[k] == n ? x : simplex[c.idx[k]];
      lambda[k] = c.lambda[k];
    }
    n = c.n;
    simplex = kept;
    v = c.v;
  }

  for (int k = 0; k < n; ++k) {
    out.pa += lambda[k] * simplex[k].a;
    out.pb += lambda[k] * simplex[k].b;
  }
  out.v = v;
  out.converged = out.converged || out.touching;
  return out;
}

}  // namespace mast::gjk
