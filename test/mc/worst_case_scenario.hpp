#pragma once
// The small two-payload scenario of the worst-case tests (worst_case_test.cpp,
// worst_case_space_test.cpp): every kind of dispersion, with requirements.

#include <doctest/doctest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"

namespace mast::test {

inline constexpr const char* kWorstCaseDispersions = R"([
  {"target": "*", "parameter": "mass_kg", "sigma": 0.02, "relative": true, "truncate_sigma": 3},
  {"target": "*", "parameter": "moi_kgm2", "sigma": 0.05, "relative": true, "truncate_sigma": 3},
  {"target": "*", "parameter": "cog_body_m", "sigma": 0.01, "truncate_sigma": 3},
  {"target": "*", "parameter": "t_sep_s", "sigma": 0.05, "truncate_sigma": 3},
  {"target": "*", "parameter": "t_act_s", "sigma": 0.002, "truncate_sigma": 2},
  {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.1, "relative": true, "truncate_sigma": 3},
  {"target": "nano_b", "parameter": "f_k_n", "sigma": 0.05, "relative": true},
  {"target": "nano_b", "parameter": "stroke_m", "sigma": 0.05, "relative": true},
  {"target": "upper_stage", "parameter": "rate_body_dps", "sigma": 0.05},
  {"target": "upper_stage", "parameter": "attitude_deg", "sigma": 0.5}])";

inline std::string worst_case_scenario_json(double t_end_s = 30.0) {
  nlohmann::json j = nlohmann::json::parse(small_campaign_scenario_json(kWorstCaseDispersions, t_end_s));
  j["requirements"] = {{"max_tip_off_rate_dps", 2.0}, {"min_clearance_m", 0.01}};
  return j.dump(1);
}

inline std::shared_ptr<const Scenario> load_or_fail(const std::string& text) {
  const LoadResult r = load_scenario_text(text);
  for (const Diagnostic& d : r.errors) MESSAGE(format_diagnostic(d));
  REQUIRE(r.ok());
  return r.scenario;
}


}  // namespace mast::test
