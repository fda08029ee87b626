// MPI campaigns (mc/campaign_mpi.hpp): `mpirun -n 3 mast mc ... --mpi` writes the runs.csv of
// `mast mc` with the same seed byte for byte (and the same summary), an MPI campaign killed
// with SIGKILL resumes (under MPI) to the same bytes, SIGINT to rank 0 stops it as in
// `mast mc` (exit 130, partial summary) and --resume completes it. Skipped, with a message,
// when the build has no MPI; then --mpi must say so. Skipped in the sanitizer builds (make
// test-asan, test-tsan): Debian's Open MPI 4.1 is not instrumented, and an empty
// MPI_Init_thread + MPI_Finalize program built with -fsanitize=address reports 121 KB leaked in
// 3,347 allocations inside Open MPI (many from MCA components unloaded at finalize, whose frames
// no suppression can name), and with -fsanitize=thread a lock-order inversion in
// mca_btl_tcp_add_procs: every rank would fail for Open MPI's reasons, not ours. The rank-0
// thread and row hand-off that MPI adds follow worker_threads.cpp, which both sanitizers run.

#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "mc/mc_processes.hpp"
#include "mc/mc_scenarios.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kDispersions = R"([
  {"target": "*", "parameter": "mass_kg", "sigma": 0.03, "relative": true},
  {"target": "*", "parameter": "t_sep_s", "sigma": 0.5, "truncate_sigma": 3},
  {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.05, "relative": true}])";

// the summary without the worst runs' replay commands (they name the directory)
[[maybe_unused]] json without_replay(json s) {
  for (auto& w : s["worst_runs"]) w.erase("replay");
  return s;
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MAST_MPI_UNDER_SANITIZER 1
#endif

#if defined(MAST_MPIEXEC) && !defined(MAST_MPI_UNDER_SANITIZER)
// mpirun -n 3 mast ARGS, as a shell command (the machine has 2 cores: oversubscribed)
std::string mpirun(const std::string& args) {
  return mast::test::sh_quote(MAST_MPIEXEC) + " --allow-run-as-root --oversubscribe -n 3 " +
         mast::test::sh_quote(MAST_CLI_PATH) + " " + args;
}

int run_shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return rc != -1 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// starts a shell command in a process group of its own; returns the group's id
pid_t start_group(const std::string& cmd) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  if (pid > 0) setpgid(pid, pid);
  return pid;
}

// the PID of rank 0: the mast process of the group whose lock file names it
pid_t lock_holder(const fs::path& dir) {
  const std::string text = mast::test::read_text(dir / "mast.lock");
  return static_cast<pid_t>(std::atol(text.c_str()));
}
#endif

}  // namespace

TEST_CASE("MPI campaign: the runs.csv of mast mc, resume after SIGKILL, SIGINT to rank 0") {
  const fs::path root = mast::test::fresh_dir("mc/mpi");
  const fs::path scenario = root / "scenario.json";
  mast::test::write_text(scenario, mast::test::small_campaign_scenario_json(kDispersions, 40.0));
  const std::string sc = mast::test::sh_quote(scenario.string());
#if defined(MAST_MPIEXEC) && defined(MAST_MPI_UNDER_SANITIZER)
  MESSAGE("skipped under a sanitizer: Open MPI itself leaks (ASan) and reports lock-order "
          "inversions (TSan); see the comment at the top of this file");
  (void)sc;
#elif !defined(MAST_MPIEXEC)
  MESSAGE("skipped: this build has no MPI (CMake did not find Open MPI: make deps installs "
          "libopenmpi-dev and openmpi-bin); checking that --mpi says so");
  const mast::test::CliResult r =
      mast::test::run_mast("mc " + sc + " --runs 3 --mpi --out " +
                               mast::test::sh_quote((root / "no_mpi").string()), root);
  CHECK(r.status == 2);
  CHECK_MESSAGE(r.err.find("has no MPI") != std::string::npos, r.err);
#else
  const auto dir = [&](const char* name) { return mast::test::sh_quote((root / name).string()); };
  const std::string common = "mc " + sc + " --runs 60 --seed 8 --quiet";
  REQUIRE(mast::test::mast_exit_status(common + " --threads 2 --out " + dir("ref")) == 0);
  const std::string ref = mast::test::read_text(root / "ref" / "runs.csv");
  const json ref_summary = json::parse(mast::test::read_text(root / "ref" / "mc_summary.json"));

  // 3 ranks: rank 0 and two workers
  const std::string log = mast::test::sh_quote((root / "mpi.log").string());
  CHECK(run_shell(mpirun(common + " --mpi --out " + dir("mpi")) + " >" + log + " 2>&1") == 0);
  MESSAGE(mast::test::read_text(root / "mpi.log"));
  CHECK(mast::test::read_text(root / "mpi" / "runs.csv") == ref);
  CHECK(without_replay(json::parse(mast::test::read_text(root / "mpi" / "mc_summary.json"))) ==
        without_replay(ref_summary));
  CHECK(!fs::exists(root / "mpi" / "mast.lock"));  // released at the end
  // a scenario that reads a second file (vega_ssms and its AOCS file): every rank's digest of
  // its inputs covers both files, as rank 0's does (a rank that digested the scenario text alone
  // refused every such campaign: found by hand in session 4)
  {
    const std::string vega = "mc " + mast::test::sh_quote(MAST_SOURCE_DIR "/scenarios/vega_ssms.json") +
                             " --runs 3 --seed 2 --quiet";
    REQUIRE(mast::test::mast_exit_status(vega + " --threads 2 --out " + dir("vega_ref")) == 0);
    const std::string vlog = mast::test::sh_quote((root / "vega_mpi.log").string());
    CHECK(run_shell(mpirun(vega + " --mpi --out " + dir("vega_mpi")) + " >" + vlog + " 2>&1") == 0);
    CHECK_MESSAGE(mast::test::read_text(root / "vega_mpi" / "runs.csv") ==
                      mast::test::read_text(root / "vega_ref" / "runs.csv"),
                  mast::test::read_text(root / "vega_mpi.log"));
  }
  // --threads has no meaning under --mpi
  CHECK(mast::test::mast_exit_status(common + " --mpi --threads 2 --out " + dir("bad")) == 64);

  // a longer campaign killed with SIGKILL (mpirun and every rank), then resumed under MPI
  // (8000 runs of ~0.5 ms CPU: long enough that the signal always lands mid-campaign, also on a
  // quiet machine, where 400 runs finished before the kill)
  const std::string longer = "mc " + sc + " --runs 8000 --seed 8 --quiet";
  REQUIRE(mast::test::mast_exit_status(longer + " --threads 2 --out " + dir("long_ref")) == 0);
  const std::string long_ref = mast::test::read_text(root / "long_ref" / "runs.csv");
  // the launcher killed with SIGKILL mid-campaign (as a scheduler or a user ends a job): Open
  // MPI starts the ranks in process groups of their own, so nothing signals them; every rank
  // watches its parent and ends with it (~0.1 s; without the watch Open MPI's lifeline ends
  // them ~1.06 s later, rank 0 appending rows until then). The test waits until no process of
  // the job is left (the time is reported, not asserted: CI machines are loaded), checks that
  // the rows are a prefix of the reference and stay so, and that --resume completes them.
  {
    const fs::path killed = root / "killed";
    const pid_t g = start_group(mpirun(longer + " --mpi --out " + dir("killed")) + " >" +
                                mast::test::sh_quote((root / "killed.log").string()) + " 2>&1");
    REQUIRE(g > 0);
    const std::size_t seen = mast::test::wait_for_lines(killed / "runs.csv", 30);
    CHECK(seen >= 30);
    kill(-g, SIGKILL);
    int status = 0;
    waitpid(g, &status, 0);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<pid_t> left;
    do {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      left = mast::test::live_processes_with_arg(killed.string());
    } while (!left.empty() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
    const long gone_ms = static_cast<long>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                               std::chrono::steady_clock::now() - t0).count());
    MESSAGE("the ranks were gone " << gone_ms << " ms after the kill");
    CHECK_MESSAGE(left.empty(), left.size() << " rank(s) outlived the SIGKILLed mpirun by 5 s");
    for (pid_t p : left) kill(p, SIGKILL);
    const std::string cut = mast::test::read_text(killed / "runs.csv");
    const std::size_t rows = mast::test::lines_in(killed / "runs.csv");
    MESSAGE("killed with " << rows << " of 8001 lines");
    CHECK(rows < 8001);
    CHECK(long_ref.compare(0, cut.size(), cut) == 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    CHECK(mast::test::read_text(killed / "runs.csv") == cut);  // nobody appends any more
    CHECK(run_shell(mpirun(longer + " --mpi --resume --out " + dir("killed")) + " >/dev/null 2>&1") == 0);
    CHECK(mast::test::read_text(killed / "runs.csv") == long_ref);
  }

  // SIGINT to rank 0: the runs in progress finish, exit 130, a partial summary; resume
  {
    const pid_t g = start_group(mpirun(longer + " --mpi --out " + dir("int")) + " >" +
                                mast::test::sh_quote((root / "int.log").string()) + " 2>&1");
    REQUIRE(g > 0);
    CHECK(mast::test::wait_for_lines(root / "int" / "runs.csv", 30) >= 30);
    const pid_t rank0 = lock_holder(root / "int");
    REQUIRE(rank0 > 0);
    kill(rank0, SIGINT);
    int status = 0;
    waitpid(g, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    const std::string out = mast::test::read_text(root / "int.log");
    CHECK_MESSAGE(out.find("interrupted with") != std::string::npos, out);
    const std::string cut = mast::test::read_text(root / "int" / "runs.csv");
    CHECK(mast::test::lines_in(root / "int" / "runs.csv") < 8001);
    CHECK(long_ref.compare(0, cut.size(), cut) == 0);
    const json partial = json::parse(mast::test::read_text(root / "int" / "mc_summary.json"));
    CHECK(partial["status"] == "partial");
    CHECK(mast::test::mast_exit_status(longer + " --resume --threads 2 --out " + dir("int")) == 0);
    CHECK(mast::test::read_text(root / "int" / "runs.csv") == long_ref);
  }
#endif
}
