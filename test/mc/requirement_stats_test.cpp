// Requirements in campaigns: the statistics equal those an independent Python script
// recomputes from runs.csv; the verdict line; close fly-bys apart from collisions;
// --fail-on-requirement of mast mc and mast run (exit 4).

#include "mc/requirement_stats.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "mc/campaign.hpp"
#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

namespace {

constexpr const char* kDispersions = R"([
  {"target": "*", "parameter": "mass_kg", "sigma": 0.03, "relative": true},
  {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.1, "relative": true},
  {"target": "nano_b", "parameter": "f_k_n", "sigma": 0.1, "relative": true},
  {"target": "*", "parameter": "cog_body_m", "sigma": 0.01}])";

// the small campaign scenario (40 s) with requirements, written to dir/scenario.json
fs::path scenario_with(const fs::path& dir, const nlohmann::json& requirements) {
  nlohmann::json j = nlohmann::json::parse(test::small_campaign_scenario_json(kDispersions, 40.0));
  j["requirements"] = requirements;
  const fs::path p = dir / "scenario.json";
  test::write_text(p, j.dump(1));
  return p;
}

nlohmann::json summary_of(const fs::path& dir) {
  return nlohmann::json::parse(test::read_text(dir / "mc_summary.json"));
}

const nlohmann::json& item(const nlohmann::json& s, const std::string& name) {
  for (const auto& i : s["requirements"]["items"])
    if (i["requirement"] == name) return i;
  FAIL("no requirement " << name);
  return s;
}

}  // namespace

TEST_CASE("campaign requirements: statistics equal an independent recomputation from runs.csv") {
  const fs::path dir = test::fresh_dir("mc/requirement_stats");
  // limits near the middle of each metric's spread, so that runs pass and runs fail
  const fs::path sc = scenario_with(dir, {{"min_clearance_m", 0.048},
                                          {"min_separation_velocity_mps", 0.75},
                                          {"max_tip_off_rate_dps", 22.0}});
  constexpr int n = 24;
  const test::CliResult r = test::run_mast(
      "mc " + test::sh_quote(sc.string()) + " --runs " + std::to_string(n) +
          " --seed 3 --threads 2 --quiet --out " + test::sh_quote((dir / "c").string()),
      dir);
  REQUIRE(r.status == 0);
  const nlohmann::json s = summary_of(dir / "c");
  REQUIRE(s.contains("requirements"));
  const auto& req = s["requirements"];
  CHECK(req["evaluated_runs"] == n);
  // the limits split the runs: some pass, some fail (else the comparison proves little)
  int split = 0;
  for (const auto& i : req["items"]) {
    MESSAGE(i["requirement"] << ": " << i["fail"] << " of " << i["runs"] << " fail, margin min "
                             << i["margin"]["min"] << " p50 " << i["margin"]["p50"]);
    split += i["fail"].get<int>() > 0 && i["fail"].get<int>() < n;
  }
  CHECK(split >= 2);
  CHECK(req["all_met"] == false);
  CHECK(req["verdict"].get<std::string>().rfind("REQUIREMENTS NOT MET in ", 0) == 0);
  // the worst runs are sorted by margin and carry a replay command
  const auto& w = item(s, "max_tip_off_rate_dps")["worst_runs"];
  REQUIRE(w.size() == 10);
  for (size_t k = 1; k < w.size(); ++k) CHECK(w[k - 1]["margin"] <= w[k]["margin"]);
  CHECK(w[0]["replay"].get<std::string>().find("mast replay ") == 0);
  // the independent script
  const std::string cmd = "python3 " +
                          test::sh_quote(std::string(MAST_SOURCE_DIR) + "/test/mc/requirement_stats_check.py") +
                          " " + test::sh_quote((dir / "c").string()) + " " + test::sh_quote(sc.string()) +
                          " > " + test::sh_quote((dir / "check.txt").string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  MESSAGE(test::read_text(dir / "check.txt"));
  CHECK(rc == 0);
  // --fail-on-requirement: exit 4, and the verdict line on stdout
  const test::CliResult f = test::run_mast(
      "mc " + test::sh_quote(sc.string()) + " --runs 4 --seed 3 --threads 2 --fail-on-requirement --out " +
          test::sh_quote((dir / "f").string()),
      dir);
  CHECK(f.status == 4);
  CHECK(f.out.find("requirements: REQUIREMENTS NOT MET") != std::string::npos);
}

TEST_CASE("campaign requirements: all met gives the Clopper-Pearson bound; exit 0 with the flag") {
  const fs::path dir = test::fresh_dir("mc/requirement_stats_met");
  const fs::path sc = scenario_with(dir, {{"min_clearance_m", 0.001},
                                          {"min_separation_velocity_mps", 0.01},
                                          {"max_tip_off_rate_dps", 50}});
  constexpr int n = 6;
  const test::CliResult r = test::run_mast(
      "mc " + test::sh_quote(sc.string()) + " --runs " + std::to_string(n) +
          " --threads 2 --fail-on-requirement --out " + test::sh_quote((dir / "c").string()),
      dir);
  CHECK(r.status == 0);
  const nlohmann::json s = summary_of(dir / "c");
  const auto& req = s["requirements"];
  CHECK(req["all_met"] == true);
  CHECK(req["any_requirement"]["fail"] == 0);
  // zero failures in n runs: the upper end is 1 - (alpha/2)^(1/n)
  const double hi = 1.0 - std::pow(0.025, 1.0 / n);
  CHECK(req["any_requirement"]["ci95_hi"].get<double>() == doctest::Approx(hi).epsilon(1e-10));
  const std::string v = req["verdict"];
  CHECK(v.rfind("all 3 requirements met in 6 runs: p_fail <= 0.4593", 0) == 0);
  CHECK(r.out.find("requirements: all 3 requirements met") != std::string::npos);
  // every requirement is reported per target too (the pairs, the payloads)
  CHECK(item(s, "min_clearance_m")["per_target"].size() >= 2);
  CHECK(item(s, "max_tip_off_rate_dps")["per_target"].size() == 2);
}

TEST_CASE("campaign summary: a close fly-by is a close approach, not a collision kind") {
  const fs::path dir = test::fresh_dir("mc/requirement_flyby");
  const fs::path sc = scenario_with(dir, nlohmann::json::object());
  REQUIRE(test::mast_exit_status("mc " + test::sh_quote(sc.string()) + " --runs 2 --threads 1 --out " +
                                 test::sh_quote((dir / "c").string())) == 0);
  const nlohmann::json s = summary_of(dir / "c");
  CHECK_FALSE(s["collision_probability"].contains("flyby"));
  CHECK(s["collision_probability"].contains("any_collision"));
  CHECK(s["close_approaches"]["flyby"]["of"] == 2);
  // no requirements: the section says so, and nothing fails
  CHECK(s["requirements"]["verdict"].get<std::string>().find("no requirements set") == 0);
  CHECK(requirements_all_met(s["requirements"]));
}

TEST_CASE("mast run --fail-on-requirement: exit 4 when a requirement fails, 0 when all hold") {
  const fs::path dir = test::fresh_dir("mc/requirement_run");
  const fs::path strict = scenario_with(dir, {{"max_tip_off_rate_dps", 1e-6}});
  const test::CliResult f = test::run_mast("run " + test::sh_quote(strict.string()) +
                                               " --t-end 30 --fail-on-requirement --out " +
                                               test::sh_quote((dir / "strict").string()),
                                           dir);
  CHECK(f.status == 4);
  CHECK(f.out.find("REQUIREMENT FAILED: max_tip_off_rate_dps") != std::string::npos);
  // without the flag the same run exits 0
  CHECK(test::mast_exit_status("run " + test::sh_quote(strict.string()) + " --t-end 30 --out " +
                               test::sh_quote((dir / "noflag").string())) == 0);
  const fs::path loose = dir / "loose";
  fs::create_directories(loose);
  const fs::path ok = scenario_with(loose, {{"max_tip_off_rate_dps", 100}, {"min_clearance_m", 0}});
  CHECK(test::mast_exit_status("run " + test::sh_quote(ok.string()) +
                               " --t-end 30 --fail-on-requirement --out " +
                               test::sh_quote((loose / "out").string())) == 0);
}
