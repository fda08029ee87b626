// Tests of the atmosphere keys (scenarios/SCHEMA.md, "Drag and the atmosphere"): the
// NRLMSISE-00 model and its space-weather inputs, each bad value reported with its JSON path.

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "environment/atmosphere.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"

namespace {

using nlohmann::json;

const char* const kBase = R"({
  "schema_version": 1,
  "name": "atmosphere_base",
  "epoch_utc": "2026-03-21T06:00:00Z",
  "simulation": {
    "t_end_s": 100,
    "environment": {
      "drag": true,
      "earth_rotation_angle_at_epoch_deg": 30,
      "atmosphere": { "model": "nrlmsise00", "f107_sfu": 180, "f107_avg_sfu": 160,
                      "ap_daily": 12, "ap_3hour": [10, 12, 15, 20, 9, 7] }
    }
  },
  "upper_stage": {
    "mass_kg": 1000,
    "moi_kgm2": [1000, 1100, 900],
    "drag_area_m2": 3,
    "initial": { "orbit": { "altitude_m": 500000, "inclination_deg": 51 } }
  }
})";

json base() {
  return json::parse(kBase);
}
json& atm(json& j) {
  return j["simulation"]["environment"]["atmosphere"];
}
const std::string kAtm = "/simulation/environment/atmosphere/";

}  // namespace

TEST_CASE("read_atmosphere: the nrlmsise00 keys arrive in the Scenario") {
  const mast::Scenario sc = mast::test::load_ok(base, [](json&) {});
  const mast::AtmosphereSpec& a = sc.sim.atmosphere;
  CHECK(a.model == mast::AtmosphereModel::kNrlmsise00);
  CHECK(a.space_weather.f107_sfu == 180.0);
  CHECK(a.space_weather.f107_avg_sfu == 160.0);
  CHECK(a.space_weather.ap_daily == 12.0);
  CHECK(a.space_weather.use_ap_3hour);
  CHECK(a.space_weather.ap_3hour[3] == 20.0);
  CHECK(a.space_weather.ap_3hour[5] == 7.0);
  // the longitude of the model comes from the environment's earth rotation
  CHECK(a.earth_angle_at_epoch_rad == doctest::Approx(30.0 * mast::kDegToRad));
  CHECK(a.earth_rotation_rate_radps == sc.sim.gravity.earth.rotation_rate_radps);

  // defaults: moderate activity, daily ap only
  const mast::Scenario d = mast::test::load_ok(base, [](json& j) {
    atm(j) = json::object();
    atm(j)["model"] = "nrlmsise00";
  });
  CHECK(d.sim.atmosphere.space_weather.f107_sfu == 150.0);
  CHECK(d.sim.atmosphere.space_weather.f107_avg_sfu == 150.0);
  CHECK(d.sim.atmosphere.space_weather.ap_daily == 4.0);
  CHECK_FALSE(d.sim.atmosphere.space_weather.use_ap_3hour);

  // the ends of the ranges
  const mast::Scenario e = mast::test::load_ok(base, [](json& j) {
    atm(j)["f107_sfu"] = 50;
    atm(j)["f107_avg_sfu"] = 500;
    atm(j)["ap_daily"] = 0;
    atm(j)["ap_3hour"] = json::array({0, 400, 0, 400, 0, 400});
  });
  CHECK(e.sim.atmosphere.space_weather.f107_sfu == 50.0);
  CHECK(e.sim.atmosphere.space_weather.ap_3hour[1] == 400.0);
}

TEST_CASE("read_atmosphere: bad space weather is reported with its path") {
  mast::test::run_loader_cases(
      base, {
                {"flux below the model's range", [](json& j) { atm(j)["f107_sfu"] = 20; },
                 kAtm + "f107_sfu", "must be in [50, 500] (got 20)"},
                {"mean flux above it", [](json& j) { atm(j)["f107_avg_sfu"] = 900; },
                 kAtm + "f107_avg_sfu", "must be in [50, 500] (got 900)"},
                {"flux not a number", [](json& j) { atm(j)["f107_sfu"] = "150"; },
                 kAtm + "f107_sfu", "must be a number (got a string)"},
                {"negative ap", [](json& j) { atm(j)["ap_daily"] = -1; }, kAtm + "ap_daily",
                 "must be in [0, 400] (got -1)"},
                {"ap above 400", [](json& j) { atm(j)["ap_daily"] = 401; }, kAtm + "ap_daily",
                 "must be in [0, 400] (got 401)"},
                {"3-hour history too short",
                 [](json& j) {
                   atm(j)["ap_3hour"] = json::array({1, 2, 3});
                 },
                 kAtm + "ap_3hour", "must be an array of 6 numbers (got 3 elements)"},
                {"3-hour history not an array", [](json& j) { atm(j)["ap_3hour"] = 5; },
                 kAtm + "ap_3hour", "must be an array (got a number)"},
                {"3-hour value out of range",
                 [](json& j) {
                   atm(j)["ap_3hour"] = json::array({1, 2, -1, 4, 5, 6});
                 },
                 kAtm + "ap_3hour/2", "must be in [0, 400] (got -1)"},
                {"3-hour value not a number",
                 [](json& j) {
                   atm(j)["ap_3hour"] = json::array({1, 2, 3, "x", 5, 6});
                 },
                 kAtm + "ap_3hour/3", "must be a number"},
                // checked with the other models too
                {"checked with exponential",
                 [](json& j) {
                   atm(j)["model"] = "exponential";
                   atm(j)["ap_daily"] = 1000;
                 },
                 kAtm + "ap_daily", "must be in [0, 400] (got 1000)"},
            });
}
