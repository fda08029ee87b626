// Output safety: files are complete or absent (streamed CSVs are NAME.part until the run ends,
// the others are written to a temporary and renamed), and an output directory holding a
// previous run's outputs is refused unless --force (mc --resume is the legitimate reuse).

#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "mc/mc_scenarios.hpp"
#include "output/run_outputs.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using mast::test::read_text;
using mast::test::write_text;
using Cli = mast::test::CliResult;
using mast::test::run_mast;

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.find(".part") != std::string::npos || f.find(".tmp") != std::string::npos) v.push_back(f);
  }
  return v;
}

}  // namespace

TEST_CASE("output safety: write_file_atomically replaces a file whole and leaves no temporary") {
  const fs::path dir = mast::test::fresh_dir("robustness/atomic");
  const std::string path = (dir / "summary.json").string();
  mast::write_file_atomically(path, "old\n");
  mast::write_file_atomically(path, std::string(1 << 20, 'x'));
  CHECK(read_text(path) == std::string(1 << 20, 'x'));
  CHECK(leftovers(dir).empty());
  CHECK_THROWS_AS(mast::write_file_atomically((dir / "no_dir" / "f").string(), "x"),
                  std::runtime_error);
}

TEST_CASE("output safety: mast run refuses a directory with a previous run unless --force") {
  const fs::path dir = mast::test::fresh_dir("robustness/run_twice");
  const fs::path sc = dir / "scenario.json";
  write_text(sc, mast::test::small_campaign_scenario_json("", 30.0));
  const std::string run = "run '" + sc.string() + "' --quiet --out '" + (dir / "out").string() + "'";
  REQUIRE(run_mast(run, dir).status == 0);
  CHECK(leftovers(dir / "out").empty());
  const std::string first = read_text(dir / "out" / "trajectory.csv");

  Cli again = run_mast(run, dir);
  CHECK(again.status == 2);
  CHECK_MESSAGE(again.err.find("holds the outputs of a previous run (actuator_forces.csv, "
                               "events.csv, geometry.json, joint_loads.csv, pair_samples.csv, "
                               "pairs.csv, separations.csv, summary.json, trajectory.csv); use "
                               "--force") != std::string::npos,
                again.err);
  // a stale file of an older run and a file of the user's: --force removes only the former
  write_text(dir / "out" / "pairs.csv.part", "stale");
  write_text(dir / "out" / "notes.txt", "mine");
  REQUIRE(run_mast(run + " --force", dir).status == 0);
  CHECK(read_text(dir / "out" / "trajectory.csv") == first);
  CHECK(read_text(dir / "out" / "notes.txt") == "mine");
  CHECK(leftovers(dir / "out").empty());
  // a directory with other files only is fine; a file in the way is not
  fs::create_directories(dir / "other");
  write_text(dir / "other" / "readme.txt", "x");
  CHECK(run_mast("run '" + sc.string() + "' --quiet --out '" + (dir / "other").string() + "'", dir)
            .status == 0);
  Cli file = run_mast("run '" + sc.string() + "' --quiet --out '" + sc.string() + "'", dir);
  CHECK(file.status == 2);
  CHECK(file.err.find("exists and is not a directory") != std::string::npos);
}

TEST_CASE("output safety: a run killed mid-way leaves no truncated output") {
  const fs::path dir = mast::test::fresh_dir("robustness/run_killed");
  const fs::path sc = dir / "scenario.json";
  // long enough to be killed while running (1e5 s of coast at 1 s steps, samples every 1 s)
  json j = json::parse(mast::test::small_campaign_scenario_json("", 100000.0));
  j["simulation"]["output_dt_s"] = 1;
  write_text(sc, j.dump());
  const fs::path out = dir / "out";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string cmd = "exec '" + std::string(MAST_CLI_PATH) + "' run '" + sc.string() +
                            "' --quiet --out '" + out.string() + "' >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 2000 && !(fs::exists(out / "trajectory.csv.part") &&
                                fs::file_size(out / "trajectory.csv.part") > 100000);
       ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(WIFSIGNALED(status));
  // only the .part files: nothing that looks like a finished output
  CHECK(fs::exists(out / "trajectory.csv.part"));
  for (const char* name : {"summary.json", "trajectory.csv", "events.csv", "pairs.csv"})
    CHECK_MESSAGE(!fs::exists(out / name), name);
  // and the next run there must say what it replaces
  const Cli next = run_mast("run '" + sc.string() + "' --quiet --t-end 5 --out '" + out.string() + "'", dir);
  CHECK(next.status == 2);
  CHECK(next.err.find("trajectory.csv.part") != std::string::npos);
  CHECK(run_mast("run '" + sc.string() + "' --quiet --t-end 5 --force --out '" + out.string() + "'",
                 dir).status == 0);
  CHECK(leftovers(out).empty());
}

TEST_CASE("output safety: mast mc, replay and merge refuse to mix campaigns") {
  const fs::path dir = mast::test::fresh_dir("robustness/mc_twice");
  const fs::path sc = dir / "scenario.json";
  write_text(sc, mast::test::small_campaign_scenario_json(
                     R"([{"target": "*", "parameter": "mass_kg", "sigma": 0.03, "relative": true}])",
                     30.0));
  const std::string mc = "mc '" + sc.string() + "' --runs 3 --threads 1 --quiet --out '" +
                         (dir / "c").string() + "'";
  REQUIRE(run_mast(mc, dir).status == 0);
  const std::string runs = read_text(dir / "c" / "runs.csv");
  Cli again = run_mast(mc, dir);
  CHECK(again.status == 2);
  CHECK(again.err.find("holds the outputs of a previous run (campaign.json, mc_summary.json, "
                       "runs.csv)") != std::string::npos);
  CHECK(run_mast(mc + " --resume", dir).status == 0);
  CHECK(run_mast(mc + " --force", dir).status == 0);
  CHECK(read_text(dir / "c" / "runs.csv") == runs);
  CHECK(run_mast(mc + " --force --resume", dir).status == 64);
  CHECK(leftovers(dir / "c").empty());
  // replay into the same directory twice
  const std::string replay = "replay '" + (dir / "c").string() + "' --run 1 --quiet";
  REQUIRE(run_mast(replay, dir).status == 0);
  CHECK(run_mast(replay, dir).status == 2);
  CHECK(run_mast(replay + " --force", dir).status == 0);
  // merge into a shard, or over another campaign
  Cli into_shard = run_mast("merge '" + (dir / "c").string() + "' --out '" + (dir / "c").string() + "'", dir);
  CHECK(into_shard.status == 2);
  CHECK(into_shard.err.find("is one of the shards") != std::string::npos);
  REQUIRE(run_mast("merge '" + (dir / "c").string() + "' --quiet --out '" + (dir / "m").string() + "'", dir).status == 0);
  CHECK(run_mast("merge '" + (dir / "c").string() + "' --quiet --out '" + (dir / "m").string() + "'", dir).status == 2);
}
