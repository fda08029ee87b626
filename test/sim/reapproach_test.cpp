#include "sim/reapproach.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace mast;

constexpr double kPiTest = 3.141592653589793;

namespace {

// the distance of a straight-line fly-by: closest d_min at t_min, relative speed v
double flyby(double t, double d_min, double t_min, double v) {
  return std::hypot(d_min, v * (t - t_min));
}

std::vector<Reapproach> feed(double t0, double t1, double dt, double limit, double (*d)(double),
                             bool exact = true) {
  ReapproachTracker tr;
  std::vector<Reapproach> out;
  for (double t = t0; t <= t1 + 1e-9; t += dt) {
    Reapproach r;
    if (tr.add(t, d(t), exact, 0.1, limit, &r)) out.push_back(r);
  }
  return out;
}

}  // namespace

TEST_CASE("reapproach: a parabola's vertex is found exactly, a straight fly-by to < 1 mm") {
  double d = 0.0;
  // d = 2 (t - 3.3)^2 + 1 sampled at 2, 3, 5
  auto p = [](double t) { return 2.0 * (t - 3.3) * (t - 3.3) + 1.0; };
  const double t_v = parabola_minimum(2.0, p(2.0), 3.0, p(3.0), 5.0, p(5.0), &d);
  CHECK(t_v == doctest::Approx(3.3).epsilon(1e-12));
  CHECK(d == doctest::Approx(1.0).epsilon(1e-12));
  // a fly-by at 2.45 m and 0.05 m/s sampled every second: the vertex of the three samples
  // around it errs by the hyperbola's fourth-order term, (v dt)^4 / (8 d^3) ~ 3e-8 m
  const auto found =
      feed(0.0, 200.0, 1.0, 50.0, [](double t) { return flyby(t, 2.45, 101.37, 0.05); });
  REQUIRE(found.size() == 1);
  CHECK(found[0].t_s == doctest::Approx(101.37).epsilon(1e-4));
  CHECK(std::abs(found[0].distance_m - 2.45) < 1e-3);
  CHECK(found[0].exact);
}

TEST_CASE("reapproach: every minimum below the limit of a periodic distance, none above") {
  // minima of 3 + 2 cos(2 pi t / 100) at t = 50, 150, 250 (1 m), maxima at 5 m
  auto wave = [](double t) { return 3.0 + 2.0 * std::cos(2.0 * kPiTest * t / 100.0); };
  const auto all = feed(0.0, 300.0, 0.7, 50.0, wave);
  REQUIRE(all.size() == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(all[k].t_s == doctest::Approx(50.0 + 100.0 * k).epsilon(1e-3));
    CHECK(all[k].distance_m == doctest::Approx(1.0).epsilon(1e-3));
  }
  // a limit of 0.5 m: none of them
  CHECK(feed(0.0, 300.0, 0.7, 0.5, wave).empty());
  // a monotonic recession (a separation) has no minimum
  CHECK(feed(0.0, 300.0, 1.0, 50.0, [](double t) { return 0.1 + 0.3 * t; }).empty());
}

TEST_CASE("reapproach: a switch between gap and exact distance is no minimum") {
  // the bounding-sphere gap falls to 5.05 m, then the exact distance (larger) takes over: the
  // jump up is not a minimum; the later exact minimum is
  ReapproachTracker tr;
  Reapproach r;
  int found = 0;
  const double gap[] = {6.0, 5.5, 5.05};
  for (int i = 0; i < 3; ++i) found += tr.add(i, gap[i], false, 0.1, 50.0, &r);
  const double exact[] = {5.3, 5.0, 4.8, 4.9, 5.2};
  for (int i = 0; i < 5; ++i) found += tr.add(3 + i, exact[i], true, 0.1, 50.0, &r);
  CHECK(found == 1);
  CHECK(r.exact);
  CHECK(r.t_s > 4.5);
  CHECK(r.t_s < 6.5);
  CHECK(r.distance_m <= 4.8);
}
