// mast export DIR [--oem] [--aem] [--scenario FILE] [--quiet]: CCSDS messages of a run.

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "environment/atmosphere.hpp"
#include "output/ccsds.hpp"
#include "output/run_outputs.hpp"
#include "report/io.hpp"
#include "report/trajectory_reader.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/read_sections.hpp"

namespace mast::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kHelp =
    "usage: mast export DIR [--oem] [--aem] [--scenario FILE] [--quiet]\n"
    "\n"
    "Writes CCSDS messages of a run directory (mast run, mast replay) from its\n"
    "trajectory.csv (docs/ccsds.md):\n"
    "  --oem  DIR/trajectory.oem: Orbit Ephemeris Message (CCSDS 502.0-B-3, KVN), one\n"
    "         segment per body: UTC epoch, position (km) and velocity (km/s) of the CoG\n"
    "  --aem  DIR/attitude.aem: Attitude Ephemeris Message (CCSDS 504.0-B-2, KVN), one\n"
    "         segment per body: UTC epoch, quaternion Q1 Q2 Q3 QC, EME2000 to body axes\n"
    "Neither flag: both. The reference frame is MAST's ECI, stated as EME2000; the epochs are\n"
    "the scenario's /epoch_utc plus the simulation time (J2000 when it has none), read from\n"
    "summary.json, or from the scenario FILE for a run directory written before summary.json\n"
    "held the epoch.\n"
    "\n"
    "exit status: 0 ok, 2 invalid input (missing or bad files), 64 usage error\n";

// the epoch of a run directory: summary.json's epoch_utc (null: J2000), else the scenario's
bool epoch_of(const fs::path& dir, const std::string& scenario, double& jd_tt) {
  if (!scenario.empty()) {
    const LoadResult r = load_scenario_file(scenario);
    if (!r.ok()) {
      print_load_errors(scenario, r.errors);
      return false;
    }
    jd_tt = r.scenario->sim.atmosphere.epoch_julian_date;
    return true;
  }
  const fs::path sp = dir / "summary.json";
  const auto summary = report::parse_json(report::read_text(sp), sp.string());
  const auto it = summary.find("epoch_utc");
  if (it == summary.end()) {
    std::fprintf(stderr,
                 "mast export: %s has no epoch_utc (written by mast run since the CCSDS export "
                 "exists): pass --scenario FILE to take the epoch from the scenario\n",
                 sp.string().c_str());
    return false;
  }
  if (it->is_null()) {
    jd_tt = 2451545.0;
    return true;
  }
  double jd_utc = 0.0;
  if (!it->is_string() || !detail::parse_utc_epoch(it->get<std::string>(), jd_utc)) {
    std::fprintf(stderr,
                 "mast export: %s: epoch_utc: must be a UTC time like "
                 "\"2026-06-21T12:00:00Z\"\n",
                 sp.string().c_str());
    return false;
  }
  jd_tt = jd_utc + kTtMinusUtc_s / 86400.0;
  return true;
}

}  // namespace

void write_ccsds(const std::string& dir, double epoch_julian_date_tt, const std::string& comment,
                 bool oem, bool aem, bool quiet) {
  const fs::path d(dir);
  const report::Trajectory tr = report::read_trajectory((d / "trajectory.csv").string(), {});
  std::vector<CcsdsTrack> tracks(tr.names.size());
  for (std::size_t b = 0; b < tr.names.size(); ++b) {
    tracks[b].name = tr.names[b];
    tracks[b].t_s = tr.t_s;
    tracks[b].pos_eci_m = tr.pos[b];
    tracks[b].vel_eci_mps = tr.vel[b];
    tracks[b].quat_body_to_eci = tr.quat[b];
  }
  CcsdsHeader h;
  h.epoch_julian_date_tt = epoch_julian_date_tt;
  h.comment = comment;
  auto put = [&](const char* name, const std::string& text) {
    const std::string path = (d / name).string();
    write_file_atomically(path, text);
    if (!quiet)
      std::printf("  %s (%zu bodies, %zu samples each)\n", path.c_str(), tracks.size(),
                  tr.t_s.size());
  };
  if (oem) put("trajectory.oem", ccsds_oem(h, tracks));
  if (aem) put("attitude.aem", ccsds_aem(h, tracks));
}

int cmd_export(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return kOk;
  }
  std::string dir, scenario;
  bool oem = false, aem = false, quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--oem")
      oem = true;
    else if (a == "--aem")
      aem = true;
    else if (a == "--quiet" || a == "-q")
      quiet = true;
    else if (a == "--scenario" && i + 1 < args.size())
      scenario = args[++i];
    else if (!a.starts_with("-") && dir.empty())
      dir = a;
    else {
      std::fprintf(stderr, "mast export: unexpected argument '%s'\n\n%s", a.c_str(), kHelp);
      return kUsage;
    }
  }
  if (dir.empty()) {
    std::fputs(kHelp, stderr);
    return kUsage;
  }
  if (!oem && !aem) oem = aem = true;
  if (!fs::exists(fs::path(dir) / "trajectory.csv")) {
    std::fprintf(stderr, "mast export: %s is not a run directory (no trajectory.csv)\n",
                 dir.c_str());
    return kInvalidInput;
  }
  try {
    double jd_tt = 0.0;
    if (!epoch_of(dir, scenario, jd_tt)) return kInvalidInput;
    std::string name;
    const fs::path sp = fs::path(dir) / "summary.json";
    if (fs::exists(sp))
      name = report::parse_json(report::read_text(sp), sp.string()).value("scenario", "");
    write_ccsds(dir, jd_tt, name.empty() ? "" : "MAST run of scenario " + name, oem, aem, quiet);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mast export: %s\n", e.what());
    return kInvalidInput;
  }
  return kOk;
}

}  // namespace mast::cli
