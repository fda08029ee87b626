// The worst-case search (its space: worst_case_space_test.cpp): the search is the same with one
// or two workers; it finds a worse tip-off than the nominal run and than a campaign of as many
// runs; mast worst's file reproduces its value exactly under mast run.

#include "mc/worst_case.hpp"

#include <doctest/doctest.h>

#include "dynamics/mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "core/constants.hpp"
#include "mc/campaign.hpp"
#include "mc/dispersion.hpp"
#include "mc/mc_scenarios.hpp"
#include "mc/worst_case_scenario.hpp"
#include "mc/runs_table.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

namespace {
std::string scenario_json(double t_end_s = 30.0) { return test::worst_case_scenario_json(t_end_s); }
std::shared_ptr<const Scenario> load(const std::string& text) { return test::load_or_fail(text); }
}  // namespace


TEST_CASE("worst-case search: deterministic for any worker count, worse than nominal and than a campaign") {
  const fs::path dir = test::fresh_dir("mc/worst_case");
  const std::string text = scenario_json(25.0);
  const auto sc = load(text);
  const SearchSpace space(sc, text, "");
  WorstCaseOptions o;
  o.metric = *parse_metric("max_tip_off_rate_dps:sat_a");
  o.evaluations = 40;
  o.seed = 4;
  o.starts = 2;
  o.scratch_dir = (dir / "s").string();
  o.threads = 1;
  const WorstCaseResult one = search_worst_case(space, o);
  o.threads = 2;
  const WorstCaseResult two = search_worst_case(space, o);
  REQUIRE(one.trace.size() == two.trace.size());
  CHECK(one.trace.size() <= 40);
  for (size_t i = 0; i < one.trace.size(); ++i) {
    CHECK(one.trace[i].z == two.trace[i].z);
    CHECK(one.trace[i].objective == two.trace[i].objective);
  }
  CHECK(one.best == two.best);
  CHECK(one.scenario_text == two.scenario_text);
  // the first evaluation is the nominal (start 0 starts at z = 0): the worst case is worse
  const WorstEvaluation& best = one.trace[one.best];
  CHECK(one.trace[0].z == std::vector<double>(space.axes().size(), 0.0));
  CHECK(best.value > one.trace[0].value);
  // and worse than the worst of a campaign of as many runs
  CampaignOptions c;
  c.scenario_path = "(test)";
  c.seed = 4;
  c.run_end = 40;
  c.threads = 2;
  c.out_dir = (dir / "mc").string();
  run_campaign(sc, c);
  const RunsTable t = read_runs_csv((dir / "mc" / "runs.csv").string());
  double mc_worst = 0.0;
  for (const auto& row : t.rows) mc_worst = std::max(mc_worst, metric_value(t.header, row, o.metric));
  MESSAGE("tip-off of sat_a: nominal " << one.trace[0].value << ", campaign of 40 worst " << mc_worst
                                       << ", search of 40 worst " << best.value);
  CHECK(best.value > mc_worst);
}

TEST_CASE("mast worst: the worst case file reproduces its value under mast run") {
  const fs::path dir = test::fresh_dir("mc/worst_cli");
  const fs::path sc = dir / "scenario.json";
  test::write_text(sc, scenario_json(25.0));
  const test::CliResult r = test::run_mast("worst " + test::sh_quote(sc.string()) +
                                               " --metric max_tip_off_rate_dps --evaluations 12 --seed 2 --threads 2 --out " +
                                               test::sh_quote((dir / "w").string()),
                                           dir);
  MESSAGE(r.out << r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json s = nlohmann::json::parse(test::read_text(dir / "w" / "worst_summary.json"));
  CHECK(s["evaluations"] == 12);
  CHECK(s["limit"] == 2.0);
  const double worst = s["worst_value"];
  const test::CliResult run = test::run_mast("run " + test::sh_quote((dir / "w" / "worst_case.json").string()) +
                                                 " --quiet --out " + test::sh_quote((dir / "run").string()),
                                             dir);
  REQUIRE(run.status == 0);
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(dir / "run" / "summary.json"));
  bool found = false;
  for (const auto& q : summary["requirements"])
    if (q["requirement"] == "max_tip_off_rate_dps") {
      found = true;
      CHECK(q["worst_value"].get<double>() == worst);  // bit for bit
    }
  CHECK(found);
  // the trace has one row per evaluation and a column per searched value
  const std::string trace = test::read_text(dir / "w" / "worst_trace.csv");
  CHECK(std::count(trace.begin(), trace.end(), '\n') == 13);
  CHECK(trace.find("sat_a.f_max_n[0]") != std::string::npos);
  // --from: the starts begin at a campaign's worst runs for the metric (the first evaluation
  // of start 0 is the worst run's point)
  REQUIRE(test::mast_exit_status("mc " + test::sh_quote(sc.string()) + " --runs 4 --seed 9 --threads 2 --out " +
                                 test::sh_quote((dir / "mc").string())) == 0);
  const test::CliResult f = test::run_mast("worst " + test::sh_quote(sc.string()) +
                                               " --metric tip_off --evaluations 6 --threads 2 --from " +
                                               test::sh_quote((dir / "mc").string()) + " --out " +
                                               test::sh_quote((dir / "wf").string()),
                                           dir);
  REQUIRE(f.status == 0);
  const nlohmann::json sf = nlohmann::json::parse(test::read_text(dir / "wf" / "worst_summary.json"));
  CHECK(sf["started_from"].get<std::string>().find("run ") != std::string::npos);
  const RunsTable mc = read_runs_csv((dir / "mc" / "runs.csv").string());
  const MetricSpec tip = *parse_metric("tip_off");
  double mc_worst = 0.0;
  for (const auto& row : mc.rows) mc_worst = std::max(mc_worst, metric_value(mc.header, row, tip));
  const RunsTable tr = read_runs_csv((dir / "wf" / "worst_trace.csv").string());
  REQUIRE(!tr.rows.empty());
  // the campaign run re-evaluated from its file: the same tip-off within rounding of z
  CHECK(std::strtod(tr.rows[0][5].c_str(), nullptr) == doctest::Approx(mc_worst).epsilon(1e-6));
  CHECK(sf["worst_value"].get<double>() >= std::strtod(tr.rows[0][5].c_str(), nullptr));
  // another scenario's campaign is refused
  CHECK(test::mast_exit_status("worst " + test::sh_quote((dir / "w" / "worst_case.json").string()) +
                               " --metric tip_off --evaluations 4 --from " + test::sh_quote((dir / "mc").string()) +
                               " --out " + test::sh_quote((dir / "wx").string())) == 2);
  // bad input: an unknown metric is a usage error, an unknown target invalid input
  CHECK(test::mast_exit_status("worst " + test::sh_quote(sc.string()) + " --metric speed --evaluations 3") == 64);
  CHECK(test::mast_exit_status("worst " + test::sh_quote(sc.string()) + " --metric tip_off:nobody --evaluations 3 --out " +
                               test::sh_quote((dir / "x").string())) == 2);
}
