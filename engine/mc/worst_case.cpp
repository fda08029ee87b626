#include "mc/worst_case.hpp"

#include <nlopt.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/constants.hpp"
#include "mc/dispersion.hpp"
#include "scenario/load_scenario.hpp"

namespace mast {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::optional<MetricSpec> parse_metric(const std::string& s) {
  MetricSpec m;
  const size_t colon = s.find(':');
  const std::string name = s.substr(0, colon);
  if (colon != std::string::npos) m.target = s.substr(colon + 1);
  if (colon != std::string::npos && m.target.empty()) return std::nullopt;
  if (name == "min_clearance_m" || name == "clearance")
    m.kind = WorstMetric::kClearance;
  else if (name == "min_separation_velocity_mps" || name == "sep_vel")
    m.kind = WorstMetric::kSeparationVelocity;
  else if (name == "max_tip_off_rate_dps" || name == "tip_off")
    m.kind = WorstMetric::kTipOff;
  else
    return std::nullopt;
  return m;
}

const char* metric_requirement(WorstMetric m) {
  switch (m) {
    case WorstMetric::kClearance: return "min_clearance_m";
    case WorstMetric::kSeparationVelocity: return "min_separation_velocity_mps";
    case WorstMetric::kTipOff: return "max_tip_off_rate_dps";
  }
  return "?";
}

double metric_objective(const MetricSpec& m, double value) {
  if (!std::isfinite(value)) return kInfeasibleObjective;
  return m.kind == WorstMetric::kTipOff ? -value : value;
}

double metric_value(const Simulation& sim, const MetricSpec& m, std::vector<std::string>* where) {
  double v = kNaN;
  auto better = [&](double x) {
    // the worse of v and x
    if (std::isnan(v)) return true;
    return m.kind == WorstMetric::kTipOff ? x > v : x < v;
  };
  if (m.kind == WorstMetric::kClearance) {
    for (const PairState& p : sim.clearance().pairs()) {
      if (!p.active || !std::isfinite(p.min_surface_m)) continue;
      if (!m.target.empty() && sim.body_name(p.a) + "/" + sim.body_name(p.b) != m.target) continue;
      if (better(p.min_surface_m)) {
        v = p.min_surface_m;
        if (where) *where = {sim.body_name(p.a), sim.body_name(p.b)};
      }
    }
    return v;
  }
  for (const SeparationResult& s : sim.separations()) {
    if (!m.target.empty() && sim.body_name(s.body) != m.target) continue;
    // as sim/requirements.cpp computes them
    const double x = m.kind == WorstMetric::kTipOff ? s.rate_rel_body_radps.norm() * kRadToDeg
                                                    : s.rel_vel_eci_mps.norm();
    if (better(x)) {
      v = x;
      if (where) *where = {sim.body_name(s.body)};
    }
  }
  return v;
}

double metric_value(const std::vector<std::string>& header, const std::vector<std::string>& row,
                    const MetricSpec& m) {
  const std::string suffix = m.kind == WorstMetric::kClearance            ? ".min_surface_m"
                             : m.kind == WorstMetric::kSeparationVelocity ? ".sep_vel_mps"
                                                                          : ".tip_off_dps";
  double v = kNaN;
  for (size_t c = 0; c < header.size() && c < row.size(); ++c) {
    if (!ends_with(header[c], suffix) || row[c].empty()) continue;
    if (!m.target.empty() && header[c] != m.target + suffix) continue;
    const double x = std::strtod(row[c].c_str(), nullptr);
    if (!std::isfinite(x)) continue;
    if (std::isnan(v) || (m.kind == WorstMetric::kTipOff ? x > v : x < v)) v = x;
  }
  return v;
}

std::string worst_case_description(const SearchSpace& space, const WorstCaseOptions& opt) {
  return "Worst case of " + std::string(metric_requirement(opt.metric.kind)) +
         (opt.metric.target.empty() ? "" : " (" + opt.metric.target + ")") + " found by mast worst (" +
         std::to_string(opt.evaluations) + " evaluations, seed " + std::to_string(opt.seed) + ", " +
         std::to_string(opt.starts) + " starts) over the dispersions of " + space.nominal().name +
         ": the drawn values are set in this file, which has no dispersions.";
}

WorstEvaluation evaluate_point(const SearchSpace& space, const MetricSpec& metric,
                               const std::vector<double>& z, const std::string& base_dir,
                               const std::string& description) {
  WorstEvaluation e;
  e.z = z;
  e.value = kNaN;
  e.objective = kInfeasibleObjective;
  const LoadResult r = load_scenario_text(space.scenario_text(z, description), base_dir);
  if (!r.ok()) {
    e.status = "invalid";
    e.message = r.errors.empty() ? "invalid" : format_diagnostic(r.errors.front());
    return e;
  }
  try {
    SimulationOptions o;
    o.record_joint_loads = false;
    o.record_pair_samples = false;
    Simulation sim(r.scenario, o);
    sim.run_to_end();
    e.value = metric_value(sim, metric, &e.where);
    e.status = std::isfinite(e.value) ? (sim.stopped_by_collision() ? "collision" : "ok") : "not_measured";
  } catch (const std::exception& ex) {
    e.status = "numerical_failure";
    e.message = ex.what();
    return e;
  }
  e.objective = metric_objective(metric, e.value);
  return e;
}

namespace {

// one start's search in this process: phase 0 the global search from z0, phase 1 the polish
struct Job {
  int phase = 0, start = 0;
  std::vector<double> z0;
  /// The axes searched (the others stay at z0); empty: all.
  std::vector<size_t> free_axes;
  std::int64_t max_evals = 0;
  std::uint64_t seed = 0;
};

struct JobContext {
  const SearchSpace* space;
  const WorstCaseOptions* opt;
  const Job* job;
  std::string description;
  std::vector<WorstEvaluation> evals;
};

// the full point of the free axes' values x (the others at z0)
std::vector<double> full_point(const Job& job, const double* x, unsigned n) {
  if (job.free_axes.empty()) return std::vector<double>(x, x + n);
  std::vector<double> z = job.z0;
  for (unsigned i = 0; i < n; ++i) z[job.free_axes[i]] = x[i];
  return z;
}

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free
  auto* c = static_cast<JobContext*>(data);
  if (static_cast<std::int64_t>(c->evals.size()) >= c->job->max_evals) return kInfeasibleObjective;
  WorstEvaluation e = evaluate_point(*c->space, c->opt->metric, full_point(*c->job, x, n),
                                     c->opt->base_dir, c->description);
  e.phase = c->job->phase;
  e.start = c->job->start;
  const double f = e.objective;
  c->evals.push_back(std::move(e));
  return f;
}

bool use_bobyqa(size_t n, std::int64_t evals) { return n <= 20 && evals >= static_cast<std::int64_t>(2 * n + 3); }

std::vector<WorstEvaluation> run_job(const SearchSpace& space, const WorstCaseOptions& opt, const Job& job) {
  const auto& axes = space.axes();
  JobContext ctx{&space, &opt, &job, worst_case_description(space, opt), {}};
  if (job.max_evals <= 0) return {};
  // the searched axes: all, or the free ones
  std::vector<size_t> which = job.free_axes;
  if (which.empty())
    for (size_t i = 0; i < axes.size(); ++i) which.push_back(i);
  const unsigned n = static_cast<unsigned>(which.size());
  std::vector<double> lb(n), ub(n), x(n);
  for (unsigned i = 0; i < n; ++i) {
    lb[i] = axes[which[i]].lower;
    ub[i] = axes[which[i]].bound;
    x[i] = std::clamp(job.z0[which[i]], lb[i], ub[i]);
  }
  nlopt_opt o = nullptr;
  if (job.phase == 0) {
    nlopt_srand(static_cast<unsigned long>(job.seed));
    o = nlopt_create(NLOPT_GN_CRS2_LM, n);
    // the population: at least a simplex, at most half the budget (Kaelo and Ali: 10 (n + 1))
    const std::int64_t pop = std::max<std::int64_t>(n + 1, std::min<std::int64_t>(10 * (n + 1), job.max_evals / 2));
    nlopt_set_population(o, static_cast<unsigned>(pop));
  } else {
    o = nlopt_create(use_bobyqa(n, job.max_evals) ? NLOPT_LN_BOBYQA : NLOPT_LN_SBPLX, n);
    std::vector<double> step(n);
    for (unsigned i = 0; i < n; ++i) step[i] = 0.25 * axes[which[i]].bound;
    nlopt_set_initial_step(o, step.data());
  }
  if (o == nullptr) throw std::runtime_error("NLopt could not create the optimizer");
  nlopt_set_lower_bounds(o, lb.data());
  nlopt_set_upper_bounds(o, ub.data());
  nlopt_set_min_objective(o, nlopt_objective, &ctx);
  nlopt_set_maxeval(o, static_cast<int>(job.max_evals));
  double minf = 0.0;
  nlopt_optimize(o, x.data(), &minf);  // any stop (budget, tolerance) ends the job; evals hold all
  nlopt_destroy(o);
  return std::move(ctx.evals);
}

ojson to_json(const std::vector<WorstEvaluation>& evals) {
  ojson a = ojson::array();
  for (const WorstEvaluation& e : evals)
    a.push_back({{"p", e.phase}, {"s", e.start}, {"z", e.z}, {"w", e.where},
                 {"v", std::isfinite(e.value) ? ojson(e.value) : ojson(nullptr)},
                 {"f", e.objective}, {"st", e.status}, {"m", e.message}});
  return a;
}

std::vector<WorstEvaluation> from_json(const nlohmann::json& a) {
  std::vector<WorstEvaluation> out;
  for (const auto& j : a) {
    WorstEvaluation e;
    e.phase = j["p"];
    e.start = j["s"];
    e.z = j["z"].get<std::vector<double>>();
    e.value = j["v"].is_null() ? kNaN : j["v"].get<double>();
    e.objective = j["f"];
    e.status = j["st"];
    e.message = j["m"];
    e.where = j["w"].get<std::vector<std::string>>();
    out.push_back(std::move(e));
  }
  return out;
}

// runs the jobs on up to `threads` worker processes (1: in this process); results in job order
std::vector<std::vector<WorstEvaluation>> run_jobs(const SearchSpace& space, const WorstCaseOptions& opt,
                                                   const std::vector<Job>& jobs) {
  std::vector<std::vector<WorstEvaluation>> out(jobs.size());
  if (opt.threads <= 1 || jobs.size() <= 1) {
    for (size_t j = 0; j < jobs.size(); ++j) out[j] = run_job(space, opt, jobs[j]);
    return out;
  }
  fs::create_directories(opt.scratch_dir);
  // named by the parent's pid (the children write what the parent reads)
  const std::string parent = std::to_string(getpid());
  auto scratch = [&](size_t j) {
    return (fs::path(opt.scratch_dir) / (".worst_job_" + parent + "_" + std::to_string(j) + ".json")).string();
  };
  std::fflush(nullptr);
  size_t next = 0, running = 0;
  std::string error;
  std::vector<std::pair<pid_t, size_t>> pids;
  while (next < jobs.size() || running > 0) {
    while (running < static_cast<size_t>(opt.threads) && next < jobs.size()) {
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("cannot start a worker process");
      if (pid == 0) {
        int rc = 0;
        try {
          std::ofstream(scratch(next), std::ios::binary) << to_json(run_job(space, opt, jobs[next])).dump();
        } catch (...) {
          rc = 2;
        }
        _exit(rc);
      }
      pids.emplace_back(pid, next++);
      ++running;
    }
    int status = 0;
    const pid_t done = wait(&status);
    if (done < 0) break;
    --running;
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) error = "a worker process failed";
  }
  if (!error.empty()) throw std::runtime_error(error);
  for (size_t j = 0; j < jobs.size(); ++j) {
    std::ifstream in(scratch(j), std::ios::binary);
    if (!in) throw std::runtime_error("a worker left no result");
    out[j] = from_json(nlohmann::json::parse(in));
    in.close();
    fs::remove(scratch(j));
  }
  return out;
}

}  // namespace

WorstCaseResult search_worst_case(const SearchSpace& space, const WorstCaseOptions& opt) {
  const size_t n = space.axes().size();
  if (n == 0) throw std::runtime_error("the scenario's dispersions draw nothing to search (no /dispersions, or every sigma is 0)");
  const int starts = std::max(1, opt.starts);
  WorstCaseResult res;
  res.global_algorithm = "NLopt GN_CRS2_LM (controlled random search with local mutation)";
  // each start's budget: the evaluations split as evenly as possible, the first starts first
  std::vector<std::int64_t> budget(static_cast<size_t>(starts), opt.evaluations / starts);
  for (std::int64_t k = 0; k < opt.evaluations % starts; ++k) ++budget[static_cast<size_t>(k)];
  std::vector<Job> global;
  for (int s = 0; s < starts; ++s) {
    Job j;
    j.phase = 0;
    j.start = s;
    j.z0 = static_cast<size_t>(s) < opt.start_points.size() ? opt.start_points[static_cast<size_t>(s)]
                                                            : std::vector<double>(n, 0.0);
    j.z0.resize(n, 0.0);
    j.max_evals = static_cast<std::int64_t>(std::floor(opt.global_fraction * double(budget[static_cast<size_t>(s)])));
    j.seed = run_seed(opt.seed, s);
    global.push_back(j);
  }
  const auto g = run_jobs(space, opt, global);
  std::int64_t done = 0;
  for (const auto& v : g) done += static_cast<std::int64_t>(v.size());
  if (opt.progress) opt.progress(done, opt.evaluations);
  // the polish from each start's best point, with what is left of its budget
  std::vector<Job> local;
  for (int s = 0; s < starts; ++s) {
    const auto& ev = g[static_cast<size_t>(s)];
    Job j;
    j.phase = 1;
    j.start = s;
    j.z0 = global[static_cast<size_t>(s)].z0;
    double best = std::numeric_limits<double>::infinity();
    const WorstEvaluation* at = nullptr;
    for (const WorstEvaluation& e : ev)
      if (e.objective < best) {
        best = e.objective;
        at = &e;
      }
    // the polish moves the values of the bodies that gave the worst value (a pair's two, or
    // the payload): a few dimensions where a local model works, instead of all of them
    if (at) {
      j.z0 = at->z;
      j.free_axes = space.axes_of(at->where);
    }
    j.max_evals = budget[static_cast<size_t>(s)] - static_cast<std::int64_t>(ev.size());
    local.push_back(j);
  }
  const auto l = run_jobs(space, opt, local);
  const size_t n_local = local.empty() || local[0].free_axes.empty() ? n : local[0].free_axes.size();
  res.local_algorithm = std::string(use_bobyqa(n_local, local.empty() ? 0 : local[0].max_evals)
                                        ? "NLopt LN_BOBYQA (bound-constrained quadratic model)"
                                        : "NLopt LN_SBPLX (subplex)") +
                        " over the values of the bodies that gave the worst value of each start's "
                        "global search";
  for (const auto* phase : {&g, &l})
    for (const auto& v : *phase)
      for (const WorstEvaluation& e : v) {
        res.trace.push_back(e);
        res.trace.back().index = static_cast<std::int64_t>(res.trace.size()) - 1;
      }
  if (res.trace.empty()) throw std::runtime_error("no evaluation was made");
  for (size_t i = 1; i < res.trace.size(); ++i)
    if (res.trace[i].objective < res.trace[res.best].objective) res.best = i;
  if (opt.progress) opt.progress(static_cast<std::int64_t>(res.trace.size()), opt.evaluations);
  res.scenario_text = space.scenario_text(res.trace[res.best].z, worst_case_description(space, opt));
  return res;
}

}  // namespace mast
