#include "scenario/load_scenario.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/frames.hpp"
#include "scenario/input_file.hpp"
#include "scenario/json_object.hpp"
#include "scenario/names.hpp"
#include "scenario/read_sections.hpp"
#include "scenario/validate.hpp"

namespace mast {

using nlohmann::json;

namespace {

// the bounds of the rules (scenario/validate.hpp)
using limits::kMaxBodyLength_m;
using limits::kMaxEndTime_s;
using limits::kMaxInertia_kgm2;
using limits::kMaxMass_kg;
using limits::kMaxSamples;
using limits::kMaxSteps;
constexpr double kMaxDragCoefficient = 100.0;
constexpr double kMaxDragArea_m2 = 1e6;

// --- sections ----------------------------------------------------------------------------

void read_body(JsonObject& o, BodySpec& b) {
  detail::read_mass_properties(o, b.mass);
  detail::read_shapes(o.array("shapes", false), o.path_of("shapes"), o.diagnostics(), b.shapes);
  // bounded (a flat plate has cd ~2.2; 1e6 m^2 is a square kilometre): cd 1e300 on 1e300 m^2
  // gave a drag force of 1e600 N
  const auto cd = o.number("cd", false);
  if (o.check_positive("cd", cd) && o.check_range("cd", cd, 0.0, kMaxDragCoefficient) && cd)
    b.drag.cd = *cd;
  const auto area = o.number("drag_area_m2", false);
  if (o.check_non_negative("drag_area_m2", area) &&
      o.check_range("drag_area_m2", area, 0.0, kMaxDragArea_m2) && area)
    b.drag.area_m2 = *area;
}

void read_simulation(JsonObject& o, SimulationSpec& sim) {
  const auto t_end = o.number("t_end_s", true);
  if (o.check_positive("t_end_s", t_end) && t_end) {
    if (*t_end < limits::kMinEndTime_s)
      o.error("t_end_s", "must be >= " + format_number(limits::kMinEndTime_s) + " s (got " +
                             format_number(*t_end) + ")");
    else if (*t_end > kMaxEndTime_s)
      o.error("t_end_s", "must be <= " + format_number(kMaxEndTime_s) + " s (got " +
                             format_number(*t_end) + ")");
    else
      sim.t_end_s = *t_end;
  }
  const auto out_dt = o.number("output_dt_s", false);
  if (o.check_positive("output_dt_s", out_dt) && out_dt) {
    sim.output_dt_s = *out_dt;
    if (sim.t_end_s > 0 && sim.t_end_s / *out_dt > kMaxSamples)
      o.error("output_dt_s", "gives more than " + format_number(kMaxSamples) +
                                 " samples over t_end_s; use a larger interval");
  }

  JsonObject step = o.object("step", false);
  const auto coast = step.number("coast_dt_s", false);
  if (step.check_range("coast_dt_s", coast, 1e-6, 60.0) && coast) sim.step.coast_dt_s = *coast;
  const auto ref_dt = step.number("reference_dt_s", false);
  if (step.check_range("reference_dt_s", ref_dt, 1e-6, 10.0) && ref_dt)
    sim.step.reference_dt_s = *ref_dt;
  const auto rot = step.number("max_rotation_per_substep_deg", false);
  if (step.check_range("max_rotation_per_substep_deg", rot, 1e-6, 10.0) && rot)
    sim.step.max_rotation_per_substep_rad = *rot * kDegToRad;
  const auto rect = step.number("rectify_distance_m", false);
  if (step.check_positive("rectify_distance_m", rect) && rect)
    sim.step.rectify_distance_m = *rect;
  const auto sep_dt = step.number("separation_dt_s", false);
  if (step.check_range("separation_dt_s", sep_dt, 1e-5, 0.1) && sep_dt)
    sim.step.separation_dt_s = *sep_dt;
  const auto window = step.number("pre_separation_window_s", false);
  if (step.check_range("pre_separation_window_s", window, 0.0, 60.0) && window)
    sim.step.pre_separation_window_s = *window;
  if (const auto joint = step.string("window_joint", false)) {
    if (*joint == "ode")
      sim.step.ode_windows = true;
    else if (*joint != "rigid")
      step.error("window_joint", "must be one of rigid, ode (got \"" + *joint + "\")");
  }
  // a run must end in a bounded number of steps
  if (sim.t_end_s > 0.0) {
    if (sim.t_end_s / sim.step.coast_dt_s > kMaxSteps)
      step.error("coast_dt_s", "gives more than " + format_number(kMaxSteps) +
                                   " steps over t_end_s; use a larger step");
    if (sim.t_end_s / sim.step.reference_dt_s > kMaxSteps)
      step.error("reference_dt_s", "gives more than " + format_number(kMaxSteps) +
                                       " steps over t_end_s; use a larger step");
  }
  step.finish();

  JsonObject env = o.object("environment", false);
  if (const auto model = env.string("gravity_model", false)) {
    static const std::map<std::string, GravityModel> models = {
        {"none", GravityModel::kNone}, {"point_mass", GravityModel::kPointMass},
        {"j2", GravityModel::kJ2}, {"j3", GravityModel::kJ3}};
    auto it = models.find(*model);
    if (it == models.end())
      env.error("gravity_model",
                "must be one of none, point_mass, j2, j3 (got \"" + *model + "\")");
    else
      sim.gravity.model = it->second;
  }
  sim.drag = env.boolean("drag", false).value_or(false);
  detail::read_atmosphere(env, sim.atmosphere);
  sim.earth_angle_at_epoch_rad = env.number_or("earth_rotation_angle_at_epoch_deg", 0.0) * kDegToRad;
  JsonObject earth = env.object("earth", false);
  EarthConstants& c = sim.gravity.earth;
  const auto mu = earth.number("mu_m3ps2", false);
  if (earth.check_positive("mu_m3ps2", mu) && mu) c.mu_m3ps2 = *mu;
  const auto radius = earth.number("radius_m", false);
  if (earth.check_positive("radius_m", radius) && radius) c.radius_m = *radius;
  c.j2 = earth.number_or("j2", c.j2);
  c.j3 = earth.number_or("j3", c.j3);
  c.rotation_rate_radps = earth.number_or("rotation_rate_radps", c.rotation_rate_radps);
  earth.finish();
  env.finish();
  // nrlmsise00 needs the longitude: the ecef frame's angle and rate
  sim.atmosphere.earth_angle_at_epoch_rad = sim.earth_angle_at_epoch_rad;
  sim.atmosphere.earth_rotation_rate_radps = c.rotation_rate_radps;
  o.finish();
}

void read_upper_stage(JsonObject& o, UpperStageSpec& us, const EarthConstants& earth) {
  const auto name = o.string("name", false);
  check_body_name(o, "name", name);
  us.name = name.value_or("upper_stage");
  read_body(o, us);
  if (const auto axis = o.vec3("longitudinal_axis_body", false)) {
    if (!(axis->norm() > 1e-9))
      o.error("longitudinal_axis_body", "must be a non-zero vector");
    else
      us.longitudinal_axis_body = axis->normalized();
  }
  detail::read_modules(o, us);
  JsonObject init = o.object("initial", true);
  if (init.valid()) {
    if (auto s = detail::read_orbit(init, earth)) us.initial_eci = *s;
    JsonObject att = init.object("attitude", false);
    if (const auto frame = att.string("frame", false)) {
      if (*frame == "eci")
        us.initial_attitude_frame = AttitudeFrame::kEci;
      else if (*frame == "lvlh")
        us.initial_attitude_frame = AttitudeFrame::kLvlh;
      else
        att.error("frame", "must be \"eci\" or \"lvlh\" (got \"" + *frame + "\")");
    } else {
      us.initial_attitude_frame = AttitudeFrame::kLvlh;
    }
    us.initial_quat_body_to_frame =
        att.quat_wxyz("quat_body_to_frame_wxyz", false).value_or(Quat::Identity());
    att.finish();
    us.initial_rate_body_radps = init.vec3("rate_body_dps", false).value_or(Vec3::Zero()) *
                                 kDegToRad;
    init.finish();
  }
  o.finish();
}

// returns whether the payload gave its own separation/t_sep_s (true too when its separation
// section is missing or broken: that is reported already)
bool read_payload(JsonObject& o, PayloadSpec& p, const Scenario& sc,
                  const detail::RoutingTable& routes) {
  const auto name = o.string("name", true);
  check_body_name(o, "name", name);
  p.name = name.value_or("");
  read_body(o, p);
  auto route = routes.payloads.find(p.name);
  const bool routed = route != routes.payloads.end();
  const bool attached = o.has("attachment") || routed, in_dispenser = o.has("dispenser"),
             free = o.has("initial_lvlh");
  // all three are known keys of a payload (for the unknown-key message), whichever is given
  if (!attached) o.object("attachment", false);
  if (!in_dispenser) o.object("dispenser", false);
  if (!free) o.object("initial_lvlh", false);
  const int ways = int(attached) + int(in_dispenser) + int(free);
  if (ways != 1) {
    o.error("", ways == 0 ? "needs attachment or dispenser (with separation), or initial_lvlh"
                          : "give exactly one of attachment, dispenser and initial_lvlh");
  }
  bool t_sep_given = false;
  if (routed) {
    JsonObject a = o.object("attachment", false);
    if (route->second.valid) detail::read_routed_attachment(&a, route->second, sc.upper_stage, p);
    else a.finish();
  } else if (attached) {
    JsonObject a = o.object("attachment", true);
    AttachmentSpec spec;
    spec.point_us_m = a.vec3("point_us_m", true).value_or(Vec3::Zero());
    if (!(spec.point_us_m.norm() <= kMaxBodyLength_m)) {
      a.error("point_us_m", "must be within " + format_number(kMaxBodyLength_m) +
                                " m of the upper stage's origin (got |point_us_m| = " +
                                format_number(spec.point_us_m.norm()) + " m)");
      spec.point_us_m = Vec3::Zero();
    }
    if (const auto n = a.vec3("normal_us", true)) {
      if (!(n->norm() > 1e-9))
        a.error("normal_us", "must be a non-zero vector");
      else
        spec.normal_us = n->normalized();
    }
    spec.interface_payload_m = a.vec3("interface_payload_m", false).value_or(Vec3::Zero());
    spec.quat_payload_to_us =
        a.quat_wxyz("quat_payload_to_us_wxyz", false).value_or(Quat::Identity());
    const auto radius = a.number("interface_radius_m", false);
    if (a.check_positive("interface_radius_m", radius) && radius) spec.interface_radius_m = *radius;
    a.finish();
    p.attachment = spec;
  }
  if (in_dispenser) {
    JsonObject d = o.object("dispenser", true);
    detail::read_dispenser_ref(d, sc.dispensers, p);
  }
  if (attached || in_dispenser) {
    JsonObject sep = o.object("separation", true);
    if (routed && !route->second.valid) t_sep_given = true;
    if (!sep.valid())
      t_sep_given = true;
    else if (p.attachment)
      t_sep_given = detail::read_separation(sep, p, sc.upper_stage);
  } else if (o.has("separation")) {
    o.error("separation", "applies to an attached payload only (add attachment or dispenser)");
    o.object("separation", false);
  } else {
    o.object("separation", false);
  }
  if (free) {
    JsonObject f = o.object("initial_lvlh", true);
    FreeInitialSpec spec;
    spec.pos_lvlh_m = f.vec3("pos_m", true).value_or(Vec3::Zero());
    spec.vel_lvlh_mps = f.vec3("vel_mps", false).value_or(Vec3::Zero());
    spec.quat_body_to_lvlh =
        f.quat_wxyz("quat_body_to_lvlh_wxyz", false).value_or(Quat::Identity());
    spec.rate_body_radps = f.vec3("rate_body_dps", false).value_or(Vec3::Zero()) * kDegToRad;
    f.finish();
    p.free_initial = spec;
  }
  o.finish();
  return t_sep_given;
}

}  // namespace

namespace detail {

bool parse_utc_epoch(const std::string& e, double& julian_date_utc) {
  // YYYY-MM-DDTHH:MM:SS[.fff][Z], digits where digits belong, a real calendar date
  auto digits = [&](size_t at, size_t n, int& out) {
    if (at + n > e.size()) return false;
    out = 0;
    for (size_t i = at; i < at + n; ++i) {
      if (e[i] < '0' || e[i] > '9') return false;
      out = out * 10 + (e[i] - '0');
    }
    return true;
  };
  int y, mo, d, h, mi, sec;
  if (!(digits(0, 4, y) && e.size() > 4 && e[4] == '-' && digits(5, 2, mo) && e[7] == '-' &&
        digits(8, 2, d) && e.size() > 10 && e[10] == 'T' && digits(11, 2, h) && e[13] == ':' &&
        digits(14, 2, mi) && e.size() > 16 && e[16] == ':' && digits(17, 2, sec)))
    return false;
  size_t i = 19;
  double frac = 0.0, scale = 0.1;
  if (i < e.size() && e[i] == '.') {
    ++i;
    if (i >= e.size() || e[i] < '0' || e[i] > '9') return false;
    for (; i < e.size() && e[i] >= '0' && e[i] <= '9'; ++i, scale *= 0.1) frac += (e[i] - '0') * scale;
  }
  // the trailing Z (UTC) may be left out: the key says UTC
  if (i < e.size() && e[i] == 'Z') ++i;
  if (i != e.size()) return false;
  static const int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  if (mo < 1 || mo > 12 || d < 1 || d > days[mo - 1] + (mo == 2 && leap ? 1 : 0) || h > 23 ||
      mi > 59 || sec > 60)
    return false;
  julian_date_utc = julian_date_from_utc(y, mo, d, h, mi, sec + frac);
  return true;
}

void read_mass_properties(JsonObject& o, MassProperties& mp) {
  const auto mass = o.number("mass_kg", true);
  if (o.check_positive("mass_kg", mass) && mass) {
    if (*mass > kMaxMass_kg)
      o.error("mass_kg", "must be <= " + format_number(kMaxMass_kg) + " kg (got " +
                             format_number(*mass) + ")");
    else
      mp.mass_kg = *mass;
  }
  const auto cog = o.vec3("cog_body_m", false);
  if (cog && !(cog->norm() <= kMaxBodyLength_m))
    o.error("cog_body_m", "must be within " + format_number(kMaxBodyLength_m) +
                              " m of the body origin (got |cog_body_m| = " +
                              format_number(cog->norm()) + " m)");
  else
    mp.cog_body_m = cog.value_or(Vec3::Zero());
  auto moi = o.vec3("moi_kgm2", true);
  const bool has_poi = o.has("poi_kgm2");
  auto poi_read = o.vec3("poi_kgm2", false);
  // bounded so that sums of parts and the parallel-axis terms stay far from overflow
  for (auto [key, v] : {std::pair{"moi_kgm2", &moi}, std::pair{"poi_kgm2", &poi_read}}) {
    if (*v && !(v->value().cwiseAbs().maxCoeff() <= kMaxInertia_kgm2)) {
      o.error(key, "must be <= " + format_number(kMaxInertia_kgm2) + " kg m^2 in magnitude (got " +
                       format_number(v->value().cwiseAbs().maxCoeff()) + ")");
      v->reset();
    }
  }
  const Vec3 poi = poi_read.value_or(Vec3::Zero());
  if (moi) {
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      if (!((*moi)[i] > 0.0)) {
        o.error("moi_kgm2", "every moment of inertia must be > 0 (got " +
                                format_number((*moi)[i]) + " at index " + std::to_string(i) + ")");
        ok = false;
        break;
      }
    }
    if (ok) {
      mp.inertia_cog_kgm2 = inertia_from_moi_poi(*moi, poi);
      const std::string bad = inertia_violation(mp.inertia_cog_kgm2);
      if (!bad.empty()) o.error("moi_kgm2", bad + (has_poi ? " (with poi_kgm2)" : ""));
    }
  }
}

}  // namespace detail

LoadResult load_scenario_text(const std::string& text, const std::string& base_dir) {
  Diagnostics diag;
  LoadResult result;
  json root;
  if (!detail::parse_document(text, diag, root)) {
    // a syntax error, too deep a nesting or a number out of range: no document to check
    result.errors = diag.items();
    return result;
  }
  if (!root.is_object()) {
    result.errors.push_back(
        {"", std::string("the scenario must be a JSON object { ... } (got ") +
                 (root.is_array() ? "an array" : root.is_string() ? "a string"
                                             : root.is_number() ? "a number"
                                             : root.is_boolean() ? "a boolean" : "null") +
                 ")"});
    return result;
  }

  // duplicate keys are reported with everything else (the last value of a key is checked)
  auto sc = std::make_shared<Scenario>();
  JsonObject top(root, "", diag);
  const auto version = top.integer("schema_version", true);
  if (version && *version != 1)
    top.error("schema_version", "must be 1 (got " + std::to_string(*version) + ")");
  const auto name = top.string("name", true);
  check_name(top, "name", name, kMaxScenarioNameChars);
  sc->name = name.value_or("");
  sc->description = top.string("description", false).value_or("");

  JsonObject sim = top.object("simulation", true);
  if (sim.valid()) read_simulation(sim, sc->sim);
  // the epoch: UTC, ISO 8601 ("2026-06-21T12:00:00Z"); it sets the Sun for Harris-Priester
  if (const auto epoch = top.string("epoch_utc", false)) {
    double jd = 0.0;
    if (!detail::parse_utc_epoch(*epoch, jd))
      top.error("epoch_utc", "must be a UTC time like \"2026-06-21T12:00:00Z\" (got \"" + *epoch +
                                 "\"): YYYY-MM-DDTHH:MM:SS[.fff][Z] on a real calendar date");
    else {
      sc->sim.atmosphere.epoch_julian_date = jd + kTtMinusUtc_s / 86400.0;
      sc->epoch_utc = *epoch;
    }
  }
  JsonObject us = top.object("upper_stage", true);
  if (us.valid()) read_upper_stage(us, sc->upper_stage, sc->sim.gravity.earth);

  const detail::RoutingTable routes =
      detail::read_routing(top.raw("routing"), diag, sc->upper_stage);
  detail::read_dispensers(top.array("dispensers", false), diag, routes, sc->upper_stage,
                          sc->dispensers);
  std::vector<bool> t_sep_given;
  const json* pls = top.array("payloads", false);
  if (pls != nullptr && pls->size() > kMaxPayloads) {
    // every pair of bodies is monitored: bounded so that a run's memory and time stay bounded
    top.error("payloads", "holds " + std::to_string(pls->size()) + " payloads; at most " +
                              std::to_string(kMaxPayloads) + " are allowed");
    pls = nullptr;
  }
  if (pls != nullptr) {
    for (size_t i = 0; i < pls->size(); ++i) {
      JsonObject p((*pls)[i], "/payloads/" + std::to_string(i), diag);
      PayloadSpec spec;
      t_sep_given.push_back(p.valid() && read_payload(p, spec, *sc, routes));
      sc->payloads.push_back(spec);
    }
  }
  detail::check_routes_used(routes, *sc, diag);
  detail::read_sequences(top.array("separation_sequences", false), diag, *sc, t_sep_given);
  detail::read_aocs(top, *sc, base_dir, result.referenced_files);
  detail::read_collision(top, *sc);
  detail::read_dispersions(top, *sc);
  top.finish();

  // names are unique over all bodies (an empty or missing name is reported already)
  std::map<std::string, std::string> names;
  const bool us_named = us.has("name");
  names[sc->upper_stage.name] =
      us_named ? "at /upper_stage/name" : "the upper stage's default name";
  for (size_t i = 0; i < sc->payloads.size(); ++i) {
    const std::string& n = sc->payloads[i].name;
    if (n.empty()) continue;
    const std::string path = "/payloads/" + std::to_string(i) + "/name";
    auto [it, inserted] = names.emplace(n, "at " + path);
    if (!inserted) diag.add(path, "duplicate body name \"" + n + "\" (also " + it->second + ")");
  }
  // every rule about the values (scenario/validate.hpp), once the sections were read
  if (diag.empty())
    for (const Diagnostic& d : validate(*sc)) diag.add(d.path, d.message);
  // geometry at t = 0, once everything else is consistent
  if (diag.empty()) detail::check_overlaps(*sc, diag);
  if (!diag.empty()) {
    result.errors = diag.items();
    return result;
  }
  result.scenario = std::move(sc);
  return result;
}

LoadResult load_scenario_file(const std::string& path, const std::string& base_dir) {
  LoadResult result;
  InputFile f = read_input_file(path, kMaxScenarioBytes);
  std::string why;
  switch (f.problem) {
    case InputFileProblem::kNone:
      break;
    case InputFileProblem::kMissing:
      why = "cannot open scenario file " + path + ": no such file";
      break;
    case InputFileProblem::kDirectory:
      why = "cannot read scenario file " + path + ": it is a directory";
      break;
    case InputFileProblem::kNotRegular:
      why = "cannot read scenario file " + path + ": it is " + f.detail +
            ", not a regular file (give the path of a JSON file)";
      break;
    case InputFileProblem::kUnreadable:
      why = "cannot open scenario file " + path + ": " + f.detail;
      break;
    case InputFileProblem::kTooLarge:
      why = "scenario file " + path + " is too large (more than " +
            std::to_string(kMaxScenarioBytes) + " bytes)";
      break;
    case InputFileProblem::kReadError:
      why = "cannot read scenario file " + path + ": " + f.detail;
      break;
  }
  if (!why.empty()) {
    result.errors.push_back({"", why});
    return result;
  }
  result = load_scenario_text(
      f.text, base_dir.empty() ? std::filesystem::path(path).parent_path().string() : base_dir);
  result.text = std::move(f.text);
  return result;
}

}  // namespace mast
