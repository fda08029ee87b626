// mast worst SCENARIO --metric M --evaluations N ...: the worst-case search over the dispersions

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "cmd_worst.hpp"
#include "commands.hpp"
#include "mc/campaign.hpp"
#include "mc/runs_table.hpp"
#include "mc/worst_case.hpp"
#include "out_dir.hpp"
#include "output/run_outputs.hpp"
#include "scenario/input_digest.hpp"
#include "scenario/load_scenario.hpp"

namespace mast::cli {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

constexpr const char* kHelp =
    "usage: mast worst SCENARIO --metric M[:TARGET] --evaluations N [--seed S] [--threads T]\n"
    "                  [--starts J] [--from DIR] [--out DIR] [--force] [--quiet]\n"
    "\n"
    "Searches the scenario's dispersion space (each drawn value within its truncation, or\n"
    "+-3 sigma without one) for the least margin of one requirement metric: a global\n"
    "derivative-free search (NLopt CRS2-LM) then a local polish (BOBYQA, or Sbplx in more than\n"
    "20 dimensions), in J independent starts (default 2) of N/J simulations each, on T worker\n"
    "processes (default: the number of cores). The result depends on the scenario, metric, N,\n"
    "S, J and --from, never on T. docs/monte_carlo.md.\n"
    "\n"
    "  --metric M     min_clearance_m (clearance), min_separation_velocity_mps (sep_vel) or\n"
    "                 max_tip_off_rate_dps (tip_off); :TARGET for one pair A/B or one payload\n"
    "  --evaluations N  simulations in all\n"
    "  --seed S       seed of the global searches (default 1)\n"
    "  --starts J     independent searches (default 2)\n"
    "  --from DIR     start the searches from the worst runs of the campaign in DIR (a mast mc\n"
    "                 directory of the same scenario)\n"
    "  --out DIR      outputs (default out/<scenario file name>_worst):\n"
    "    worst_case.json    the worst case as an ordinary scenario file (the values set, the\n"
    "                       AOCS file inlined, no dispersions): mast run reproduces it exactly\n"
    "    worst_trace.csv    every evaluation: phase, start, status, objective, value, the values\n"
    "    worst_summary.json the metric's worst value and margin, where it was found, the values\n"
    "  --force        replace the outputs of a previous search in DIR\n"
    "\n"
    "exit status: 0 done, 2 invalid input (or DIR refused, or an I/O error), 64 usage error\n";

bool parse_count(const std::string& s, long long& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(s.c_str(), &end, 10);
  return end != s.c_str() && *end == '\0' && errno == 0;
}

std::string num17(double v) {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string clean(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = c == ',' ? ';' : ' ';
  return s;
}

// the start points from a campaign's worst runs for the metric
std::vector<std::vector<double>> campaign_starts(const std::string& dir, const std::string& digest,
                                                 const SearchSpace& space, const MetricSpec& m,
                                                 int starts, std::string& note) {
  const CampaignInfo info = read_campaign_info(dir);
  if (info.scenario_digest != digest)
    throw std::runtime_error("--from " + dir + " is a campaign of another scenario (or of this file before a change)");
  const RunsTable t = read_runs_csv((fs::path(dir) / "runs.csv").string());
  std::vector<std::pair<double, size_t>> order;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][2] == "numerical_failure") continue;
    const double f = metric_objective(m, metric_value(t.header, t.rows[r], m));
    if (f < kInfeasibleObjective) order.emplace_back(f, r);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<double>> out;
  for (size_t k = 0; k < order.size() && static_cast<int>(k) < starts; ++k) {
    std::map<std::string, double> drawn;
    const auto& row = t.rows[order[k].second];
    for (size_t c = 0; c < t.header.size(); ++c)
      if (!row[c].empty()) drawn[t.header[c]] = std::strtod(row[c].c_str(), nullptr);
    out.push_back(space.z_of(drawn));
    note += (note.empty() ? "" : ", ") + std::string("run ") + row[0];
  }
  return out;
}

}  // namespace

int cmd_worst(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return kOk;
  }
  std::string scenario, out_dir, from, metric_text;
  long long evaluations = 0, starts = 2, seed = 1;
  long long threads = std::max(1u, std::thread::hardware_concurrency());
  bool quiet = false, force = false;
  auto usage = [&](const std::string& why) {
    std::fprintf(stderr, "mast worst: %s\n\n%s", why.c_str(), kHelp);
    return kUsage;
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--metric" && has_value) {
      metric_text = args[++i];
    } else if (a == "--evaluations" && has_value) {
      if (!parse_count(args[++i], evaluations) || evaluations < 1 || evaluations > 100000000)
        return usage("--evaluations needs an integer in [1, 1e8]");
    } else if (a == "--seed" && has_value) {
      if (!parse_count(args[++i], seed) || seed < 0) return usage("--seed needs a non-negative integer");
    } else if (a == "--threads" && has_value) {
      if (!parse_count(args[++i], threads) || threads < 1 || threads > 1024)
        return usage("--threads needs an integer in [1, 1024]");
    } else if (a == "--starts" && has_value) {
      if (!parse_count(args[++i], starts) || starts < 1 || starts > 1024)
        return usage("--starts needs an integer in [1, 1024]");
    } else if (a == "--from" && has_value) {
      from = args[++i];
    } else if (a == "--out" && has_value) {
      out_dir = args[++i];
    } else if (a == "--force") {
      force = true;
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.starts_with("-") && scenario.empty()) {
      scenario = a;
    } else {
      return usage("unexpected argument '" + a + "'");
    }
  }
  if (scenario.empty()) return usage("needs a scenario file");
  if (metric_text.empty()) return usage("needs --metric M (min_clearance_m, min_separation_velocity_mps, max_tip_off_rate_dps)");
  const std::optional<MetricSpec> metric = parse_metric(metric_text);
  if (!metric)
    return usage("--metric: unknown metric '" + metric_text +
                 "' (min_clearance_m, min_separation_velocity_mps, max_tip_off_rate_dps, optionally :TARGET)");
  if (evaluations < 1) return usage("needs --evaluations N");
  if (starts > evaluations) return usage("--starts must not exceed --evaluations");
  if (out_dir.empty()) out_dir = (fs::path("out") / (fs::path(scenario).stem().string() + "_worst")).string();

  const LoadResult r = load_scenario_file(scenario);
  if (!r.ok()) {
    print_load_errors(scenario, r.errors);
    return kInvalidInput;
  }
  try {
    // the target must be a monitored pair or a separating payload
    if (!metric->target.empty()) {
      const RunsLayout l = runs_layout(*r.scenario);
      std::string known;
      bool found = false;
      if (metric->kind == WorstMetric::kClearance) {
        for (const auto& [a, b] : l.pairs) {
          const std::string p = l.body_names[static_cast<size_t>(a)] + "/" + l.body_names[static_cast<size_t>(b)];
          found = found || p == metric->target;
          if (known.size() < 200) known += (known.empty() ? "" : ", ") + p;
        }
      } else {
        for (int b : l.separating) {
          found = found || l.body_names[static_cast<size_t>(b)] == metric->target;
          known += (known.empty() ? "" : ", ") + l.body_names[static_cast<size_t>(b)];
        }
      }
      if (!found) {
        std::fprintf(stderr, "mast worst: --metric %s: \"%s\" is not a %s of the scenario (%s%s)\n",
                     metric_text.c_str(), metric->target.c_str(),
                     metric->kind == WorstMetric::kClearance ? "monitored pair A/B" : "separating payload",
                     known.c_str(), known.size() >= 200 ? ", ..." : "");
        return kInvalidInput;
      }
    }
    const std::string base_dir = fs::absolute(scenario).parent_path().string();
    const SearchSpace space(r.scenario, r.text, base_dir);
    WorstCaseOptions opt;
    opt.metric = *metric;
    opt.evaluations = evaluations;
    opt.seed = static_cast<std::uint64_t>(seed);
    opt.threads = static_cast<int>(threads);
    opt.starts = static_cast<int>(starts);
    opt.base_dir = base_dir;
    opt.scratch_dir = out_dir;
    std::string from_note;
    if (!from.empty())
      opt.start_points = campaign_starts(from, inputs_digest(r.text, r.referenced_files), space, *metric, opt.starts, from_note);
    if (!prepare_out_dir("worst", out_dir, {"worst_case.json", "worst_trace.csv", "worst_summary.json"}, force))
      return kInvalidInput;
    if (!quiet)
      opt.progress = [&](std::int64_t done, std::int64_t total) {
        std::fprintf(stderr, "  %lld/%lld evaluations\n", static_cast<long long>(done), static_cast<long long>(total));
      };
    const auto t0 = std::chrono::steady_clock::now();
    const WorstCaseResult res = search_worst_case(space, opt);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // the trace
    const auto& axes = space.axes();
    std::string trace = "eval,phase,start,status,objective,value,message";
    for (const SearchAxis& a : axes) trace += "," + clean(a.name);
    trace += "\n";
    for (const WorstEvaluation& e : res.trace) {
      trace += std::to_string(e.index) + "," + (e.phase == 0 ? "global" : "local") + "," +
               std::to_string(e.start) + "," + e.status + "," + num17(e.objective) + "," +
               num17(e.value) + "," + clean(e.message);
      for (double v : space.axis_values(e.z)) trace += "," + num17(v);
      trace += "\n";
    }
    const WorstEvaluation& best = res.trace[res.best];
    const fs::path out(out_dir);
    write_file_atomically((out / "worst_case.json").string(), res.scenario_text);
    write_file_atomically((out / "worst_trace.csv").string(), trace);
    ojson s;
    s["scenario"] = fs::absolute(scenario).lexically_normal().string();
    s["scenario_digest"] = inputs_digest(r.text, r.referenced_files);
    s["metric"] = metric_requirement(metric->kind);
    s["target"] = metric->target.empty() ? "worst" : metric->target;
    s["evaluations"] = res.trace.size();
    s["seed"] = seed;
    s["starts"] = starts;
    s["global_algorithm"] = res.global_algorithm;
    s["local_algorithm"] = res.local_algorithm;
    s["dimensions"] = axes.size();
    if (!from.empty()) s["started_from"] = from + ": " + from_note;
    s["worst_value"] = std::isfinite(best.value) ? ojson(best.value) : ojson(nullptr);
    s["worst_status"] = best.status;
    const RequirementsSpec& q = r.scenario->requirements;
    const std::optional<double> limit = metric->kind == WorstMetric::kClearance ? q.min_clearance_m
                                        : metric->kind == WorstMetric::kSeparationVelocity ? q.min_separation_velocity_mps
                                                                                             : q.max_tip_off_rate_dps;
    if (limit && std::isfinite(best.value)) {
      const double margin = metric->kind == WorstMetric::kTipOff ? *limit - best.value : best.value - *limit;
      s["limit"] = *limit;
      s["margin"] = margin;
      s["pass"] = margin >= 0.0;
    }
    s["found_at"] = {{"eval", best.index}, {"phase", best.phase == 0 ? "global" : "local"}, {"start", best.start}};
    ojson values = ojson::object(), zs = ojson::object();
    const std::vector<double> v = space.axis_values(best.z);
    for (size_t i = 0; i < axes.size(); ++i) {
      values[axes[i].name] = v[i];
      zs[axes[i].name] = best.z[i];
    }
    s["values"] = values;
    s["z_sigma"] = zs;
    s["reproduce"] = "mast run " + (out / "worst_case.json").string();
    write_file_atomically((out / "worst_summary.json").string(), s.dump(2) + "\n");
    if (!quiet)
      std::printf("%s: worst %s%s = %.6g (%s) at evaluation %lld of %zu (%s, start %d) in %.1f s; "
                  "%zu dimensions; outputs in %s\n",
                  r.scenario->name.c_str(), metric_requirement(metric->kind),
                  metric->target.empty() ? "" : (" of " + metric->target).c_str(), best.value,
                  best.status.c_str(), static_cast<long long>(best.index), res.trace.size(),
                  best.phase == 0 ? "global" : "local", best.start, wall, axes.size(), out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mast worst: %s\n", e.what());
    return kInvalidInput;
  }
  return kOk;
}

}  // namespace mast::cli
