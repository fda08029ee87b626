#include "mc/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include "mc/requirement_stats.hpp"
#include "mc/sensitivity.hpp"
#include "mc/statistics.hpp"
#include "output/run_outputs.hpp"
#include "scenario/load_scenario.hpp"

namespace mast {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

constexpr double kClaimP = 0.0027;
constexpr double kConfidence = 0.95;
constexpr size_t kWorstRuns = 10;

std::string join(const std::vector<std::string>& f) {
  std::string s;
  for (size_t i = 0; i < f.size(); ++i) s += (i ? "," : "") + f[i];
  return s;
}

std::string campaign_json(const CampaignInfo& c) {
  ojson j;
  j["format"] = "mast-mc-1";
  j["scenario"] = c.scenario_path;
  j["scenario_digest"] = c.scenario_digest;
  j["seed"] = c.seed;
  j["run_begin"] = c.run_begin;
  j["run_end"] = c.run_end;
  return j.dump(2) + "\n";
}

std::int64_t count_status(const RunsTable& t, const std::string& status) {
  std::int64_t n = 0;
  for (const auto& r : t.rows) n += r.size() > 2 && r[2] == status;
  return n;
}

double parse_double(const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(s.c_str(), nullptr);
}

ojson stats_json(const SampleStats& s, bool percentiles) {
  ojson j;
  j["n"] = s.n;
  if (s.n == 0) return j;
  j["min"] = s.min;
  if (percentiles) {
    j["p1"] = s.p1;
    j["p5"] = s.p5;
    j["p50"] = s.p50;
  }
  j["mean"] = s.mean;
  j["sigma"] = s.sigma;
  j["max"] = s.max;
  return j;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// the columns campaign_summary_json reads (besides run, seed, status): all but the message,
// the end time and the pairs' times and flags (a large campaign's summary does not hold the
// whole text; the drawn values stay for the sensitivity)
bool summary_column(const std::string& name) {
  return name != "message" && name != "t_end_s" && !ends_with(name, ".t_min_surface_s") &&
         !ends_with(name, ".flags");
}

// a worker process's stop request: SIGINT (from the terminal, or forwarded by the parent)
volatile std::sig_atomic_t g_worker_stop = 0;
extern "C" void on_worker_interrupt(int) { g_worker_stop = 1; }

bool stop_requested(const volatile std::sig_atomic_t* stop) {
  return stop != nullptr && *stop != 0;
}

// Runs [start, end) on n worker processes (worker w takes start + w, start + w + n, ...),
// each sending its rows over a pipe; deliver(run, line) is called in the parent as rows
// arrive; deliver returns false to cancel (the workers are then ended at once, which processes
// allow and threads would not).
// A stop request (*stop, or SIGINT in a worker) lets every worker finish its current run and
// start no other; the parent forwards its own request to the workers as SIGINT.
void run_worker_processes(int n, std::int64_t start, std::int64_t end,
                          const std::function<std::string(std::int64_t)>& row,
                          const std::function<bool(std::int64_t, std::string)>& deliver,
                          const volatile std::sig_atomic_t* stop) {
  std::fflush(nullptr);
  std::vector<pid_t> pids;
  std::vector<int> fds;
  // SIGINT stays blocked from before the fork until the worker has its own handler
  sigset_t block, saved;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigprocmask(SIG_BLOCK, &block, &saved);
  for (int w = 0; w < n; ++w) {
    int p[2];
    if (pipe(p) != 0) {
      sigprocmask(SIG_SETMASK, &saved, nullptr);
      throw std::runtime_error("cannot create a pipe for a worker");
    }
    const pid_t pid = fork();
    if (pid < 0) {
      sigprocmask(SIG_SETMASK, &saved, nullptr);
      throw std::runtime_error("cannot start a worker process");
    }
    if (pid == 0) {
      struct sigaction sa {};
      sa.sa_handler = on_worker_interrupt;
      sigemptyset(&sa.sa_mask);
      sigaction(SIGINT, &sa, nullptr);
      sigprocmask(SIG_SETMASK, &saved, nullptr);
      close(p[0]);
      for (int fd : fds) close(fd);
      for (std::int64_t i = start + w; i < end; i += n) {
        if (g_worker_stop || stop_requested(stop)) break;
        const std::string line = row(i) + "\n";
        size_t off = 0;
        while (off < line.size()) {
          const ssize_t k = write(p[1], line.data() + off, line.size() - off);
          if (k < 0 && errno == EINTR) continue;
          if (k <= 0) _exit(2);
          off += static_cast<size_t>(k);
        }
      }
      close(p[1]);
      _exit(0);
    }
    close(p[1]);
    pids.push_back(pid);
    fds.push_back(p[0]);
  }
  sigprocmask(SIG_SETMASK, &saved, nullptr);
  bool forwarded = false;
  std::vector<std::string> buf(fds.size());
  std::vector<bool> open(fds.size(), true);
  size_t n_open = fds.size();
  std::string error;
  bool cancelled = false;  // deliver said stop (CampaignOptions::keep_going)
  while (n_open > 0 && !cancelled) {
    if (!forwarded && stop_requested(stop)) {
      for (pid_t pid : pids) kill(pid, SIGINT);
      forwarded = true;
    }
    std::vector<pollfd> pf;
    std::vector<size_t> which;
    for (size_t i = 0; i < fds.size(); ++i)
      if (open[i]) {
        pf.push_back({fds[i], POLLIN, 0});
        which.push_back(i);
      }
    if (poll(pf.data(), pf.size(), -1) < 0) {
      if (errno == EINTR) continue;
      error = "poll failed";
      break;
    }
    for (size_t j = 0; j < pf.size(); ++j) {
      if (!(pf[j].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const size_t i = which[j];
      char chunk[1 << 16];
      const ssize_t k = read(fds[i], chunk, sizeof chunk);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) {
        close(fds[i]);
        open[i] = false;
        --n_open;
        continue;
      }
      buf[i].append(chunk, static_cast<size_t>(k));
      size_t nl;
      while ((nl = buf[i].find('\n')) != std::string::npos) {
        std::string line = buf[i].substr(0, nl);
        buf[i].erase(0, nl + 1);
        const std::int64_t run = std::stoll(line.substr(0, line.find(',')));
        if (error.empty() && !cancelled) {
          try {
            cancelled = !deliver(run, std::move(line));
          } catch (const std::exception& e) {
            error = e.what();
          }
        }
      }
    }
    if (!error.empty()) break;
  }
  for (size_t i = 0; i < fds.size(); ++i)
    if (open[i]) close(fds[i]);
  for (pid_t pid : pids) {
    int status = 0;
    if (!error.empty() || cancelled) kill(pid, SIGTERM);
    waitpid(pid, &status, 0);
    if (error.empty() && !cancelled && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      error = "a worker process died (" +
              (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                   : "exit " + std::to_string(WEXITSTATUS(status))) + ")";
  }
  if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace

std::string text_digest(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

CampaignInfo read_campaign_info(const std::string& dir) {
  const fs::path p = fs::path(dir) / "campaign.json";
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string() + " (not a campaign directory?)");
  CampaignInfo c;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    c.scenario_path = j.at("scenario").get<std::string>();
    c.scenario_digest = j.at("scenario_digest").get<std::string>();
    c.seed = j.at("seed").get<std::uint64_t>();
    c.run_begin = j.at("run_begin").get<std::int64_t>();
    c.run_end = j.at("run_end").get<std::int64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(p.string() + ": " + e.what());
  }
  return c;
}

CampaignProgress run_campaign(std::shared_ptr<const Scenario> scenario,
                              const CampaignOptions& opt) {
  if (opt.run_end < opt.run_begin) throw std::runtime_error("empty run range");
  const fs::path dir(opt.out_dir);
  fs::create_directories(dir);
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
      throw std::runtime_error("--resume: " + dir.string() +
                               " holds a different campaign (seed, scenario or run range)");
    try {
      const RunsTable t = read_runs_csv(runs_path.string());
      if (join(t.header) != header)
        throw std::runtime_error("--resume: the runs.csv header in " + dir.string() +
                                 " does not match the scenario");
      // keep the rows that continue the run sequence from run_begin
      std::uint64_t keep = header.size() + 1;
      size_t k = 0;
      for (; k < t.rows.size(); ++k) {
        if (t.rows[k][0] != std::to_string(opt.run_begin + static_cast<std::int64_t>(k))) break;
        keep += t.lines[k].size();
        if (t.rows[k][2] == "collision") ++prog.collisions;
        if (t.rows[k][2] == "numerical_failure") ++prog.failures;
      }
      fs::resize_file(runs_path, keep);
      start = opt.run_begin + static_cast<std::int64_t>(k);
      prog.done = static_cast<std::int64_t>(k);
      fresh = false;
    } catch (const std::runtime_error& e) {
      if (std::string(e.what()).find("--resume") != std::string::npos) throw;
      fresh = true;  // no header: start over
    }
  }
  if (fresh) {
    write_file_atomically(info_path.string(), campaign_json(info));
    write_file_atomically(runs_path.string(), header + "\n");
  }

  std::FILE* f = std::fopen(runs_path.string().c_str(), "ab");
  if (f == nullptr) throw std::runtime_error("cannot append to " + runs_path.string());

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
        std::fclose(f);
        throw std::runtime_error("cannot write " + runs_path.string());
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
  const int n_workers =
      static_cast<int>(std::min<std::int64_t>(std::max(1, opt.threads), opt.run_end - start));
  // one RunSimulator (one Simulation, one ODE world) per worker, reused across its runs; each
  // forked worker has its own copy of this one, untouched in the parent
  RunSimulator runner(layout);
  if (n_workers <= 1) {
    for (std::int64_t i = start; i < opt.run_end && !stop_requested(opt.stop); ++i)
      if (!accept(i, runner.run(*scenario, opt.seed, i).line)) break;
  } else {
    run_worker_processes(n_workers, start, opt.run_end, [&](std::int64_t i) {
      return runner.run(*scenario, opt.seed, i).line;
    }, accept, opt.stop);
  }
  std::fclose(f);
  if (prog.cancelled) {
    std::error_code ec;
    fs::remove(dir / "mc_summary.json", ec);
    return prog;
  }
  // rows after a gap (a worker stopped before an earlier run) are dropped: resume reruns them
  prog.interrupted = next_write != opt.run_end && stop_requested(opt.stop);
  if (next_write != opt.run_end && !prog.interrupted)
    throw std::runtime_error("runs " + std::to_string(next_write) + ".." +
                             std::to_string(opt.run_end - 1) + " were not completed");

  const RunsTable t = read_runs_csv_columns(runs_path.string(), summary_column);
  write_file_atomically((dir / "mc_summary.json").string(),
                        campaign_summary_json(t, info, dir.string(), &scenario->requirements));
  return prog;
}

std::string campaign_summary_json(const RunsTable& t, const CampaignInfo& info,
                                  const std::string& dir, const RequirementsSpec* req) {
  auto col = [&](const std::string& name) -> long {
    for (size_t i = 0; i < t.header.size(); ++i)
      if (t.header[i] == name) return static_cast<long>(i);
    return -1;
  };
  const std::int64_t n = static_cast<std::int64_t>(t.rows.size());
  const std::int64_t failed = count_status(t, "numerical_failure");
  const std::int64_t evaluated = n - failed;
  ojson j;
  j["scenario"] = info.scenario_path;
  j["scenario_digest"] = info.scenario_digest;
  j["seed"] = info.seed;
  // partial: an interrupted campaign (mast mc --resume completes it)
  j["status"] = n == info.run_end - info.run_begin ? "complete" : "partial";
  j["runs_planned"] = info.run_end - info.run_begin;
  std::int64_t first = 0, last = -1, rej_inertia = 0, rej_other = 0;
  if (n > 0) {
    first = std::stoll(t.rows.front()[0]);
    last = std::stoll(t.rows.back()[0]);
  }
  const long ci = col("inertia_rejections"), co = col("other_rejections");
  for (const auto& r : t.rows) {
    if (ci >= 0) rej_inertia += std::stoll(r[static_cast<size_t>(ci)]);
    if (co >= 0) rej_other += std::stoll(r[static_cast<size_t>(co)]);
  }
  j["runs"] = {{"done", n},
               {"ok", count_status(t, "ok")},
               {"stopped_by_collision", count_status(t, "collision")},
               {"failed", failed},
               {"first_run", first},
               {"last_run", last}};
  j["draw_rejections"] = {{"inertia", rej_inertia}, {"other", rej_other}};

  // collision probability per kind, over the runs that did not fail
  ojson prob;
  const std::vector<std::pair<std::string, std::vector<std::string>>> kinds = {
      {"geometry", {"any_geometry"}},
      {"constant_spheres", {"any_constant_spheres"}},
      {"growing_spheres", {"any_growing_spheres"}},
      {"any_collision", {"any_geometry", "any_constant_spheres", "any_growing_spheres"}}};
  for (const auto& [kind, cols] : kinds) {
    std::int64_t k = 0;
    for (const auto& r : t.rows) {
      if (r[2] == "numerical_failure") continue;
      bool hit = false;
      for (const std::string& c : cols) {
        const long i = col(c);
        hit = hit || (i >= 0 && r[static_cast<size_t>(i)] == "1");
      }
      k += hit;
    }
    const Interval iv = clopper_pearson(k, evaluated, kConfidence);
    prob[kind] = {{"runs", k},
                  {"of", evaluated},
                  {"p", evaluated > 0 ? double(k) / double(evaluated) : 0.0},
                  {"ci95_lo", iv.lo},
                  {"ci95_hi", iv.hi}};
  }
  j["collision_probability"] = prob;
  // a close fly-by is a close approach, not a collision
  j["close_approaches"] = close_approaches_json(t, evaluated);
  j["claim"] = {{"p_max", kClaimP},
                {"confidence", kConfidence},
                {"runs_needed_with_zero_collisions", runs_needed_zero_events(kClaimP, kConfidence)},
                {"met", evaluated >= runs_needed_zero_events(kClaimP, kConfidence) &&
                            prob["any_collision"]["runs"].get<std::int64_t>() == 0}};

  // clearance per pair, and the worst runs
  const std::string min_suffix = ".min_surface_m";
  std::vector<double> run_min(t.rows.size(), std::numeric_limits<double>::infinity());
  std::vector<std::string> run_min_pair(t.rows.size());
  ojson pairs = ojson::array();
  for (size_t c = 0; c < t.header.size(); ++c) {
    if (!ends_with(t.header[c], min_suffix)) continue;
    const std::string pair = t.header[c].substr(0, t.header[c].size() - min_suffix.size());
    std::vector<double> v;
    double worst = std::numeric_limits<double>::infinity();
    std::string worst_run;
    for (size_t r = 0; r < t.rows.size(); ++r) {
      const double x = parse_double(t.rows[r][c]);
      if (!std::isfinite(x)) continue;
      v.push_back(x);
      if (x < worst) {
        worst = x;
        worst_run = t.rows[r][0];
      }
      if (x < run_min[r]) {
        run_min[r] = x;
        run_min_pair[r] = pair;
      }
    }
    if (v.empty()) continue;
    ojson p;
    p["pair"] = pair;
    p["min_surface_m"] = stats_json(sample_stats(v), true);
    p["run_of_min"] = std::stoll(worst_run);
    pairs.push_back(p);
  }
  j["clearance"] = pairs;

  ojson seps = ojson::array();
  const std::string vel_suffix = ".sep_vel_mps";
  for (size_t c = 0; c < t.header.size(); ++c) {
    if (!ends_with(t.header[c], vel_suffix)) continue;
    const std::string body = t.header[c].substr(0, t.header[c].size() - vel_suffix.size());
    const long ct = col(body + ".tip_off_dps");
    std::vector<double> v, w;
    for (const auto& r : t.rows) {
      const double x = parse_double(r[c]);
      if (std::isfinite(x)) v.push_back(x);
      if (ct >= 0) {
        const double y = parse_double(r[static_cast<size_t>(ct)]);
        if (std::isfinite(y)) w.push_back(y);
      }
    }
    seps.push_back({{"payload", body},
                    {"sep_vel_mps", stats_json(sample_stats(v), false)},
                    {"tip_off_dps", stats_json(sample_stats(w), false)}});
  }
  j["separations"] = seps;

  std::vector<size_t> order;
  for (size_t r = 0; r < t.rows.size(); ++r)
    if (std::isfinite(run_min[r])) order.push_back(r);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return run_min[a] < run_min[b]; });
  ojson worst = ojson::array();
  for (size_t i = 0; i < order.size() && i < kWorstRuns; ++i) {
    const auto& r = t.rows[order[i]];
    worst.push_back({{"run", std::stoll(r[0])},
                     {"min_surface_m", run_min[order[i]]},
                     {"pair", run_min_pair[order[i]]},
                     {"status", r[2]},
                     {"replay", "mast replay " + dir + " --run " + r[0]}});
  }
  j["worst_runs"] = worst;
  // the requirements over the runs (mc/requirement_stats.hpp)
  // and which dispersions drive them (mc/sensitivity.hpp)
  if (req) j["requirements"] = requirements_summary(t, *req, dir);
  if (req) j["sensitivity"] = sensitivity_summary(t);
  return j.dump(2) + "\n";
}

std::int64_t merge_campaigns(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw std::runtime_error("merge: no campaign directories");
  CampaignInfo merged;
  std::string header;
  std::map<std::int64_t, std::string> lines;
  std::map<std::int64_t, std::string> from;
  for (size_t d = 0; d < dirs.size(); ++d) {
    const CampaignInfo c = read_campaign_info(dirs[d]);
    const RunsTable t = read_runs_csv((fs::path(dirs[d]) / "runs.csv").string());
    const std::string h = join(t.header);
    if (d == 0) {
      merged = c;
      header = h;
    } else {
      if (c.seed != merged.seed)
        throw std::runtime_error("merge: " + dirs[d] + " has seed " + std::to_string(c.seed) +
                                 ", " + dirs[0] + " has " + std::to_string(merged.seed));
      if (c.scenario_digest != merged.scenario_digest || h != header)
        throw std::runtime_error("merge: " + dirs[d] + " is a campaign of a different scenario than " +
                                 dirs[0]);
      merged.run_begin = std::min(merged.run_begin, c.run_begin);
      merged.run_end = std::max(merged.run_end, c.run_end);
    }
    for (size_t r = 0; r < t.rows.size(); ++r) {
      const std::int64_t run = std::stoll(t.rows[r][0]);
      auto [it, inserted] = lines.emplace(run, t.lines[r]);
      if (!inserted)
        throw std::runtime_error("merge: run " + std::to_string(run) + " is in both " + from[run] +
                                 " and " + dirs[d] + " (shards must have disjoint run ranges)");
      from[run] = dirs[d];
    }
  }
  fs::create_directories(out_dir);
  std::string text = header + "\n";
  for (const auto& [run, line] : lines) text += line;
  const fs::path dir(out_dir);
  write_file_atomically((dir / "campaign.json").string(), campaign_json(merged));
  write_file_atomically((dir / "runs.csv").string(), text);
  const RunsTable t = read_runs_csv_columns((dir / "runs.csv").string(), summary_column);
  // the requirements come from the scenario, when it is there unchanged
  const LoadResult sc = load_scenario_file(merged.scenario_path);
  const bool same = sc.ok() && text_digest(sc.text) == merged.scenario_digest;
  write_file_atomically((dir / "mc_summary.json").string(),
                        campaign_summary_json(t, merged, out_dir,
                                              same ? &sc.scenario->requirements : nullptr));
  return static_cast<std::int64_t>(lines.size());
}

}  // namespace mast
