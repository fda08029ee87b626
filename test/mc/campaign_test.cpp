// Campaigns: runs.csv independent of the worker count and of shards, replay equals its row,
// resume after an interruption equals the uninterrupted campaign, collisions and their
// Clopper-Pearson interval, failed runs recorded (the statistics helpers: statistics_test.cpp).

#include <chrono>
#include <csignal>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>
#include "mc/campaign.hpp"

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mc/mc_scenarios.hpp"
#include "test_support.hpp"
#include "mc/statistics.hpp"
#include "scenario/load_scenario.hpp"

using namespace mast;

namespace {

namespace fs = std::filesystem;
using mast::test::read_text;
using mast::test::write_text;

fs::path fresh_dir(const std::string& name) { return mast::test::fresh_dir("mc/" + name); }

constexpr const char* kDispersions = R"([
  {"target": "*", "parameter": "mass_kg", "sigma": 0.03, "relative": true},
  {"target": "*", "parameter": "moi_kgm2", "sigma": 0.05, "relative": true},
  {"target": "*", "parameter": "cog_body_m", "sigma": 0.01},
  {"target": "*", "parameter": "t_sep_s", "sigma": 0.5, "truncate_sigma": 3},
  {"target": "*", "parameter": "t_act_s", "sigma": 0.002, "truncate_sigma": 2},
  {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.05, "relative": true},
  {"target": "nano_*", "parameter": "f_k_n", "sigma": 0.05, "relative": true},
  {"target": "nano_*", "parameter": "stroke_m", "sigma": 0.05, "relative": true}])";

// the small scenario with dispersions, as a file in dir
struct ScenarioFile {
  fs::path path;
  std::string text;
  std::shared_ptr<const Scenario> scenario;
};
ScenarioFile scenario_file(const fs::path& dir, const std::string& text) {
  ScenarioFile f;
  f.path = dir / "scenario.json";
  f.text = text;
  write_text(f.path, text);
  const LoadResult r = load_scenario_file(f.path.string());
  for (const Diagnostic& d : r.errors) MESSAGE(format_diagnostic(d));
  REQUIRE(r.ok());
  f.scenario = r.scenario;
  return f;
}

CampaignOptions options(const ScenarioFile& f, const fs::path& out, std::int64_t a,
                        std::int64_t b, int threads, std::uint64_t seed = 11) {
  CampaignOptions o;
  o.scenario_path = fs::absolute(f.path).string();
  o.scenario_digest = text_digest(f.text);
  o.seed = seed;
  o.run_begin = a;
  o.run_end = b;
  o.threads = threads;
  o.out_dir = out.string();
  return o;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

int run_cli(const std::string& args) { return mast::test::mast_exit_status(args); }

}  // namespace

TEST_CASE("campaign: runs.csv is the same with 1 and 2 workers and with merged shards") {
  const fs::path root = fresh_dir("threads");
  const ScenarioFile f = scenario_file(root, test::small_campaign_scenario_json(kDispersions));
  const CampaignProgress p1 = run_campaign(f.scenario, options(f, root / "t1", 0, 24, 1));
  CHECK(p1.done == 24);
  CHECK(p1.failures == 0);
  run_campaign(f.scenario, options(f, root / "t2", 0, 24, 2));
  const std::string ref = read_text(root / "t1" / "runs.csv");
  CHECK(lines_of(ref).size() == 25);
  CHECK(read_text(root / "t2" / "runs.csv") == ref);
  CHECK(read_text(root / "t2" / "mc_summary.json").size() > 100);

  // shards, merged in any order
  run_campaign(f.scenario, options(f, root / "s1", 0, 9, 2));
  run_campaign(f.scenario, options(f, root / "s2", 9, 24, 1));
  CHECK(merge_campaigns({(root / "s2").string(), (root / "s1").string()}, (root / "m").string()) == 24);
  CHECK(read_text(root / "m" / "runs.csv") == ref);
  const nlohmann::json summary = nlohmann::json::parse(read_text(root / "m" / "mc_summary.json"));
  CHECK(summary["runs"]["done"] == 24);
  CHECK(summary["clearance"].size() == 3);
  CHECK(summary["separations"].size() == 2);
  CHECK(summary["worst_runs"].size() == 10);
  CHECK(summary["claim"]["runs_needed_with_zero_collisions"] == 1109);
  // every run's draws differ
  const auto rows = lines_of(ref);
  CHECK(rows[1] != rows[2]);

  // overlap and mismatched campaigns are errors
  CHECK_THROWS_WITH_AS(merge_campaigns({(root / "s1").string(), (root / "t1").string()},
                                       (root / "bad").string()),
                       doctest::Contains("is in both"), std::runtime_error);
  run_campaign(f.scenario, options(f, root / "other_seed", 9, 12, 1, 12));
  CHECK_THROWS_WITH_AS(merge_campaigns({(root / "s1").string(), (root / "other_seed").string()},
                                       (root / "bad").string()),
                       doctest::Contains("seed"), std::runtime_error);

  // the command line gives the same rows, and replays a run to its row exactly
  CHECK(run_cli("mc '" + f.path.string() + "' --runs 24 --seed 11 --threads 2 --quiet --out '" +
                (root / "cli").string() + "'") == 0);
  CHECK(read_text(root / "cli" / "runs.csv") == ref);
  for (int k : {0, 13}) {
    const fs::path rd = root / ("replay_" + std::to_string(k));
    CHECK(run_cli("replay '" + (root / "cli").string() + "' --run " + std::to_string(k) +
                  " --out '" + rd.string() + "'") == 0);
    const auto replayed = lines_of(read_text(rd / "run.csv"));
    REQUIRE(replayed.size() == 2);
    CHECK(replayed[0] == rows[0]);
    CHECK(replayed[1] == rows[static_cast<size_t>(k) + 1]);
    CHECK(fs::exists(rd / "summary.json"));
    CHECK(fs::exists(rd / "trajectory.csv"));
    CHECK(fs::exists(rd / "pairs.csv"));
  }
  CHECK(run_cli("merge '" + (root / "s1").string() + "' '" + (root / "s2").string() + "' --out '" +
                (root / "cli_merged").string() + "'") == 0);
  CHECK(read_text(root / "cli_merged" / "runs.csv") == ref);
  CHECK(run_cli("merge '" + (root / "s1").string() + "' '" + (root / "t1").string() + "' --out '" +
                (root / "cli_bad").string() + "'") == 2);
  CHECK(run_cli("mc '" + f.path.string() + "' --seed 3") == 64);
}

TEST_CASE("campaign: resume after an interruption equals the uninterrupted campaign") {
  const fs::path root = fresh_dir("resume");
  const ScenarioFile f = scenario_file(root, test::small_campaign_scenario_json(kDispersions));
  run_campaign(f.scenario, options(f, root / "full", 0, 16, 1));
  const std::string ref = read_text(root / "full" / "runs.csv");
  const std::string summary = read_text(root / "full" / "mc_summary.json");
  const auto rows = lines_of(ref);
  for (int threads : {1, 2}) {
    // interrupted after 6 rows, in the middle of the 7th (a partial last line)
    const fs::path dir = root / ("cut_" + std::to_string(threads));
    fs::create_directories(dir);
    fs::copy_file(root / "full" / "campaign.json", dir / "campaign.json");
    std::string cut;
    for (size_t i = 0; i < 7; ++i) cut += rows[i] + "\n";
    cut += rows[7].substr(0, rows[7].size() / 2);
    write_text(dir / "runs.csv", cut);
    CampaignOptions o = options(f, dir, 0, 16, threads);
    o.resume = true;
    const CampaignProgress p = run_campaign(f.scenario, o);
    CHECK(p.ran_now == 10);
    CHECK(p.done == 16);
    CHECK(read_text(dir / "runs.csv") == ref);
    CHECK(read_text(dir / "mc_summary.json") ==
          summary.substr(0, summary.find("\"worst_runs\"")) +
              read_text(dir / "mc_summary.json").substr(summary.find("\"worst_runs\"")));
  }
  // a complete campaign resumes to itself; a different seed is refused
  CampaignOptions again = options(f, root / "full", 0, 16, 2);
  again.resume = true;
  CHECK(run_campaign(f.scenario, again).ran_now == 0);
  CHECK(read_text(root / "full" / "runs.csv") == ref);
  CampaignOptions other = options(f, root / "full", 0, 16, 1, 99);
  other.resume = true;
  CHECK_THROWS_WITH_AS(run_campaign(f.scenario, other), doctest::Contains("different campaign"),
                       std::runtime_error);
  // only the header survived: every run is run again
  write_text(root / "full" / "runs.csv", rows[0] + "\n" + rows[1].substr(0, 5));
  CHECK(run_campaign(f.scenario, again).ran_now == 16);
  CHECK(read_text(root / "full" / "runs.csv") == ref);
}

TEST_CASE("campaign: a campaign killed with SIGKILL resumes to the uninterrupted result") {
  const fs::path root = fresh_dir("kill");
  const ScenarioFile f = scenario_file(root, test::small_campaign_scenario_json(kDispersions));
  const std::string common = "mc '" + f.path.string() + "' --runs 400 --seed 5 --threads 2 --quiet";
  REQUIRE(run_cli(common + " --out '" + (root / "full").string() + "'") == 0);
  const std::string ref = read_text(root / "full" / "runs.csv");
  // start the same campaign in a process group of its own, kill it mid-way
  const fs::path cut = root / "cut";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    setpgid(0, 0);
    const std::string cmd = "exec '" + std::string(MAST_CLI_PATH) + "' " + common + " --out '" +
                            cut.string() + "' > /dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  size_t rows_seen = 0;
  for (int i = 0; i < 2000 && rows_seen < 40; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    rows_seen = lines_of(read_text(cut / "runs.csv")).size();
  }
  kill(-pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const size_t rows_at_kill = lines_of(read_text(cut / "runs.csv")).size();
  MESSAGE("killed with " << rows_at_kill << " of 401 lines on disk");
  CHECK(rows_at_kill < 401);  // it really was interrupted
  REQUIRE(run_cli(common + " --resume --out '" + cut.string() + "'") == 0);
  CHECK(read_text(cut / "runs.csv") == ref);
}

TEST_CASE("campaign: the collision case with tiny dispersions collides in every run") {
  const fs::path root = fresh_dir("collision");
  nlohmann::json j =
      nlohmann::json::parse(read_text(fs::path(MAST_SOURCE_DIR) / "scenarios" / "collision_case.json"));
  j["aocs"]["file"] = (fs::path(MAST_SOURCE_DIR) / "scenarios" / "vega_ssms_aocs.json").string();
  j["dispersions"] = nlohmann::json::parse(R"([
    {"target": "mini_sat", "parameter": "mass_kg", "sigma": 1e-5, "relative": true},
    {"target": "micro_0", "parameter": "t_sep_s", "sigma": 1e-4}])");
  const ScenarioFile f = scenario_file(root, j.dump(1));
  constexpr int n = 4;
  const CampaignProgress p = run_campaign(f.scenario, options(f, root / "c", 0, n, 2));
  CHECK(p.collisions == n);
  const nlohmann::json s = nlohmann::json::parse(read_text(root / "c" / "mc_summary.json"));
  CHECK(s["runs"]["stopped_by_collision"] == n);
  const auto& geo = s["collision_probability"]["geometry"];
  CHECK(geo["runs"] == n);
  CHECK(geo["p"] == 1.0);
  CHECK(geo["ci95_lo"].get<double>() == doctest::Approx(std::pow(0.025, 1.0 / n)).epsilon(1e-10));
  CHECK(geo["ci95_hi"] == 1.0);
  CHECK(s["collision_probability"]["any_collision"]["runs"] == n);
  CHECK(s["claim"]["met"] == false);
  CHECK(s["worst_runs"][0]["pair"] == "mini_sat/micro_0");
  CHECK(s["worst_runs"][0]["min_surface_m"].get<double>() <= 1e-3);
  for (const auto& line : lines_of(read_text(root / "c" / "runs.csv")))
    if (line.rfind("run,", 0) != 0) CHECK(line.find(",collision,") != std::string::npos);
}

TEST_CASE("campaign: a failed run is recorded and the campaign goes on") {
  const fs::path root = fresh_dir("failure");
  // a CoG drawn at ~1e300 m breaks the rule of every scenario (within 1e3 m of the body): its
  // draw is refused, the run recorded as failed
  const ScenarioFile f = scenario_file(
      root, test::small_campaign_scenario_json(
                R"([{"target": "sat_a", "parameter": "cog_body_m", "sigma": 1e300}])"));
  const CampaignProgress p = run_campaign(f.scenario, options(f, root / "c", 0, 5, 2));
  CHECK(p.done == 5);
  CHECK(p.failures == 5);
  const auto rows = lines_of(read_text(root / "c" / "runs.csv"));
  REQUIRE(rows.size() == 6);
  for (size_t i = 1; i < rows.size(); ++i) {
    CHECK(rows[i].rfind(std::to_string(i - 1) + ",", 0) == 0);
    CHECK(rows[i].find(",numerical_failure,") != std::string::npos);
    CHECK(rows[i].find("cog_body_m") != std::string::npos);
    CHECK(rows[i].find("more than 10000 draws broke its rules") != std::string::npos);
  }
  const nlohmann::json s = nlohmann::json::parse(read_text(root / "c" / "mc_summary.json"));
  CHECK(s["runs"]["failed"] == 5);
  CHECK(s["collision_probability"]["geometry"]["of"] == 0);
}
