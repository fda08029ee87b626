// The page data of a run directory: bodies and shapes, decimated pose tracks, pair series,
// events, separations, requirements (docs/report.md, "Page data").

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/frames.hpp"
#include "report/csv_reader.hpp"
#include "report/hull.hpp"
#include "report/io.hpp"
#include "report/page_numbers.hpp"
#include "report/pair_series.hpp"
#include "report/reapproach_table.hpp"
#include "report/report.hpp"
#include "report/run_series.hpp"
#include "report/trajectory_reader.hpp"

namespace mast::report {

namespace {

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 vec3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error(what + ": expected [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

double num(const json& j, const char* key, double fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

// keeps a track's quaternions on one hemisphere, so that the page's slerp is the short arc
void make_continuous(std::vector<Quat>& q) {
  for (std::size_t k = 1; k < q.size(); ++k)
    if (q[k].dot(q[k - 1]) < 0.0) q[k].coeffs() = -q[k].coeffs();
}

std::string track_json(const PoseTrack& tr, const std::vector<std::size_t>& keep) {
  std::string s = "{\"t\":[";
  for (std::size_t n = 0; n < keep.size(); ++n) {
    if (n) s += ',';
    put_time(s, tr.t_s[keep[n]]);
  }
  s += "],\"p\":[";
  for (std::size_t n = 0; n < keep.size(); ++n) {
    const Vec3& p = tr.pos_m[keep[n]];
    for (int i = 0; i < 3; ++i) {
      if (n || i) s += ',';
      put_fixed(s, p[i], 4);
    }
  }
  s += "],\"q\":[";
  for (std::size_t n = 0; n < keep.size(); ++n) {
    const Quat& q = tr.quat[keep[n]];
    const double c[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int i = 0; i < 4; ++i) {
      if (n || i) s += ',';
      put_fixed(s, c[i], 6);
    }
  }
  return s + "]}";
}

json shape_for_page(const json& s) {
  json out = s;
  if (s.value("kind", "") == "convex_hull" && s.contains("points_m")) {
    std::vector<Vec3> pts;
    for (const json& p : s["points_m"]) pts.push_back(vec3(p, "geometry.json points_m"));
    json faces = json::array();
    for (const auto& f : convex_hull_triangles(pts)) faces.push_back({f[0], f[1], f[2]});
    out["hull_faces"] = faces;
  }
  return out;
}

}  // namespace

std::string run_page_data(const std::string& dir_str, const ReportOptions& opt, ReportStats* stats,
                          std::size_t data_budget_bytes) {
  const fs::path dir(dir_str);
  const json summary = parse_json(read_text(dir / "summary.json"), (dir / "summary.json").string());
  json geometry;
  if (!opt.geometry_json.empty()) {
    geometry = parse_json(opt.geometry_json, "geometry");
  } else {
    const fs::path gp = dir / "geometry.json";
    if (!fs::exists(gp))
      throw std::runtime_error(gp.string() +
                               " is missing (written by `mast run` since the report exists): "
                               "re-run the scenario, or pass --scenario FILE to take the "
                               "geometry from the scenario");
    geometry = parse_json(read_text(gp), gp.string());
  }
  if (!geometry.contains("bodies") || !geometry["bodies"].is_array() || geometry["bodies"].empty())
    throw std::runtime_error("geometry.json: no bodies");

  // bodies and their separation times
  std::vector<std::string> names;
  for (const json& b : geometry["bodies"]) names.push_back(b.value("name", ""));
  const std::size_t nb = names.size();
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < nb; ++i) index[names[i]] = i;
  std::vector<double> t_free(nb, kInf), t_release(nb, kInf), t_command(nb, kInf);
  for (std::size_t i = 1; i < nb; ++i)
    if (!geometry["bodies"][i].value("attached", true)) t_free[i] = 0.0;
  for (const json& s : summary.value("separations", json::array())) {
    const auto it = index.find(s.value("payload", ""));
    if (it == index.end()) continue;
    t_free[it->second] = num(s, "t_free_s", kInf);
    t_release[it->second] = num(s, "t_release_s", kInf);
    t_command[it->second] = num(s, "t_command_s", kInf);
  }
  std::vector<Vec3> cog_body(nb);
  std::vector<double> radius(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    cog_body[i] = vec3(geometry["bodies"][i]["cog_body_m"], "geometry.json cog_body_m");
    radius[i] = geometry["bodies"][i].value("collision_radius_m", 0.0);
  }

  const Trajectory tr = read_trajectory((dir / "trajectory.csv").string(), names);
  const std::size_t ns = tr.t_s.size();

  // the times every track must keep: events, pair minima and flags
  std::vector<std::vector<double>> key_times(nb);
  auto key = [&](std::size_t b, double t) {
    if (b < nb && std::isfinite(t)) key_times[b].push_back(t);
  };
  for (const json& e : summary.value("events", json::array())) {
    const double t = num(e, "t_s", kInf);
    const auto a = index.find(e.value("body", "")), o = index.find(e.value("other", ""));
    const bool collision = e.value("event", "") == "collision";
    for (std::size_t b = 0; b < nb; ++b)
      if (collision || (a != index.end() && a->second == b) || (o != index.end() && o->second == b))
        key(b, t);
  }
  const json pairs_summary = summary.value("pairs", json::array());
  for (const json& p : pairs_summary) {
    const auto a = index.find(p.value("body_a", "")), b = index.find(p.value("body_b", ""));
    if (a == index.end() || b == index.end()) continue;
    std::vector<double> ts = {num(p, "t_min_surface_distance_s", kInf),
                              num(p, "t_min_cog_distance_s", kInf),
                              num(p, "flyby_refined_time_s", kInf)};
    if (p.contains("first_flag_time_s"))
      for (const auto& [k, v] : p["first_flag_time_s"].items())
        if (v.is_number()) ts.push_back(v.get<double>());
    for (double t : ts) key(a->second, t), key(b->second, t);
  }
  for (std::size_t b = 0; b < nb; ++b)
    key(b, t_free[b]), key(b, t_release[b]), key(b, t_command[b]);

  // the upper stage's attitude and the LVLH frame at every sample
  std::vector<Quat> q_us = tr.quat[0], q_lvlh(ns);
  for (std::size_t k = 0; k < ns; ++k)
    q_lvlh[k] = Quat(dcm_lvlh_to_eci(tr.pos[0][k], tr.vel[0][k])).normalized();
  make_continuous(q_us);
  make_continuous(q_lvlh);

  // per payload: attached track (pose in the upper stage's body frame) up to the first sample
  // at or after it is free, free track (CoG relative to the upper stage's, ECI axes) from the
  // last sample before
  std::vector<PoseTrack> att(nb), fre(nb);
  for (std::size_t b = 1; b < nb; ++b) {
    std::size_t k_free = ns;  // first sample at or after t_free
    for (std::size_t k = 0; k < ns; ++k)
      if (tr.t_s[k] >= t_free[b]) {
        k_free = k;
        break;
      }
    if (k_free > 0) {
      const std::size_t last = std::min(k_free, ns - 1);
      for (std::size_t k = 0; k <= last; ++k) {
        const Quat qi = tr.quat[0][k].conjugate();
        att[b].t_s.push_back(tr.t_s[k]);
        att[b].pos_m.push_back(qi * (tr.pos[b][k] - tr.pos[0][k]));
        att[b].quat.push_back((qi * tr.quat[b][k]).normalized());
      }
      make_continuous(att[b].quat);
    }
    if (k_free < ns) {
      for (std::size_t k = k_free > 0 ? k_free - 1 : 0; k < ns; ++k) {
        fre[b].t_s.push_back(tr.t_s[k]);
        fre[b].pos_m.push_back(tr.pos[b][k] - tr.pos[0][k]);
        fre[b].quat.push_back(tr.quat[b][k]);
      }
      make_continuous(fre[b].quat);
    }
  }

  // tracks JSON at a tolerance; the size budget doubles it until the tracks fit
  auto must_keep = [&](const std::vector<double>& ts, std::size_t b) {
    std::vector<std::size_t> keep;
    for (double t : key_times[b]) add_samples_around(ts, t, 1, keep);
    return keep;
  };
  std::size_t samples_out = 0;
  auto build_tracks = [&](const PoseTolerance& tol) {
    samples_out = 0;
    // the frame: upper stage attitude and LVLH, one time base
    std::vector<std::size_t> fk;
    for (double t : key_times[0]) add_samples_around(tr.t_s, t, 1, fk);
    const auto keep_frame =
        decimate_indices(ns, fk, [&](std::size_t i, std::size_t k, std::size_t j) {
          const double u = (tr.t_s[k] - tr.t_s[i]) / (tr.t_s[j] - tr.t_s[i]);
          const double e1 = angle_between(q_us[i].slerp(u, q_us[j]), q_us[k]);
          const double e2 = angle_between(q_lvlh[i].slerp(u, q_lvlh[j]), q_lvlh[k]);
          return std::max(e1, e2) / tol.angle_rad;
        });
    samples_out += keep_frame.size();
    std::string s = "\"frame\":{\"t\":[";
    for (std::size_t n = 0; n < keep_frame.size(); ++n) {
      if (n) s += ',';
      put_time(s, tr.t_s[keep_frame[n]]);
    }
    for (int which = 0; which < 2; ++which) {
      s += which == 0 ? "],\"q_us\":[" : "],\"q_lvlh\":[";
      const std::vector<Quat>& qs = which == 0 ? q_us : q_lvlh;
      for (std::size_t n = 0; n < keep_frame.size(); ++n) {
        const Quat& q = qs[keep_frame[n]];
        const double c[4] = {q.w(), q.x(), q.y(), q.z()};
        for (int i = 0; i < 4; ++i) {
          if (n || i) s += ',';
          put_fixed(s, c[i], 6);
        }
      }
    }
    s += "]},\"tracks\":[null";
    for (std::size_t b = 1; b < nb; ++b) {
      s += ",{\"attached\":";
      if (att[b].t_s.empty()) {
        s += "null";
      } else {
        const auto keep = decimate_pose_track(att[b], tol, must_keep(att[b].t_s, b));
        samples_out += keep.size();
        s += track_json(att[b], keep);
      }
      s += ",\"free\":";
      if (fre[b].t_s.empty()) {
        s += "null";
      } else {
        const auto keep = decimate_pose_track(fre[b], tol, must_keep(fre[b].t_s, b));
        samples_out += keep.size();
        s += track_json(fre[b], keep);
      }
      s += ",\"t_switch_s\":";
      // the page uses the attached track before the free track's second sample
      if (att[b].t_s.empty())
        s += "0";
      else if (fre[b].t_s.empty())
        s += "null";
      else
        put_time(s, att[b].t_s.back());
      s += '}';
    }
    return s + "]";
  };

  // pair series (pairs.csv merged with the monitor's own samples, pair_samples.csv) for the
  // pairs of interest: flagged ones first, then the closest
  auto series = read_pair_series(dir.string(), index, tr);
  struct Interest {
    std::size_t a, b;
    int rank;
    double min_surface;
    const json* entry;
  };
  std::vector<Interest> interest;
  for (const json& p : pairs_summary) {
    const auto a = index.find(p.value("body_a", "")), b = index.find(p.value("body_b", ""));
    if (a == index.end() || b == index.end()) continue;
    int rank = 3;
    for (const json& f : p.value("flags", json::array())) {
      const std::string n = f.get<std::string>();
      rank = std::min(rank, n == "geometry" ? 0 : n == "flyby" ? 2 : 1);
    }
    interest.push_back({a->second, b->second, rank, num(p, "min_surface_distance_m", kInf), &p});
  }
  std::stable_sort(interest.begin(), interest.end(), [](const Interest& x, const Interest& y) {
    return x.rank != y.rank ? x.rank < y.rank : x.min_surface < y.min_surface;
  });
  const json& coll = geometry.contains("collision") ? geometry["collision"] : json::object();
  const double grace = num(coll, "sphere_grace_period_s", 25.0);
  const double growth = num(coll, "sphere_growth_mps", 0.001);
  std::string pairs_text = "\"pairs\":[";
  int n_pairs = 0;
  for (const Interest& in : interest) {
    if (n_pairs >= 12) break;
    auto it = series.find({in.a, in.b});
    if (it == series.end() || it->second.t.size() < 2) continue;
    PairSeries& s = it->second;
    const double t_active = num(*in.entry, "monitored_from_s", 0.0);
    // the growing-sphere threshold
    for (std::size_t k = 0; k < s.t.size(); ++k) {
      const double t = s.t[k];
      auto age = [&](std::size_t body) {
        return (body == 0 || t < t_free[body]) ? t - t_active : t - t_free[body];
      };
      s.grow.push_back(t - t_active >= grace
                           ? radius[in.a] + radius[in.b] + growth * (age(in.a) + age(in.b))
                           : std::numeric_limits<double>::quiet_NaN());
    }
    // decimation of the series: keep the minima, the flag and exactness changes
    const auto kept = pair_series_kept(s);
    if (n_pairs) pairs_text += ',';
    ++n_pairs;
    pairs_text +=
        "{\"a\":" + std::to_string(in.a) + ",\"b\":" + std::to_string(in.b) + ",\"sphere_sum_m\":";
    put_fixed(pairs_text, radius[in.a] + radius[in.b], 6);
    pairs_text += ",\"t_spheres_from_s\":";
    put_time(pairs_text, t_active + grace);
    pairs_text += ",\"summary\":" + in.entry->dump();
    pairs_text += ",";
    put_channel(
        pairs_text, "t", kept, [&](std::size_t k) { return s.t[k]; }, -1);
    pairs_text += ",";
    put_channel(
        pairs_text, "cog", kept, [&](std::size_t k) { return s.cog[k]; }, 5);
    pairs_text += ",";
    put_channel(
        pairs_text, "surf", kept, [&](std::size_t k) { return s.surf[k]; }, 6);
    pairs_text += ",";
    put_channel(
        pairs_text, "exact", kept, [&](std::size_t k) { return static_cast<double>(s.exact[k]); },
        0);
    pairs_text += ",";
    put_channel(
        pairs_text, "rdot", kept, [&](std::size_t k) { return s.rdot[k]; }, 6);
    pairs_text += ",";
    put_channel(
        pairs_text, "dv", kept, [&](std::size_t k) { return s.dv[k]; }, 6);
    pairs_text += ",";
    put_channel(
        pairs_text, "grow", kept, [&](std::size_t k) { return s.grow[k]; }, 5);
    pairs_text += ",";
    put_channel(
        pairs_text, "flags", kept, [&](std::size_t k) { return static_cast<double>(s.flags[k]); },
        0);
    pairs_text += ",";
    put_channel(
        pairs_text, "kind", kept, [&](std::size_t k) { return static_cast<double>(s.kind[k]); }, 0);
    pairs_text += '}';
  }
  pairs_text += ']';

  // everything but the tracks
  json page;
  page["kind"] = "run";
  page["scenario"] = summary.value("scenario", geometry.value("scenario", ""));
  page["status"] = summary.value("status", "");
  if (summary.contains("message")) page["message"] = summary["message"];
  page["t_start_s"] = tr.t_s.front();
  page["t_end_s"] = tr.t_s.back();
  page["t_end_scenario_s"] = num(summary, "t_end_s", tr.t_s.back());
  page["wall_time_s"] = num(summary, "wall_time_s", 0.0);
  page["steps"] = summary.value("steps", 0);
  page["collision"] = coll;
  json bodies = json::array();
  for (std::size_t i = 0; i < nb; ++i) {
    const json& g = geometry["bodies"][i];
    json b;
    b["name"] = names[i];
    b["role"] = g.value("role", i == 0 ? "upper_stage" : "payload");
    b["cog_body_m"] = g["cog_body_m"];
    b["collision_radius_m"] = radius[i];
    b["mass_kg"] = g.value("mass_kg", 0.0);
    b["dispenser"] = g.value("dispenser", "");
    json shapes = json::array();
    for (const json& s : g.value("shapes", json::array())) shapes.push_back(shape_for_page(s));
    b["shapes"] = shapes;
    auto opt_time = [](double t) { return std::isfinite(t) ? json(t) : json(nullptr); };
    b["t_command_s"] = opt_time(t_command[i]);
    b["t_release_s"] = opt_time(t_release[i]);
    b["t_free_s"] = opt_time(t_free[i]);
    bodies.push_back(b);
  }
  page["bodies"] = bodies;
  page["events"] = summary.value("events", json::array());
  page["separations"] = summary.value("separations", json::array());
  page["requirements"] = summary.value("requirements", json::array());
  page["flag_counts"] = summary.value("pairs_with_collision_flags", json::object());
  // the pair table: flagged and closest first
  json table = json::array();
  for (const Interest& in : interest) {
    if (table.size() >= 40) break;
    table.push_back(*in.entry);
  }
  page["pair_table"] = table;
  // the closest approach between payloads and of a payload to the upper stage
  const Interest* closest[2] = {nullptr, nullptr};
  for (const Interest& in : interest) {
    const int k = (in.a == 0 || in.b == 0) ? 1 : 0;
    if (!closest[k] || in.min_surface < closest[k]->min_surface) closest[k] = &in;
  }
  page["closest"] = {{"payloads", closest[0] ? *closest[0]->entry : json(nullptr)},
                     {"stage", closest[1] ? *closest[1]->entry : json(nullptr)}};
  page["pairs_monitored"] = pairs_summary.size();
  page["reapproaches"] = reapproach_rows(summary);

  // the upper stage's rates and torque (kept around every event), the joint loads
  const std::string more_series = stage_series_json(tr, key_times[0]) + "," +
                                  joint_loads_json((dir / "joint_loads.csv").string()) + "," +
                                  actuator_forces_json((dir / "actuator_forces.csv").string());

  PoseTolerance tol = opt.tolerance;
  std::string head = page.dump();
  head.pop_back();  // the closing brace: the large parts follow
  std::string tracks;
  for (int attempt = 0;; ++attempt) {
    tracks = build_tracks(tol);
    const std::size_t total =
        head.size() + tracks.size() + pairs_text.size() + more_series.size() + 300;
    if (total <= data_budget_bytes || attempt >= 20) break;
    tol.pos_m *= 2.0;
    tol.angle_rad *= 2.0;
  }
  json dec = {{"samples_in", ns * nb},
              {"samples_out", samples_out},
              {"pos_tol_m", tol.pos_m},
              {"angle_tol_deg", tol.angle_rad * kRadToDeg}};
  if (stats) {
    stats->samples_in = ns * nb;
    stats->samples_out = samples_out;
    stats->tolerance_used = tol;
  }
  return head + ",\"decimation\":" + dec.dump() + "," + tracks + "," + pairs_text + "," +
         more_series + "}";
}

}  // namespace mast::report
