// The worst-case search against a plain Monte Carlo campaign of the same number of simulations
// (issue 17's target): on vega_ssms, the campaign's worst run of a metric and what mast worst's
// search finds with as many simulations, with the wall and CPU time of each.

#include "worst_case_bench.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mc/campaign.hpp"
#include "mc/runs_table.hpp"
#include "mc/worst_case.hpp"
#include "scenario/load_scenario.hpp"

namespace mast::bench {

namespace {

namespace fs = std::filesystem;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU time (user + system) of this process and its waited-for children, s
double cpu_s() {
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  auto secs = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return secs(self.ru_utime) + secs(self.ru_stime) + secs(children.ru_utime) + secs(children.ru_stime);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

nlohmann::ordered_json worst_case_vs_campaign(const std::string& scenario_path,
                                              const std::string& metric_text, int simulations,
                                              int workers, std::uint64_t seed) {
  const std::string text = read_file(scenario_path);
  const std::string base_dir = fs::path(scenario_path).parent_path().string();
  const LoadResult r = load_scenario_text(text, base_dir);
  if (!r.ok()) throw std::runtime_error("cannot load " + scenario_path);
  const MetricSpec metric = *parse_metric(metric_text);
  const fs::path dir = fs::temp_directory_path() / ("mast_bench_worst_" + std::to_string(getpid()));
  fs::remove_all(dir);

  // the campaign
  CampaignOptions o;
  o.scenario_path = scenario_path;
  o.seed = seed;
  o.run_end = simulations;
  o.threads = workers;
  o.out_dir = (dir / "mc").string();
  double cpu0 = cpu_s(), t0 = now_s();
  run_campaign(r.scenario, o);
  const double mc_wall = now_s() - t0, mc_cpu = cpu_s() - cpu0;
  const RunsTable t = read_runs_csv((dir / "mc" / "runs.csv").string());
  double mc_best = kInfeasibleObjective, mc_value = NAN;
  std::string mc_run, mc_where;
  for (const auto& row : t.rows) {
    const double v = metric_value(t.header, row, metric);
    const double f = metric_objective(metric, v);
    if (f < mc_best) {
      mc_best = f;
      mc_value = v;
      mc_run = row[0];
      // the pair or payload: the first column holding the value
      for (size_t c = 0; c < t.header.size() && c < row.size(); ++c)
        if (!row[c].empty() && t.header[c].find('.') != std::string::npos &&
            std::strtod(row[c].c_str(), nullptr) == v &&
            metric_value({t.header[c]}, {row[c]}, metric) == v) {
          mc_where = t.header[c].substr(0, t.header[c].rfind('.'));
          break;
        }
    }
  }

  // the search, as many simulations
  const SearchSpace space(r.scenario, text, base_dir);
  WorstCaseOptions w;
  w.metric = metric;
  w.evaluations = simulations;
  w.seed = seed;
  w.threads = workers;
  w.starts = 2;
  w.base_dir = base_dir;
  w.scratch_dir = (dir / "worst").string();
  cpu0 = cpu_s();
  t0 = now_s();
  const WorstCaseResult res = search_worst_case(space, w);
  const double ws_wall = now_s() - t0, ws_cpu = cpu_s() - cpu0;
  const WorstEvaluation& best = res.trace[res.best];
  fs::remove_all(dir);
  const bool better = best.objective < mc_best;
  return {{"case", "worst_case_vs_mc_" + std::string(metric_requirement(metric.kind))},
          {"scenario", r.scenario->name},
          {"metric", metric_text},
          {"simulations", simulations},
          {"workers", workers},
          {"seed", seed},
          {"dimensions", space.axes().size()},
          {"mc_worst_value", mc_value},
          {"mc_worst_run", mc_run},
          {"mc_worst_where", mc_where},
          {"mc_wall_s", mc_wall},
          {"mc_cpu_s", mc_cpu},
          {"search_worst_value", best.value},
          {"search_found_at", best.index},
          {"search_worst_where", best.where},
          {"search_worst_status", best.status},
          {"search_phase", best.phase == 0 ? "global" : "local"},
          {"search_evaluations", res.trace.size()},
          {"search_wall_s", ws_wall},
          {"search_cpu_s", ws_cpu},
          {"search_finds_worse", better}};
}

}  // namespace mast::bench
