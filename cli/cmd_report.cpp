// mast report DIR [--scenario FILE] [--max-mb N] [--quiet]

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "core/printable.hpp"
#include "output/geometry_json.hpp"
#include "report/report.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

namespace mast::cli {

namespace {

constexpr const char* kHelp =
    "usage: mast report DIR [--scenario FILE] [--max-mb N] [--quiet]\n"
    "\n"
    "Writes DIR/report.html, one self-contained page that opens offline (docs/report.md):\n"
    "  a run directory (mast run, mast replay): 3D playback of the upper stage and the\n"
    "    payloads with a timeline, camera presets, the separation events and collisions;\n"
    "    plots of the pairs of interest (surface and CoG distance, relative velocity,\n"
    "    collision flag, collision-sphere thresholds); separations, requirement checks,\n"
    "    closest pairs and events tables\n"
    "  a Monte Carlo directory (mast mc): collision probabilities with their intervals,\n"
    "    histograms of the minimum clearance per pair, of the separation velocity and of\n"
    "    the tip-off rate, the worst runs with their mast replay command\n"
    "\n"
    "  --scenario FILE  take the bodies' geometry from FILE (for a run directory without\n"
    "                   geometry.json, written by mast run since the report exists)\n"
    "  --max-mb N       size limit of the page, MB (default 10): the trajectory is decimated\n"
    "                   more coarsely until it fits; close approaches and events are kept\n"
    "\n"
    "The page inlines three.js and Chart.js from Debian's libjs-three and libjs-chart.js\n"
    "(/usr/share/javascript; `make deps` installs them).\n"
    "\n"
    "exit status: 0 ok, 2 invalid input (missing or bad files), 64 usage error\n";

}  // namespace

int write_report_for(const std::string& dir, bool quiet) {
  try {
    const report::ReportStats st = report::write_report(dir, report::ReportOptions{});
    if (!quiet) std::printf("  report: %s (%zu bytes)\n", st.path.c_str(), st.bytes);
    return kOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mast report: %s\n", printable(e.what()).c_str());
    return kInvalidInput;
  }
}

int cmd_report(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return kOk;
  }
  std::string dir, scenario;
  bool quiet = false;
  report::ReportOptions opt;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--scenario" && i + 1 < args.size()) {
      scenario = args[++i];
    } else if (a == "--max-mb" && i + 1 < args.size()) {
      double mb = 0.0;
      if (!parse_positive(args[++i], mb)) {
        std::fprintf(stderr, "mast report: --max-mb needs a positive number (got '%s')\n",
                     printable(args[i]).c_str());
        return kUsage;
      }
      opt.max_bytes = static_cast<std::size_t>(mb * 1e6);
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.starts_with("-") && dir.empty()) {
      dir = a;
    } else {
      std::fprintf(stderr, "mast report: unexpected argument '%s'\n\n%s", printable(a).c_str(), kHelp);
      return kUsage;
    }
  }
  if (dir.empty()) {
    std::fputs(kHelp, stderr);
    return kUsage;
  }
  if (!std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "mast report: %s is not a directory\n", printable(dir).c_str());
    return kInvalidInput;
  }
  if (!scenario.empty()) {
    LoadResult r = load_scenario_file(scenario);
    if (!r.ok()) {
      print_load_errors(scenario, r.errors);
      return kInvalidInput;
    }
    opt.geometry_json = geometry_json(Simulation(r.scenario));
  }
  try {
    const report::ReportStats st = report::write_report(dir, opt);
    if (!quiet) {
      std::printf("%s (%zu bytes", st.path.c_str(), st.bytes);
      if (st.samples_in > 0)
        std::printf("; %zu of %zu pose samples, within %g m and %g deg", st.samples_out,
                    st.samples_in, st.tolerance_used.pos_m, st.tolerance_used.angle_rad * kRadToDeg);
      std::printf(")\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mast report: %s\n", printable(e.what()).c_str());
    return kInvalidInput;
  }
  return kOk;
}

}  // namespace mast::cli
