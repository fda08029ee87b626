// Statistics of a campaign (mc/statistics.cpp): the incomplete beta function, Clopper-Pearson
// intervals, runs needed for a zero-event claim, sample statistics, against closed forms and
// published values.

#include "mc/statistics.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <cstdint>
#include <vector>

using namespace mast;

TEST_CASE("statistics: regularized incomplete beta, Clopper-Pearson, runs needed") {
  // I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1, b) = 1 - (1 - x)^b; I_0.5(a, a) = 0.5
  CHECK(regularized_incomplete_beta(0.3, 1, 1) == doctest::Approx(0.3).epsilon(1e-13));
  CHECK(regularized_incomplete_beta(0.3, 3, 1) == doctest::Approx(0.027).epsilon(1e-13));
  CHECK(regularized_incomplete_beta(0.3, 1, 4) == doctest::Approx(1 - std::pow(0.7, 4)).epsilon(1e-13));
  CHECK(regularized_incomplete_beta(0.5, 7.5, 7.5) == doctest::Approx(0.5).epsilon(1e-13));
  // binomial tail: I_p(k, n - k + 1) = P(X >= k), n = 10, k = 3, p = 0.2: 0.3222004736
  CHECK(regularized_incomplete_beta(0.2, 3, 8) == doctest::Approx(0.3222004736).epsilon(1e-9));
  for (std::int64_t n : {1, 5, 20, 100, 1109}) {
    const Interval zero = clopper_pearson(0, n);
    CHECK(zero.lo == 0.0);
    CHECK(zero.hi == doctest::Approx(1.0 - std::pow(0.025, 1.0 / double(n))).epsilon(1e-10));
    const Interval all = clopper_pearson(n, n);
    CHECK(all.hi == 1.0);
    CHECK(all.lo == doctest::Approx(std::pow(0.025, 1.0 / double(n))).epsilon(1e-10));
  }
  // 3 of 10 (R binom.test): [0.06673951, 0.65245285]
  const Interval mid = clopper_pearson(3, 10);
  CHECK(mid.lo == doctest::Approx(0.06673951).epsilon(1e-7));
  CHECK(mid.hi == doctest::Approx(0.65245285).epsilon(1e-7));
  // (1 - 0.0027)^n <= 0.05: 1108 runs leave 0.050004, 1109 runs 0.049869
  CHECK(runs_needed_zero_events(0.0027, 0.95) == 1109);
  CHECK(std::pow(1 - 0.0027, 1108) > 0.05);
  CHECK(std::pow(1 - 0.0027, 1109) <= 0.05);
  const SampleStats s = sample_stats({5, 1, 4, 2, 3});
  CHECK(s.min == 1);
  CHECK(s.p50 == 3);
  CHECK(s.p5 == doctest::Approx(1.2));
  CHECK(s.mean == 3);
  CHECK(s.sigma == doctest::Approx(std::sqrt(2.5)));
}

TEST_CASE("statistics: quantiles interpolate between order statistics (type 7)") {
  const std::vector<double> v{10, 20, 30, 40};
  // h = (n - 1) q: q = 0.5 -> between 20 and 30; q = 1/3 -> exactly 20
  CHECK(quantile_sorted(v, 0.0) == 10);
  CHECK(quantile_sorted(v, 1.0) == 40);
  CHECK(quantile_sorted(v, 0.5) == doctest::Approx(25.0));
  CHECK(quantile_sorted(v, 1.0 / 3.0) == doctest::Approx(20.0));
  CHECK(quantile_sorted(v, 0.1) == doctest::Approx(13.0));
  CHECK(std::isnan(quantile_sorted({}, 0.5)));
  // beta_quantile inverts the incomplete beta function
  const double x = beta_quantile(0.3222004736, 3, 8);
  CHECK(x == doctest::Approx(0.2).epsilon(1e-8));
}

TEST_CASE("statistics: smallest_k is the first k of a stable sort of the finite keys") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // ties (the 2s and the 0.5s) keep their positions' order; NaN and inf are left out
  const std::vector<double> keys{3, 2, nan, 0.5, 2, inf, -1, 0.5, 2, 7, -inf};
  CHECK(smallest_k(keys, 4) == std::vector<size_t>{6, 3, 7, 1});
  CHECK(smallest_k(keys, 5) == std::vector<size_t>{6, 3, 7, 1, 4});
  CHECK(smallest_k(keys, 0).empty());
  CHECK(smallest_k(keys, 100) == std::vector<size_t>{6, 3, 7, 1, 4, 8, 0, 9});
  // against a stable sort, on keys with many ties
  std::vector<double> many(500);
  for (size_t i = 0; i < many.size(); ++i) many[i] = static_cast<double>((i * 7919) % 37);
  std::vector<size_t> order(many.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return many[a] < many[b]; });
  order.resize(10);
  CHECK(smallest_k(many, 10) == order);
}
