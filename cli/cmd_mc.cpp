// mast mc SCENARIO --runs N ..., mast replay DIR --run K, mast merge DIR... --out DIR

#include "cmd_mc.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "core/printable.hpp"
#include "core/errors.hpp"
#include "mc_mpi.hpp"
#include "out_dir.hpp"
#include "progress.hpp"
#include "mc/campaign.hpp"
#include "mc/requirement_stats.hpp"
#include "output/run_outputs.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

namespace mast::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kMcHelp =
    "usage: mast mc SCENARIO --runs N [--seed S] [--threads T | --mpi] [--out DIR]\n"
    "               [--runs-range A:B] [--resume | --force] [--fail-on-requirement] [--quiet]\n"
    "\n"
    "Runs a Monte Carlo campaign of the scenario's dispersions (its \"dispersions\" section;\n"
    "docs/monte_carlo.md): runs 0..N-1, or only A..B-1 with --runs-range (a shard). The draws of\n"
    "run i depend only on (seed, i), so the results do not depend on threads or shards.\n"
    "Writes, in DIR (default out/<scenario file name>_mc):\n"
    "  campaign.json    scenario path and digest, seed, run range (for replay, resume, merge)\n"
    "  runs.csv         one row per run, in run order, appended as runs finish\n"
    "  mc_summary.json  collision probabilities (95% Clopper-Pearson), close fly-bys, clearance,\n"
    "                   separation velocity and tip-off statistics, worst runs with their replay\n"
    "                   command, the requirements per run (pass/fail, p_fail, margins, worst\n"
    "                   runs) with a verdict line, the sensitivity of the margins\n"
    "\n"
    "  --seed S        campaign seed (default 1)\n"
    "  --threads T     worker processes (default: the number of cores)\n"
    "  --mpi           run on the ranks of an MPI job: mpirun -n K mast mc ... --mpi (or srun);\n"
    "                  rank 0 writes DIR, every rank runs runs (one at a time: one rank per\n"
    "                  core); the same runs.csv as without MPI\n"
    "  --resume        continue an interrupted campaign in DIR (same scenario, seed, range)\n"
    "  --force         replace the outputs of a previous campaign in DIR (without --force or\n"
    "                  --resume, a DIR that holds them is refused)\n"
    "  --fail-on-requirement  exit 4 when any run failed a requirement of /requirements\n"
    "  --quiet         no progress (progress is shown only when stderr is a terminal)\n"
    "\n"
    "DIR is locked while the campaign runs (DIR/mast.lock): a second mast mc, --resume, merge or\n"
    "replay into it is refused at once (exit 2), naming the PID of the process that holds it.\n"
    "\n"
    "SIGINT (Ctrl-C) or SIGTERM: the runs in progress finish, runs.csv keeps every row in run\n"
    "order, mc_summary.json is written with \"status\": \"partial\", and mast exits 130;\n"
    "--resume completes the campaign to the same results. A second signal stops at once.\n"
    "\n"
    "exit status: 0 done (runs that collide or fail are recorded, the campaign goes on),\n"
    "2 invalid input, DIR refused or an I/O error, 4 a run failed a requirement with\n"
    "--fail-on-requirement, 64 usage error, 130 interrupted\n";

constexpr const char* kReplayHelp =
    "usage: mast replay DIR --run K [--out DIR2] [--force] [--quiet]\n"
    "\n"
    "Re-runs run K of the campaign in DIR alone, with the full outputs of mast run\n"
    "(summary.json, trajectory.csv, events.csv, separations.csv, joint_loads.csv,\n"
    "actuator_forces.csv, pairs.csv, pair_samples.csv)\n"
    "and run.csv (the header and the run's row, equal to row K of DIR/runs.csv), in DIR2\n"
    "(default DIR/replay_K). A DIR2 that holds outputs already is refused unless --force.\n"
    "\n"
    "exit status: 0 done, 2 invalid input (campaign or scenario unreadable or changed, or K\n"
    "outside the campaign's run range), 3 numerical failure, 64 usage error\n";

constexpr const char* kMergeHelp =
    "usage: mast merge DIR1 DIR2 ... --out DIR [--force]\n"
    "\n"
    "Merges campaign shards (same scenario and seed, disjoint run ranges) into DIR:\n"
    "campaign.json, runs.csv in run order, and a recomputed mc_summary.json. A DIR that holds\n"
    "campaign outputs already is refused unless --force.\n"
    "\n"
    "exit status: 0 merged, 2 mismatched campaigns, overlapping runs or an I/O error,\n"
    "64 usage error\n";

bool parse_int(const std::string& s, long long& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(s.c_str(), &end, 10);
  return end != s.c_str() && *end == '\0' && errno == 0;
}

bool parse_u64(const std::string& s, std::uint64_t& out) {
  char* end = nullptr;
  errno = 0;
  if (s.empty() || s[0] == '-') return false;
  out = std::strtoull(s.c_str(), &end, 10);
  return end != s.c_str() && *end == '\0' && errno == 0;
}

// reads a scenario file's text and loads it; prints the errors
std::shared_ptr<const Scenario> load_with_digest(const std::string& path, std::string& digest) {
  LoadResult r = load_scenario_file(path);
  if (!r.ok()) {
    print_load_errors(path, r.errors);
    return nullptr;
  }
  digest = inputs_digest(r.text, r.referenced_files);
  return r.scenario;
}

// SIGINT / SIGTERM during a campaign: a stop request (the campaign winds down); a second one
// stops at once
volatile std::sig_atomic_t g_stop = 0;
// the process that installed the handlers: a forked worker inherits them, and must not print
// the notice when the parent ends it (on an I/O error, for instance)
pid_t g_main_pid = 0;

extern "C" void on_stop_signal(int sig) {
  if (g_stop) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_stop = 1;
  if (getpid() != g_main_pid) return;
  static const char msg[] =
      "\nmast mc: interrupted; finishing the runs in progress (signal again to stop at once)\n";
  const ssize_t ignored = write(2, msg, sizeof msg - 1);
  (void)ignored;
}

void install_stop_handlers() {
  g_main_pid = getpid();
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking poll() returns to look at the request
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

constexpr int kInterrupted = 130;

// prints the campaign's requirement verdict (mc_summary.json); kRequirementFailed when a run
// failed one and fail_on_requirement
int requirements_verdict(const std::string& out_dir, bool quiet, bool fail_on_requirement) {
  nlohmann::json s;
  try {
    std::ifstream in(fs::path(out_dir) / "mc_summary.json", std::ios::binary);
    s = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mast mc: cannot read %s/mc_summary.json: %s\n", out_dir.c_str(), e.what());
    return kInvalidInput;
  }
  if (!s.contains("requirements")) return kOk;
  const nlohmann::json& r = s["requirements"];
  if (!quiet) std::printf("requirements: %s\n", r.value("verdict", "").c_str());
  return fail_on_requirement && !requirements_all_met(r) ? kRequirementFailed : kOk;
}

}  // namespace

int cmd_mc(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kMcHelp, stdout);
    return kOk;
  }
  std::string scenario, out_dir;
  std::optional<long long> runs;
  std::optional<std::pair<long long, long long>> range;
  std::uint64_t seed = 1;
  long long threads = std::max(1u, std::thread::hardware_concurrency());
  bool resume = false, quiet = false, force = false, fail_on_requirement = false;
  bool mpi = false, threads_given = false;
  auto usage = [&](const std::string& why) {
    std::fprintf(stderr, "mast mc: %s\n\n%s", printable(why).c_str(), kMcHelp);
    return kUsage;
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--runs" && has_value) {
      long long n;
      if (!parse_int(args[++i], n) || n <= 0) return usage("--runs needs a positive integer");
      runs = n;
    } else if (a == "--seed" && has_value) {
      if (!parse_u64(args[++i], seed)) return usage("--seed needs a non-negative integer");
    } else if (a == "--threads" && has_value) {
      if (!parse_int(args[++i], threads) || threads < 1 || threads > 1024)
        return usage("--threads needs an integer in [1, 1024]");
      threads_given = true;
    } else if (a == "--mpi") {
      mpi = true;
    } else if (a == "--out" && has_value) {
      out_dir = args[++i];
    } else if (a == "--runs-range" && has_value) {
      const std::string v = args[++i];
      const auto colon = v.find(':');
      long long lo, hi;
      if (colon == std::string::npos || !parse_int(v.substr(0, colon), lo) ||
          !parse_int(v.substr(colon + 1), hi) || lo < 0 || hi <= lo)
        return usage("--runs-range needs A:B with 0 <= A < B (runs A..B-1)");
      range = std::make_pair(lo, hi);
    } else if (a == "--resume") {
      resume = true;
    } else if (a == "--force") {
      force = true;
    } else if (a == "--fail-on-requirement") {
      fail_on_requirement = true;
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.starts_with("-") && scenario.empty()) {
      scenario = a;
    } else {
      return usage("unexpected argument '" + a + "'");
    }
  }
  if (scenario.empty()) return usage("needs a scenario file");
  if (!runs && !range) return usage("needs --runs N (or --runs-range A:B)");
  if (runs && range && range->second > *runs)
    return usage("--runs-range must lie within the --runs N runs 0..N-1");
  if (resume && force) return usage("--resume and --force exclude each other");
  if (mpi && threads_given)
    return usage("--threads and --mpi exclude each other (under MPI each rank runs one run at a "
                 "time: start one rank per core)");
  if (out_dir.empty())
    out_dir = (fs::path("out") / (fs::path(scenario).stem().string() + "_mc")).string();

  // --mpi: every rank runs this command; rank 0 owns DIR and the others serve it (mc_mpi.hpp)
  std::unique_ptr<McMpi> mpi_job;
  if (mpi && !(mpi_job = McMpi::start())) return kInvalidInput;
  const bool root = !mpi_job || mpi_job->root();
  std::string digest;
  std::shared_ptr<const Scenario> sc;
  if (root) sc = load_with_digest(scenario, digest);
  if (mpi_job && !mpi_job->load_on_every_rank(scenario, sc, digest)) return kInvalidInput;
  if (!sc) return kInvalidInput;
  // one process per campaign directory; a new campaign never mixes with an old one's files
  // (--resume is the legitimate reuse)
  std::optional<DirLock> lock;
  bool refused = false;
  if (root) {
    lock = lock_out_dir("mc", out_dir);
    refused = !lock || (!resume && !prepare_out_dir("mc", out_dir, campaign_output_names(), force));
  }
  if (mpi_job) refused = mpi_job->any(refused);
  if (refused) return kInvalidInput;
  if (!root) {
    install_stop_handlers();
    return mpi_job->serve(*sc, seed, &g_stop);
  }
  // rank 0 of an MPI job ends with the others (they exit with its status)
  auto done = [&](int status) { return mpi_job ? mpi_job->finish(status) : status; };

  CampaignOptions opt;
  opt.scenario_path = fs::absolute(scenario).lexically_normal().string();
  opt.scenario_digest = digest;
  opt.seed = seed;
  opt.run_begin = range ? range->first : 0;
  opt.run_end = range ? range->second : *runs;
  opt.threads = static_cast<int>(threads);
  opt.out_dir = out_dir;
  opt.resume = resume;
  opt.caller_holds_lock = true;
  if (mpi_job) {
    opt.executor = mpi::coordinator();
    threads = mpi_job->ranks();
  }
  opt.stop = &g_stop;
  install_stop_handlers();
  const auto t0 = std::chrono::steady_clock::now();
  // under mpirun, a rank's stdout is the job's terminal but its stderr a pipe
  const bool terminal = isatty(2) || (mpi_job && isatty(1));
  ProgressBar bar(*sc, (fs::path(out_dir) / "runs.csv").string(), stderr, !quiet, terminal);
  opt.progress = [&bar](const CampaignProgress& p) { bar.update(p); };
  CampaignProgress p;
  try {
    p = run_campaign(sc, opt);
  } catch (const std::exception& e) {
    bar.finish();
    std::fprintf(stderr, "mast mc: %s\n", printable(e.what()).c_str());
    return done(kInvalidInput);
  }
  bar.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!quiet)
    std::printf("%s: %lld runs (%lld now, %lld %s) in %.2f s, %.2f runs/s; %lld stopped by a "
                "collision, %lld failed; outputs in %s\n",
                sc->name.c_str(), static_cast<long long>(p.done), static_cast<long long>(p.ran_now),
                threads, mpi_job ? "MPI ranks" : "threads", wall, wall > 0 ? double(p.ran_now) / wall : 0.0,
                static_cast<long long>(p.collisions), static_cast<long long>(p.failures),
                out_dir.c_str());
  if (p.interrupted) {
    std::fprintf(stderr,
                 "mast mc: interrupted with %lld of %lld runs in %s (mc_summary.json is "
                 "partial); complete it with the same command and --resume\n",
                 static_cast<long long>(p.done), static_cast<long long>(p.total),
                 out_dir.c_str());
    return done(kInterrupted);
  }
  return done(requirements_verdict(out_dir, quiet, fail_on_requirement));
}

int cmd_replay(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kReplayHelp, stdout);
    return kOk;
  }
  std::string dir, out_dir;
  std::optional<long long> run;
  bool quiet = false, force = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    long long k;
    if (a == "--run" && i + 1 < args.size()) {
      if (!parse_int(args[++i], k) || k < 0) {
        std::fprintf(stderr, "mast replay: --run needs a run index >= 0\n\n%s", kReplayHelp);
        return kUsage;
      }
      run = k;
    } else if (a == "--out" && i + 1 < args.size()) {
      out_dir = args[++i];
    } else if (a == "--force") {
      force = true;
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.starts_with("-") && dir.empty()) {
      dir = a;
    } else {
      std::fprintf(stderr, "mast replay: unexpected argument '%s'\n\n%s", printable(a).c_str(), kReplayHelp);
      return kUsage;
    }
  }
  if (dir.empty() || !run) {
    std::fputs(kReplayHelp, stderr);
    return kUsage;
  }
  if (out_dir.empty()) out_dir = (fs::path(dir) / ("replay_" + std::to_string(*run))).string();
  try {
    const CampaignInfo info = read_campaign_info(dir);
    if (*run < info.run_begin || *run >= info.run_end) {
      // a run of the same seed outside the campaign (or the shard) is not one of its runs
      std::fprintf(stderr, "mast replay: run %lld is not in the campaign in %s (its runs are %lld..%lld)\n",
                   *run, printable(dir).c_str(), static_cast<long long>(info.run_begin),
                   static_cast<long long>(info.run_end - 1));
      return kInvalidInput;
    }
    std::string digest;
    const auto nominal = load_with_digest(info.scenario_path, digest);
    if (!nominal) return kInvalidInput;
    if (digest != info.scenario_digest) {
      std::fprintf(stderr, "mast replay: %s has changed since the campaign%s (digest %s, campaign %s)\n",
                   printable(info.scenario_path).c_str(),
                   changed_inputs_text(info.scenario_digest, digest).c_str(), digest.c_str(),
                   info.scenario_digest.c_str());
      return kInvalidInput;
    }
    const RunsLayout layout = runs_layout(*nominal);
    DrawRecord draws;
    std::shared_ptr<Scenario> sc;
    std::string draw_error;
    try {
      sc = apply_dispersions(*nominal, info.seed, *run, draws);
    } catch (const std::exception& e) {
      draw_error = e.what();
    }
    const std::optional<DirLock> lock = lock_out_dir("replay", out_dir);
    if (!lock) return kInvalidInput;
    if (!prepare_out_dir("replay", out_dir, run_output_names(), force)) return kInvalidInput;
    const fs::path out(out_dir);
    const std::string header = runs_csv_header(layout) + "\n";
    if (!sc) {
      write_file_atomically((out / "run.csv").string(),
                            header + runs_csv_row(layout, *run, draws, nullptr,
                                                  McStatus::kNumericalFailure, draw_error).line + "\n");
      std::fprintf(stderr, "mast replay: run %lld: %s\n", *run, printable(draw_error).c_str());
      return kNumericalFailure;
    }
    RunInfo ri;
    McStatus status = McStatus::kOk;
    const auto t0 = std::chrono::steady_clock::now();
    RunStreams streams(out.string());
    std::unique_ptr<Simulation> sim;
    try {
      sim = std::make_unique<Simulation>(sc);
      streams.attach(*sim);
      sim->run_to_end();
      if (sim->stopped_by_collision()) {
        ri.status = RunStatus::kCollision;
        status = McStatus::kCollision;
      }
    } catch (const std::exception& e) {
      ri.status = RunStatus::kNumericalFailure;
      ri.message = e.what();
      status = McStatus::kNumericalFailure;
    }
    ri.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    streams.close();
    write_file_atomically((out / "run.csv").string(),
                          header + runs_csv_row(layout, *run, draws, sim.get(), status, ri.message).line +
                              "\n");
    if (sim)
      write_run_files(out.string(), *sim, ri);
    else
      write_failed_run_files(out.string(), *sc, ri);  // a failure at t = 0
    if (!quiet)
      std::printf("run %lld of %s (seed %llu): %s at %g s; outputs in %s\n", *run,
                  info.scenario_path.c_str(), static_cast<unsigned long long>(draws.seed),
                  mc_status_name(status), sim ? sim->time_s() : 0.0, out_dir.c_str());
    if (status == McStatus::kNumericalFailure) {
      std::fprintf(stderr, "mast replay: numerical failure: %s\n", printable(ri.message).c_str());
      return kNumericalFailure;
    }
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "mast replay: %s\n", printable(e.what()).c_str());
    return kInvalidInput;
  }
  return kOk;
}

int cmd_merge(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kMergeHelp, stdout);
    return kOk;
  }
  std::vector<std::string> dirs;
  std::string out_dir;
  bool quiet = false, force = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out" && i + 1 < args.size()) {
      out_dir = args[++i];
    } else if (a == "--force") {
      force = true;
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.starts_with("-")) {
      dirs.push_back(a);
    } else {
      std::fprintf(stderr, "mast merge: unexpected argument '%s'\n\n%s", printable(a).c_str(), kMergeHelp);
      return kUsage;
    }
  }
  if (dirs.empty() || out_dir.empty()) {
    std::fputs(kMergeHelp, stderr);
    return kUsage;
  }
  for (const std::string& d : dirs) {
    std::error_code ec;
    if (fs::equivalent(d, out_dir, ec)) {
      std::fprintf(stderr, "mast merge: --out %s is one of the shards; choose another directory\n",
                   out_dir.c_str());
      return kInvalidInput;
    }
  }
  const std::optional<DirLock> lock = lock_out_dir("merge", out_dir);
  if (!lock) return kInvalidInput;
  if (!prepare_out_dir("merge", out_dir, campaign_output_names(), force)) return kInvalidInput;
  try {
    const std::int64_t n = merge_campaigns(dirs, out_dir, true);
    if (!quiet)
      std::printf("merged %lld runs from %zu shards into %s\n", static_cast<long long>(n),
                  dirs.size(), out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mast %s\n", printable(e.what()).c_str());
    return kInvalidInput;
  }
  return kOk;
}

}  // namespace mast::cli
