#pragma once
// Statistics of a Monte Carlo campaign: binomial confidence intervals (Clopper-Pearson, from
// the regularized incomplete beta function) and sample statistics.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mast {

/// The regularized incomplete beta function I_x(a, b), x in [0, 1], a, b > 0 (continued
/// fraction, Lentz's method; relative accuracy ~1e-14).
double regularized_incomplete_beta(double x, double a, double b);
/// The x in [0, 1] with I_x(a, b) = p (bisection to 1e-15).
double beta_quantile(double p, double a, double b);

struct Interval {
  double lo = 0.0, hi = 1.0;
};
/// The exact (Clopper-Pearson) two-sided interval of a binomial proportion: k events in n
/// trials at the given confidence (0.95: 95%). n = 0 gives [0, 1].
Interval clopper_pearson(std::int64_t k, std::int64_t n, double confidence = 0.95);

/// Runs without any event needed to claim p <= p_max at the given confidence:
/// the smallest n with (1 - p_max)^n <= 1 - confidence, ceil(ln(1 - c) / ln(1 - p_max)).
std::int64_t runs_needed_zero_events(double p_max, double confidence);

/// Sample statistics of a set of values (percentiles interpolated linearly between order
/// statistics, "type 7").
struct SampleStats {
  std::int64_t n = 0;
  double min = 0, max = 0, mean = 0, sigma = 0, p1 = 0, p5 = 0, p50 = 0;
};
SampleStats sample_stats(std::vector<double> values);
/// The q-quantile (q in [0, 1]) of sorted values.
double quantile_sorted(const std::vector<double>& sorted, double q);

/// The positions of the k smallest finite keys, smallest first, equal keys in position order:
/// the first k of a stable sort of the finite keys, in O(n k) time and O(k) memory.
std::vector<size_t> smallest_k(const std::vector<double>& keys, size_t k);

}  // namespace mast
