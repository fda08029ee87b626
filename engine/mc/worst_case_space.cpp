#include "mc/worst_case_space.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "core/constants.hpp"
#include "dynamics/mass_properties.hpp"
#include "mc/dispersion.hpp"

namespace mast {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

const BodySpec& body_of(const Scenario& sc, int b) {
  return b == 0 ? static_cast<const BodySpec&>(sc.upper_stage)
                : static_cast<const BodySpec&>(sc.payloads[static_cast<size_t>(b - 1)]);
}

bool is_actuator(DispersedParameter p) {
  return p == DispersedParameter::kStrokeM || p == DispersedParameter::kFkN ||
         p == DispersedParameter::kFMaxN;
}

// the loaded value of an axis's quantity
double nominal_value(const Scenario& sc, int b, DispersedParameter p, int c) {
  const BodySpec& body = body_of(sc, b);
  const Mat3& I = body.mass.inertia_cog_kgm2;
  static const int poi_r[] = {0, 0, 1}, poi_c[] = {1, 2, 2};
  switch (p) {
    case DispersedParameter::kMassKg: return body.mass.mass_kg;
    case DispersedParameter::kMoiKgm2: return I(c, c);
    case DispersedParameter::kPoiKgm2: return I(poi_r[c], poi_c[c]);
    case DispersedParameter::kCogBodyM: return body.mass.cog_body_m[c];
    case DispersedParameter::kAttitudeDeg: return 0.0;
    case DispersedParameter::kRateBodyDps:
      return (b == 0 ? sc.upper_stage.initial_rate_body_radps
                     : sc.payloads[static_cast<size_t>(b - 1)].free_initial->rate_body_radps)[c] /
             kDegToRad;
    case DispersedParameter::kAocsNaturalFrequencyRadps: return sc.aocs.natural_frequency_radps;
    case DispersedParameter::kAocsDampingRatio: return sc.aocs.damping_ratio;
    case DispersedParameter::kAocsRateTimeConstantS: return sc.aocs.rate_time_constant_s;
    case DispersedParameter::kAocsTorqueLimitNm: return sc.aocs.torque_limit_nm[c];
    case DispersedParameter::kTSepS: return sc.payloads[static_cast<size_t>(b - 1)].separation.t_sep_s;
    case DispersedParameter::kTActS: return sc.payloads[static_cast<size_t>(b - 1)].separation.t_act_s;
    case DispersedParameter::kStrokeM:
    case DispersedParameter::kFkN:
    case DispersedParameter::kFMaxN: {
      const ActuatorSpec& a =
          sc.payloads[static_cast<size_t>(b - 1)].separation.actuators[static_cast<size_t>(c)];
      return p == DispersedParameter::kStrokeM ? a.stroke_m
             : p == DispersedParameter::kFkN   ? a.f_k_n
                                               : a.f_max_n;
    }
  }
  return 0.0;
}

// parameters whose values must be >= 0 (times) or > 0 (the others listed)
bool positive_rule(DispersedParameter p) {
  switch (p) {
    case DispersedParameter::kCogBodyM:
    case DispersedParameter::kPoiKgm2:
    case DispersedParameter::kAttitudeDeg:
    case DispersedParameter::kRateBodyDps: return false;
    default: return true;
  }
}
bool zero_allowed(DispersedParameter p) {
  return p == DispersedParameter::kTSepS || p == DispersedParameter::kTActS;
}

// sets element c of the 3-vector at o[key] (written whole from `whole` when absent)
void set_component(ojson& o, const std::string& key, int c, double v, const Vec3& whole) {
  if (!o.contains(key) || !o[key].is_array() || o[key].size() != 3)
    o[key] = {whole[0], whole[1], whole[2]};
  o[key][static_cast<size_t>(c)] = v;
}

ojson read_json_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return ojson::parse(s.str());
}

}  // namespace

SearchSpace::SearchSpace(std::shared_ptr<const Scenario> sc, const std::string& text,
                         const std::string& base_dir)
    : sc_(std::move(sc)), doc_(ojson::parse(text)) {
  const Scenario& s = *sc_;
  // the AOCS file inlined (the written case stands alone); the dispersions dropped (it is a point)
  if (doc_.contains("aocs") && doc_["aocs"].is_object() && doc_["aocs"].contains("file")) {
    fs::path f = doc_["aocs"]["file"].get<std::string>();
    if (f.is_relative()) f = fs::path(base_dir) / f;
    doc_["aocs"] = read_json_file(f);
  }
  doc_.erase("dispersions");
  std::map<std::string, int> used;
  const int n_bodies = 1 + static_cast<int>(s.payloads.size());
  for (size_t ei = 0; ei < s.dispersions.entries.size(); ++ei) {
    const DispersionEntry& e = s.dispersions.entries[ei];
    for (int b = 0; b < n_bodies; ++b) {
      if (!pattern_matches(e.target, body_of(s, b).name)) continue;
      const std::vector<std::string> names = dispersion_value_names(s, e, b);
      if (names.empty()) continue;  // the parameter does not apply to this body
      std::vector<int> comps;
      if (is_actuator(e.parameter)) {
        const auto& acts = s.payloads[static_cast<size_t>(b - 1)].separation.actuators;
        for (size_t i = 0; i < acts.size(); ++i)
          if ((e.parameter == DispersedParameter::kFMaxN) == (acts[i].model == ActuatorModel::kCosine))
            comps.push_back(static_cast<int>(i));
      } else {
        for (size_t i = 0; i < names.size(); ++i) comps.push_back(static_cast<int>(i));
      }
      for (size_t i = 0; i < names.size() && i < comps.size(); ++i) {
        SearchAxis a;
        a.name = used[names[i]]++ == 0 ? names[i] : names[i] + "#" + std::to_string(ei);
        a.body = b;
        a.parameter = e.parameter;
        a.component = comps[i];
        a.nominal = nominal_value(s, b, e.parameter, a.component);
        a.sigma = e.relative ? e.sigma * std::abs(a.nominal) : e.sigma;
        a.bound = e.truncate_sigma > 0.0 ? e.truncate_sigma : 3.0;
        a.lower = -a.bound;
        a.entry = ei;
        // the rules a campaign redraws for, as bounds: times >= 0, masses, moments, forces,
        // strokes and gains > 0 (a draw of the search never breaks them)
        if (a.sigma > 0.0 && positive_rule(e.parameter)) {
          const double floor_value = zero_allowed(e.parameter) ? 0.0 : 1e-6 * std::abs(a.nominal);
          a.lower = std::max(a.lower, (floor_value - a.nominal) / a.sigma);
        }
        if (a.sigma > 0.0) axes_.push_back(a);
      }
    }
  }
  // a dispersed payload mass keeps its cosine springs' release mass as loaded (as a campaign)
  for (const SearchAxis& a : axes_) {
    if (a.parameter != DispersedParameter::kMassKg || a.body == 0) continue;
    const auto& acts = s.payloads[static_cast<size_t>(a.body - 1)].separation.actuators;
    ojson& p = doc_["payloads"][static_cast<size_t>(a.body - 1)];
    if (!p.contains("separation")) continue;
    for (size_t k = 0; k < acts.size(); ++k) {
      ojson& aj = p["separation"]["actuators"][k];
      if (acts[k].model == ActuatorModel::kCosine && !aj.contains("release_mass_kg"))
        aj["release_mass_kg"] = acts[k].release_mass_kg;
    }
  }
}

std::vector<double> SearchSpace::axis_values(const std::vector<double>& z) const {
  std::vector<double> v(axes_.size());
  for (size_t i = 0; i < axes_.size(); ++i) v[i] = axes_[i].nominal + axes_[i].sigma * z[i];
  return v;
}

std::vector<size_t> SearchSpace::axes_of(const std::vector<std::string>& bodies) const {
  std::vector<size_t> out;
  for (size_t i = 0; i < axes_.size(); ++i)
    for (const std::string& b : bodies)
      if (body_of(*sc_, axes_[i].body).name == b) out.push_back(i);
  return out;
}

std::vector<double> SearchSpace::z_of(const std::map<std::string, double>& drawn) const {
  std::vector<double> z(axes_.size(), 0.0);
  for (size_t i = 0; i < axes_.size(); ++i) {
    const SearchAxis& a = axes_[i];
    if (a.name.find('#') != std::string::npos) continue;  // a second entry: given to the first
    const auto it = drawn.find(a.name);
    if (it == drawn.end() || !std::isfinite(it->second)) continue;
    z[i] = std::clamp((it->second - a.nominal) / a.sigma, a.lower, a.bound);
  }
  return z;
}

std::string SearchSpace::scenario_text(const std::vector<double>& z,
                                       const std::string& description) const {
  const Scenario& s = *sc_;
  ojson doc = doc_;
  if (!description.empty()) doc["description"] = description;
  // each quantity's value: the nominal plus every entry's sigma z
  using Key = std::tuple<int, DispersedParameter, int>;
  std::map<Key, double> value;
  std::map<int, std::vector<Vec3>> rotations;  // per body, the attitude entries' rotations (deg)
  std::map<std::pair<int, size_t>, size_t> rotation_index;
  for (size_t i = 0; i < axes_.size(); ++i) {
    const SearchAxis& a = axes_[i];
    if (a.parameter == DispersedParameter::kAttitudeDeg) {
      // the three components of one entry form one rotation, turned in entry order
      auto [it, fresh] = rotation_index.emplace(std::make_pair(a.body, a.entry), rotations[a.body].size());
      if (fresh) rotations[a.body].push_back(Vec3::Zero());
      rotations[a.body][it->second][a.component] = a.sigma * z[i];
      continue;
    }
    const Key k{a.body, a.parameter, a.component};
    auto it = value.find(k);
    if (it == value.end()) it = value.emplace(k, a.nominal).first;
    it->second += a.sigma * z[i];
  }
  // a body whose drawn inertia tensor is not physical has its MoI / PoI deviation scaled back
  // (bisection on the scale) until it is: a campaign redraws such a tensor, the search keeps
  // its direction
  std::map<int, bool> inertia_bodies;
  for (const auto& [k, v] : value)
    if (std::get<1>(k) == DispersedParameter::kMoiKgm2 || std::get<1>(k) == DispersedParameter::kPoiKgm2)
      inertia_bodies[std::get<0>(k)] = true;
  for (const auto& [b, unused] : inertia_bodies) {
    (void)unused;
    const Mat3& I0 = body_of(s, b).mass.inertia_cog_kgm2;
    const Vec3 moi0(I0(0, 0), I0(1, 1), I0(2, 2)), poi0(I0(0, 1), I0(0, 2), I0(1, 2));
    Vec3 moi = moi0, poi = poi0;
    for (int c = 0; c < 3; ++c) {
      auto m = value.find(Key{b, DispersedParameter::kMoiKgm2, c});
      if (m != value.end()) moi[c] = m->second;
      auto q = value.find(Key{b, DispersedParameter::kPoiKgm2, c});
      if (q != value.end()) poi[c] = q->second;
    }
    if (inertia_violation(inertia_from_moi_poi(moi, poi)).empty()) continue;
    double lo = 0.0, hi = 1.0;  // the nominal (0) is physical, the point (1) is not
    for (int it = 0; it < 60; ++it) {
      const double t = 0.5 * (lo + hi);
      (inertia_violation(inertia_from_moi_poi(moi0 + t * (moi - moi0), poi0 + t * (poi - poi0))).empty() ? lo : hi) = t;
    }
    for (int c = 0; c < 3; ++c) {
      auto m = value.find(Key{b, DispersedParameter::kMoiKgm2, c});
      if (m != value.end()) m->second = moi0[c] + lo * (moi[c] - moi0[c]);
      auto q = value.find(Key{b, DispersedParameter::kPoiKgm2, c});
      if (q != value.end()) q->second = poi0[c] + lo * (poi[c] - poi0[c]);
    }
  }
  auto body_json = [&](int b) -> ojson& {
    return b == 0 ? doc["upper_stage"] : doc["payloads"][static_cast<size_t>(b - 1)];
  };
  for (const auto& [k, v] : value) {
    const auto& [b, p, c] = k;
    ojson& o = body_json(b);
    const BodySpec& body = body_of(s, b);
    const Mat3& I = body.mass.inertia_cog_kgm2;
    switch (p) {
      case DispersedParameter::kMassKg: o["mass_kg"] = v; break;
      case DispersedParameter::kMoiKgm2: set_component(o, "moi_kgm2", c, v, Vec3(I(0, 0), I(1, 1), I(2, 2))); break;
      case DispersedParameter::kPoiKgm2: set_component(o, "poi_kgm2", c, v, Vec3(I(0, 1), I(0, 2), I(1, 2))); break;
      case DispersedParameter::kCogBodyM: set_component(o, "cog_body_m", c, v, body.mass.cog_body_m); break;
      case DispersedParameter::kRateBodyDps: {
        ojson& init = b == 0 ? o["initial"] : o["initial_lvlh"];
        const Vec3 w = (b == 0 ? s.upper_stage.initial_rate_body_radps
                               : s.payloads[static_cast<size_t>(b - 1)].free_initial->rate_body_radps) / kDegToRad;
        set_component(init, "rate_body_dps", c, v, w);
        break;
      }
      case DispersedParameter::kAocsNaturalFrequencyRadps: doc["aocs"]["controller"]["natural_frequency_radps"] = v; break;
      case DispersedParameter::kAocsDampingRatio: doc["aocs"]["controller"]["damping_ratio"] = v; break;
      case DispersedParameter::kAocsRateTimeConstantS: doc["aocs"]["controller"]["rate_time_constant_s"] = v; break;
      case DispersedParameter::kAocsTorqueLimitNm:
        set_component(doc["aocs"]["controller"], "torque_limit_nm", c, v, s.aocs.torque_limit_nm);
        break;
      case DispersedParameter::kTActS: o["separation"]["t_act_s"] = v; break;
      case DispersedParameter::kStrokeM:
      case DispersedParameter::kFkN:
      case DispersedParameter::kFMaxN: {
        const char* key = p == DispersedParameter::kStrokeM ? "stroke_m" : p == DispersedParameter::kFkN ? "f_k_n" : "f_max_n";
        o["separation"]["actuators"][static_cast<size_t>(c)][key] = v;
        break;
      }
      case DispersedParameter::kTSepS: {
        ojson& sep = o["separation"];
        if (sep.contains("t_sep_s")) {
          sep["t_sep_s"] = v;
          break;
        }
        // the time comes from a sequence: its element (sequential), or the payload leaves a
        // simultaneous sequence of several for a time of its own
        const std::string name = o["name"].get<std::string>();
        ojson& seqs = doc["separation_sequences"];
        bool done = false;
        for (size_t i = 0; i < seqs.size() && !done; ++i) {
          ojson& q = seqs[i];
          auto& members = q["payloads"];
          for (size_t m = 0; m < members.size() && !done; ++m) {
            if (members[m] != name) continue;
            done = true;
            if (q["t_sep_s"].is_array()) {
              q["t_sep_s"][m] = v;
            } else if (members.size() == 1) {
              q["t_sep_s"] = v;
            } else {
              members.erase(m);
              sep["t_sep_s"] = v;
            }
          }
        }
        if (!done) throw std::runtime_error("no separation time to set for " + name);
        break;
      }
      case DispersedParameter::kAttitudeDeg: break;
    }
  }
  for (const auto& [b, rots] : rotations) {
    Quat q = b == 0 ? s.upper_stage.initial_quat_body_to_frame
                    : s.payloads[static_cast<size_t>(b - 1)].free_initial->quat_body_to_lvlh;
    for (const Vec3& r_deg : rots) {
      const Vec3 r = r_deg * kDegToRad;
      if (r.norm() > 0.0) q = (q * Quat(Eigen::AngleAxisd(r.norm(), r.normalized()))).normalized();
    }
    ojson quat = {q.w(), q.x(), q.y(), q.z()};
    if (b == 0)
      doc["upper_stage"]["initial"]["attitude"]["quat_body_to_frame_wxyz"] = quat;
    else
      body_json(b)["initial_lvlh"]["quat_body_to_lvlh_wxyz"] = quat;
  }
  return doc.dump(1) + "\n";
}

}  // namespace mast
