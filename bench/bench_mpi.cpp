// The campaign cases of issue 18 (docs/performance.md, "MPI campaigns"), each a `mast`
// command run as a child process and measured with wait4 (wall time, CPU time of the whole
// process tree: mpirun, every rank, every worker; the peak RSS of its largest process):
//   mpi_vega_ssms_1rank / _2ranks   mpirun -n 1 | 2 mast mc vega_ssms --mpi: the throughput ratio
//   mpi_overhead                    mast mc --threads 1 and mpirun -n 2 --mpi at two run counts,
//                                   the CPU per run from the differences (start-up costs
//                                   cancel): single_separation (a run's cost), and the same
//                                   without its joint window, cut to 1.2 s (cheap runs: what
//                                   MPI adds per run stands out above the noise)
//   mc_memory_N                     single_separation (no joint window), --threads 2, N runs
//                                   up to 100,000: the peak RSS of the campaign, then of its
//                                   summary alone (--resume of the finished campaign), and the
//                                   bytes per run that each grows by from 1,000 runs to N
// mast_bench --only campaigns runs these alone (build/bench_campaigns.json).

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace {

using ojson = nlohmann::ordered_json;
namespace fs = std::filesystem;

std::string q(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct Measured {
  int status = -1;
  double wall_s = 0, cpu_s = 0;
  long max_rss_kb = 0;
  std::vector<long> rss_kb;  // the command's own process (after exec), every 20 ms
};

// VmRSS of a process, kB (0 when it is gone)
long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return 0;
}

// runs a shell command, output discarded; wall, CPU (user + system of it and every process it
// waited for) and the largest peak RSS among them
Measured measure(const std::string& cmd) {
  Measured m;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string c = cmd + " >/dev/null 2>&1 </dev/null";
    execl("/bin/sh", "sh", "-c", c.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  while (wait4(pid, &status, WNOHANG, &ru) == 0) {
    const long r = rss_kb(pid);
    if (r > 0) m.rss_kb.push_back(r);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto secs = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  m.cpu_s = secs(ru.ru_utime) + secs(ru.ru_stime);
  m.max_rss_kb = ru.ru_maxrss;
  m.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return m;
}

double load_average() {
  double l[1] = {0};
  return getloadavg(l, 1) > 0 ? l[0] : NAN;
}

ojson figures(const std::string& name, long runs, const Measured& m) {
  return {{"case", name},
          {"runs", runs},
          {"exit_status", m.status},
          {"wall_s", m.wall_s},
          {"cpu_s", m.cpu_s},
          {"runs_per_s", double(runs) / m.wall_s},
          {"runs_per_cpu_s", double(runs) / m.cpu_s},
          {"max_rss_kb", m.max_rss_kb},
          {"load_average_1min_after", load_average()}};
}

void print(const ojson& c) {
  std::printf("%-28s %7lld runs  wall %8.2f s  cpu %8.2f s  %9.2f runs/s  %9.2f runs/cpu-s  "
              "rss %7ld kB  load %.1f%s\n",
              c["case"].get<std::string>().c_str(), c["runs"].get<long long>(),
              c["wall_s"].get<double>(), c["cpu_s"].get<double>(), c["runs_per_s"].get<double>(),
              c["runs_per_cpu_s"].get<double>(), c["max_rss_kb"].get<long>(),
              c["load_average_1min_after"].get<double>(),
              c["exit_status"].get<int>() == 0 ? "" : "  FAILED");
  std::fflush(stdout);
}

}  // namespace

ojson mast_bench_campaign_cases(bool quick) {
  ojson out;
  const fs::path tmp = fs::temp_directory_path() / ("mast_bench_mpi_" + std::to_string(getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const std::string mast = q(MAST_CLI_PATH);
  const std::string vega = q(MAST_SOURCE_DIR "/scenarios/vega_ssms.json");
  const std::string single = q(MAST_SOURCE_DIR "/scenarios/single_separation.json");
  // single_separation without its 1 s joint window (cheap runs: the memory case), and that cut
  // to 1.2 s (little but the run's set-up, the springs and its row: MPI's overhead case)
  {
    nlohmann::json j =
        nlohmann::json::parse(std::ifstream(MAST_SOURCE_DIR "/scenarios/single_separation.json"));
    nlohmann::json w = j;
    w["simulation"]["step"]["pre_separation_window_s"] = 0.0;
    std::ofstream(tmp / "single_no_window.json") << w.dump(1);
    w["simulation"]["t_end_s"] = 1.2;  // release at 1.01 s, springs for 0.12 s, the end
    w["simulation"]["output_dt_s"] = 1.2;
    std::ofstream(tmp / "tiny.json") << w.dump(1);
  }
  const std::string tiny = q((tmp / "tiny.json").string());
  auto dir = [&](const std::string& n) { return q((tmp / n).string()); };
  ojson cases = ojson::array();
  auto add = [&](const ojson& c) {
    print(c);
    cases.push_back(c);
    return c;
  };

#ifdef MAST_MPIEXEC
  const std::string mpirun = q(MAST_MPIEXEC) + " --allow-run-as-root --oversubscribe";
  // throughput of 1 and 2 ranks
  const long vr = quick ? 6 : 16;
  const ojson r1 = add(figures("mpi_vega_ssms_1rank", vr,
                               measure(mpirun + " -n 1 " + mast + " mc " + vega + " --runs " +
                                       std::to_string(vr) + " --mpi --quiet --out " + dir("v1"))));
  const ojson r2 = add(figures("mpi_vega_ssms_2ranks", vr,
                               measure(mpirun + " -n 2 " + mast + " mc " + vega + " --runs " +
                                       std::to_string(vr) + " --mpi --quiet --out " + dir("v2"))));
  out["mpi_2rank_over_1rank_throughput"] =
      r2["runs_per_s"].get<double>() / r1["runs_per_s"].get<double>();
  out["mpi_2rank_over_1rank_runs_per_cpu_s"] =
      r2["runs_per_cpu_s"].get<double>() / r1["runs_per_cpu_s"].get<double>();

  // the CPU per run that MPI adds, from two run counts
  auto plain = [&](const std::string& what, const std::string& sc, long n) {
    return add(figures("mc_" + what + "_" + std::to_string(n), n,
                       measure(mast + " mc " + sc + " --runs " + std::to_string(n) +
                               " --threads 1 --quiet --out " + dir("p" + what + std::to_string(n)))));
  };
  auto mpi = [&](const std::string& what, const std::string& sc, long n) {
    return add(figures("mpi_" + what + "_" + std::to_string(n), n,
                       measure(mpirun + " -n 2 " + mast + " mc " + sc + " --runs " +
                               std::to_string(n) + " --mpi --quiet --out " +
                               dir("m" + what + std::to_string(n)))));
  };
  auto per_run = [](const ojson& a, const ojson& b) {
    return (b["cpu_s"].get<double>() - a["cpu_s"].get<double>()) /
           (b["runs"].get<double>() - a["runs"].get<double>());
  };
  const long n1 = quick ? 100 : 300, n2 = quick ? 500 : 1500;
  const double run_cpu = per_run(plain("single_separation", single, n1),
                                 plain("single_separation", single, n2));
  const double run_mpi = per_run(mpi("single_separation", single, n1),
                                 mpi("single_separation", single, n2));
  const long t1 = quick ? 500 : 1000, t2 = quick ? 2500 : 5000;
  const double tiny_cpu = per_run(plain("tiny", tiny, t1), plain("tiny", tiny, t2));
  const double tiny_mpi = per_run(mpi("tiny", tiny, t1), mpi("tiny", tiny, t2));
  out["single_separation_cpu_per_run_us"] = run_cpu * 1e6;
  out["single_separation_mpi_cpu_per_run_us"] = run_mpi * 1e6;
  out["tiny_run_cpu_per_run_us"] = tiny_cpu * 1e6;
  out["tiny_run_mpi_cpu_per_run_us"] = tiny_mpi * 1e6;
  out["mpi_overhead_per_run_us"] = (tiny_mpi - tiny_cpu) * 1e6;
  out["mpi_overhead_fraction_of_a_run"] = (tiny_mpi - tiny_cpu) / run_cpu;
  std::printf("MPI: 2 ranks / 1 rank %.2f (wall), %.2f (runs per CPU-s); overhead per run %.1f us "
              "(1.2 s runs) = %.2f %% of a single-separation run (%.0f us of CPU)\n",
              out["mpi_2rank_over_1rank_throughput"].get<double>(),
              out["mpi_2rank_over_1rank_runs_per_cpu_s"].get<double>(),
              out["mpi_overhead_per_run_us"].get<double>(),
              100 * out["mpi_overhead_fraction_of_a_run"].get<double>(), run_cpu * 1e6);
#else
  std::printf("MPI cases skipped: this build has no MPI\n");
#endif

  // memory against the number of runs: the campaign, then its summary alone (--resume of the
  // finished campaign reads runs.csv and writes mc_summary.json, nothing else)
  ojson memory = ojson::array();
  for (long n : quick ? std::vector<long>{1000, 10000} : std::vector<long>{1000, 10000, 100000}) {
    const std::string cmd = "exec " + mast + " mc " + q((tmp / "single_no_window.json").string()) +
                            " --runs " + std::to_string(n) + " --threads 2 --quiet --out " +
                            dir("mem" + std::to_string(n));
    const Measured m = measure(cmd);
    ojson c = figures("mc_memory_" + std::to_string(n), n, m);
    const Measured summary = measure(cmd + " --resume");
    c["summary_only_peak_rss_kb"] = summary.max_rss_kb;
    c["summary_only_cpu_s"] = summary.cpu_s;
    // the parent's RSS at 10 %, 20 %, ... 90 % of the campaign's samples and its peak: the
    // runs, then the summary at the end (which holds the runs' summary columns)
    ojson at = ojson::array();
    for (int k = 1; k <= 9 && !m.rss_kb.empty(); ++k)
      at.push_back(m.rss_kb[m.rss_kb.size() * static_cast<size_t>(k) / 10]);
    c["parent_rss_kb_at_10pct_steps"] = at;
    c["parent_peak_rss_kb"] =
        m.rss_kb.empty() ? 0 : *std::max_element(m.rss_kb.begin(), m.rss_kb.end());
    add(c);
    std::printf("  parent RSS over the campaign (kB): %s; the summary alone: peak %ld kB, %.2f s CPU\n",
                at.dump().c_str(), summary.max_rss_kb, summary.cpu_s);
    memory.push_back(c);
  }
  out["memory"] = memory;
  // flat: the bytes per run that the peaks grow by from the fewest runs to the most
  if (memory.size() >= 2) {
    const ojson& a = memory.front();
    const ojson& z = memory.back();
    const double runs = z["runs"].get<double>() - a["runs"].get<double>();
    auto slope = [&](const char* key) {
      return 1024.0 * (z[key].get<double>() - a[key].get<double>()) / runs;
    };
    out["memory_bytes_per_run_campaign_peak"] = slope("max_rss_kb");
    out["memory_bytes_per_run_summary_only"] = slope("summary_only_peak_rss_kb");
    std::printf("memory from %ld to %ld runs: the campaign's peak grows by %.1f bytes per run, the "
                "summary's by %.1f\n",
                a["runs"].get<long>(), z["runs"].get<long>(),
                out["memory_bytes_per_run_campaign_peak"].get<double>(),
                out["memory_bytes_per_run_summary_only"].get<double>());
  }
  out["cases"] = cases;
  fs::remove_all(tmp);
  return out;
}
