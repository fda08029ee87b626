#include "mc/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mast {

namespace {

// the continued fraction of I_x(a, b) (Numerical Recipes 6.4), modified Lentz
double beta_continued_fraction(double x, double a, double b) {
  constexpr double tiny = 1e-300, eps = 1e-16;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < eps) break;
  }
  return h;
}

}  // namespace

double regularized_incomplete_beta(double x, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                           a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  // the continued fraction converges fast for x < (a + 1) / (a + b + 2); use symmetry beyond
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(x, a, b) / a;
  return 1.0 - front * beta_continued_fraction(1.0 - x, b, a) / b;
}

double beta_quantile(double p, double a, double b) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (regularized_incomplete_beta(mid, a, b) < p)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

Interval clopper_pearson(std::int64_t k, std::int64_t n, double confidence) {
  Interval r;
  if (n <= 0) return r;
  const double alpha = 1.0 - confidence;
  const double kd = static_cast<double>(k), nd = static_cast<double>(n);
  r.lo = k <= 0 ? 0.0 : beta_quantile(0.5 * alpha, kd, nd - kd + 1.0);
  r.hi = k >= n ? 1.0 : beta_quantile(1.0 - 0.5 * alpha, kd + 1.0, nd - kd);
  return r;
}

std::int64_t runs_needed_zero_events(double p_max, double confidence) {
  return static_cast<std::int64_t>(std::ceil(std::log(1.0 - confidence) / std::log1p(-p_max)));
}

double quantile_sorted(const std::vector<double>& s, double q) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = q * static_cast<double>(s.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(h));
  if (i + 1 >= s.size()) return s.back();
  return s[i] + (h - static_cast<double>(i)) * (s[i + 1] - s[i]);
}

std::vector<size_t> smallest_k(const std::vector<double>& keys, size_t k) {
  std::vector<size_t> best;  // sorted by key, then position
  if (k == 0) return best;
  for (size_t i = 0; i < keys.size(); ++i) {
    const double x = keys[i];
    if (!std::isfinite(x) || (best.size() == k && !(x < keys[best.back()]))) continue;
    // after the equal keys: they came first
    const auto at = std::upper_bound(best.begin(), best.end(), x,
                                     [&](double v, size_t j) { return v < keys[j]; });
    best.insert(at, i);
    if (best.size() > k) best.pop_back();
  }
  return best;
}

SampleStats sample_stats(std::vector<double> v) {
  SampleStats st;
  st.n = static_cast<std::int64_t>(v.size());
  if (v.empty()) return st;
  std::sort(v.begin(), v.end());
  st.min = v.front();
  st.max = v.back();
  double sum = 0.0;
  for (double x : v) sum += x;
  st.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - st.mean) * (x - st.mean);
  st.sigma = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  st.p1 = quantile_sorted(v, 0.01);
  st.p5 = quantile_sorted(v, 0.05);
  st.p50 = quantile_sorted(v, 0.50);
  return st;
}

}  // namespace mast
