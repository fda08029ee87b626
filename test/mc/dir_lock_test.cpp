// The lock on an output directory: a second holder is refused at once naming the first's PID,
// a lock whose holder died is taken over, merge refuses a shard being written; and through the
// command line: a running `mast mc` refuses a second mc, --resume, merge and replay into its
// directory (exit 2, its PID in the message), and once it is killed --resume takes over.

#include "mc/dir_lock.hpp"

#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "mc/campaign.hpp"
#include "mc/mc_processes.hpp"
#include "mc/mc_scenarios.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

namespace fs = std::filesystem;

// a child process that takes dir's lock, says so on a pipe, and holds it until killed
pid_t hold_lock_in_child(const fs::path& dir) {
  int p[2];
  REQUIRE(pipe(p) == 0);
  const pid_t pid = fork();
  if (pid == 0) {
    close(p[0]);
    try {
      DirLock l = DirLock::acquire(dir.string());
      const char ok = 1;
      if (write(p[1], &ok, 1) != 1) _exit(2);
      pause();
    } catch (...) {
      _exit(1);
    }
    _exit(0);
  }
  close(p[1]);
  char ok = 0;
  REQUIRE(read(p[0], &ok, 1) == 1);
  close(p[0]);
  return pid;
}

void kill_and_reap(pid_t pid) {
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
}

}  // namespace

TEST_CASE("dir lock: one holder, refused at once with the holder's PID, released on exit") {
  const fs::path dir = test::fresh_dir("mc/lock/basic") / "out";
  {
    DirLock a = DirLock::acquire(dir.string());  // creates the directory
    CHECK(a.held());
    CHECK(fs::exists(dir / kLockFileName));
    CHECK(test::read_text(dir / kLockFileName).rfind(std::to_string(getpid()) + " ", 0) == 0);
    // a second acquisition (even in this process: another open file) is refused
    const auto t0 = std::chrono::steady_clock::now();
    try {
      DirLock b = DirLock::acquire(dir.string());
      FAIL("the second lock was granted");
    } catch (const DirLockedError& e) {
      CHECK(e.holder_pid() == getpid());
      CHECK(std::string(e.what()).find("PID " + std::to_string(getpid())) != std::string::npos);
    }
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 1.0);
  }
  // released: the file is gone and the lock can be taken again
  CHECK(!fs::exists(dir / kLockFileName));
  DirLock c = DirLock::acquire(dir.string());
  CHECK(c.held());
  c.release();
  CHECK(!c.held());
  CHECK_NOTHROW(check_dir_unlocked(dir.string()));
}

TEST_CASE("dir lock: another process's lock refuses, its death releases it (a stale lock)") {
  const fs::path dir = test::fresh_dir("mc/lock/stale") / "out";
  const pid_t holder = hold_lock_in_child(dir);
  try {
    DirLock::acquire(dir.string());
    FAIL("granted while another process holds it");
  } catch (const DirLockedError& e) {
    CHECK(e.holder_pid() == holder);
  }
  CHECK_THROWS_AS(check_dir_unlocked(dir.string()), DirLockedError);
  // killed without releasing: the file still names it, but the lock is free
  kill_and_reap(holder);
  REQUIRE(fs::exists(dir / kLockFileName));
  CHECK(test::read_text(dir / kLockFileName).rfind(std::to_string(holder) + " ", 0) == 0);
  CHECK_NOTHROW(check_dir_unlocked(dir.string()));
  DirLock mine = DirLock::acquire(dir.string());
  CHECK(test::read_text(dir / kLockFileName).rfind(std::to_string(getpid()) + " ", 0) == 0);
  // a lock file with junk in it (not locked) is no refusal either
  mine.release();
  test::write_text(dir / kLockFileName, "not a pid\n");
  CHECK_NOTHROW(DirLock::acquire(dir.string()));
}

TEST_CASE("dir lock: mast mc, --resume, merge and replay refuse a directory in use") {
  const fs::path root = test::fresh_dir("mc/lock/cli");
  const fs::path scenario = root / "scenario.json";
  test::write_text(scenario, test::small_campaign_scenario_json(
                                 R"([{"target": "*", "parameter": "mass_kg", "sigma": 0.03,
                                      "relative": true}])",
                                 30.0));
  const std::string sc = test::sh_quote(scenario.string());
  const std::string busy = test::sh_quote((root / "busy").string());
  // a short campaign to merge and replay from
  REQUIRE(test::mast_exit_status("mc " + sc + " --runs 3 --seed 2 --threads 1 --quiet --out " +
                                 test::sh_quote((root / "small").string())) == 0);
  // a long one, in the background
  const std::string common = "mc " + sc + " --runs 100000 --seed 2 --threads 1 --quiet";
  const pid_t pid = test::start_mast(common + " --out " + busy, root / "busy.log");
  REQUIRE(pid > 0);
  REQUIRE(test::wait_for_lines(root / "busy" / "runs.csv", 3) >= 3);
  const std::string holder = "PID " + std::to_string(pid);
  struct Attempt {
    const char* what;
    std::string args;
  };
  const Attempt attempts[] = {
      {"a second campaign", common + " --out " + busy},
      {"another seed with --force", "mc " + sc + " --runs 10 --seed 3 --force --quiet --out " + busy},
      {"--resume", common + " --resume --out " + busy},
      {"merge", "merge " + test::sh_quote((root / "small").string()) + " --force --out " + busy},
      {"replay", "replay " + test::sh_quote((root / "small").string()) + " --run 1 --out " + busy},
  };
  for (const Attempt& a : attempts) {
    INFO(a.what);
    const auto t0 = std::chrono::steady_clock::now();
    const test::CliResult r = test::run_mast(a.args, root);
    CHECK(r.status == 2);
    CHECK_MESSAGE(r.err.find(holder) != std::string::npos, r.err);
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 10.0);
  }
  // merge also refuses to read a shard that is being written
  const test::CliResult m =
      test::run_mast("merge " + busy + " --out " + test::sh_quote((root / "merged").string()), root);
  CHECK(m.status == 2);
  CHECK_MESSAGE(m.err.find(holder) != std::string::npos, m.err);
  // the running campaign was not disturbed: its rows are still in run order
  const std::string rows = test::read_text(root / "busy" / "runs.csv");
  CHECK(rows.find("\n0,") != std::string::npos);
  // killed: the lock is stale, and --resume takes the directory over (a short range of the
  // same campaign is refused as a different one, which shows the lock was granted)
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const test::CliResult after =
      test::run_mast("mc " + sc + " --runs 10 --seed 2 --threads 1 --quiet --resume --out " + busy, root);
  CHECK(after.status == 2);
  CHECK_MESSAGE(after.err.find("different campaign") != std::string::npos, after.err);
  CHECK(after.err.find("locked") == std::string::npos);
}
