#pragma once
// The requirements of a campaign (scenario "requirements", sim/requirements.hpp) over its runs:
// per requirement and per pair or payload the runs that pass and fail, the failure probability
// with its 95% Clopper-Pearson interval, margin statistics (min, p1, p50) and the worst runs
// with their replay command, and one verdict line. Computed from runs.csv alone, the same way
// evaluate_requirements judges one run (a run of the campaign and `mast replay` of it agree).

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mc/runs_numbers.hpp"
#include "scenario/scenario.hpp"

namespace mast {

/// A requirement metric of one run, read from runs.csv: the worst value over its targets (the
/// pairs' minimum surface distance, the payloads' separation velocity or tip-off rate).
struct RequirementMetric {
  /// min_clearance_m, min_separation_velocity_mps or max_tip_off_rate_dps.
  std::string requirement;
  /// m, m/s, deg/s.
  std::string unit;
  /// true: the smallest value is the worst (clearance, separation velocity).
  bool lower_is_worse = true;
  /// The pairs "A/B" or payloads measured, and their columns in the table.
  std::vector<std::string> targets;
  std::vector<size_t> columns;
};

/// The three requirement metrics of a runs table (those with no column are left out).
std::vector<RequirementMetric> requirement_metrics(const RunsNumbers& t);

/// Takes x, the value of target i in a row, as the row's worst so far when it is worse than
/// `worst` (or the first measured: which < 0); the first target wins a tie, as in
/// evaluate_requirements.
inline void take_if_worse(const RequirementMetric& m, double x, int i, double& worst, int& which) {
  if (which < 0 || (m.lower_is_worse ? x < worst : x > worst)) {
    worst = x;
    which = i;
  }
}

/// The worst value of a metric in every row over its targets (NaN when none was measured) and,
/// with which, the target that gave it (index into targets, -1 for none); reads the targets'
/// columns one at a time.
std::vector<double> worst_values(const RequirementMetric& m, const RunsNumbers& t,
                                 std::vector<int>* which = nullptr);

/// The requirements section of mc_summary.json: per requirement the limit, runs evaluated,
/// passed and failed, p_fail with its 95% interval, value and margin statistics, the worst runs
/// (replay commands name dir), and per pair or payload the same counts; the runs failing any
/// requirement; the verdict line. Runs that failed numerically are not evaluated.
nlohmann::ordered_json requirements_summary(const RunsNumbers& t, const RequirementsSpec& req,
                                            const std::string& dir);

/// The close approaches of mc_summary.json, apart from the collisions: the runs with a close
/// fly-by (any_flyby) of the `evaluated` runs that did not fail, p and its 95% interval.
nlohmann::ordered_json close_approaches_json(const RunsNumbers& t, std::int64_t evaluated);

/// Whether a requirements section says that no evaluated run failed a requirement.
bool requirements_all_met(const nlohmann::json& requirements_section);

}  // namespace mast
