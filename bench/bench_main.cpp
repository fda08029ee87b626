// mast_bench: the benchmark harness of issue 10 (docs/performance.md). Prints a table and writes
// bench/results.json. Run with `make bench` (everything, ~15 min on 2 free cores) or
// `make bench-quick` (no brute-force baseline, shorter campaigns).
//
//   mast_bench [--quick] [--no-baseline] [--only campaigns] [--out FILE]
//   mast_bench --worst-only [--worst-runs N] [--worst-metric M] [--out FILE]   the worst-case
//                            comparison alone (one metric with --worst-metric), merged into
//                            FILE's worst_case_vs_mc
//
// Every case runs in a forked child process of its own, so that its peak RSS (getrusage:
// RUSAGE_SELF for the process that runs it, RUSAGE_CHILDREN for its campaign workers) is its
// own. Cases:
//   vega_ssms                the reference scenario, one run on one core (best of 3)
//   vega_ssms_0-1400         the first 1400 s, normal and --brute-force: the baseline ratio,
//                            every pair's minimum distance and collision verdict compared
//   collision checking       vega_ssms with the broad phase on / off against no geometry
//   campaign vega_ssms_mc    the reference scenario with dispersions: 1 and 2 workers (the
//                            ratio), 100 and 1000 runs with 2 workers (throughput, peak RSS)
//   campaign single_separation[_no_window]  scenarios/single_separation.json: 1 and 2 workers,
//                            100 and 1000 runs (peak RSS); _no_window sets its
//                            pre_separation_window_s to 0 (no joint-load window)
//   free_bodies_21, coast_attached_N, separation_window_N  step costs of the building blocks
//   worst_case_vs_mc_*       vega_ssms: mast worst's search against a campaign of as many
//                            runs (500 each, 2 workers; not in --quick): the worst tip-off and
//                            clearance found, wall and CPU time (worst_case_bench.cpp)
//   campaigns (bench_mpi.cpp)  MPI ranks 1 vs 2, MPI's CPU per run, memory up to 100,000 runs;
//                            --only campaigns runs these alone
//   rideshare (rideshare_bench.cpp)  scenarios/rideshare_150.json and its first 50 payloads:
//                            CPU medians of 6000 s runs, their ratio, the pairs' calendar
//                            against every pair at every update; --only rideshare alone
//   distance (distance_bench.cpp)  shape_distance's CPU per call on pairs apart, near
//                            contact, touching and overlapping; --only distance alone
//   density (density_bench.cpp)  NRLMSISE-00's CPU per density_kgpm3 call; --only density

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mc/campaign.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"
#include "density_bench.hpp"
#include "distance_bench.hpp"
#include "rideshare_bench.hpp"
#include "worst_case_bench.hpp"

nlohmann::ordered_json mast_bench_campaign_cases(bool quick);

namespace {

using namespace mast;
using ojson = nlohmann::ordered_json;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// --- running a case in a child process -------------------------------------------------------

// Runs f in a forked child; f returns a JSON object, to which the child adds its peak RSS
// (peak_rss_kb: the child itself; workers_peak_rss_kb: the largest of its worker processes).
ojson in_child(const std::function<ojson()>& f) {
  std::fflush(nullptr);
  int p[2];
  if (pipe(p) != 0) return {{"error", "pipe"}};
  const pid_t pid = fork();
  if (pid == 0) {
    close(p[0]);
    ojson j;
    try {
      j = f();
    } catch (const std::exception& e) {
      j["error"] = e.what();
    }
    rusage self{}, children{};
    getrusage(RUSAGE_SELF, &self);
    getrusage(RUSAGE_CHILDREN, &children);
    j["peak_rss_kb"] = self.ru_maxrss;
    if (children.ru_maxrss > 0) j["workers_peak_rss_kb"] = children.ru_maxrss;
    // CPU time of the case and its workers (user + system): a figure that other load on the
    // machine inflates much less than the wall time
    auto secs = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    const double cpu = secs(self.ru_utime) + secs(self.ru_stime) + secs(children.ru_utime) +
                       secs(children.ru_stime);
    j["cpu_s"] = cpu;
    if (j.contains("runs") && j["runs"].get<double>() > 1.0)
      j["runs_per_cpu_s"] = j["runs"].get<double>() / cpu;
    const std::string s = j.dump();
    size_t off = 0;
    while (off < s.size()) {
      const ssize_t k = write(p[1], s.data() + off, s.size() - off);
      if (k <= 0) break;
      off += static_cast<size_t>(k);
    }
    close(p[1]);
    std::fflush(nullptr);
    _exit(0);
  }
  close(p[1]);
  std::string s;
  char buf[4096];
  ssize_t k;
  while ((k = read(p[0], buf, sizeof buf)) > 0) s.append(buf, static_cast<size_t>(k));
  close(p[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (s.empty()) return {{"error", "the case's process died"}};
  ojson j = ojson::parse(s);
  double l[1] = {0};
  if (getloadavg(l, 1) > 0) j["load_average_1min_after"] = l[0];  // other work on the machine
  return j;
}

// --- scenarios --------------------------------------------------------------------------------

std::shared_ptr<const Scenario> load_or_die(const std::string& text, const std::string& what) {
  const LoadResult r = load_scenario_text(text, MAST_SOURCE_DIR "/scenarios");
  if (!r.ok()) {
    std::fprintf(stderr, "mast_bench: cannot load %s\n", what.c_str());
    for (const Diagnostic& d : r.errors) std::fprintf(stderr, "  %s\n", format_diagnostic(d).c_str());
    std::exit(2);
  }
  return r.scenario;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::shared_ptr<const Scenario> vega() {
  return load_or_die(read_file(MAST_SOURCE_DIR "/scenarios/vega_ssms.json"), "vega_ssms.json");
}

// the reference scenario with its dispersions (paper Table 3's parameters; the sigmas are
// hypothetical, see scenarios/tools/make_vega_ssms.py)
std::shared_ptr<const Scenario> vega_mc() { return vega(); }

std::shared_ptr<const Scenario> single_separation(bool window) {
  ojson j = ojson::parse(read_file(MAST_SOURCE_DIR "/scenarios/single_separation.json"));
  if (!window) j["simulation"]["step"]["pre_separation_window_s"] = 0.0;
  return load_or_die(j.dump(), "single_separation.json");
}

// --- single runs ------------------------------------------------------------------------------

struct RunFigures {
  double wall_s = 1e300;
  std::int64_t steps = 0, ode_steps = 0;
  long long gjk = 0;
};

RunFigures best_run(const std::shared_ptr<const Scenario>& sc, int reps, SimulationOptions o = {}) {
  RunFigures f;
  o.record_joint_loads = false;
  for (int rep = 0; rep < reps; ++rep) {
    Simulation sim(sc, o);
    const double t0 = now_s();
    sim.run_to_end();
    f.wall_s = std::min(f.wall_s, now_s() - t0);
    f.steps = sim.steps_taken();
    f.ode_steps = sim.ode_steps_taken();
    f.gjk = sim.clearance().narrow_checks();
  }
  return f;
}

ojson run_case(const std::string& name, const std::shared_ptr<const Scenario>& sc, int reps) {
  const RunFigures f = best_run(sc, reps);
  return {{"case", name},
          {"scenario", sc->name},
          {"bodies", sc->payloads.size() + 1},
          {"runs", 1},
          {"workers", 1},
          {"wall_s", f.wall_s},
          {"runs_per_s", 1.0 / f.wall_s},
          {"steps", f.steps},
          {"ode_steps", f.ode_steps},
          {"us_per_step", f.wall_s / static_cast<double>(f.steps) * 1e6},
          {"real_time_factor", sc->sim.t_end_s / f.wall_s}};
}

// --- the brute-force baseline -----------------------------------------------------------------

ojson baseline_case() {
  auto sc = std::make_shared<Scenario>(*vega());
  sc->sim.t_end_s = 1400.0;
  SimulationOptions normal_o, brute_o;
  normal_o.record_joint_loads = brute_o.record_joint_loads = false;
  brute_o.brute_force = true;
  // normal: best of 3; brute force: once (minutes)
  double normal_wall = 1e300;
  std::unique_ptr<Simulation> normal;
  for (int rep = 0; rep < 3; ++rep) {
    normal = std::make_unique<Simulation>(sc, normal_o);
    const double t0 = now_s();
    normal->run_to_end();
    normal_wall = std::min(normal_wall, now_s() - t0);
  }
  Simulation brute(sc, brute_o);
  const double t0 = now_s();
  brute.run_to_end();
  const double brute_wall = now_s() - t0;

  ojson pairs = ojson::array();
  double worst_abs = 0.0, worst_rel = 0.0;
  std::string worst_pair;
  int compared = 0, verdicts_equal = 0, within = 0;
  const auto& np = normal->clearance().pairs();
  const auto& bp = brute.clearance().pairs();
  for (size_t i = 0; i < np.size() && i < bp.size(); ++i) {
    if (!np[i].active && !bp[i].active) continue;
    ++compared;
    const std::string name = normal->body_name(np[i].a) + "/" + normal->body_name(np[i].b);
    const double d = std::abs(np[i].min_surface_m - bp[i].min_surface_m);
    const double rel = d / std::max(std::abs(bp[i].min_surface_m), 1e-12);
    const bool same_verdict = np[i].flags == bp[i].flags && np[i].active == bp[i].active;
    const bool ok = d <= 1e-3 || rel <= 1e-3;
    verdicts_equal += same_verdict;
    within += ok;
    if (d > worst_abs) worst_abs = d, worst_pair = name;
    worst_rel = std::max(worst_rel, rel);
    pairs.push_back({{"pair", name},
                     {"min_surface_m", np[i].min_surface_m},
                     {"t_min_s", np[i].t_min_surface_s},
                     {"brute_min_surface_m", bp[i].min_surface_m},
                     {"brute_t_min_s", bp[i].t_min_surface_s},
                     {"delta_m", d},
                     {"flags", np[i].flags},
                     {"brute_flags", bp[i].flags}});
  }
  double worst_dv = 0.0;
  for (size_t i = 0; i < normal->separations().size() && i < brute.separations().size(); ++i)
    worst_dv = std::max(worst_dv, (normal->separations()[i].rel_vel_eci_mps -
                                   brute.separations()[i].rel_vel_eci_mps).norm());
  return {{"case", "vega_ssms_0-1400_baseline"},
          {"scenario", sc->name},
          {"t_end_s", sc->sim.t_end_s},
          {"normal", {{"wall_s", normal_wall},
                      {"steps", normal->steps_taken()},
                      {"us_per_step", normal_wall / static_cast<double>(normal->steps_taken()) * 1e6},
                      {"real_time_factor", sc->sim.t_end_s / normal_wall},
                      {"gjk_calls", normal->clearance().narrow_checks()}}},
          {"brute_force", {{"wall_s", brute_wall},
                           {"steps", brute.steps_taken()},
                           {"us_per_step", brute_wall / static_cast<double>(brute.steps_taken()) * 1e6},
                           {"real_time_factor", sc->sim.t_end_s / brute_wall},
                           {"gjk_calls", brute.clearance().narrow_checks()}}},
          {"ratio", brute_wall / normal_wall},
          {"pairs_compared", compared},
          {"pairs_within_1mm_or_0.1pct", within},
          {"verdicts_equal", verdicts_equal},
          {"max_delta_m", worst_abs},
          {"max_delta_pair", worst_pair},
          {"max_delta_rel", worst_rel},
          {"max_separation_velocity_delta_mps", worst_dv},
          {"separations", normal->separations().size()},
          {"pairs", pairs}};
}

// --- collision checking -----------------------------------------------------------------------

ojson collision_case() {
  const auto sc = vega();
  const RunFigures on = best_run(sc, 3);
  auto no_geometry = std::make_shared<Scenario>(*sc);
  no_geometry->upper_stage.shapes.clear();
  for (auto& m : no_geometry->upper_stage.modules) m.shapes.clear();
  for (auto& d : no_geometry->dispensers) d.shapes.clear();
  for (auto& p : no_geometry->payloads) p.shapes.clear();
  auto all_pairs = std::make_shared<Scenario>(*sc);
  all_pairs->collision.near_distance_m = 1e12;  // GJK on every monitored pair at every step
  const RunFigures none = best_run(no_geometry, 3);
  const RunFigures off = best_run(all_pairs, 3);
  auto per_step = [&](const RunFigures& f) {
    return (f.wall_s - none.wall_s) / static_cast<double>(f.steps) * 1e6;
  };
  return {{"case", "vega_ssms_collision_checking"},
          {"broad_phase_on", {{"us_per_step", per_step(on)}, {"gjk_calls", on.gjk}, {"steps", on.steps}}},
          {"broad_phase_off", {{"us_per_step", per_step(off)}, {"gjk_calls", off.gjk}, {"steps", off.steps}}}};
}

// --- campaigns --------------------------------------------------------------------------------

ojson campaign_case(const std::string& name, const std::shared_ptr<const Scenario>& sc, int runs,
                    int workers) {
  // steps of one nominal run, for the per-step figure
  Simulation nominal(sc);
  nominal.set_record_joint_loads(false);
  nominal.run_to_end();
  const double steps = static_cast<double>(nominal.steps_taken());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("mast_bench_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  CampaignOptions o;
  o.scenario_path = "(bench)";
  o.seed = 7;
  o.run_begin = 0;
  o.run_end = runs;
  o.threads = workers;
  o.out_dir = dir.string();
  const double t0 = now_s();
  const CampaignProgress p = run_campaign(sc, o);
  const double wall = now_s() - t0;
  std::filesystem::remove_all(dir);
  return {{"case", name},
          {"scenario", sc->name},
          {"bodies", sc->payloads.size() + 1},
          {"runs", runs},
          {"workers", workers},
          {"wall_s", wall},
          {"runs_per_s", runs / wall},
          {"steps", steps},
          {"us_per_step", wall * workers / (runs * steps) * 1e6},
          {"real_time_factor", runs * sc->sim.t_end_s / wall},
          {"collisions", p.collisions},
          {"failures", p.failures}};
}

// --- the building blocks (step costs) ---------------------------------------------------------

std::shared_ptr<Scenario> free_bodies_scenario(int n_payloads, double t_end_s) {
  auto sc = std::make_shared<Scenario>();
  sc->name = "bench_free_bodies";
  sc->sim.t_end_s = t_end_s;
  sc->sim.output_dt_s = t_end_s;
  OrbitalElements el;
  el.semi_major_axis_m = sc->sim.gravity.earth.radius_m + 800e3;
  el.inclination_rad = 98.696 * kDegToRad;
  sc->upper_stage.name = "upper_stage";
  sc->upper_stage.mass.mass_kg = 1500.0;
  sc->upper_stage.mass.inertia_cog_kgm2 = inertia_from_moi_poi({900, 1000, 1100}, {10, -5, 3});
  sc->upper_stage.initial_eci = elements_to_state(el, sc->sim.gravity.earth.mu_m3ps2);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  for (int i = 0; i < n_payloads; ++i) {
    PayloadSpec p;
    p.name = "payload_" + std::to_string(i);
    p.mass.mass_kg = 10.0 + i;
    p.mass.inertia_cog_kgm2 = inertia_from_moi_poi({1.0, 1.2, 1.4}, {0.01, 0.0, 0.02});
    FreeInitialSpec f;
    f.pos_lvlh_m = Vec3(0.5 * i, 0.1 * i, -0.2 * i);
    f.vel_lvlh_mps = Vec3(0.3 + 0.05 * i, 0.02 * i, -0.01 * i);
    f.rate_body_radps = Vec3(0.5, -0.3, 0.2 + 0.01 * i) * kDegToRad;
    p.free_initial = f;
    sc->payloads.push_back(p);
  }
  return sc;
}

// an upper stage spinning at the Table 4 rate carrying n payloads on a ring, each with one
// cosine spring; payload 0 separates at t_sep
std::shared_ptr<Scenario> attached_scenario(int n, double t_end_s, double t_sep_s) {
  auto sc = free_bodies_scenario(0, t_end_s);
  sc->name = "bench_attached";
  for (int i = 0; i < n; ++i) {
    PayloadSpec p;
    p.name = "payload_" + std::to_string(i);
    p.mass.mass_kg = 20.0;
    p.mass.cog_body_m = Vec3(0, 0, 0.2);
    p.mass.inertia_cog_kgm2 = inertia_from_moi_poi({0.5, 0.6, 0.4}, {0, 0, 0});
    const double a = 2.0 * kPi * i / n;
    AttachmentSpec at;
    at.point_us_m = Vec3(1.2 * std::cos(a), 1.2 * std::sin(a), 1.5);
    p.attachment = at;
    p.separation.t_sep_s = i == 0 ? t_sep_s : t_end_s - 1.0;
    ActuatorSpec s;
    s.pos_us_m = at.point_us_m;
    s.f_max_n = 400.0;
    s.k_npm = 2.0e4;
    s.release_mass_kg = 20.0;
    s.t_impulse_s = 0.5 * kPi * std::sqrt(20.0 / 2.0e4);
    p.separation.actuators = {s};
    sc->payloads.push_back(p);
  }
  return sc;
}

ojson block_case(const std::string& name, int bodies, double wall, std::int64_t steps,
                 double simulated_s) {
  return {{"case", name},
          {"bodies", bodies},
          {"runs", 1},
          {"workers", 1},
          {"wall_s", wall},
          {"steps", steps},
          {"us_per_step", wall / static_cast<double>(steps) * 1e6},
          {"real_time_factor", simulated_s / wall}};
}

ojson building_blocks() {
  ojson out = ojson::array();
  {
    auto sc = free_bodies_scenario(20, 6000.0);
    Simulation sim(sc);
    sim.run_to_end();  // warm-up
    double best = 1e300;
    for (int rep = 0; rep < 5; ++rep) {
      sim.reset();
      const double t0 = now_s();
      sim.run_to_end();
      best = std::min(best, now_s() - t0);
    }
    out.push_back(block_case("free_bodies_21", sim.body_count(), best, sim.steps_taken(), 6000.0));
  }
  for (int n : {1, 5, 20}) {
    {
      // coast with n payloads in the composite: 1000 s, no separation in it
      Simulation sim(attached_scenario(n, 2000.0, 1500.0));
      double best = 1e300;
      for (int rep = 0; rep < 5; ++rep) {
        sim.reset();
        const double t0 = now_s();
        sim.advance_to(1000.0);
        best = std::min(best, now_s() - t0);
      }
      out.push_back(block_case("coast_attached_" + std::to_string(n), sim.body_count(), best,
                               sim.steps_taken(), 1000.0));
    }
    {
      // one separation window (pre-separation window + actuation) with n - 1 others attached
      Simulation sim(attached_scenario(n, 20.0, 10.0));
      double best = 1e300;
      std::int64_t ode_steps = 0;
      for (int rep = 0; rep < 5; ++rep) {
        sim.reset();
        sim.advance_to(8.0);
        const std::int64_t s0 = sim.ode_steps_taken();
        const double t0 = now_s();
        sim.advance_to(12.0);
        best = std::min(best, now_s() - t0);
        ode_steps = sim.ode_steps_taken() - s0;
      }
      out.push_back(block_case("separation_window_" + std::to_string(n), sim.body_count(), best,
                               ode_steps, 4.0));
    }
  }
  return out;
}

// --- output -----------------------------------------------------------------------------------

void print_row(const ojson& c) {
  if (c.contains("error")) {
    std::printf("%-34s ERROR %s\n", c.value("case", "?").c_str(), c["error"].get<std::string>().c_str());
    return;
  }
  auto num = [&](const char* k) { return c.contains(k) ? c[k].get<double>() : NAN; };
  std::printf("%-34s %6.0f %6.0f %5.0f %10.3f %10.1f %9.1f %11.0f %9.2f %11.0f %7.1f %7.1f\n",
              c["case"].get<std::string>().c_str(), num("bodies"), num("runs"), num("workers"),
              num("wall_s"), num("runs_per_s"), num("runs_per_cpu_s"), num("steps"), num("us_per_step"),
              num("real_time_factor"), num("peak_rss_kb") / 1024.0,
              num("workers_peak_rss_kb") / 1024.0);
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

double load_average() {
  double l[3] = {0, 0, 0};
  return getloadavg(l, 3) > 0 ? l[0] : NAN;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, baseline = true, worst_only = false, only_campaigns = false,
       only_rideshare = false, only_distance = false, only_density = false;
  int worst_runs = 500;
  std::vector<std::string> worst_metrics = {"max_tip_off_rate_dps", "min_clearance_m"};
  std::string out = MAST_SOURCE_DIR "/bench/results.json";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
      baseline = false;
    } else if (a == "--no-baseline") {
      baseline = false;
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--worst-only") {
      worst_only = true;
    } else if (a == "--worst-runs" && i + 1 < argc) {
      worst_runs = std::max(2, std::atoi(argv[++i]));
    } else if (a == "--worst-metric" && i + 1 < argc) {
      worst_metrics = {argv[++i]};
    } else if (a == "--only" && i + 1 < argc && std::string(argv[i + 1]) == "campaigns") {
      ++i;
      only_campaigns = true;
    } else if (a == "--only" && i + 1 < argc && std::string(argv[i + 1]) == "rideshare") {
      ++i;
      only_rideshare = true;
    } else if (a == "--only" && i + 1 < argc && std::string(argv[i + 1]) == "distance") {
      ++i;
      only_distance = true;
    } else if (a == "--only" && i + 1 < argc && std::string(argv[i + 1]) == "density") {
      ++i;
      only_density = true;
    } else {
      std::fprintf(stderr, "usage: mast_bench [--quick] [--no-baseline] [--out FILE] | --worst-only [--worst-runs N] [--worst-metric M] [--out FILE] | --only campaigns|rideshare|distance|density [--quick] [--out FILE]\n");
      return 64;
    }
  }
  ojson results;
  results["generated_utc"] = utc_now();
  results["host"] = {{"cores", sysconf(_SC_NPROCESSORS_ONLN)}, {"load_average_1min_at_start", load_average()}};
  results["quick"] = quick;
  if (only_campaigns) {
    if (out == MAST_SOURCE_DIR "/bench/results.json") out = "bench_campaigns.json";
    results["campaigns"] = mast_bench_campaign_cases(quick);
    results["host"]["load_average_1min_at_end"] = load_average();
    std::ofstream(out) << results.dump(2) << "\n";
    std::printf("\nresults in %s\n", out.c_str());
    return 0;
  }
  if (only_distance) {
    if (out == MAST_SOURCE_DIR "/bench/results.json") out = "bench_distance.json";
    std::printf("shape_distance: CPU per call, one core\n");
    results["distance"] = mast::bench::distance_cases(quick ? 3 : 5);
    results["host"]["load_average_1min_at_end"] = load_average();
    std::ofstream(out) << results.dump(2) << "\n";
    std::printf("\nresults in %s\n", out.c_str());
    return 0;
  }
  if (only_density) {
    if (out == MAST_SOURCE_DIR "/bench/results.json") out = "bench_density.json";
    std::printf("density_kgpm3: CPU per call, one core\n");
    results["density"] = mast::bench::density_cases(quick ? 3 : 5);
    results["host"]["load_average_1min_at_end"] = load_average();
    std::ofstream(out) << results.dump(2) << "\n";
    std::printf("\nresults in %s\n", out.c_str());
    return 0;
  }
  auto rideshare = [&] {
    std::printf("\nrideshare (issue 16): CPU per 6000 s run, one core\n");
    std::fflush(stdout);
    return in_child([&] { return mast::bench::rideshare_cases(quick ? 3 : 5); });
  };
  if (only_rideshare) {
    if (out == MAST_SOURCE_DIR "/bench/results.json") out = "bench_rideshare.json";
    results["rideshare"] = rideshare();
    results["host"]["load_average_1min_at_end"] = load_average();
    std::ofstream(out) << results.dump(2) << "\n";
    std::printf("\nresults in %s\n", out.c_str());
    return 0;
  }
  ojson cases = ojson::array();
  std::printf("%-34s %6s %6s %5s %10s %10s %9s %11s %9s %11s %7s %7s\n", "case", "bodies", "runs",
              "wrk", "wall_s", "runs/s", "runs/cpu", "steps", "us/step", "rt_factor", "rss_MB",
              "wrk_MB");
  auto add = [&](ojson c) {
    print_row(c);
    std::fflush(stdout);
    cases.push_back(std::move(c));
  };
  // the worst-case search against a campaign of as many runs (issue 17), tip-off and clearance
  auto worst_cases = [&] {
    ojson all = ojson::array();
    for (const std::string& metric : worst_metrics) {
      const ojson w = in_child([&] {
        return mast::bench::worst_case_vs_campaign(MAST_SOURCE_DIR "/scenarios/vega_ssms.json", metric,
                                                   worst_runs, 2, 7);
      });
      std::printf("%s: campaign of %d runs worst %.6g (run %s, %.0f s CPU), search worst %.6g "
                  "(evaluation %lld, %.0f s CPU): the search finds %s\n",
                  w.value("case", "?").c_str(), worst_runs, w.value("mc_worst_value", NAN),
                  w.value("mc_worst_run", "?").c_str(), w.value("mc_cpu_s", NAN),
                  w.value("search_worst_value", NAN), w.value("search_found_at", -1LL),
                  w.value("search_cpu_s", NAN), w.value("search_finds_worse", false) ? "worse" : "NOT worse");
      std::fflush(stdout);
      all.push_back(w);
    }
    return all;
  };
  if (worst_only) {
    // into the results file's worst_case_vs_mc (a case of the same name replaced), the rest of
    // the file (the last make bench) kept
    ojson file;
    if (std::ifstream in(out); in) file = ojson::parse(in, nullptr, false);
    if (!file.is_object()) file = ojson::object();
    ojson& list = file["worst_case_vs_mc"];
    if (!list.is_array()) list = ojson::array();
    for (ojson w : worst_cases()) {
      w["generated_utc"] = utc_now();
      w["load_average_1min_at_start"] = results["host"]["load_average_1min_at_start"];
      w["load_average_1min_at_end"] = load_average();
      bool replaced = false;
      for (ojson& old : list)
        if (old.value("case", "") == w.value("case", "")) old = w, replaced = true;
      if (!replaced) list.push_back(w);
    }
    std::ofstream f(out);
    f << file.dump(2) << "\n";
    std::printf("\nresults in %s\n", out.c_str());
    return 0;
  }

  add(in_child([] { return run_case("vega_ssms", vega(), 3); }));
  add(in_child([] { return run_case("single_separation", single_separation(true), 5); }));

  const int vega_ratio_runs = quick ? 6 : 20;
  const ojson v1 = in_child([&] { return campaign_case("mc_vega_ssms_1w", vega_mc(), vega_ratio_runs, 1); });
  add(v1);
  const ojson v2 = in_child([&] { return campaign_case("mc_vega_ssms_2w", vega_mc(), vega_ratio_runs, 2); });
  add(v2);
  const int ss_runs = quick ? 1000 : 4000;
  const ojson s1 = in_child([&] { return campaign_case("mc_single_separation_1w", single_separation(true), ss_runs, 1); });
  add(s1);
  const ojson s2 = in_child([&] { return campaign_case("mc_single_separation_2w", single_separation(true), ss_runs, 2); });
  add(s2);
  const ojson n1 = in_child([&] { return campaign_case("mc_single_separation_no_window_1w", single_separation(false), ss_runs, 1); });
  add(n1);
  const ojson n2 = in_child([&] { return campaign_case("mc_single_separation_no_window_2w", single_separation(false), ss_runs, 2); });
  add(n2);
  // memory: peak RSS at 100 and 1000 runs (2 workers)
  ojson memory = ojson::array();
  for (int runs : {100, 1000}) {
    ojson c = in_child([&] {
      return campaign_case("mc_single_separation_2w_" + std::to_string(runs), single_separation(true), runs, 2);
    });
    add(c);
    memory.push_back(c);
  }
  if (!quick)
    for (int runs : {100, 1000}) {
      ojson c = in_child([&] { return campaign_case("mc_vega_ssms_2w_" + std::to_string(runs), vega_mc(), runs, 2); });
      add(c);
      memory.push_back(c);
    }

  const ojson blocks = in_child([] {
    ojson j;
    j["blocks"] = building_blocks();
    return j;
  });
  if (blocks.contains("blocks"))
    for (const ojson& c : blocks["blocks"]) add(c);
  else
    add(blocks);

  const ojson coll = in_child(collision_case);
  std::printf("\ncollision checking on vega_ssms (beyond the same run without geometry): broad phase on "
              "%.2f us/step (%lld GJK calls), off %.2f us/step (%lld GJK calls)\n",
              coll["broad_phase_on"]["us_per_step"].get<double>(),
              coll["broad_phase_on"]["gjk_calls"].get<long long>(),
              coll["broad_phase_off"]["us_per_step"].get<double>(),
              coll["broad_phase_off"]["gjk_calls"].get<long long>());
  results["collision_checking"] = coll;

  auto ratio = [](const ojson& a, const ojson& b) {
    return a.contains("runs_per_s") && b.contains("runs_per_s")
               ? b["runs_per_s"].get<double>() / a["runs_per_s"].get<double>()
               : NAN;
  };
  ojson scaling = {{"vega_ssms_mc", ratio(v1, v2)},
                   {"single_separation", ratio(s1, s2)},
                   {"single_separation_no_window", ratio(n1, n2)}};
  std::printf("\n2-worker / 1-worker throughput: vega_ssms_mc %.2f, single_separation %.2f, "
              "single_separation_no_window %.2f\n",
              scaling["vega_ssms_mc"].get<double>(), scaling["single_separation"].get<double>(),
              scaling["single_separation_no_window"].get<double>());
  results["worker_scaling"] = scaling;
  results["memory"] = memory;

  if (baseline) {
    std::printf("\nbrute-force baseline: vega_ssms 0-1400 s (minutes)...\n");
    std::fflush(stdout);
    const ojson b = in_child(baseline_case);
    if (b.contains("error")) {
      std::printf("  ERROR %s\n", b["error"].get<std::string>().c_str());
    } else {
      std::printf("  normal %.3f s (%lld steps), brute force %.1f s (%lld steps): %.0f times faster\n"
                  "  %d pairs compared: %d within 1 mm or 0.1 %%, %d with the same verdicts; largest "
                  "delta %.3g mm (%s); separation velocities within %.3g m/s\n",
                  b["normal"]["wall_s"].get<double>(), b["normal"]["steps"].get<long long>(),
                  b["brute_force"]["wall_s"].get<double>(), b["brute_force"]["steps"].get<long long>(),
                  b["ratio"].get<double>(), b["pairs_compared"].get<int>(),
                  b["pairs_within_1mm_or_0.1pct"].get<int>(), b["verdicts_equal"].get<int>(),
                  b["max_delta_m"].get<double>() * 1e3, b["max_delta_pair"].get<std::string>().c_str(),
                  b["max_separation_velocity_delta_mps"].get<double>());
    }
    results["baseline"] = b;
  }
  if (!quick) results["worst_case_vs_mc"] = worst_cases();
  results["rideshare"] = rideshare();
  std::printf("\ncampaigns (MPI, memory):\n");
  results["campaigns"] = mast_bench_campaign_cases(quick);
  results["cases"] = cases;
  results["host"]["load_average_1min_at_end"] = load_average();
  std::ofstream f(out);
  f << results.dump(2) << "\n";
  std::printf("\nresults in %s\n", out.c_str());
  return 0;
}
