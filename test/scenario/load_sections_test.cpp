// Tests of the loader's collision, requirements, epoch and atmosphere keys (scenarios/SCHEMA.md:
// "Top level", "Drag and the atmosphere", "Collision detection", "Requirements"). One bad
// scenario per rule, each checked for its JSON path, message and error count; then the valid
// base, its values in the Scenario, and the defaults.

#include <doctest/doctest.h>

#include "scenario/loader_checks.hpp"

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "environment/atmosphere.hpp"
#include "scenario/load_scenario.hpp"

using mast::test::all_errors;
using mast::test::has_error;
using mast::test::load;

namespace {

using mast::LoadResult;
using nlohmann::json;

// a valid scenario that sets every key of the four sections to a value other than its default
const char* const kBase = R"({
  "schema_version": 1,
  "name": "sections_base",
  "epoch_utc": "2026-06-21T12:00:00Z",
  "simulation": {
    "t_end_s": 100,
    "environment": {
      "gravity_model": "point_mass",
      "drag": true,
      "atmosphere": { "model": "harris_priester", "hp_exponent": 4 }
    }
  },
  "upper_stage": {
    "name": "us",
    "mass_kg": 1000,
    "moi_kgm2": [1000, 1100, 900],
    "drag_area_m2": 3,
    "initial": { "orbit": { "altitude_m": 700000, "inclination_deg": 98 } }
  },
  "payloads": [
    {
      "name": "sat",
      "mass_kg": 100,
      "moi_kgm2": [10, 11, 9],
      "attachment": { "point_us_m": [0, 0, 1], "normal_us": [0, 0, 1] },
      "separation": { "t_sep_s": 10, "actuators": [ { "model": "cosine", "f_max_n": 200, "k_npm": 10000 } ] }
    }
  ],
  "collision": {
    "threshold_m": 0.002,
    "continue_after_collision": true,
    "sphere_grace_period_s": 12.5,
    "sphere_growth_mps": 0.004,
    "flyby_distance_m": 20,
    "refine_dt_s": 0.0005,
    "near_distance_m": 8,
    "report_distance_m": 75,
    "min_step_s": 0.002
  },
  "requirements": {
    "min_clearance_m": 0.5,
    "min_separation_velocity_mps": 0.2,
    "max_tip_off_rate_dps": 3
  }
})";

json base() { return json::parse(kBase); }

using Case = mast::test::LoaderCase;

void run_cases(const std::vector<Case>& cases) { mast::test::run_loader_cases(base, cases); }

// loads a mutated base that must be valid
mast::Scenario load_ok(const std::function<void(json&)>& mutate) {
  return mast::test::load_ok(base, mutate);
}


json& col(json& j) { return j["collision"]; }
json& req(json& j) { return j["requirements"]; }
json& env(json& j) { return j["simulation"]["environment"]; }
json& atm(json& j) { return j["simulation"]["environment"]["atmosphere"]; }

// Julian date (TT) of a UTC calendar time, as the loader computes it
double jd_tt(double jd_utc) { return jd_utc + mast::kTtMinusUtc_s / 86400.0; }

}  // namespace

TEST_CASE("load_sections: the valid base loads") {
  const LoadResult r = load(base());
  REQUIRE_MESSAGE(r.ok(), all_errors(r));
  CHECK(r.errors.empty());
}

TEST_CASE("load_sections: /collision rules") {
  run_cases({
      {"collision not an object", [](json& j) { j["collision"] = 1; }, "/collision",
       "must be an object (got a number)"},
      {"threshold_m zero", [](json& j) { col(j)["threshold_m"] = 0; }, "/collision/threshold_m",
       "must be > 0 (got 0)"},
      {"threshold_m negative", [](json& j) { col(j)["threshold_m"] = -0.001; },
       "/collision/threshold_m", "must be > 0 (got -0.001)"},
      {"threshold_m not a number", [](json& j) { col(j)["threshold_m"] = "1mm"; },
       "/collision/threshold_m", "must be a number (got a string)"},
      {"continue_after_collision not a boolean",
       [](json& j) { col(j)["continue_after_collision"] = "yes"; },
       "/collision/continue_after_collision", "must be true or false (got a string)"},
      {"continue_after_collision a number",
       [](json& j) { col(j)["continue_after_collision"] = 1; },
       "/collision/continue_after_collision", "must be true or false (got a number)"},
      {"sphere_grace_period_s negative", [](json& j) { col(j)["sphere_grace_period_s"] = -1; },
       "/collision/sphere_grace_period_s", "must be >= 0 (got -1)"},
      {"sphere_grace_period_s not a number",
       [](json& j) { col(j)["sphere_grace_period_s"] = json::array(); },
       "/collision/sphere_grace_period_s", "must be a number (got an array)"},
      {"sphere_growth_mps negative", [](json& j) { col(j)["sphere_growth_mps"] = -0.1; },
       "/collision/sphere_growth_mps", "must be >= 0 (got -0.1)"},
      {"flyby_distance_m zero", [](json& j) { col(j)["flyby_distance_m"] = 0; },
       "/collision/flyby_distance_m", "must be > 0 (got 0)"},
      {"flyby_distance_m negative", [](json& j) { col(j)["flyby_distance_m"] = -10; },
       "/collision/flyby_distance_m", "must be > 0 (got -10)"},
      {"refine_dt_s zero", [](json& j) { col(j)["refine_dt_s"] = 0; }, "/collision/refine_dt_s",
       "must be in [1e-05, 1] (got 0)"},
      {"refine_dt_s below 1e-5", [](json& j) { col(j)["refine_dt_s"] = 5e-6; },
       "/collision/refine_dt_s", "must be in [1e-05, 1] (got 5e-06)"},
      {"refine_dt_s above 1", [](json& j) { col(j)["refine_dt_s"] = 1.5; },
       "/collision/refine_dt_s", "must be in [1e-05, 1] (got 1.5)"},
      {"near_distance_m zero", [](json& j) { col(j)["near_distance_m"] = 0; },
       "/collision/near_distance_m", "must be > 0 (got 0)"},
      {"report_distance_m negative", [](json& j) { col(j)["report_distance_m"] = -50; },
       "/collision/report_distance_m", "must be > 0 (got -50)"},
      {"min_step_s zero", [](json& j) { col(j)["min_step_s"] = 0; }, "/collision/min_step_s",
       "must be in [1e-05, 1] (got 0)"},
      {"min_step_s above 1", [](json& j) { col(j)["min_step_s"] = 2; }, "/collision/min_step_s",
       "must be in [1e-05, 1] (got 2)"},
      {"unknown key in collision", [](json& j) { col(j)["threshold_mm"] = 1; },
       "/collision/threshold_mm",
       "unknown key (known keys here: continue_after_collision, flyby_distance_m, min_step_s, "
       "near_distance_m, refine_dt_s, report_distance_m, sphere_grace_period_s, "
       "sphere_growth_cap_s, sphere_growth_mps, threshold_m)"},
      // every broken key is reported, not only the first
      {"two broken keys",
       [](json& j) {
         col(j)["threshold_m"] = 0;
         col(j)["min_step_s"] = 0;
       },
       "/collision/min_step_s", "must be in [1e-05, 1] (got 0)", 2},
  });

  // a duplicate key is reported with the path, and the last value is checked
  std::string text = base().dump();
  const std::string key = "\"threshold_m\":0.002";
  const auto at = text.find(key);
  REQUIRE(at != std::string::npos);
  text.replace(at, key.size(), "\"threshold_m\":0.002,\"threshold_m\":-1");
  const LoadResult r = mast::load_scenario_text(text);
  CHECK(r.errors.size() == 2);
  CHECK_ERROR(r, "/collision/threshold_m", "duplicate key (each key may appear once)");
  CHECK_ERROR(r, "/collision/threshold_m", "must be > 0 (got -1)");
}

TEST_CASE("load_sections: /requirements rules") {
  run_cases({
      {"requirements not an object", [](json& j) { j["requirements"] = json::array(); },
       "/requirements", "must be an object (got an array)"},
      {"min_clearance_m negative", [](json& j) { req(j)["min_clearance_m"] = -0.1; },
       "/requirements/min_clearance_m", "must be >= 0 (got -0.1)"},
      {"min_clearance_m not a number", [](json& j) { req(j)["min_clearance_m"] = "0.5 m"; },
       "/requirements/min_clearance_m", "must be a number (got a string)"},
      {"min_separation_velocity_mps negative",
       [](json& j) { req(j)["min_separation_velocity_mps"] = -1; },
       "/requirements/min_separation_velocity_mps", "must be >= 0 (got -1)"},
      {"min_separation_velocity_mps null",
       [](json& j) { req(j)["min_separation_velocity_mps"] = nullptr; },
       "/requirements/min_separation_velocity_mps", "must be a number (got null)"},
      {"max_tip_off_rate_dps zero", [](json& j) { req(j)["max_tip_off_rate_dps"] = 0; },
       "/requirements/max_tip_off_rate_dps", "must be > 0 (got 0)"},
      {"max_tip_off_rate_dps negative", [](json& j) { req(j)["max_tip_off_rate_dps"] = -3; },
       "/requirements/max_tip_off_rate_dps", "must be > 0 (got -3)"},
      {"unknown key in requirements", [](json& j) { req(j)["max_tip_off_rate_radps"] = 0.1; },
       "/requirements/max_tip_off_rate_radps",
       "unknown key (known keys here: max_tip_off_rate_dps, min_clearance_m, "
       "min_separation_velocity_mps)"},
  });
}

TEST_CASE("load_sections: /epoch_utc rules") {
  const std::string msg = "must be a UTC time like \"2026-06-21T12:00:00Z\" (got \"";
  auto epoch = [](const char* e) { return [e](json& j) { j["epoch_utc"] = e; }; };
  run_cases({
      {"epoch a number", [](json& j) { j["epoch_utc"] = 2461213.0; }, "/epoch_utc",
       "must be a string (got a number)"},
      {"empty", epoch(""), "/epoch_utc", msg + "\")"},
      {"another format", epoch("21/06/2026"), "/epoch_utc", msg + "21/06/2026\")"},
      {"date only", epoch("2026-06-21"), "/epoch_utc", msg + "2026-06-21\")"},
      {"no seconds", epoch("2026-06-21T12:00Z"), "/epoch_utc", msg + "2026-06-21T12:00Z\")"},
      {"space instead of T", epoch("2026-06-21 12:00:00Z"), "/epoch_utc",
       msg + "2026-06-21 12:00:00Z\")"},
      {"time zone offset", epoch("2026-06-21T12:00:00+02:00"), "/epoch_utc",
       msg + "2026-06-21T12:00:00+02:00\")"},
      {"lower-case z", epoch("2026-06-21T12:00:00z"), "/epoch_utc",
       msg + "2026-06-21T12:00:00z\")"},
      {"five-digit year", epoch("20261-06-21T12:00:00Z"), "/epoch_utc",
       msg + "20261-06-21T12:00:00Z\")"},
      {"month 0", epoch("2026-00-21T12:00:00Z"), "/epoch_utc", msg},
      {"month 13", epoch("2026-13-21T12:00:00Z"), "/epoch_utc", msg},
      {"day 0", epoch("2026-06-00T12:00:00Z"), "/epoch_utc", msg},
      {"day 32", epoch("2026-06-32T12:00:00Z"), "/epoch_utc", msg},
      {"hour 24", epoch("2026-06-21T24:00:00Z"), "/epoch_utc", msg},
      {"minute 60", epoch("2026-06-21T12:60:00Z"), "/epoch_utc", msg},
      {"second 61", epoch("2026-06-21T12:00:61Z"), "/epoch_utc", msg},
      {"negative second", epoch("2026-06-21T12:00:-1Z"), "/epoch_utc", msg},
  });
}

TEST_CASE("load_sections: /simulation/environment/atmosphere and drag rules") {
  run_cases({
      {"atmosphere not an object", [](json& j) { atm(j) = "exponential"; },
       "/simulation/environment/atmosphere", "must be an object (got a string)"},
      {"unknown model", [](json& j) { atm(j)["model"] = "msis"; },
       "/simulation/environment/atmosphere/model",
       "must be \"exponential\", \"harris_priester\" or \"nrlmsise00\" (got \"msis\")"},
      {"model is case-sensitive", [](json& j) { atm(j)["model"] = "Harris_Priester"; },
       "/simulation/environment/atmosphere/model",
       "must be \"exponential\", \"harris_priester\" or \"nrlmsise00\" (got \"Harris_Priester\")"},
      {"model not a string", [](json& j) { atm(j)["model"] = 2; },
       "/simulation/environment/atmosphere/model", "must be a string (got a number)"},
      {"hp_exponent below 2", [](json& j) { atm(j)["hp_exponent"] = 1.9; },
       "/simulation/environment/atmosphere/hp_exponent", "must be in [2, 6] (got 1.9)"},
      {"hp_exponent above 6", [](json& j) { atm(j)["hp_exponent"] = 6.5; },
       "/simulation/environment/atmosphere/hp_exponent", "must be in [2, 6] (got 6.5)"},
      {"hp_exponent not a number", [](json& j) { atm(j)["hp_exponent"] = "4"; },
       "/simulation/environment/atmosphere/hp_exponent", "must be a number (got a string)"},
      // the exponent is checked with the exponential model too
      {"hp_exponent out of range with exponential",
       [](json& j) {
         atm(j)["model"] = "exponential";
         atm(j)["hp_exponent"] = 0;
       },
       "/simulation/environment/atmosphere/hp_exponent", "must be in [2, 6] (got 0)"},
      {"unknown key in atmosphere", [](json& j) { atm(j)["f107"] = 150; },
       "/simulation/environment/atmosphere/f107",
       "unknown key (known keys here: ap_3hour, ap_daily, f107_avg_sfu, f107_sfu, hp_exponent, model)"},
      {"drag not a boolean", [](json& j) { env(j)["drag"] = "on"; },
       "/simulation/environment/drag", "must be true or false (got a string)"},
  });
}

TEST_CASE("load_sections: the values arrive in the Scenario") {
  const mast::Scenario sc = load_ok([](json&) {});
  const mast::CollisionSpec& c = sc.collision;
  CHECK(c.threshold_m == 0.002);
  CHECK(c.continue_after_collision);
  CHECK(c.sphere_grace_period_s == 12.5);
  CHECK(c.sphere_growth_mps == 0.004);
  CHECK(c.flyby_distance_m == 20.0);
  CHECK(c.refine_dt_s == 0.0005);
  CHECK(c.near_distance_m == 8.0);
  CHECK(c.report_distance_m == 75.0);
  CHECK(c.min_step_s == 0.002);
  const mast::RequirementsSpec& q = sc.requirements;
  REQUIRE(q.min_clearance_m);
  CHECK(*q.min_clearance_m == 0.5);
  REQUIRE(q.min_separation_velocity_mps);
  CHECK(*q.min_separation_velocity_mps == 0.2);
  REQUIRE(q.max_tip_off_rate_dps);
  CHECK(*q.max_tip_off_rate_dps == 3.0);  // kept in deg/s
  CHECK(sc.sim.drag);
  CHECK(sc.sim.atmosphere.model == mast::AtmosphereModel::kHarrisPriester);
  CHECK(sc.sim.atmosphere.hp_exponent == 4.0);
  // 2026-06-21 12:00 UTC is Julian date 2461213.0 UTC; the loader stores TT
  CHECK(sc.sim.atmosphere.epoch_julian_date == doctest::Approx(jd_tt(2461213.0)).epsilon(1e-15));
  CHECK(sc.upper_stage.drag.area_m2 == 3.0);
  CHECK(sc.upper_stage.drag.cd == 2.2);

  // the ends of the ranges, and zero where zero is allowed
  const mast::Scenario lo = load_ok([](json& j) {
    col(j)["refine_dt_s"] = 1e-5;
    col(j)["min_step_s"] = 1e-5;
    col(j)["sphere_grace_period_s"] = 0;
    col(j)["sphere_growth_mps"] = 0;
    req(j)["min_clearance_m"] = 0;
    req(j)["min_separation_velocity_mps"] = 0;
    atm(j)["hp_exponent"] = 2;
  });
  CHECK(lo.collision.refine_dt_s == 1e-5);
  CHECK(lo.collision.min_step_s == 1e-5);
  CHECK(lo.collision.sphere_grace_period_s == 0.0);
  CHECK(lo.collision.sphere_growth_mps == 0.0);
  REQUIRE(lo.requirements.min_clearance_m);
  CHECK(*lo.requirements.min_clearance_m == 0.0);
  REQUIRE(lo.requirements.min_separation_velocity_mps);
  CHECK(*lo.requirements.min_separation_velocity_mps == 0.0);
  CHECK(lo.sim.atmosphere.hp_exponent == 2.0);
  const mast::Scenario hi = load_ok([](json& j) {
    col(j)["refine_dt_s"] = 1;
    col(j)["min_step_s"] = 1;
    atm(j)["hp_exponent"] = 6;
    atm(j)["model"] = "exponential";
  });
  CHECK(hi.collision.refine_dt_s == 1.0);
  CHECK(hi.collision.min_step_s == 1.0);
  CHECK(hi.sim.atmosphere.hp_exponent == 6.0);
  CHECK(hi.sim.atmosphere.model == mast::AtmosphereModel::kExponential);

  // the accepted forms of the epoch: a fraction of a second, a leap second, no Z
  const mast::Scenario frac = load_ok([](json& j) { j["epoch_utc"] = "2024-02-29T06:30:15.5Z"; });
  CHECK(frac.sim.atmosphere.epoch_julian_date ==
        doctest::Approx(jd_tt(2460369.75 + 1815.5 / 86400.0)).epsilon(1e-15));
  const mast::Scenario j2000 = load_ok([](json& j) { j["epoch_utc"] = "2000-01-01T12:00:00Z"; });
  CHECK(j2000.sim.atmosphere.epoch_julian_date == doctest::Approx(jd_tt(2451545.0)).epsilon(1e-15));
  const mast::Scenario leap = load_ok([](json& j) { j["epoch_utc"] = "2016-12-31T23:59:60.5Z"; });
  CHECK(leap.sim.atmosphere.epoch_julian_date > jd_tt(2457754.5));
  const mast::Scenario no_z = load_ok([](json& j) { j["epoch_utc"] = "2026-06-21T12:00:00"; });
  CHECK(no_z.sim.atmosphere.epoch_julian_date == sc.sim.atmosphere.epoch_julian_date);

  // without the sections: the defaults
  const mast::Scenario def = load_ok([](json& j) {
    j.erase("collision");
    j.erase("requirements");
    j.erase("epoch_utc");
    env(j).erase("atmosphere");
    env(j).erase("drag");
  });
  const mast::CollisionSpec d;
  CHECK(def.collision.threshold_m == 1e-3);
  CHECK(def.collision.threshold_m == d.threshold_m);
  CHECK_FALSE(def.collision.continue_after_collision);
  CHECK(def.collision.sphere_grace_period_s == 25.0);
  CHECK(def.collision.sphere_growth_mps == 0.001);
  CHECK(def.collision.flyby_distance_m == 10.0);
  CHECK(def.collision.refine_dt_s == 1e-3);
  CHECK(def.collision.near_distance_m == 5.0);
  CHECK(def.collision.report_distance_m == 50.0);
  CHECK(def.collision.min_step_s == 1e-3);
  CHECK_FALSE(def.requirements.min_clearance_m);
  CHECK_FALSE(def.requirements.min_separation_velocity_mps);
  CHECK_FALSE(def.requirements.max_tip_off_rate_dps);
  CHECK_FALSE(def.sim.drag);
  CHECK(def.sim.atmosphere.model == mast::AtmosphereModel::kExponential);
  CHECK(def.sim.atmosphere.hp_exponent == 2.0);
  CHECK(def.sim.atmosphere.epoch_julian_date == 2451545.0);  // J2000, TT
  // empty objects are all defaults too
  const mast::Scenario empty = load_ok([](json& j) {
    j["collision"] = json::object();
    j["requirements"] = json::object();
    atm(j) = json::object();
  });
  CHECK(empty.collision.threshold_m == 1e-3);
  CHECK(empty.collision.report_distance_m == 50.0);
  CHECK_FALSE(empty.requirements.min_clearance_m);
  CHECK(empty.sim.atmosphere.model == mast::AtmosphereModel::kExponential);
}

// Epochs that are not valid UTC times are refused (these were once accepted).
TEST_CASE("load_sections: invalid calendar epochs are refused") {
  for (const std::string e : {"2026-02-31T12:00:00Z",      // no 31 February
                              "2025-02-29T00:00:00Z",      // not a leap year
                              "2026-06-21T-1:00:00Z",      // negative hour
                              "2026-06-21T12:-5:00Z",      // negative minute
                              "2026-06-21T12:00:nanZ",     // NaN seconds
                              "2026-06-21T12:00:00Zjunk",  // characters after the Z
                              "2026-06-21T12:00:00.Z"}) {  // a dot without digits
    INFO("epoch " << e);
    json j = base();
    j["epoch_utc"] = e;
    const LoadResult r = load(j);
    CHECK_ERROR(r, "/epoch_utc", "must be a UTC time like");
  }
  // and real ones load: a leap day, a fraction of a second
  for (const std::string e : {"2024-02-29T23:59:59Z", "2026-06-21T12:00:00.25Z"}) {
    INFO("epoch " << e);
    json j = base();
    j["epoch_utc"] = e;
    CHECK_MESSAGE(load(j).ok(), all_errors(load(j)));
  }
}
