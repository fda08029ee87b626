#include "report/hull.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace mast::report {

std::vector<std::array<int, 3>> convex_hull_triangles(const std::vector<Vec3>& points) {
  std::vector<std::array<int, 3>> out;
  const int n = static_cast<int>(points.size());
  if (n < 4) return out;
  double scale = 0.0;
  for (const Vec3& p : points) scale = std::max(scale, (p - points[0]).norm());
  if (!(scale > 0.0)) return out;
  const double eps = 1e-9 * scale;
  std::set<std::vector<int>> faces_seen;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        Vec3 normal = (points[j] - points[i]).cross(points[k] - points[i]);
        const double len = normal.norm();
        if (!(len > eps * scale)) continue;  // collinear
        normal /= len;
        // a face plane has every point on one side; orient the normal outward
        int above = 0, below = 0;
        std::vector<int> on;
        for (int m = 0; m < n; ++m) {
          const double d = normal.dot(points[m] - points[i]);
          if (d > eps) ++above;
          else if (d < -eps) ++below;
          else on.push_back(m);
        }
        if (above > 0 && below > 0) continue;
        if (above == 0 && below == 0) return {};  // all points on one plane: flat
        if (above > 0) normal = -normal;
        if (!faces_seen.insert(on).second) continue;
        // the face's own 2D hull (gift wrapping in the plane), counter-clockwise about normal
        const Vec3 u = (points[on[1]] - points[on[0]]).normalized();
        const Vec3 v = normal.cross(u);
        auto xy = [&](int m) {
          const Vec3 d = points[m] - points[on[0]];
          return std::array<double, 2>{d.dot(u), d.dot(v)};
        };
        int start = on[0];
        for (int m : on) {
          const auto a = xy(m), b = xy(start);
          if (a[0] < b[0] - eps || (std::abs(a[0] - b[0]) <= eps && a[1] < b[1])) start = m;
        }
        std::vector<int> ring;
        int cur = start;
        for (std::size_t guard = 0; guard <= on.size(); ++guard) {
          ring.push_back(cur);
          int next = -1;
          for (int m : on) {
            if (m == cur) continue;
            if (next < 0) {
              next = m;
              continue;
            }
            const auto c = xy(cur), a = xy(next), b = xy(m);
            const double cross = (a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0]);
            const double da = std::hypot(a[0] - c[0], a[1] - c[1]);
            const double db = std::hypot(b[0] - c[0], b[1] - c[1]);
            // m is to the right of cur->next (clockwise): take it; collinear: the farther
            if (cross < -eps * scale || (std::abs(cross) <= eps * scale && db > da)) next = m;
          }
          cur = next;
          if (cur == start || cur < 0) break;
        }
        for (std::size_t m = 1; m + 1 < ring.size(); ++m)
          out.push_back({ring[0], ring[m], ring[m + 1]});
      }
  return out;
}

}  // namespace mast::report
