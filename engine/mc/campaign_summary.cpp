// mc_summary.json: the statistics of a campaign's runs table (campaign_summary_json).

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "mc/campaign.hpp"
#include "mc/campaign_files.hpp"
#include "mc/requirement_stats.hpp"
#include "mc/runs_numbers.hpp"
#include "mc/sensitivity.hpp"
#include "mc/statistics.hpp"

namespace mast {

using ojson = nlohmann::ordered_json;

namespace {

constexpr double kClaimP = 0.0027;
constexpr double kConfidence = 0.95;
constexpr size_t kWorstRuns = 10;

std::int64_t count_status(const RunsNumbers& t, McStatus status) {
  std::int64_t n = 0;
  for (McStatus s : t.status) n += s == status;
  return n;
}

// a count column's total (empty fields count 0)
std::int64_t column_total(const RunsNumbers& t, long c) {
  std::int64_t n = 0;
  if (c < 0) return n;
  for (double x : t.values(static_cast<size_t>(c)))
    if (std::isfinite(x)) n += std::llround(x);
  return n;
}

ojson stats_json(const SampleStats& s, bool percentiles) {
  ojson j;
  j["n"] = s.n;
  if (s.n == 0) return j;
  j["min"] = s.min;
  if (percentiles) {
    j["p1"] = s.p1;
    j["p5"] = s.p5;
    j["p50"] = s.p50;
  }
  j["mean"] = s.mean;
  j["sigma"] = s.sigma;
  j["max"] = s.max;
  return j;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}


}  // namespace

// all but the message, the end time and the pairs' times and flags (a large campaign's summary
// does not hold the whole text; the drawn values stay for the sensitivity)
bool summary_column(const std::string& name) {
  return name != "message" && name != "t_end_s" && !ends_with(name, ".t_min_surface_s") &&
         !ends_with(name, ".flags");
}

// Each statistic reads one column at a time from the table's scratch file (RunsNumbers::values),
// so the summary holds a few columns of 8 bytes per run at once, never the whole table.
std::string campaign_summary_json(const RunsNumbers& t, const CampaignInfo& info,
                                  const std::string& dir, const RequirementsSpec* req) {
  auto col = [&](const std::string& name) { return t.column(name); };
  const std::int64_t n = static_cast<std::int64_t>(t.rows());
  const std::int64_t failed = count_status(t, McStatus::kNumericalFailure);
  const std::int64_t evaluated = n - failed;
  ojson j;
  j["scenario"] = info.scenario_path;
  j["scenario_digest"] = info.scenario_digest;
  j["seed"] = info.seed;
  // partial: an interrupted campaign (mast mc --resume completes it)
  j["status"] = n == info.run_end - info.run_begin ? "complete" : "partial";
  j["runs_planned"] = info.run_end - info.run_begin;
  std::int64_t first = 0, last = -1;
  if (n > 0) {
    first = t.run.front();
    last = t.run.back();
  }
  const std::int64_t rej_inertia = column_total(t, col("inertia_rejections"));
  const std::int64_t rej_other = column_total(t, col("other_rejections"));
  j["runs"] = {{"done", n},
               {"ok", count_status(t, McStatus::kOk)},
               {"stopped_by_collision", count_status(t, McStatus::kCollision)},
               {"failed", failed},
               {"first_run", first},
               {"last_run", last}};
  j["draw_rejections"] = {{"inertia", rej_inertia}, {"other", rej_other}};

  // collision probability per kind, over the runs that did not fail
  ojson prob;
  const std::vector<std::pair<std::string, std::vector<std::string>>> kinds = {
      {"geometry", {"any_geometry"}},
      {"constant_spheres", {"any_constant_spheres"}},
      {"growing_spheres", {"any_growing_spheres"}},
      {"any_collision", {"any_geometry", "any_constant_spheres", "any_growing_spheres"}}};
  for (const auto& [kind, cols] : kinds) {
    std::vector<bool> hit(t.rows(), false);
    for (const std::string& c : cols) {
      if (col(c) < 0) continue;
      const std::vector<double> v = t.values(static_cast<size_t>(col(c)));
      for (size_t r = 0; r < t.rows(); ++r) hit[r] = hit[r] || v[r] == 1.0;
    }
    std::int64_t k = 0;
    for (size_t r = 0; r < t.rows(); ++r) k += !t.failed(r) && hit[r];
    const Interval iv = clopper_pearson(k, evaluated, kConfidence);
    prob[kind] = {{"runs", k},
                  {"of", evaluated},
                  {"p", evaluated > 0 ? double(k) / double(evaluated) : 0.0},
                  {"ci95_lo", iv.lo},
                  {"ci95_hi", iv.hi}};
  }
  j["collision_probability"] = prob;
  // a close fly-by is a close approach, not a collision
  j["close_approaches"] = close_approaches_json(t, evaluated);
  j["claim"] = {{"p_max", kClaimP},
                {"confidence", kConfidence},
                {"runs_needed_with_zero_collisions", runs_needed_zero_events(kClaimP, kConfidence)},
                {"met", evaluated >= runs_needed_zero_events(kClaimP, kConfidence) &&
                            prob["any_collision"]["runs"].get<std::int64_t>() == 0}};

  // clearance per pair, and the worst runs (the run's least clearance and its pair, 12 bytes
  // per run, released before the requirements and the sensitivity)
  const std::string min_suffix = ".min_surface_m";
  std::vector<double> run_min(t.rows(), std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> run_min_column(t.rows(), 0);  // the column of the run's closest pair
  ojson pairs = ojson::array();
  for (size_t c = 0; c < t.header.size(); ++c) {
    if (!ends_with(t.header[c], min_suffix)) continue;
    const std::string pair = t.header[c].substr(0, t.header[c].size() - min_suffix.size());
    const std::vector<double> column = t.values(c);
    std::vector<double> v;
    double worst = std::numeric_limits<double>::infinity();
    std::int64_t worst_run = -1;
    for (size_t r = 0; r < t.rows(); ++r) {
      const double x = column[r];
      if (!std::isfinite(x)) continue;
      v.push_back(x);
      if (x < worst) {
        worst = x;
        worst_run = t.run[r];
      }
      if (x < run_min[r]) {
        run_min[r] = x;
        run_min_column[r] = static_cast<std::uint32_t>(c);
      }
    }
    if (v.empty()) continue;
    ojson p;
    p["pair"] = pair;
    p["min_surface_m"] = stats_json(sample_stats(v), true);
    p["run_of_min"] = worst_run;
    pairs.push_back(p);
  }
  j["clearance"] = pairs;

  ojson seps = ojson::array();
  const std::string vel_suffix = ".sep_vel_mps";
  for (size_t c = 0; c < t.header.size(); ++c) {
    if (!ends_with(t.header[c], vel_suffix)) continue;
    const std::string body = t.header[c].substr(0, t.header[c].size() - vel_suffix.size());
    const long ct = col(body + ".tip_off_dps");
    std::vector<double> v, w;
    for (double x : t.values(c))
      if (std::isfinite(x)) v.push_back(x);
    if (ct >= 0)
      for (double y : t.values(static_cast<size_t>(ct)))
        if (std::isfinite(y)) w.push_back(y);
    seps.push_back({{"payload", body},
                    {"sep_vel_mps", stats_json(sample_stats(v), false)},
                    {"tip_off_dps", stats_json(sample_stats(w), false)}});
  }
  j["separations"] = seps;

  ojson worst = ojson::array();
  for (const size_t r : smallest_k(run_min, kWorstRuns)) {
    worst.push_back({{"run", t.run[r]},
                     {"min_surface_m", run_min[r]},
                     {"pair", t.header[run_min_column[r]].substr(
                                  0, t.header[run_min_column[r]].size() - min_suffix.size())},
                     {"status", mc_status_name(t.status[r])},
                     {"replay", "mast replay " + dir + " --run " + std::to_string(t.run[r])}});
  }
  j["worst_runs"] = worst;
  std::vector<double>().swap(run_min);
  std::vector<std::uint32_t>().swap(run_min_column);
  // the requirements over the runs (mc/requirement_stats.hpp)
  // and which dispersions drive them (mc/sensitivity.hpp)
  if (req) j["requirements"] = requirements_summary(t, *req, dir);
  if (req) j["sensitivity"] = sensitivity_summary(t);
  return j.dump(2) + "\n";
}

}  // namespace mast
