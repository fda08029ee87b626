#pragma once
// Which dispersions drive the margins: for each requirement metric of a campaign (the run's
// worst clearance, separation velocity and tip-off, and each pair's clearance and each
// payload's separation velocity and tip-off) the Spearman rank correlation of every drawn value
// with it, with its two-sided significance.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mc/runs_numbers.hpp"

namespace mast {

/// Ranks of values (1 .. n; ties get the mean of their ranks).
std::vector<double> average_ranks(const std::vector<double>& v);

/// A rank correlation and its significance.
struct RankCorrelation {
  /// Spearman's rho (the Pearson correlation of the ranks), in [-1, 1].
  double rho = 0.0;
  /// Two-sided p-value of rho = 0: t = rho sqrt((n - 2) / (1 - rho^2)) against Student's t
  /// with n - 2 degrees of freedom (p = I_{(n-2)/(n-2+t^2)}((n - 2)/2, 1/2)).
  double p = 1.0;
  std::int64_t n = 0;
  /// false when either sample is constant or n < 3 (rho undefined).
  bool defined = false;
};
RankCorrelation spearman(const std::vector<double>& x, const std::vector<double>& y);

/// The two-sided p-value of Student's t with df degrees of freedom, P(|T| >= |t|).
double student_t_two_sided_p(double t, double df);

/// The sensitivity section of mc_summary.json (runs that failed numerically are left out; a
/// drawn value that is constant over the runs is left out). Per metric: the parameters sorted
/// by |rho| (all of them for the three run-level metrics, the first top_per_target for each
/// pair and payload).
nlohmann::ordered_json sensitivity_summary(const RunsNumbers& t, size_t top_per_target = 8);

}  // namespace mast
