// A campaign interrupted with SIGINT (Ctrl-C: the whole process group; or `kill -INT` of the
// parent alone) finishes the runs in progress, keeps runs.csv in run order, writes a partial
// mc_summary.json and exits 130; --resume then completes it to the bytes of an uninterrupted
// campaign. (SIGKILL + resume: campaign_test.cpp.)

#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "mc/mc_scenarios.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kDispersions = R"([
  {"target": "*", "parameter": "mass_kg", "sigma": 0.03, "relative": true},
  {"target": "*", "parameter": "t_sep_s", "sigma": 0.5, "truncate_sigma": 3},
  {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.05, "relative": true}])";

int run_cli(const std::string& args) { return mast::test::mast_exit_status(args); }

std::size_t line_count(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// the summary without the worst runs' replay commands (they name the directory)
json without_replay(json s) {
  for (auto& w : s["worst_runs"]) w.erase("replay");
  return s;
}

}  // namespace

TEST_CASE("campaign: SIGINT finishes the runs in progress, exits 130, and resume completes it") {
  const fs::path root = mast::test::fresh_dir("mc/interrupt");
  const fs::path scenario = root / "scenario.json";
  mast::test::write_text(scenario, mast::test::small_campaign_scenario_json(kDispersions));
  constexpr int kRuns = 200;
  const auto common = [&](int threads) {
    return "mc '" + scenario.string() + "' --runs " + std::to_string(kRuns) +
           " --seed 9 --quiet --threads " + std::to_string(threads);
  };
  REQUIRE(run_cli(common(2) + " --out '" + (root / "full").string() + "'") == 0);
  const std::string ref = mast::test::read_text(root / "full" / "runs.csv");
  const json ref_summary =
      json::parse(mast::test::read_text(root / "full" / "mc_summary.json"));
  CHECK(ref_summary["status"] == "complete");
  CHECK(line_count(ref) == kRuns + 1);

  struct Variant {
    const char* name;
    int threads;
    bool whole_group;  // a terminal's Ctrl-C; otherwise kill -INT of the parent only
  };
  for (const Variant v : {Variant{"group_2", 2, true}, Variant{"parent_2", 2, false},
                          Variant{"parent_1", 1, false}}) {
    INFO("variant " << std::string(v.name));
    const fs::path dir = root / v.name;
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      setpgid(0, 0);
      const std::string cmd = "exec '" + std::string(MAST_CLI_PATH) + "' " + common(v.threads) +
                              " --out '" + dir.string() + "' > /dev/null 2>'" +
                              (root / (std::string(v.name) + ".err")).string() + "'";
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    setpgid(pid, pid);
    std::size_t seen = 0;
    for (int i = 0; i < 4000 && seen < 21; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      seen = line_count(mast::test::read_text(dir / "runs.csv"));
    }
    kill(v.whole_group ? -pid : pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    const std::string err = mast::test::read_text(root / (std::string(v.name) + ".err"));
    CHECK_MESSAGE(err.find("interrupted with") != std::string::npos, err);
    // what is on disk: complete rows in run order, equal to the reference's first rows
    const std::string cut = mast::test::read_text(dir / "runs.csv");
    const std::size_t rows = line_count(cut) - 1;
    MESSAGE(std::string(v.name) << ": interrupted with " << rows << " of " << kRuns << " runs");
    CHECK(rows >= 20);
    CHECK(rows < kRuns);
    REQUIRE(!cut.empty());
    CHECK(cut.back() == '\n');
    CHECK(ref.compare(0, cut.size(), cut) == 0);
    const json partial = json::parse(mast::test::read_text(dir / "mc_summary.json"));
    CHECK(partial["status"] == "partial");
    CHECK(partial["runs"]["done"] == rows);
    CHECK(partial["runs_planned"] == kRuns);
    // a new campaign may not reuse the directory; --resume completes it
    CHECK(run_cli(common(v.threads) + " --out '" + dir.string() + "'") == 2);
    REQUIRE(run_cli(common(v.threads) + " --resume --out '" + dir.string() + "'") == 0);
    CHECK(mast::test::read_text(dir / "runs.csv") == ref);
    const json done = json::parse(mast::test::read_text(dir / "mc_summary.json"));
    CHECK(done["status"] == "complete");
    CHECK(without_replay(done) == without_replay(ref_summary));
  }
}
