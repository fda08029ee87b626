// run_campaign: the campaign's directory (lock, resume), the writer of runs.csv in run order,
// and the choice of workers.

#include "mc/campaign.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>

#include "mc/campaign_files.hpp"
#include "mc/dir_lock.hpp"
#include "output/run_outputs.hpp"
#include "scenario/load_scenario.hpp"

namespace mast {

namespace fs = std::filesystem;

namespace {

// what a resume keeps of runs.csv: the complete rows that continue the run sequence from
// run_begin (a truncated or damaged row and everything after it go)
struct KeptRows {
  bool header = false;  // a complete header line
  std::int64_t rows = 0, collisions = 0, failures = 0;
  std::uint64_t bytes = 0;  // of the header and the kept rows
};

// streamed: a resume of a long campaign does not hold its text; throws when the header is not
// the scenario's
KeptRows rows_to_keep(const fs::path& path, const std::string& header, std::int64_t run_begin,
                      const fs::path& dir) {
  std::ifstream in(path, std::ios::binary);
  KeptRows k;
  const auto n_fields = std::count(header.begin(), header.end(), ',');
  std::string line;
  while (std::getline(in, line) && !in.eof()) {  // eof: a last line without its newline
    if (!k.header) {
      if (line != header)
        throw ResumeMismatch("--resume: the runs.csv header in " + dir.string() +
                             " does not match the scenario");
      k.header = true;
      k.bytes = line.size() + 1;
      continue;
    }
    if (std::count(line.begin(), line.end(), ',') != n_fields) break;
    const auto fields = split_csv_line(line.substr(0, line.find(',', line.find(',', line.find(',') + 1) + 1)));
    if (fields.size() < 3 || fields[0] != std::to_string(run_begin + k.rows)) break;
    k.collisions += fields[2] == "collision";
    k.failures += fields[2] == "numerical_failure";
    ++k.rows;
    k.bytes += line.size() + 1;
  }
  return k;
}

}  // namespace

CampaignProgress run_campaign(std::shared_ptr<const Scenario> scenario,
                              const CampaignOptions& opt) {
  if (opt.run_end < opt.run_begin) throw std::runtime_error("empty run range");
  const fs::path dir(opt.out_dir);
  fs::create_directories(dir);
  // one writer per directory (the CLI takes the lock before it clears the directory)
  DirLock lock;
  if (!opt.caller_holds_lock) lock = DirLock::acquire(opt.out_dir);
  const RunsLayout layout = runs_layout(*scenario);
  const std::string header = runs_csv_header(layout);
  CampaignInfo info;
  info.scenario_path = opt.scenario_path;
  info.scenario_digest = opt.scenario_digest;
  info.seed = opt.seed;
  info.run_begin = opt.run_begin;
  info.run_end = opt.run_end;
  const fs::path runs_path = dir / "runs.csv";
  const fs::path info_path = dir / "campaign.json";

  // what is on disk already (resume)
  CampaignProgress prog;
  prog.total = opt.run_end - opt.run_begin;
  std::int64_t start = opt.run_begin;
  bool fresh = true;
  if (opt.resume && fs::exists(info_path) && fs::exists(runs_path)) {
    const CampaignInfo old = read_campaign_info(dir.string());
    if (old.seed != info.seed || old.scenario_digest != info.scenario_digest ||
        old.run_begin != info.run_begin || old.run_end != info.run_end)
      throw ResumeMismatch(
          "--resume: " + dir.string() + " holds a different campaign (seed, scenario or run range)" +
          changed_inputs_text(old.scenario_digest, info.scenario_digest));
    const KeptRows k = rows_to_keep(runs_path, header, opt.run_begin, dir);
    if (k.header) {
      fs::resize_file(runs_path, k.bytes);
      start = opt.run_begin + k.rows;
      prog.done = k.rows;
      prog.collisions = k.collisions;
      prog.failures = k.failures;
      fresh = false;
    }  // else no header: start over
  }
  if (fresh) {
    write_file_atomically(info_path.string(), campaign_json(info));
    write_file_atomically(runs_path.string(), header + "\n");
  }

  std::FILE* f = std::fopen(runs_path.string().c_str(), "ab");
  if (f == nullptr)
    throw std::runtime_error("cannot append to " + runs_path.string() + ": " + std::strerror(errno));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(f, &std::fclose);

  // rows arrive in any order; the writer appends them in run order (a reorder buffer)
  std::map<std::int64_t, std::string> pending;
  std::int64_t next_write = start;
  // returns false when keep_going stops the campaign
  auto accept = [&](std::int64_t run, std::string line) -> bool {
    pending.emplace(run, std::move(line));
    while (!pending.empty() && pending.begin()->first == next_write) {
      std::string& l = pending.begin()->second;
      const auto fields = split_csv_line(l.substr(0, l.find(',', l.find(',', l.find(',') + 1) + 1)));
      const std::string status = fields.size() > 2 ? fields[2] : "";
      l += "\n";
      if (std::fwrite(l.data(), 1, l.size(), f) != l.size() || std::fflush(f) != 0) {
        const int err = errno;  // ENOSPC, EFBIG, EIO: the reason, in the message
        throw std::runtime_error("cannot write " + runs_path.string() + ": " + std::strerror(err) +
                                 " (the complete rows are kept: --resume continues after them)");
      }
      ++prog.done;
      ++prog.ran_now;
      prog.collisions += status == "collision";
      prog.failures += status == "numerical_failure";
      pending.erase(pending.begin());
      ++next_write;
      if (opt.progress) opt.progress(prog);
      if (opt.keep_going && !opt.keep_going(prog)) {
        prog.cancelled = true;
        return false;
      }
    }
    return true;
  };
  WorkerJob job;
  job.scenario = scenario.get();
  job.seed = opt.seed;
  job.layout = &layout;
  job.start = start;
  job.end = opt.run_end;
  job.workers =
      static_cast<int>(std::min<std::int64_t>(std::max(1, opt.threads), opt.run_end - start));
  job.stop = opt.stop;
  bool interrupted = false;  // an executor's workers took a stop request of their own
  if (opt.executor) {
    interrupted = opt.executor(job, accept);
  } else if (job.workers <= 1) {
    // one RunSimulator (one Simulation, one ODE world) reused across the runs
    RunSimulator runner(layout);
    for (std::int64_t i = start; i < opt.run_end && !stop_requested(opt.stop); ++i)
      if (!accept(i, runner.run(*scenario, opt.seed, i).line)) break;
  } else if (opt.worker_threads) {
    run_worker_threads(job, accept);
  } else {
    run_worker_processes(job, accept);
  }
  closer.reset();
  if (prog.cancelled) {
    std::error_code ec;
    fs::remove(dir / "mc_summary.json", ec);
    return prog;
  }
  // rows after a gap (a worker stopped before an earlier run) are dropped: resume reruns them
  prog.interrupted = next_write != opt.run_end && (stop_requested(opt.stop) || interrupted);
  if (next_write != opt.run_end && !prog.interrupted)
    throw std::runtime_error("runs " + std::to_string(next_write) + ".." +
                             std::to_string(opt.run_end - 1) + " were not completed");

  const RunsNumbers t = read_runs_csv_numbers(runs_path.string(), summary_column);
  write_file_atomically((dir / "mc_summary.json").string(),
                        campaign_summary_json(t, info, dir.string(), &scenario->requirements));
  return prog;
}

}  // namespace mast
