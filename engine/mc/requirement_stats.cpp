#include "mc/requirement_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mc/statistics.hpp"

namespace mast {

using ojson = nlohmann::ordered_json;

namespace {

constexpr double kConfidence = 0.95;
constexpr size_t kWorstRuns = 10;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string num(double v, int digits = 4) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

ojson margin_stats(std::vector<double> m) {
  ojson j;
  j["n"] = m.size();
  if (m.empty()) return j;
  std::sort(m.begin(), m.end());
  j["min"] = m.front();
  j["p1"] = quantile_sorted(m, 0.01);
  j["p50"] = quantile_sorted(m, 0.50);
  return j;
}

// pass / fail counts of one requirement (or of one of its targets) over the evaluated runs
struct Tally {
  std::int64_t runs = 0, fail = 0;
  std::vector<double> margins, values;
  double worst_margin = std::numeric_limits<double>::infinity();
  std::int64_t worst_run = -1;
};

void add_probability(ojson& j, const Tally& t) {
  const Interval iv = clopper_pearson(t.fail, t.runs, kConfidence);
  j["runs"] = t.runs;
  j["pass"] = t.runs - t.fail;
  j["fail"] = t.fail;
  j["p_fail"] = t.runs > 0 ? double(t.fail) / double(t.runs) : 0.0;
  j["ci95_lo"] = iv.lo;
  j["ci95_hi"] = iv.hi;
}

}  // namespace

std::vector<RequirementMetric> requirement_metrics(const RunsNumbers& t) {
  struct Kind {
    const char* requirement;
    const char* unit;
    const char* suffix;
    bool lower_is_worse;
  };
  static const Kind kinds[] = {{"min_clearance_m", "m", ".min_surface_m", true},
                               {"min_separation_velocity_mps", "m/s", ".sep_vel_mps", true},
                               {"max_tip_off_rate_dps", "deg/s", ".tip_off_dps", false}};
  std::vector<RequirementMetric> out;
  for (const Kind& k : kinds) {
    RequirementMetric m;
    m.requirement = k.requirement;
    m.unit = k.unit;
    m.lower_is_worse = k.lower_is_worse;
    const std::string suffix = k.suffix;
    for (size_t c = 0; c < t.header.size(); ++c)
      if (ends_with(t.header[c], suffix)) {
        m.targets.push_back(t.header[c].substr(0, t.header[c].size() - suffix.size()));
        m.columns.push_back(c);
      }
    if (!m.columns.empty()) out.push_back(std::move(m));
  }
  return out;
}

std::vector<double> worst_values(const RequirementMetric& m, const RunsNumbers& t,
                                 std::vector<int>* which) {
  std::vector<double> worst(t.rows(), std::numeric_limits<double>::quiet_NaN());
  if (which) which->assign(t.rows(), -1);
  for (size_t i = 0; i < m.columns.size(); ++i) {
    const std::vector<double> v = t.values(m.columns[i]);
    for (size_t r = 0; r < t.rows(); ++r) {
      if (!std::isfinite(v[r])) continue;
      // NaN: nothing measured yet (the same test as take_if_worse's which < 0)
      if (std::isnan(worst[r]) || (m.lower_is_worse ? v[r] < worst[r] : v[r] > worst[r])) {
        worst[r] = v[r];
        if (which) (*which)[r] = static_cast<int>(i);
      }
    }
  }
  return worst;
}

// Each target's column is read once; the run's worst value over the targets is kept per run
// (12 bytes), so a requirement holds a few numbers per run, not the table.
ojson requirements_summary(const RunsNumbers& t, const RequirementsSpec& req, const std::string& dir) {
  const std::vector<RequirementMetric> metrics = requirement_metrics(t);
  std::vector<std::pair<std::string, double>> given;
  if (req.min_clearance_m) given.emplace_back("min_clearance_m", *req.min_clearance_m);
  if (req.min_separation_velocity_mps)
    given.emplace_back("min_separation_velocity_mps", *req.min_separation_velocity_mps);
  if (req.max_tip_off_rate_dps) given.emplace_back("max_tip_off_rate_dps", *req.max_tip_off_rate_dps);

  std::int64_t evaluated = 0;
  for (size_t r = 0; r < t.rows(); ++r) evaluated += !t.failed(r);
  std::vector<bool> run_fails(t.rows(), false);

  ojson items = ojson::array();
  std::vector<std::string> failed_lines;
  for (const auto& [name, limit] : given) {
    const RequirementMetric* m = nullptr;
    for (const RequirementMetric& x : metrics)
      if (x.requirement == name) m = &x;
    ojson item;
    item["requirement"] = name;
    item["limit"] = limit;
    item["unit"] = m ? m->unit : (name == "min_clearance_m" ? "m" : name == "max_tip_off_rate_dps" ? "deg/s" : "m/s");
    Tally all;
    all.runs = evaluated;  // nothing measured: passes, as in a single run
    // per run of those evaluated: its worst value over the targets, which target gave it
    std::vector<double> worst(t.rows(), std::numeric_limits<double>::quiet_NaN());
    std::vector<int> which(t.rows(), -1);
    ojson targets = ojson::array();
    const double lim = limit;
    auto margin_of = [&](double v) { return m->lower_is_worse ? v - lim : lim - v; };
    for (size_t i = 0; m != nullptr && i < m->columns.size(); ++i) {
      const std::vector<double> v = t.values(m->columns[i]);
      Tally pt;
      for (size_t r = 0; r < t.rows(); ++r) {
        const double x = v[r];
        if (t.failed(r) || !std::isfinite(x)) continue;
        const double mg = margin_of(x);
        ++pt.runs;
        pt.fail += mg < 0.0;
        pt.margins.push_back(mg);
        if (mg < pt.worst_margin) {
          pt.worst_margin = mg;
          pt.worst_run = t.run[r];
        }
        take_if_worse(*m, x, static_cast<int>(i), worst[r], which[r]);
      }
      if (pt.runs == 0) continue;
      ojson j;
      j["where"] = m->targets[i];
      add_probability(j, pt);
      j["margin"] = margin_stats(std::move(pt.margins));
      j["run_of_min_margin"] = pt.worst_run;
      targets.push_back(j);
    }
    // the run's margin (NaN: nothing measured), over the evaluated runs in run order
    std::vector<double> margin(t.rows(), std::numeric_limits<double>::quiet_NaN());
    for (size_t r = 0; r < t.rows(); ++r) {
      if (which[r] < 0) continue;
      const double mg = margin_of(worst[r]);
      margin[r] = mg;
      all.fail += mg < 0.0;
      if (mg < 0.0) run_fails[r] = true;
      all.margins.push_back(mg);
      all.values.push_back(worst[r]);
    }
    add_probability(item, all);
    item["margin"] = margin_stats(std::move(all.margins));
    ojson values = margin_stats(all.values);
    if (!all.values.empty()) {
      values["max"] = *std::max_element(all.values.begin(), all.values.end());
      if (!m->lower_is_worse) {
        // the worst tip-off is the largest: its high percentiles
        std::sort(all.values.begin(), all.values.end());
        values["p99"] = quantile_sorted(all.values, 0.99);
      }
    }
    std::vector<double>().swap(all.values);
    item["value"] = values;
    // the runs of least margin (ties in run order)
    const std::vector<size_t> least = smallest_k(margin, kWorstRuns);
    auto where = [&](size_t row) { return m->targets[static_cast<size_t>(which[row])]; };
    ojson worst_runs = ojson::array();
    for (const size_t row : least) {
      worst_runs.push_back({{"run", t.run[row]},
                            {"value", worst[row]},
                            {"margin", margin[row]},
                            {"where", where(row)},
                            {"pass", margin[row] >= 0.0},
                            {"status", mc_status_name(t.status[row])},
                            {"replay", "mast replay " + dir + " --run " + std::to_string(t.run[row])}});
    }
    item["worst_runs"] = worst_runs;
    item["per_target"] = targets;
    if (all.fail > 0) {
      const size_t w = least.front();
      const Interval iv = clopper_pearson(all.fail, all.runs, kConfidence);
      failed_lines.push_back(name + " failed in " + std::to_string(all.fail) + " of " +
                             std::to_string(all.runs) + " runs (p_fail " +
                             num(double(all.fail) / double(all.runs)) + ", 95% [" + num(iv.lo) +
                             ", " + num(iv.hi) + "]; worst " + num(worst[w]) + " " + item["unit"].get<std::string>() +
                             ", " + where(w) + ", run " + std::to_string(t.run[w]) + ")");
    }
    items.push_back(item);
  }

  ojson j;
  const size_t n_evaluated = static_cast<size_t>(evaluated);
  j["evaluated_runs"] = n_evaluated;
  j["not_evaluated_numerical_failures"] = t.rows() - n_evaluated;
  Tally any;
  any.runs = evaluated;
  for (size_t r = 0; r < t.rows(); ++r) any.fail += run_fails[r];
  ojson a;
  add_probability(a, any);
  j["any_requirement"] = a;
  j["all_met"] = !given.empty() && any.fail == 0 && any.runs > 0;
  j["items"] = items;
  std::string verdict;
  const std::string failures =
      t.rows() > n_evaluated
          ? " (" + std::to_string(t.rows() - n_evaluated) +
                " runs failed numerically and are not counted)"
          : "";
  if (given.empty()) {
    verdict = "no requirements set (/requirements): nothing to verify";
  } else if (evaluated == 0) {
    verdict = "requirements not verified: no run was evaluated" + failures;
  } else if (any.fail == 0) {
    const Interval iv = clopper_pearson(0, any.runs, kConfidence);
    verdict = "all " + std::to_string(given.size()) + " requirements met in " +
              std::to_string(any.runs) + " runs: p_fail <= " + num(iv.hi) +
              " (upper end of the 95% Clopper-Pearson interval)" + failures;
  } else {
    verdict = "REQUIREMENTS NOT MET in " + std::to_string(any.fail) + " of " +
              std::to_string(any.runs) + " runs: ";
    for (size_t i = 0; i < failed_lines.size(); ++i) verdict += (i ? "; " : "") + failed_lines[i];
    verdict += failures;
  }
  j["verdict"] = verdict;
  return j;
}

ojson close_approaches_json(const RunsNumbers& t, std::int64_t evaluated) {
  const long col = t.column("any_flyby");
  Tally f;
  f.runs = evaluated;
  if (col >= 0) {
    const std::vector<double> v = t.values(static_cast<size_t>(col));
    for (size_t r = 0; r < t.rows(); ++r)
      if (!t.failed(r) && v[r] == 1.0) ++f.fail;
  }
  ojson fly;
  fly["runs"] = f.fail;
  fly["of"] = f.runs;
  fly["p"] = f.runs > 0 ? double(f.fail) / double(f.runs) : 0.0;
  const Interval iv = clopper_pearson(f.fail, f.runs, kConfidence);
  fly["ci95_lo"] = iv.lo;
  fly["ci95_hi"] = iv.hi;
  ojson j;
  j["flyby"] = fly;
  j["note"] = "a close fly-by (range rate changing sign within /collision/flyby_distance_m) is "
              "a close approach, not a collision";
  return j;
}

bool requirements_all_met(const nlohmann::json& s) {
  // no requirement given, or no run evaluated: nothing failed
  if (!s.contains("any_requirement")) return true;
  return s["any_requirement"].value("fail", 0) == 0;
}

}  // namespace mast
