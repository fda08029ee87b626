// Pairs built from a common support point: for a unit u, b placed so that a's support point
// along u and b's along -u coincide touches a exactly (the plane through that point normal
// to u separates them), and moved on by g along u is exactly g apart. Random primitives
// (box, cylinder, hexagonal prism, cone frustum, sphere) in random orientations: a generic u
// meets a cylinder at a rim, so the near and touching sets are mostly rim and corner
// contacts, GJK's slow case; the apart set (0.05 to 5 m) is the clearance monitor's usual one.
#include "distance_bench.hpp"

#include "bench_clock.hpp"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "geometry/distance.hpp"

namespace mast::bench {

namespace {

struct Rng {
  std::mt19937_64 gen{1616};
  double uniform() { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  Vec3 unit() {
    while (true) {
      const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      if (v.squaredNorm() > 1e-4 && v.squaredNorm() <= 1.0) return v.normalized();
    }
  }
  Quat rotation() {
    const Vec3 axis = unit();
    return Quat(Eigen::AngleAxisd(uniform(0, 2 * kPi), axis));
  }
  Shape primitive() {
    Shape s;
    switch (gen() % 5) {
      case 0:
        s.kind = ShapeKind::kBox;
        s.size_m = Vec3(uniform(0.1, 2), uniform(0.1, 2), uniform(0.1, 2));
        break;
      case 1:
        s.kind = ShapeKind::kCylinder;
        break;
      case 2:
        s.kind = ShapeKind::kHexPrism;
        break;
      case 3:
        s.kind = ShapeKind::kConeFrustum;
        s.radius_bottom_m = uniform(0.1, 1);
        s.radius_top_m = uniform(0.05, 1);
        break;
      default:
        s.kind = ShapeKind::kSphere;
        break;
    }
    s.radius_m = uniform(0.1, 1);
    s.height_m = uniform(0.1, 2);
    return s;
  }
};

struct Set {
  const char* name;
  std::vector<Shape> shapes;
  std::vector<PlacedShape> a, b;
  std::vector<double> exact_m;  // NaN: not known exactly (overlaps)
};

// gap_m(rng): the distance of each pair; negative: b moved into a by that much
template <class Gap>
Set make_set(const char* name, int n, Rng& rng, Gap gap_m) {
  Set s;
  s.name = name;
  s.shapes.reserve(2 * static_cast<size_t>(n));
  for (int k = 0; k < 2 * n; ++k) s.shapes.push_back(rng.primitive());
  for (int k = 0; k < n; ++k) {
    const Shape& sa = s.shapes[2 * static_cast<size_t>(k)];
    const Shape& sb = s.shapes[2 * static_cast<size_t>(k) + 1];
    const PlacedShape a{&sa, Vec3(rng.uniform(-100, 100), rng.uniform(-100, 100), 0.0),
                        rng.rotation()};
    PlacedShape b{&sb, Vec3::Zero(), rng.rotation()};
    const Vec3 u = rng.unit();
    const Vec3 pa = shape_support_world(a, u);
    const Vec3 pb_rel = shape_support_world(b, -u);
    const double g = gap_m(rng);
    b.pos_m = pa - pb_rel + g * u;
    s.a.push_back(a);
    s.b.push_back(b);
    s.exact_m.push_back(g >= 0.0 ? g : std::nan(""));
  }
  return s;
}

}  // namespace

nlohmann::ordered_json distance_cases(int reps) {
  Rng rng;
  const int n = 1000;
  std::vector<Set> sets;
  sets.push_back(make_set("apart 0.05-5 m", n, rng, [](Rng& r) { return r.uniform(0.05, 5.0); }));
  sets.push_back(make_set("near 1e-6-1e-3 m", n, rng,
                          [](Rng& r) { return std::pow(10.0, -r.uniform(3, 6)); }));
  sets.push_back(make_set("touching", n, rng, [](Rng&) { return 0.0; }));
  sets.push_back(make_set("overlapping 1e-3 m", n, rng, [](Rng&) { return -1e-3; }));
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Set& s : sets) {
    // passes per timing: about 0.1 s each
    const int passes = 40;
    std::vector<double> ns;
    double sink = 0.0, worst_m = 0.0;
    for (size_t k = 0; k < s.a.size(); ++k) {
      const double d = shape_distance(s.a[k], s.b[k]).distance_m;
      if (!std::isnan(s.exact_m[k])) worst_m = std::max(worst_m, std::abs(d - s.exact_m[k]));
    }
    for (int r = 0; r < reps; ++r) {
      const double t0 = cpu_s();
      for (int p = 0; p < passes; ++p)
        for (size_t k = 0; k < s.a.size(); ++k) sink += shape_distance(s.a[k], s.b[k]).distance_m;
      ns.push_back((cpu_s() - t0) * 1e9 / (passes * static_cast<double>(s.a.size())));
    }
    std::sort(ns.begin(), ns.end());
    const double median = ns[ns.size() / 2];
    std::printf("  %-22s %8.0f ns per call (median of %d; %.0f-%.0f)  worst error %.3g m%s\n",
                s.name, median, reps, ns.front(), ns.back(), worst_m, sink == 12345.0 ? " " : "");
    out.push_back({{"set", s.name},
                   {"pairs", s.a.size()},
                   {"ns_per_call_median", median},
                   {"ns_per_call_runs", ns},
                   {"worst_error_m", worst_m}});
  }
  return out;
}

}  // namespace mast::bench
