// The names of the dispersed parameters and values (scenario/dispersion_names.hpp): the keys
// of /dispersions/i/parameter, the glob over body names, and the runs.csv column names.

#include "scenario/dispersion_names.hpp"

#include <doctest/doctest.h>

#include <map>

#include "mc/mc_scenarios.hpp"
#include "scenario/loader_checks.hpp"

using namespace mast;

TEST_CASE("dispersion names: glob patterns") {
  CHECK(pattern_matches("*", "upper_stage"));
  CHECK(pattern_matches("nano_*", "nano_b"));
  CHECK_FALSE(pattern_matches("nano_*", "sat_a"));
  CHECK(pattern_matches("*_a", "sat_a"));
  CHECK(pattern_matches("s*t*a", "sat_a"));
  CHECK(pattern_matches("upper_stage", "upper_stage"));
  CHECK_FALSE(pattern_matches("upper", "upper_stage"));
  CHECK(pattern_matches("**b", "nano_b"));
  CHECK_FALSE(pattern_matches("", "x"));
}

TEST_CASE("dispersion names: every parameter key round-trips and is listed") {
  const std::string all = dispersed_parameter_names();
  int listed = 0;
  for (int i = 0; i <= static_cast<int>(DispersedParameter::kAocsTorqueLimitNm); ++i) {
    const auto p = static_cast<DispersedParameter>(i);
    const std::string name = dispersed_parameter_name(p);
    INFO(name);
    CHECK(name != "?");
    REQUIRE(dispersed_parameter_from_name(name).has_value());
    CHECK(*dispersed_parameter_from_name(name) == p);
    CHECK(all.find(name) != std::string::npos);
    ++listed;
  }
  CHECK(listed == 15);
  CHECK_FALSE(dispersed_parameter_from_name("mass").has_value());
  CHECK_FALSE(dispersed_parameter_from_name("").has_value());
}

TEST_CASE("dispersion names: the values an entry draws per body") {
  // upper_stage (body 0), sat_a (two cosine springs), nano_b (one stroke actuator)
  const auto sc = test::load_text_ok(test::small_campaign_scenario_json("[]"));
  auto entry = [](const char* target, DispersedParameter p) {
    DispersionEntry e;
    e.target = target;
    e.parameter = p;
    e.sigma = 1.0;
    return e;
  };
  CHECK(dispersion_body(*sc, 0).name == "upper_stage");
  CHECK(dispersion_body(*sc, 2).name == "nano_b");
  const DispersionEntry cog = entry("*", DispersedParameter::kCogBodyM);
  CHECK(dispersion_matched_bodies(*sc, cog) == std::vector<int>{0, 1, 2});
  CHECK(dispersion_value_names(*sc, cog, 1) ==
        std::vector<std::string>{"sat_a.cog_body_m.x", "sat_a.cog_body_m.y", "sat_a.cog_body_m.z"});
  // a separation time has no meaning for the upper stage
  const DispersionEntry tsep = entry("*", DispersedParameter::kTSepS);
  CHECK(dispersion_value_names(*sc, tsep, 0).empty());
  CHECK(dispersion_value_names(*sc, tsep, 1) == std::vector<std::string>{"sat_a.t_sep_s"});
  // actuator parameters per actuator of the right model, indexed in the payload's list
  CHECK(dispersion_value_names(*sc, entry("*", DispersedParameter::kFMaxN), 1) ==
        std::vector<std::string>{"sat_a.f_max_n[0]", "sat_a.f_max_n[1]"});
  CHECK(dispersion_value_names(*sc, entry("*", DispersedParameter::kFMaxN), 2).empty());
  CHECK(dispersion_value_names(*sc, entry("*", DispersedParameter::kStrokeM), 2) ==
        std::vector<std::string>{"nano_b.stroke_m[0]"});
  CHECK(dispersion_matched_bodies(*sc, entry("nano_*", DispersedParameter::kMassKg)) ==
        std::vector<int>{2});
  CHECK(dispersion_matched_bodies(*sc, entry("pico_*", DispersedParameter::kMassKg)).empty());
}

TEST_CASE("dispersion names: a value drawn by two entries gets the second's index") {
  std::map<std::string, int> used;
  CHECK(dispersion_unique_name(used, "sat_a.mass_kg", 0) == "sat_a.mass_kg");
  CHECK(dispersion_unique_name(used, "nano_b.mass_kg", 0) == "nano_b.mass_kg");
  CHECK(dispersion_unique_name(used, "sat_a.mass_kg", 3) == "sat_a.mass_kg#3");
  // the scenario's whole list: the same rule over its entries
  const auto sc = test::load_text_ok(test::small_campaign_scenario_json(R"([
    {"target": "*", "parameter": "mass_kg", "sigma": 0.02, "relative": true},
    {"target": "sat_a", "parameter": "mass_kg", "sigma": 0.5}])"));
  CHECK(dispersion_value_names(*sc) ==
        std::vector<std::string>{"upper_stage.mass_kg", "sat_a.mass_kg", "nano_b.mass_kg",
                                 "sat_a.mass_kg#1"});
}
