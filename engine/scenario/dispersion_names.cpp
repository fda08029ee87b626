// The names of the dispersed parameters and of the values a scenario's dispersions draw (the
// columns of runs.csv), and which bodies an entry applies to: plain functions of the model,
// shared by the loader (its checks) and the campaigns (the draws).

#include "scenario/dispersion_names.hpp"

#include <map>

namespace mast {

namespace {

struct ParameterInfo {
  DispersedParameter p;
  const char* name;
};
constexpr ParameterInfo kParameters[] = {
    {DispersedParameter::kMassKg, "mass_kg"},   {DispersedParameter::kMoiKgm2, "moi_kgm2"},
    {DispersedParameter::kPoiKgm2, "poi_kgm2"}, {DispersedParameter::kCogBodyM, "cog_body_m"},
    {DispersedParameter::kTSepS, "t_sep_s"},    {DispersedParameter::kTActS, "t_act_s"},
    {DispersedParameter::kStrokeM, "stroke_m"}, {DispersedParameter::kFkN, "f_k_n"},
    {DispersedParameter::kFMaxN, "f_max_n"},
    {DispersedParameter::kAttitudeDeg, "attitude_deg"},
    {DispersedParameter::kRateBodyDps, "rate_body_dps"},
    {DispersedParameter::kAocsNaturalFrequencyRadps, "aocs_natural_frequency_radps"},
    {DispersedParameter::kAocsDampingRatio, "aocs_damping_ratio"},
    {DispersedParameter::kAocsRateTimeConstantS, "aocs_rate_time_constant_s"},
    {DispersedParameter::kAocsTorqueLimitNm, "aocs_torque_limit_nm"},
};

constexpr const char* kMoiAxes[] = {"xx", "yy", "zz"};
constexpr const char* kPoiAxes[] = {"xy", "xz", "yz"};
constexpr const char* kCogAxes[] = {"x", "y", "z"};

// the payload of a body with a separation system, or nullptr
const PayloadSpec* separating_payload(const Scenario& sc, int body) {
  if (body == 0) return nullptr;
  const PayloadSpec& p = sc.payloads[static_cast<size_t>(body - 1)];
  return p.attachment ? &p : nullptr;
}

// a body with an initial state of its own: the upper stage, a payload free from the start
bool has_initial_state(const Scenario& sc, int body) {
  return body == 0 || sc.payloads[static_cast<size_t>(body - 1)].free_initial.has_value();
}

}  // namespace

const BodySpec& dispersion_body(const Scenario& sc, int body) {
  return body == 0 ? static_cast<const BodySpec&>(sc.upper_stage)
                   : static_cast<const BodySpec&>(sc.payloads[static_cast<size_t>(body - 1)]);
}

bool dispersion_actuator_applies(DispersedParameter p, const ActuatorSpec& a) {
  if (p == DispersedParameter::kFMaxN) return a.model == ActuatorModel::kCosine;
  return a.model == ActuatorModel::kStroke;
}

const char* dispersed_parameter_name(DispersedParameter p) {
  for (const ParameterInfo& i : kParameters)
    if (i.p == p) return i.name;
  return "?";
}

std::optional<DispersedParameter> dispersed_parameter_from_name(const std::string& name) {
  for (const ParameterInfo& i : kParameters)
    if (name == i.name) return i.p;
  return std::nullopt;
}

std::string dispersed_parameter_names() {
  std::string s;
  for (const ParameterInfo& i : kParameters) s += (s.empty() ? "" : ", ") + std::string(i.name);
  return s;
}

bool pattern_matches(const std::string& pattern, const std::string& name) {
  // iterative glob with backtracking to the last '*'
  size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (p < pattern.size() && pattern[p] == name[n]) {
      ++p;
      ++n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<std::string> dispersion_value_names(const Scenario& sc, const DispersionEntry& e,
                                                int body) {
  const std::string base = dispersion_body(sc, body).name + "." + dispersed_parameter_name(e.parameter);
  std::vector<std::string> names;
  switch (e.parameter) {
    case DispersedParameter::kMassKg:
      names.push_back(base);
      break;
    case DispersedParameter::kMoiKgm2:
      for (const char* a : kMoiAxes) names.push_back(base + "." + a);
      break;
    case DispersedParameter::kPoiKgm2:
      for (const char* a : kPoiAxes) names.push_back(base + "." + a);
      break;
    case DispersedParameter::kCogBodyM:
      for (const char* a : kCogAxes) names.push_back(base + "." + a);
      break;
    case DispersedParameter::kAttitudeDeg:
    case DispersedParameter::kRateBodyDps:
      if (has_initial_state(sc, body))
        for (const char* a : kCogAxes) names.push_back(base + "." + a);
      break;
    case DispersedParameter::kAocsNaturalFrequencyRadps:
    case DispersedParameter::kAocsDampingRatio:
    case DispersedParameter::kAocsRateTimeConstantS:
      if (body == 0 && sc.aocs.enabled) names.push_back(base);
      break;
    case DispersedParameter::kAocsTorqueLimitNm:
      if (body == 0 && sc.aocs.enabled)
        for (const char* a : kCogAxes) names.push_back(base + "." + a);
      break;
    case DispersedParameter::kTSepS:
    case DispersedParameter::kTActS:
      if (separating_payload(sc, body)) names.push_back(base);
      break;
    case DispersedParameter::kStrokeM:
    case DispersedParameter::kFkN:
    case DispersedParameter::kFMaxN:
      if (const PayloadSpec* p = separating_payload(sc, body)) {
        const auto& acts = p->separation.actuators;
        for (size_t i = 0; i < acts.size(); ++i)
          if (dispersion_actuator_applies(e.parameter, acts[i]))
            names.push_back(base + "[" + std::to_string(i) + "]");
      }
      break;
  }
  return names;
}

std::vector<int> dispersion_matched_bodies(const Scenario& sc, const DispersionEntry& e) {
  std::vector<int> out;
  const int n = 1 + static_cast<int>(sc.payloads.size());
  for (int b = 0; b < n; ++b)
    if (pattern_matches(e.target, dispersion_body(sc, b).name)) out.push_back(b);
  return out;
}

std::string dispersion_unique_name(std::map<std::string, int>& used, const std::string& name, size_t entry) {
  if (used[name]++ == 0) return name;
  return name + "#" + std::to_string(entry);
}

std::vector<std::string> dispersion_value_names(const Scenario& sc) {
  std::vector<std::string> out;
  std::map<std::string, int> used;
  for (size_t ei = 0; ei < sc.dispersions.entries.size(); ++ei) {
    const DispersionEntry& e = sc.dispersions.entries[ei];
    for (int b : dispersion_matched_bodies(sc, e))
      for (const std::string& n : dispersion_value_names(sc, e, b))
        out.push_back(dispersion_unique_name(used, n, ei));
  }
  return out;
}

}  // namespace mast
