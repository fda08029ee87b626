// Reader of the AOCS section (paper §3.5): controller, engine, sensing, and the attitude and
// orbit timelines, inline or in a file of its own.

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "scenario/input_file.hpp"
#include "scenario/load_scenario.hpp"
#include "core/text_digest.hpp"
#include "scenario/read_sections.hpp"

namespace mast::detail {

using nlohmann::json;

namespace {

std::string fmtn(double v) { return format_number(v); }

void read_attitude(JsonObject& o, AttitudeCommand& c) {
  static const std::map<std::string, AttitudeMode> modes = {
      {"coast", AttitudeMode::kCoast},       {"detumble", AttitudeMode::kDetumble},
      {"spin", AttitudeMode::kSpin},         {"eci_hold", AttitudeMode::kEciHold},
      {"lvlh_hold", AttitudeMode::kLvlhHold}};
  c.t_s = o.number("t_s", true).value_or(0.0);
  const auto mode = o.string("mode", true);
  bool known = false;
  if (mode) {
    auto it = modes.find(*mode);
    if (it == modes.end())
      o.error("mode", "unknown attitude mode \"" + *mode +
                          "\" (modes: coast, detumble, spin, eci_hold, lvlh_hold)");
    else
      c.mode = it->second, known = true;
  }
  // each mode reads its own parameter; the others are unknown keys there
  if (known && c.mode == AttitudeMode::kEciHold)
    c.quat_ref = o.quat_wxyz("quat_body_to_eci_wxyz", false).value_or(Quat::Identity());
  if (known && c.mode == AttitudeMode::kLvlhHold)
    c.quat_ref = o.quat_wxyz("quat_body_to_lvlh_wxyz", false).value_or(Quat::Identity());
  if (known && c.mode == AttitudeMode::kSpin)
    c.rate_body_radps = o.vec3("rate_body_dps", true).value_or(Vec3::Zero()) * kDegToRad;
  o.finish();
}

void read_orbit(JsonObject& o, OrbitCommand& c) {
  c.t_s = o.number("t_s", true).value_or(0.0);
  const auto mode = o.string("mode", true);
  if (mode && *mode == "boost") {
    c.mode = OrbitMode::kBoost;
    const auto d = o.number("duration_s", true);
    if (o.check_positive("duration_s", d) && d) c.duration_s = *d;
  } else if (mode && *mode == "delta_v") {
    c.mode = OrbitMode::kDeltaV;
    if (const auto dv = o.vec3("dv_mps", true)) {
      if (!(dv->norm() > 0.0))
        o.error("dv_mps", "must be a non-zero velocity change");
      else
        c.dv_mps = *dv;
    }
    const auto frame = o.string("frame", false).value_or("lvlh");
    if (frame == "eci")
      c.dv_frame = DeltaVFrame::kEci;
    else if (frame == "lvlh")
      c.dv_frame = DeltaVFrame::kLvlh;
    else
      o.error("frame", "must be \"eci\" or \"lvlh\" (got \"" + frame + "\")");
  } else if (mode) {
    o.error("mode", "unknown orbit mode \"" + *mode + "\" (modes: boost, delta_v)");
  }
  o.finish();
}

void read_aocs_object(JsonObject& o, AocsSpec& a, const Scenario& sc, const std::string& where) {
  Diagnostics& diag = o.diagnostics();
  JsonObject ctl = o.object("controller", false);
  const auto wn = ctl.number("natural_frequency_radps", false);
  if (ctl.check_positive("natural_frequency_radps", wn) && wn) a.natural_frequency_radps = *wn;
  const auto zeta = ctl.number("damping_ratio", false);
  if (ctl.check_positive("damping_ratio", zeta) && zeta) a.damping_ratio = *zeta;
  const auto tau = ctl.number("rate_time_constant_s", false);
  if (ctl.check_positive("rate_time_constant_s", tau) && tau) a.rate_time_constant_s = *tau;
  const auto rate = ctl.number("rate_hz", false);
  if (rate) a.rate_hz = *rate;  // its range: validate()
  if (const auto lim = ctl.vec3("torque_limit_nm", false)) {
    if (!(lim->minCoeff() > 0.0))
      ctl.error("torque_limit_nm", "every torque limit must be > 0");
    else
      a.torque_limit_nm = *lim;
  }
  ctl.finish();
  JsonObject eng = o.object("engine", false);
  const auto thrust = eng.number("thrust_n", false);
  if (eng.check_positive("thrust_n", thrust) && thrust) a.thrust_n = *thrust;
  if (const auto axis = eng.vec3("axis_body", false)) {
    if (!(axis->norm() > 1e-9))
      eng.error("axis_body", "must be a non-zero vector");
    else
      a.engine_axis_body = axis->normalized();
  }
  eng.finish();
  JsonObject sen = o.object("sensing", false);
  const auto an = sen.number("attitude_noise_deg", false);
  if (sen.check_non_negative("attitude_noise_deg", an) && an) a.attitude_noise_rad = *an * kDegToRad;
  const auto rn = sen.number("rate_noise_dps", false);
  if (sen.check_non_negative("rate_noise_dps", rn) && rn) a.rate_noise_radps = *rn * kDegToRad;
  if (const auto seed = sen.integer("seed", false)) {
    if (*seed < 0)
      sen.error("seed", "must be >= 0");
    else
      a.noise_seed = static_cast<std::uint64_t>(*seed);
  }
  sen.finish();

  const double t_end = sc.sim.t_end_s;
  if (const json* att = o.array("attitude", false)) {
    for (size_t i = 0; i < att->size(); ++i) {
      JsonObject c((*att)[i], o.path_of("attitude") + "/" + std::to_string(i), diag);
      AttitudeCommand cmd;
      if (!c.valid()) continue;
      read_attitude(c, cmd);
      if (!(cmd.t_s >= 0.0 && cmd.t_s < t_end))
        c.error("t_s", "must be in [0, t_end_s = " + fmtn(t_end) + ") s (got " + fmtn(cmd.t_s) + ")");
      if (!a.attitude.empty() && !(cmd.t_s > a.attitude.back().t_s))
        c.error("t_s", "attitude commands must be in increasing time order, one mode at a time (" +
                           fmtn(cmd.t_s) + " s after " + fmtn(a.attitude.back().t_s) + " s)");
      a.attitude.push_back(cmd);
    }
  }
  if (const json* orb = o.array("orbit", false)) {
    // a delta-v burn lasts |dv| m / F; its end is estimated with the composite mass at t = 0
    double mass = sc.upper_stage.mass.mass_kg;
    for (const DispenserSpec& d : sc.dispensers) mass += d.mass.mass_kg;
    for (const ModuleSpec& m : sc.upper_stage.modules) mass += m.mass.mass_kg;
    for (const PayloadSpec& p : sc.payloads) mass += p.attachment ? p.mass.mass_kg : 0.0;
    double previous_end = -1.0;
    for (size_t i = 0; i < orb->size(); ++i) {
      JsonObject c((*orb)[i], o.path_of("orbit") + "/" + std::to_string(i), diag);
      OrbitCommand cmd;
      if (!c.valid()) continue;
      read_orbit(c, cmd);
      const double duration = cmd.mode == OrbitMode::kBoost
                                  ? cmd.duration_s
                                  : cmd.dv_mps.norm() * mass / a.thrust_n;
      if (!(cmd.t_s >= 0.0 && cmd.t_s + duration < t_end))
        c.error("t_s", "the manoeuvre (" + fmtn(cmd.t_s) + " s to " + fmtn(cmd.t_s + duration) +
                           " s) must lie within the run [0, " + fmtn(t_end) + ") s");
      if (cmd.t_s < previous_end)
        c.error("t_s", "overlaps the previous manoeuvre, which runs until " +
                           fmtn(previous_end) + " s");
      previous_end = std::max(previous_end, cmd.t_s + duration);
      a.orbit.push_back(cmd);
    }
  }
  o.finish();
  (void)where;
}

}  // namespace

void read_aocs(JsonObject& top, Scenario& sc, const std::string& base_dir,
               std::vector<LoadedFile>& files_read) {
  const json* j = top.raw("aocs");
  if (j == nullptr) return;
  Diagnostics& diag = top.diagnostics();
  JsonObject o(*j, "/aocs", diag);
  if (!o.valid()) return;
  sc.aocs.enabled = true;
  if (!o.has("file")) {
    read_aocs_object(o, sc.aocs, sc, "");
    return;
  }
  // the timeline in a file of its own (as in the paper): nothing else in the section
  const auto file = o.string("file", true);
  o.finish();
  if (!file) return;
  if (file->empty()) {
    o.error("file", "must not be empty");
    return;
  }
  const std::string path = (base_dir.empty() || (*file)[0] == '/') ? *file : base_dir + "/" + *file;
  // where it looked, absolute (a relative name resolves from the working directory or base_dir)
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(path, ec).lexically_normal();
  const std::string looked =
      ec || std::filesystem::path(path).is_absolute() ? path : path + " (looked at " + abs.string() + ")";
  const InputFile in = read_input_file(path, kMaxScenarioBytes);
  switch (in.problem) {
    case InputFileProblem::kNone:
      break;
    case InputFileProblem::kDirectory:
      o.error("file", "the AOCS file " + looked + " is a directory");
      return;
    case InputFileProblem::kNotRegular:
      o.error("file", "the AOCS file " + looked + " is " + in.detail + ", not a regular file");
      return;
    case InputFileProblem::kTooLarge:
      o.error("file", "the AOCS file " + looked + " is too large (more than " +
                          std::to_string(kMaxScenarioBytes) + " bytes)");
      return;
    case InputFileProblem::kMissing:
    case InputFileProblem::kUnreadable:
    case InputFileProblem::kReadError:
      o.error("file", "cannot open the AOCS file " + looked + ": " + in.detail);
      return;
  }
  const std::string& text = in.text;
  // its digest: a campaign notices an edited AOCS file (mast mc --resume, mast replay)
  // (named by its absolute path: the same file whether the scenario was named relative to the
  // working directory or not, as a campaign's replay names it)
  files_read.push_back({ec ? path : abs.string(), text_digest(text)});
  json doc;
  if (!parse_json_checked(text, "/aocs/file:" + *file, diag, doc)) return;
  // errors in the file are reported as /aocs/file:<name>/<path in the file>
  JsonObject f(doc, "/aocs/file:" + *file, diag);
  if (f.valid()) read_aocs_object(f, sc.aocs, sc, path);
}

}  // namespace mast::detail
