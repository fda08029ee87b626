// Tests of read_collision (scenarios/SCHEMA.md, "Collision detection" and "Requirements"): the
// keys arrive in the Scenario, the defaults are the documented ones, every bad value is
// reported with its JSON path and rule.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"

namespace {

using nlohmann::json;

const char* const kBase = R"({
  "schema_version": 1,
  "name": "collision_base",
  "simulation": { "t_end_s": 100 },
  "upper_stage": {
    "mass_kg": 1000,
    "moi_kgm2": [1000, 1100, 900],
    "initial": { "orbit": { "altitude_m": 700000, "inclination_deg": 98 } }
  }
})";

json base() { return json::parse(kBase); }

}  // namespace

TEST_CASE("read_collision: without the sections, the documented defaults") {
  const mast::Scenario sc = mast::test::load_ok(base, [](json&) {});
  const mast::CollisionSpec& c = sc.collision;
  CHECK(c.threshold_m == 0.001);
  CHECK_FALSE(c.continue_after_collision);
  CHECK(c.sphere_grace_period_s == 25.0);
  CHECK(c.sphere_growth_mps == 0.001);
  CHECK(c.flyby_distance_m == 10.0);
  CHECK(c.refine_dt_s == 0.001);
  CHECK(c.near_distance_m == 5.0);
  CHECK(c.report_distance_m == 50.0);
  CHECK(c.min_step_s == 0.001);
  // the growth cap: one period of the initial orbit, 2 pi sqrt(a^3 / mu) with a = R + 700 km
  const double mu = sc.sim.gravity.earth.mu_m3ps2;
  const double a = sc.sim.gravity.earth.radius_m + 700000.0;
  CHECK(c.sphere_growth_cap_s == doctest::Approx(2.0 * M_PI * std::sqrt(a * a * a / mu)).epsilon(1e-9));
  CHECK(c.sphere_growth_cap_s > 5900.0);
  CHECK(c.sphere_growth_cap_s < 6000.0);
  // nothing required
  CHECK_FALSE(sc.requirements.min_clearance_m.has_value());
  CHECK_FALSE(sc.requirements.min_separation_velocity_mps.has_value());
  CHECK_FALSE(sc.requirements.max_tip_off_rate_dps.has_value());
}

TEST_CASE("read_collision: every key arrives in the Scenario") {
  const mast::Scenario sc = mast::test::load_ok(base, [](json& j) {
    j["collision"] = {{"threshold_m", 0.002},        {"continue_after_collision", true},
                      {"sphere_grace_period_s", 0},  {"sphere_growth_mps", 0.005},
                      {"sphere_growth_cap_s", 1234}, {"flyby_distance_m", 3},
                      {"refine_dt_s", 0.01},         {"near_distance_m", 2},
                      {"report_distance_m", 20},     {"min_step_s", 0.0005}};
    j["requirements"] = {{"min_clearance_m", 0},
                         {"min_separation_velocity_mps", 0.25},
                         {"max_tip_off_rate_dps", 4}};
  });
  const mast::CollisionSpec& c = sc.collision;
  CHECK(c.threshold_m == 0.002);
  CHECK(c.continue_after_collision);
  CHECK(c.sphere_grace_period_s == 0.0);
  CHECK(c.sphere_growth_mps == 0.005);
  CHECK(c.sphere_growth_cap_s == 1234.0);
  CHECK(c.flyby_distance_m == 3.0);
  CHECK(c.refine_dt_s == 0.01);
  CHECK(c.near_distance_m == 2.0);
  CHECK(c.report_distance_m == 20.0);
  CHECK(c.min_step_s == 0.0005);
  REQUIRE(sc.requirements.min_clearance_m.has_value());
  CHECK(*sc.requirements.min_clearance_m == 0.0);
  CHECK(*sc.requirements.min_separation_velocity_mps == 0.25);
  // kept in deg/s (the one exception to SI in the schema)
  CHECK(*sc.requirements.max_tip_off_rate_dps == 4.0);
}

TEST_CASE("read_collision: bad values are reported with their path and rule") {
  const std::string c = "/collision/";
  const std::string q = "/requirements/";
  mast::test::run_loader_cases(
      base,
      {
          {"zero threshold", [](json& j) { j["collision"]["threshold_m"] = 0; },
           c + "threshold_m", "must be > 0 (got 0)"},
          {"threshold at the near distance",
           [](json& j) {
             j["collision"]["threshold_m"] = 2;
             j["collision"]["near_distance_m"] = 2;
           },
           c + "threshold_m", "must be below near_distance_m (2 m)"},
          {"negative grace period", [](json& j) { j["collision"]["sphere_grace_period_s"] = -1; },
           c + "sphere_grace_period_s", "must be >= 0 (got -1)"},
          {"negative growth", [](json& j) { j["collision"]["sphere_growth_mps"] = -0.1; },
           c + "sphere_growth_mps", "must be >= 0 (got -0.1)"},
          {"zero growth cap", [](json& j) { j["collision"]["sphere_growth_cap_s"] = 0; },
           c + "sphere_growth_cap_s", "must be > 0 (got 0)"},
          {"refinement step too long", [](json& j) { j["collision"]["refine_dt_s"] = 2; },
           c + "refine_dt_s", "must be in ["},
          {"close-approach step too short", [](json& j) { j["collision"]["min_step_s"] = 1e-7; },
           c + "min_step_s", "must be in ["},
          {"negative report distance", [](json& j) { j["collision"]["report_distance_m"] = -5; },
           c + "report_distance_m", "must be > 0 (got -5)"},
          {"flag not a boolean",
           [](json& j) { j["collision"]["continue_after_collision"] = 1; },
           c + "continue_after_collision", "must be true or false (got a number)"},
          {"distance as a string", [](json& j) { j["collision"]["flyby_distance_m"] = "10"; },
           c + "flyby_distance_m", "must be a number (got a string)"},
          {"unknown collision key", [](json& j) { j["collision"]["threshold"] = 0.001; },
           c + "threshold", "unknown key"},
          {"negative clearance requirement",
           [](json& j) { j["requirements"]["min_clearance_m"] = -0.01; },
           q + "min_clearance_m", "must be >= 0 (got -0.01)"},
          {"zero tip-off limit", [](json& j) { j["requirements"]["max_tip_off_rate_dps"] = 0; },
           q + "max_tip_off_rate_dps", "must be > 0 (got 0)"},
          {"unknown requirement", [](json& j) { j["requirements"]["max_clearance_m"] = 1; },
           q + "max_clearance_m", "unknown key"},
      });
}
