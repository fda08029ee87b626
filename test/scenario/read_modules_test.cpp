// Tests of read_modules (scenarios/SCHEMA.md "Upper-stage modules"): a module's mass, placement,
// shapes and attachment points arrive in the Scenario as written (normals normalised, the
// defaults documented), and every bad value is reported with its path and rule.

#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"

namespace {

using nlohmann::json;

const char* const kBase = R"({
  "schema_version": 1,
  "name": "modules_base",
  "simulation": { "t_end_s": 10 },
  "upper_stage": {
    "mass_kg": 1000,
    "moi_kgm2": [1000, 1100, 900],
    "initial": { "orbit": { "altitude_m": 700000, "inclination_deg": 98 } },
    "modules": [
      { "name": "plate", "kind": "plate", "mass_kg": 40, "moi_kgm2": [5, 5, 9],
        "cog_body_m": [0, 0, 0.01],
        "placement": { "pos_us_m": [0, 0, 2.0], "quat_module_to_us_wxyz": [0.7071067811865476, 0, 0, 0.7071067811865476] },
        "shapes": [ { "type": "cylinder", "radius_m": 1.0, "height_m": 0.02 } ],
        "attachment_points": [
          { "name": "p0", "pos_m": [0.5, 0, 0.01], "normal": [0, 0, 2] },
          { "name": "p1", "pos_m": [-0.5, 0, 0.01], "normal": [0, 0, 1], "interface_radius_m": 0.2 } ] },
      { "name": "column", "mass_kg": 10, "moi_kgm2": [1, 1, 1] } ]
  }
})";

json base() { return json::parse(kBase); }
json& mod(json& j, int i) { return j["upper_stage"]["modules"][i]; }
const std::string kM = "/upper_stage/modules/";

}  // namespace

TEST_CASE("read_modules: modules arrive as written, with the documented defaults") {
  const mast::Scenario sc = mast::test::load_ok(base, [](json&) {});
  const auto& m = sc.upper_stage.modules;
  REQUIRE(m.size() == 2);
  CHECK(m[0].name == "plate");
  CHECK(m[0].kind == "plate");
  CHECK(m[0].mass.mass_kg == 40.0);
  CHECK(m[0].mass.cog_body_m.z() == 0.01);
  CHECK(m[0].placement.pos_m == mast::Vec3(0, 0, 2.0));
  // 90 deg about z: the module's x axis is the stage's y axis
  const mast::Vec3 x_us = m[0].placement.quat_child_to_parent * mast::Vec3::UnitX();
  CHECK(x_us.y() == doctest::Approx(1.0).epsilon(1e-12));
  REQUIRE(m[0].shapes.size() == 1);
  REQUIRE(m[0].points.size() == 2);
  CHECK(m[0].points[0].name == "p0");
  CHECK(m[0].points[0].normal == mast::Vec3(0, 0, 1));  // normalised
  CHECK(m[0].points[0].interface_radius_m == 0.5);      // the default
  CHECK(m[0].points[1].interface_radius_m == 0.2);
  // defaults of a bare module
  CHECK(m[1].kind == "generic");
  CHECK(m[1].placement.pos_m == mast::Vec3::Zero());
  CHECK(m[1].shapes.empty());
  CHECK(m[1].points.empty());
}

TEST_CASE("read_modules: bad modules are reported with their path and rule") {
  mast::test::run_loader_cases(
      base,
      {
          {"unknown kind", [](json& j) { mod(j, 0)["kind"] = "ring"; }, kM + "0/kind",
           "must be one of adapter, hex, plate, column, tower, generic (got \"ring\")"},
          {"duplicate module name", [](json& j) { mod(j, 1)["name"] = "plate"; }, kM + "1/name",
           "duplicate module name \"plate\""},
          {"empty name", [](json& j) { mod(j, 1)["name"] = ""; }, kM + "1/name", "empty"},
          {"no name", [](json& j) { mod(j, 1).erase("name"); }, kM + "1/name", "is required"},
          {"negative module mass", [](json& j) { mod(j, 1)["mass_kg"] = -1; }, kM + "1/mass_kg",
           "must be > 0 (got -1)"},
          {"placement not unit",
           [](json& j) { mod(j, 0)["placement"]["quat_module_to_us_wxyz"] = {1, 1, 0, 0}; },
           kM + "0/placement/quat_module_to_us_wxyz", "must be a unit quaternion"},
          {"unknown placement key", [](json& j) { mod(j, 0)["placement"]["pos_m"] = {0, 0, 0}; },
           kM + "0/placement/pos_m", "unknown key"},
          {"zero normal",
           [](json& j) { mod(j, 0)["attachment_points"][0]["normal"] = {0, 0, 0}; },
           kM + "0/attachment_points/0/normal", "must be a non-zero vector"},
          {"duplicate point",
           [](json& j) { mod(j, 0)["attachment_points"][1]["name"] = "p0"; },
           kM + "0/attachment_points/1/name", "duplicate attachment point \"p0\" in module \"plate\""},
          {"point without position",
           [](json& j) { mod(j, 0)["attachment_points"][1].erase("pos_m"); },
           kM + "0/attachment_points/1/pos_m", "is required"},
          {"zero interface radius",
           [](json& j) { mod(j, 0)["attachment_points"][1]["interface_radius_m"] = 0; },
           kM + "0/attachment_points/1/interface_radius_m", "must be > 0 (got 0)"},
          {"point not an object", [](json& j) { mod(j, 0)["attachment_points"][1] = 3; },
           kM + "0/attachment_points/1", "must be an object"},
          {"modules not an array", [](json& j) { j["upper_stage"]["modules"] = json::object(); },
           "/upper_stage/modules", "must be an array"},
      });
}
