#pragma once
// The worst-case search over a scenario's dispersions (mast worst, docs/monte_carlo.md): a
// global derivative-free search (NLopt's CRS2 with local mutation) in the box of each drawn
// value's truncation (mc/worst_case_space.hpp), then a local polish (BOBYQA, or Sbplx in many
// dimensions), for the least margin of one requirement metric. The search runs `starts`
// independent searches, each with its own seed and start point, on worker processes; each is
// deterministic, so the result depends on (scenario, metric, evaluations, seed, starts, start
// points) and never on the number of workers.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mc/worst_case_space.hpp"
#include "sim/simulation.hpp"

namespace mast {

/// A requirement metric of one run.
enum class WorstMetric { kClearance, kSeparationVelocity, kTipOff };

struct MetricSpec {
  WorstMetric kind = WorstMetric::kClearance;
  /// "" for the run's worst over its pairs or payloads; else one pair "A/B" or one payload.
  std::string target;
};
/// Parses "min_clearance_m", "min_separation_velocity_mps", "max_tip_off_rate_dps" (or
/// "clearance", "sep_vel", "tip_off"), optionally ":TARGET"; nullopt when unknown.
std::optional<MetricSpec> parse_metric(const std::string& s);
/// The requirement key of a metric.
const char* metric_requirement(WorstMetric m);
/// The metric of a finished run (NaN when nothing was measured: no monitored pair, no
/// separation, an unknown target): the same arithmetic as sim/requirements.cpp. where (if not
/// null) gets the bodies that gave it (the pair's two, or the payload).
double metric_value(const Simulation& sim, const MetricSpec& m,
                    std::vector<std::string>* where = nullptr);
/// The metric of a runs.csv row (header names), NaN when not measured.
double metric_value(const std::vector<std::string>& header, const std::vector<std::string>& row,
                    const MetricSpec& m);
/// What the search minimises: the value, or minus the value for the tip-off (larger is worse).
double metric_objective(const MetricSpec& m, double value);

/// One evaluation of the search.
struct WorstEvaluation {
  /// Global index in the trace (phase, start, order within the start).
  std::int64_t index = 0;
  /// 0 global, 1 local polish.
  int phase = 0;
  int start = 0;
  std::vector<double> z;
  /// The metric (NaN when infeasible) and the objective (kInfeasible when infeasible).
  double value = 0.0, objective = 0.0;
  /// ok | collision | invalid (the file breaks a rule) | numerical_failure | not_measured
  std::string status;
  std::string message;
  /// The bodies that gave the value (a pair's two, or one payload).
  std::vector<std::string> where;
};
/// The objective of a point that cannot be evaluated.
constexpr double kInfeasibleObjective = 1e30;

struct WorstCaseOptions {
  MetricSpec metric;
  /// Simulations in all (global and polish, over every start).
  std::int64_t evaluations = 100;
  std::uint64_t seed = 1;
  /// Worker processes (>= 1).
  int threads = 1;
  /// Independent searches (each gets evaluations / starts).
  int starts = 2;
  /// Start points (z), one per start at most (the others start at the nominal, z = 0).
  std::vector<std::vector<double>> start_points;
  /// Fraction of each start's evaluations for the global phase.
  double global_fraction = 0.7;
  /// Directory for the workers' scratch files.
  std::string scratch_dir;
  /// The scenario file's directory (the loader's base_dir).
  std::string base_dir;
  /// Called in the parent after each phase (done, total); may be empty.
  std::function<void(std::int64_t, std::int64_t)> progress;
};

struct WorstCaseResult {
  std::vector<WorstEvaluation> trace;
  /// Index into trace of the worst case (least objective; the first on a tie).
  size_t best = 0;
  /// The worst case's scenario file text.
  std::string scenario_text;
  std::string global_algorithm, local_algorithm;
};

/// Evaluates one point: writes its scenario text (with the description), loads it (base_dir)
/// and simulates it.
WorstEvaluation evaluate_point(const SearchSpace& space, const MetricSpec& metric,
                               const std::vector<double>& z, const std::string& base_dir,
                               const std::string& description);

/// The description written into the worst case's file.
std::string worst_case_description(const SearchSpace& space, const WorstCaseOptions& opt);

/// Runs the search. Throws std::runtime_error (no axis to search, a worker that died, I/O).
WorstCaseResult search_worst_case(const SearchSpace& space, const WorstCaseOptions& opt);

}  // namespace mast
