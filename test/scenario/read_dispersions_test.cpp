// Tests of read_dispersions (scenarios/SCHEMA.md "Dispersions"): the section arrives in the
// Scenario, every bad entry is reported with its JSON path and rule.

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "mc/mc_scenarios.hpp"
#include "scenario/dispersion_names.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"

using namespace mast;

namespace {

std::shared_ptr<const Scenario> load_ok(const std::string& dispersions) {
  return test::load_text_ok(test::small_campaign_scenario_json(dispersions));
}

std::vector<Diagnostic> load_errors(const std::string& dispersions) {
  return load_scenario_text(test::small_campaign_scenario_json(dispersions)).errors;
}

bool has_error(const std::vector<Diagnostic>& errors, const std::string& path,
               const std::string& fragment) {
  for (const Diagnostic& d : errors)
    if (d.path == path && d.message.find(fragment) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("read_dispersions: the section and its errors with JSON paths") {
  const auto sc = load_ok(R"([
    {"target": "*", "parameter": "mass_kg", "sigma": 0.02, "relative": true},
    {"target": "nano_*", "parameter": "stroke_m", "sigma": 0.002, "truncate_sigma": 3}])");
  REQUIRE(sc->dispersions.entries.size() == 2);
  CHECK(sc->dispersions.entries[0].relative);
  CHECK(sc->dispersions.entries[1].truncate_sigma == 3.0);
  CHECK(dispersion_value_names(*sc) ==
        std::vector<std::string>{"upper_stage.mass_kg", "sat_a.mass_kg", "nano_b.mass_kg",
                                 "nano_b.stroke_m[0]"});

  CHECK(has_error(load_errors(R"([{"target": "*", "parameter": "mass", "sigma": 1}])"),
                  "/dispersions/0/parameter", "unknown parameter \"mass\""));
  CHECK(has_error(load_errors(R"([{"target": "pico_*", "parameter": "mass_kg", "sigma": 1}])"),
                  "/dispersions/0/target", "matches no body"));
  CHECK(has_error(load_errors(R"([{"target": "*", "parameter": "mass_kg", "sigma": -1}])"),
                  "/dispersions/0/sigma", "must be >= 0"));
  CHECK(has_error(load_errors(R"([{"target": "*", "parameter": "mass_kg", "sigma": 1,
                                   "truncate_sigma": 0}])"),
                  "/dispersions/0/truncate_sigma", "must be >= 0.1 (got 0)"));
  CHECK(has_error(load_errors(R"([{"target": "*", "parameter": "mass_kg"}])"),
                  "/dispersions/0/sigma", "is required"));
  CHECK(has_error(load_errors(R"([{"target": "*", "parameter": "mass_kg", "sigma": 1,
                                   "sigma_kg": 1}])"),
                  "/dispersions/0/sigma_kg", ""));
  CHECK(has_error(load_errors(R"([{"target": "upper_stage", "parameter": "t_sep_s", "sigma": 1}])"),
                  "/dispersions/0/parameter", "applies to none"));
  CHECK(has_error(load_errors(R"([{"target": "sat_a", "parameter": "stroke_m", "sigma": 1}])"),
                  "/dispersions/0/parameter", "applies to none"));
  CHECK(has_error(load_errors(R"([{"target": "", "parameter": "mass_kg", "sigma": 1}])"),
                  "/dispersions/0/target", "must not be empty"));
  CHECK(has_error(load_errors(R"({"target": "*"})"), "/dispersions", "must be an array"));
}


TEST_CASE("read_dispersions: attitude has no relative sigma; every broken entry is reported") {
  CHECK(has_error(load_errors(R"([{"target": "upper_stage", "parameter": "attitude_deg",
                                   "sigma": 1, "relative": true}])"),
                  "/dispersions/0/relative", "attitude_deg has no nominal to be relative to"));
  const auto errors = load_errors(R"([
    {"target": "*", "parameter": "mass_kg", "sigma": -1},
    {"target": "*", "parameter": "mass_kg", "sigma": 0.1},
    {"target": "x*", "parameter": "moi_kgm2", "sigma": 0.1}])");
  CHECK(has_error(errors, "/dispersions/0/sigma", "must be >= 0"));
  CHECK(has_error(errors, "/dispersions/2/target", "\"x*\" matches no body"));
  for (const Diagnostic& d : errors) CHECK(d.path.rfind("/dispersions/1", 0) != 0);
  CHECK(kMinTruncateSigma == 0.1);
  CHECK(has_error(load_errors(R"([{"target": "*", "parameter": "mass_kg", "sigma": 1,
                                   "truncate_sigma": 0.099}])"),
                  "/dispersions/0/truncate_sigma", "must be >= 0.1 (got 0.099)"));
  CHECK(load_ok(R"([{"target": "*", "parameter": "mass_kg", "sigma": 1, "truncate_sigma": 0.1}])")
            ->dispersions.entries.size() == 1);
}
