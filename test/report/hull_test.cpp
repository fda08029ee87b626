// Convex-hull triangles for drawing hull shapes (engine/report/hull.hpp).

#include "report/hull.hpp"

#include <doctest/doctest.h>

#include <cmath>

namespace {

using namespace mast;

struct Closed {
  double area = 0.0, volume = 0.0;
  bool outward = true;
};
// area, and volume by the divergence theorem (sum of signed tetrahedra from the origin): both
// right only when the triangles close the hull and face outward
Closed measure(const std::vector<Vec3>& p, const std::vector<std::array<int, 3>>& tris,
               const Vec3& inside) {
  Closed c;
  for (const auto& t : tris) {
    const Vec3 n = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
    c.area += 0.5 * n.norm();
    c.volume += p[t[0]].dot(p[t[1]].cross(p[t[2]])) / 6.0;
    if (n.dot(p[t[0]] - inside) <= 0.0) c.outward = false;
  }
  return c;
}

}  // namespace

TEST_CASE("the hull of a box with an inner point: 12 outward triangles, area 2(ab+bc+ca), volume abc") {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? 1.0 : -1.0, i & 2 ? 0.5 : -0.5, i & 4 ? 0.25 : -0.25);
  p.emplace_back(0.1, 0.0, 0.05);  // inside: not on any face
  const auto tris = mast::report::convex_hull_triangles(p);
  CHECK(tris.size() == 12);
  for (const auto& t : tris)
    for (int k : t) CHECK(k != 8);
  const Closed c = measure(p, tris, Vec3::Zero());
  CHECK(c.outward);
  CHECK(c.area == doctest::Approx(2 * (2 * 1 + 1 * 0.5 + 0.5 * 2)));
  CHECK(c.volume == doctest::Approx(2 * 1 * 0.5));
}

TEST_CASE("the hull of an octahedron and of a pyramid with coplanar base points") {
  const std::vector<Vec3> oct = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const auto t1 = mast::report::convex_hull_triangles(oct);
  CHECK(t1.size() == 8);
  const Closed c1 = measure(oct, t1, Vec3::Zero());
  CHECK(c1.outward);
  CHECK(c1.volume == doctest::Approx(4.0 / 3.0));
  // square base with a point in the middle of one edge (collinear on the base's outline)
  const std::vector<Vec3> pyr = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, -1, 0}, {0, 0, 2}};
  const auto t2 = mast::report::convex_hull_triangles(pyr);
  const Closed c2 = measure(pyr, t2, Vec3(0, 0, 0.5));
  CHECK(c2.outward);
  CHECK(c2.volume == doctest::Approx(4.0 * 2.0 / 3.0));
  CHECK(c2.area == doctest::Approx(4.0 + 4 * 0.5 * 2 * std::sqrt(5.0)));
}

TEST_CASE("degenerate point sets give no triangles") {
  CHECK(mast::report::convex_hull_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).empty());
  CHECK(mast::report::convex_hull_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}).empty());
  CHECK(mast::report::convex_hull_triangles({}).empty());
}
