// mast run SCENARIO [--out DIR]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <string>

#include "commands.hpp"
#include "core/errors.hpp"
#include "core/printable.hpp"
#include "out_dir.hpp"
#include "output/run_outputs.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/requirements.hpp"
#include "scenario/validate.hpp"
#include "sim/simulation.hpp"

namespace mast::cli {

namespace {

constexpr const char* kHelp =
    "usage: mast run SCENARIO [--out DIR] [--force] [--t-end S] [--fail-on-collision]\n"
    "                [--fail-on-requirement] [--brute-force] [--report] [--ccsds] [--quiet]\n"
    "\n"
    "Runs a scenario to its end time and writes, in DIR (default out/<scenario file name>):\n"
    "  summary.json    status, times, steps, final ECI state and elements per body, events\n"
    "  trajectory.csv  t_s, body, ECI position/velocity of the CoG, quaternion body->ECI\n"
    "                  (w, x, y, z), body rates (deg/s), at the scenario's output rate\n"
    "  events.csv      t_s, event, body, other, detail\n"
    "  separations.csv per payload: times, separation velocity (ECI and attachment frame),\n"
    "                  tip-off rates (deg/s), attachment drift at release\n"
    "  joint_loads.csv fixed-joint force and torque on each payload during its ODE window\n"
    "  actuator_forces.csv each separation spring's force (N) and impulse (N s) per ODE step\n"
    "  pairs.csv       monitored pairs below the report distance: CoG and surface distance,\n"
    "                  range rate, collision flags (1 geometry, 2 constant spheres, 4 growing\n"
    "                  spheres, 8 close fly-by)\n"
    "  pair_samples.csv the clearance monitor's own samples of each pair within 60 s of\n"
    "                  every minimum and flag (checks; minima located, refined, swept)\n"
    "  geometry.json   every body's shapes, CoG and collision-sphere radius (for mast report)\n"
    "Streamed files are written as NAME.part and renamed when the run ends; the others are\n"
    "written atomically. A DIR that holds outputs of a previous run is refused (exit 2).\n"
    "\n"
    "  --force               replace the outputs of a previous run in DIR\n"
    "  --t-end S             end at S seconds instead of the scenario's end time, earlier\n"
    "                        or later (the scenario's rules hold for it: at most 1e7 s,\n"
    "                        samples, steps); a note says which\n"
    "  --fail-on-collision   exit 1 when any pair collided (geometry or collision spheres)\n"
    "  --fail-on-requirement exit 4 when a requirement of /requirements failed (summary.json)\n"
    "  --brute-force         the benchmark baseline: a fixed 1 ms step throughout, every\n"
    "                        payload an ODE body on its fixed joint from t = 0, every pair\n"
    "                        checked every step (same models; slow: docs/performance.md)\n"
    "  --report              also write report.html (as mast report DIR does)\n"
    "  --ccsds               also write trajectory.oem and attitude.aem (as mast export DIR)\n"
    "\n"
    "A geometric collision stops the run (status \"collision\" in summary.json) unless the\n"
    "scenario sets /collision/continue_after_collision.\n"
    "\n"
    "exit status: 0 completed or stopped by a collision, 1 a collision with\n"
    "--fail-on-collision, 2 invalid input (or DIR refused), 3 numerical failure (outputs up to\n"
    "the failure are kept), 4 a requirement failed with --fail-on-requirement (a collision with\n"
    "--fail-on-collision comes first), 64 usage error\n";

struct RunArgs {
  std::string scenario;
  std::string out_dir;
  bool quiet = false;
  bool fail_on_collision = false;
  bool fail_on_requirement = false;
  bool brute_force = false;
  bool report = false;
  bool ccsds = false;
  bool force = false;
  std::optional<double> t_end_s;
};

std::optional<RunArgs> parse(const std::vector<std::string>& args) {
  RunArgs r;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out" && i + 1 < args.size()) {
      r.out_dir = args[++i];
    } else if (a == "--quiet" || a == "-q") {
      r.quiet = true;
    } else if (a == "--fail-on-collision") {
      r.fail_on_collision = true;
    } else if (a == "--fail-on-requirement") {
      r.fail_on_requirement = true;
    } else if (a == "--brute-force") {
      r.brute_force = true;
    } else if (a == "--report") {
      r.report = true;
    } else if (a == "--ccsds") {
      r.ccsds = true;
    } else if (a == "--force") {
      r.force = true;
    } else if (a == "--t-end" && i + 1 < args.size()) {
      double t = 0.0;
      if (!parse_positive(args[++i], t) || t < limits::kMinEndTime_s) {
        std::fprintf(stderr, "mast run: --t-end needs a number of seconds >= 1e-06 (got '%s')\n",
                     printable(args[i]).c_str());
        return std::nullopt;
      }
      r.t_end_s = t;
    } else if (!a.starts_with("-") && r.scenario.empty()) {
      r.scenario = a;
    } else {
      std::fprintf(stderr, "mast run: unexpected argument '%s'\n", printable(a).c_str());
      return std::nullopt;
    }
  }
  if (r.scenario.empty()) return std::nullopt;
  if (r.out_dir.empty())
    r.out_dir = (std::filesystem::path("out") / std::filesystem::path(r.scenario).stem()).string();
  return r;
}

// a run that could not finish or whose outputs could not be written: the reason, and what is
// left in dir (so that no NAME.part file is left unexplained)
int report_unfinished(const std::filesystem::path& dir, double t_s, const std::exception& e) {
  const bool oom = dynamic_cast<const std::bad_alloc*>(&e) != nullptr;
  std::string what = oom ? "out of memory (" + std::string(e.what()) + ")" : e.what();
  if (t_s >= 0.0) {
    char t[48];
    std::snprintf(t, sizeof t, "; the run stopped at t = %.6g s", t_s);
    what += t;
  }
  std::fprintf(stderr, "mast run: %s\n", printable(what).c_str());
  const std::string left = unfinished_outputs(dir.string());
  if (!left.empty())
    std::fprintf(stderr,
                 "mast run: %s holds unfinished outputs (%s): the outputs up to the failure, not "
                 "a finished run; --force replaces them\n",
                 printable(dir.string()).c_str(), printable(left).c_str());
  return kInvalidInput;
}

}  // namespace

int cmd_run(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return kOk;
  }
  const auto ra = parse(args);
  if (!ra) {
    std::fputs(kHelp, stderr);
    return kUsage;
  }
  LoadResult r = load_scenario_file(ra->scenario);
  if (!r.ok()) {
    print_load_errors(ra->scenario, r.errors);
    return kInvalidInput;
  }
  if (ra->t_end_s) {
    // the same scenario with another end time (events after it do not happen), checked by
    // the rules every scenario obeys (scenario/validate.hpp)
    auto sc = std::make_shared<Scenario>(*r.scenario);
    sc->sim.t_end_s = *ra->t_end_s;
    const std::vector<Diagnostic> bad = validate(*sc);
    if (!bad.empty()) {
      char given[64];
      std::snprintf(given, sizeof given, "%.12g", *ra->t_end_s);
      print_load_errors(ra->scenario + " with --t-end " + given, bad);
      return kInvalidInput;
    }
    // said, never silent
    const double t_scenario = r.scenario->sim.t_end_s;
    if (!ra->quiet && *ra->t_end_s != t_scenario)
      std::printf("note: --t-end %g s %s the run (the scenario ends at %g s)\n", *ra->t_end_s,
                  *ra->t_end_s > t_scenario ? "lengthens" : "shortens", t_scenario);
    r.scenario = sc;
  }
  if (!prepare_out_dir("run", ra->out_dir, run_output_names(), ra->force)) return kInvalidInput;
  const std::filesystem::path dir(ra->out_dir);

  RunInfo info;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    RunStreams streams(dir.string());
    std::unique_ptr<Simulation> sim;
    try {
      SimulationOptions so;
      so.brute_force = ra->brute_force;
      sim = std::make_unique<Simulation>(r.scenario, so);
      streams.attach(*sim);
      sim->run_to_end();
      if (sim->stopped_by_collision()) info.status = RunStatus::kCollision;
    } catch (const NumericalFailure& e) {
      info.status = RunStatus::kNumericalFailure;
      info.message = e.what();
    } catch (const std::exception& e) {
      // out of memory, or a streamed output that cannot be written (disk full, file size
      // limit): the run cannot finish; its streamed outputs stay NAME.part
      streams.abandon();
      return report_unfinished(dir, sim ? sim->time_s() : 0.0, e);
    }
    info.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    streams.close();
    if (sim)
      write_run_files(dir.string(), *sim, info);
    else
      write_failed_run_files(dir.string(), *r.scenario, info);  // a failure at t = 0
    if (info.status == RunStatus::kNumericalFailure) {
      std::fprintf(stderr, "mast run: numerical failure: %s\n", printable(info.message).c_str());
      return kNumericalFailure;
    }
    int collided = 0;
    for (const PairState& p : sim->clearance().pairs())
      collided += (p.flags & (kFlagGeometry | kFlagConstantSpheres | kFlagGrowingSpheres)) ? 1 : 0;
    if (!ra->quiet) {
      std::printf("%s%s: %s at %g s in %.3f s wall (%lld steps, real-time factor %.0f)\n",
                  r.scenario->name.c_str(), ra->brute_force ? " (brute force)" : "",
                  info.status == RunStatus::kCollision ? "stopped by a collision" : "completed",
                  sim->time_s(), info.wall_time_s, static_cast<long long>(sim->steps_taken()),
                  sim->time_s() / std::max(info.wall_time_s, 1e-9));
      for (const Event& e : sim->events())
        if (e.kind == EventKind::kCollision)
          std::printf("  COLLISION at %.3f s: %s / %s: %s\n", e.t_s,
                      event_body_name(sim->scenario(), e.body).c_str(),
                      event_body_name(sim->scenario(), e.other).c_str(), event_detail(e).c_str());
      std::printf("  %zu events, %d pairs with collision flags; outputs in %s\n",
                  sim->events().size(), collided, ra->out_dir.c_str());
    }
    // the requirements' verdict (summary.json has the details)
    int requirements_failed = 0;
    const std::vector<RequirementResult> reqs = evaluate_requirements(*sim);
    for (const RequirementResult& q : reqs) {
      requirements_failed += q.pass ? 0 : 1;
      if (!q.pass && !ra->quiet)
        std::printf("  REQUIREMENT FAILED: %s: worst %g (%s), limit %g, margin %g\n",
                    q.name.c_str(), q.value, q.where.c_str(), q.limit, q.margin);
    }
    if (!reqs.empty() && requirements_failed == 0 && !ra->quiet)
      std::printf("  requirements: all %zu met\n", reqs.size());
    if (ra->ccsds)
      write_ccsds(ra->out_dir, r.scenario->sim.atmosphere.epoch_julian_date,
                  "MAST run of scenario " + r.scenario->name, true, true, ra->quiet);
    if (ra->report && write_report_for(ra->out_dir, ra->quiet) != kOk) return kInvalidInput;
    if (ra->fail_on_collision && collided > 0) return kCollision;
    if (ra->fail_on_requirement && requirements_failed > 0) return kRequirementFailed;
  } catch (const std::exception& e) {
    return report_unfinished(dir, -1.0, e);
  }
  return kOk;
}

}  // namespace mast::cli
