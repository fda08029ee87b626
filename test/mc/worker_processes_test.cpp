// Worker processes die with their parent: `mast mc --threads 2` killed with SIGKILL (the
// parent alone, not its process group) in the middle of runs that take seconds (so a worker
// cannot just notice at its next row) leaves no worker running one second later; its stale
// directory lock does not stop --resume, which completes the campaign to the same bytes.

#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "mc/mc_processes.hpp"
#include "mc/mc_scenarios.hpp"
#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;
}  // namespace

TEST_CASE("worker processes: SIGKILL of the parent leaves no worker alive one second later") {
  const fs::path root = mast::test::fresh_dir("mc/orphans");
  const fs::path scenario = root / "scenario.json";
  // 2000 s coasting at 1 ms: ~2 s of CPU per run (more on a loaded machine)
  std::string text = mast::test::small_campaign_scenario_json(
      R"([{"target": "*", "parameter": "t_sep_s", "sigma": 0.5, "truncate_sigma": 3}])", 2000.0);
  const std::string coarse = "\"coast_dt_s\": 1.0";
  REQUIRE(text.find(coarse) != std::string::npos);
  text.replace(text.find(coarse), coarse.size(), "\"coast_dt_s\": 0.001");
  mast::test::write_text(scenario, text);
  const std::string common = "mc " + mast::test::sh_quote(scenario.string()) +
                             " --runs 2 --seed 3 --threads 2 --quiet";
  const fs::path dir = root / "cut";
  const pid_t parent = mast::test::start_mast(common + " --out " + mast::test::sh_quote(dir.string()),
                                              root / "cut.log");
  REQUIRE(parent > 0);
  // the parent and its two workers are running, in their first runs
  std::size_t alive = 0;
  for (int i = 0; i < 2000 && alive < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    alive = mast::test::live_processes_of_group(parent).size();
  }
  REQUIRE(alive == 3);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  CHECK(mast::test::lines_in(dir / "runs.csv") == 1);  // no run done yet: they are mid-run
  kill(parent, SIGKILL);  // the parent only: its workers are not signalled by anyone
  int status = 0;
  waitpid(parent, &status, 0);
  CHECK(WIFSIGNALED(status));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const auto after = mast::test::live_processes_of_group(parent);
  CHECK_MESSAGE(after.empty(), after.size() << " worker(s) still alive, e.g. PID "
                                            << (after.empty() ? 0 : after[0]));
  for (pid_t p : after) kill(p, SIGKILL);  // leave nothing behind if the check failed
  const std::size_t rows = mast::test::lines_in(dir / "runs.csv");
  CHECK(rows < 3);
  // the stale lock is no refusal; resume completes the campaign
  REQUIRE(mast::test::mast_exit_status(common + " --out " + mast::test::sh_quote((root / "full").string())) == 0);
  REQUIRE(mast::test::mast_exit_status(common + " --resume --out " + mast::test::sh_quote(dir.string())) == 0);
  CHECK(mast::test::read_text(dir / "runs.csv") == mast::test::read_text(root / "full" / "runs.csv"));
}
