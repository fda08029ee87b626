#include "rideshare_bench.hpp"

#include "bench_clock.hpp"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

namespace mast::bench {

namespace {

using ojson = nlohmann::ordered_json;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? NAN : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

// the shipped 150-payload flight, or its first n payloads (released every 20 s from 100 s,
// on the same stage)
std::shared_ptr<const Scenario> rideshare(int n) {
  std::ifstream in(MAST_SOURCE_DIR "/scenarios/rideshare_150.json", std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  ojson j = ojson::parse(s.str());
  auto& p = j["payloads"];
  while (static_cast<int>(p.size()) > n) p.erase(p.size() - 1);
  j["name"] = "rideshare_" + std::to_string(n);
  const LoadResult r = load_scenario_text(j.dump(), MAST_SOURCE_DIR "/scenarios");
  if (!r.ok()) throw std::runtime_error("rideshare_150.json does not load");
  return r.scenario;
}

struct Run {
  double cpu_s = 0.0, wall_s = 0.0;
  std::unique_ptr<Simulation> sim;
};

Run run_once(const std::shared_ptr<const Scenario>& sc, bool all_pairs,
             bool global_clock = false) {
  SimulationOptions o;
  o.record_joint_loads = false;
  o.all_pairs_every_update = all_pairs;
  o.free_bodies_on_global_clock = global_clock;
  Run r;
  r.sim = std::make_unique<Simulation>(sc, o);
  const double c0 = cpu_s();
  timespec w0{}, w1{};
  clock_gettime(CLOCK_MONOTONIC, &w0);
  r.sim->run_to_end();
  clock_gettime(CLOCK_MONOTONIC, &w1);
  r.cpu_s = cpu_s() - c0;
  r.wall_s = static_cast<double>(w1.tv_sec - w0.tv_sec) + 1e-9 * static_cast<double>(w1.tv_nsec - w0.tv_nsec);
  return r;
}

ojson figures(const Simulation& sim) {
  double worst = INFINITY;
  int active = 0, flagged = 0;
  for (const PairState& p : sim.clearance().pairs()) {
    if (!p.active) continue;
    ++active;
    flagged += p.flags != 0;
    worst = std::min(worst, p.min_surface_m);
  }
  return {{"steps", sim.steps_taken()},
          {"ode_steps", sim.ode_steps_taken()},
          {"pairs_monitored", active},
          {"pairs_flagged", flagged},
          {"min_clearance_m", worst},
          {"pair_checks", sim.clearance().pair_checks()},
          {"gjk_calls", sim.clearance().narrow_checks()},
          {"schedule_kicks", sim.clearance().schedule_kicks()},
          {"swept_tests", sim.clearance().swept_tests()}};
}

}  // namespace

ojson rideshare_cases(int reps) {
  const int sizes[2] = {50, 150};
  std::shared_ptr<const Scenario> sc[2] = {rideshare(sizes[0]), rideshare(sizes[1])};
  std::vector<double> cpu[2], wall[2];
  ojson fig[2];
  // alternating, so that a change of the machine's load hits both alike
  for (int rep = 0; rep < reps; ++rep)
    for (int i = 0; i < 2; ++i) {
      const Run r = run_once(sc[i], false);
      cpu[i].push_back(r.cpu_s);
      wall[i].push_back(r.wall_s);
      if (rep == 0) fig[i] = figures(*r.sim);
      std::printf("  rideshare_%d run %d: %.3f s CPU\n", sizes[i], rep + 1, r.cpu_s);
      std::fflush(stdout);
    }
  ojson out = ojson::array();
  for (int i = 0; i < 2; ++i) {
    // every pair at every update: the reference of the calendar (its minima and flags)
    const Run ref = run_once(sc[i], true);
    const Run cal = run_once(sc[i], false);
    const auto& a = cal.sim->clearance().pairs();
    const auto& b = ref.sim->clearance().pairs();
    const double report = sc[i]->collision.report_distance_m;
    double worst_near = 0.0, worst_far = 0.0;
    int flags_differ = 0, near = 0;
    for (size_t k = 0; k < a.size() && k < b.size(); ++k) {
      if (!a[k].active && !b[k].active) continue;
      flags_differ += a[k].flags != b[k].flags;
      const double d = std::abs(a[k].min_surface_m - b[k].min_surface_m);
      if (b[k].min_surface_m < report) {
        ++near;
        worst_near = std::max(worst_near, d);
      } else {
        worst_far = std::max(worst_far, a[k].min_surface_m - b[k].min_surface_m);
      }
    }
    // every free body over every run step (before the free bodies' own clocks)
    const Run glob = run_once(sc[i], false, true);
    double worst_clock = 0.0;
    for (int body = 0; body < cal.sim->body_count(); ++body)
      worst_clock = std::max(worst_clock, (cal.sim->body_state_eci(body).pos_eci_m -
                                           glob.sim->body_state_eci(body).pos_eci_m)
                                              .norm());
    std::printf("  rideshare_%d: calendar %.3f s CPU, every pair at every update %.3f s CPU; "
                "%d pairs nearer than the report distance, their minima within %.3g m; flags "
                "differ for %d pairs; free bodies on the global clock %.3f s CPU (final "
                "states within %.3g m of the own clocks')\n",
                sizes[i], cal.cpu_s, ref.cpu_s, near, worst_near, flags_differ, glob.cpu_s,
                worst_clock);
    ojson c = {{"case", "rideshare_" + std::to_string(sizes[i])},
               {"payloads", sizes[i]},
               {"t_end_s", sc[i]->sim.t_end_s},
               {"cpu_s_median", median(cpu[i])},
               {"cpu_s_runs", cpu[i]},
               {"wall_s_median", median(wall[i])},
               {"figures", fig[i]},
               {"every_pair_every_update",
                {{"cpu_s", ref.cpu_s},
                 {"figures", figures(*ref.sim)},
                 {"pairs_below_report_distance", near},
                 {"max_min_distance_delta_below_report_m", worst_near},
                 {"max_min_distance_rise_above_report_m", worst_far},
                 {"pairs_with_other_flags", flags_differ}}},
               {"free_bodies_on_global_clock",
                {{"cpu_s", glob.cpu_s},
                 {"figures", figures(*glob.sim)},
                 {"max_final_position_delta_m", worst_clock}}}};
    out.push_back(c);
  }
  const double ratio = median(cpu[1]) / median(cpu[0]);
  std::printf("  rideshare: 150 payloads %.3f s CPU (target <= 2 s), 50 payloads %.3f s; "
              "ratio %.2f (target <= 4)\n",
              median(cpu[1]), median(cpu[0]), ratio);
  return {{"cases", out}, {"cpu_ratio_150_over_50", ratio}};
}

}  // namespace mast::bench
