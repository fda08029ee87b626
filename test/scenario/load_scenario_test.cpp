// Tests of the scenario loader (schema v1, scenarios/SCHEMA.md): one bad scenario per rule,
// each checked for its JSON path and message; the valid base and its conversion to SI units.

#include "scenario/load_scenario.hpp"

#include <doctest/doctest.h>

#include "scenario/loader_checks.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/orbital_elements.hpp"

using mast::test::all_errors;
using mast::test::has_error;
using mast::test::load;

namespace {

using mast::LoadResult;
using nlohmann::json;

// a valid scenario that uses every key of schema v1 (except the alternatives semi_major_axis_m,
// arg_latitude_deg and state_eci, which the tests put in)
const char* const kBase = R"({
  "schema_version": 1,
  "name": "loader_base",
  "description": "every key of schema v1",
  "simulation": {
    "t_end_s": 100,
    "output_dt_s": 5,
    "step": {
      "coast_dt_s": 0.5,
      "reference_dt_s": 0.25,
      "max_rotation_per_substep_deg": 0.5,
      "rectify_distance_m": 5000
    },
    "environment": {
      "gravity_model": "j2",
      "drag": false,
      "earth_rotation_angle_at_epoch_deg": 90,
      "earth": {
        "mu_m3ps2": 3.986e14,
        "radius_m": 6378000,
        "j2": 1.08e-3,
        "j3": -2.5e-6,
        "rotation_rate_radps": 7.29e-5
      }
    }
  },
  "upper_stage": {
    "name": "us",
    "mass_kg": 1000,
    "cog_body_m": [0, 0, 1],
    "moi_kgm2": [1000, 1100, 900],
    "poi_kgm2": [10, -5, 3],
    "cd": 2.0,
    "drag_area_m2": 4,
    "initial": {
      "orbit": {
        "altitude_m": 700000,
        "eccentricity": 0.001,
        "inclination_deg": 98,
        "raan_deg": 30,
        "arg_perigee_deg": 45,
        "true_anomaly_deg": 10
      },
      "attitude": { "frame": "eci", "quat_body_to_frame_wxyz": [0.5, 0.5, 0.5, 0.5] },
      "rate_body_dps": [1, 2, 3]
    }
  },
  "payloads": [
    {
      "name": "sat_a",
      "mass_kg": 100,
      "cog_body_m": [0, 0, 0.4],
      "moi_kgm2": [10, 11, 9],
      "poi_kgm2": [0.1, 0, 0],
      "cd": 2.2,
      "drag_area_m2": 1,
      "attachment": {
        "point_us_m": [0, 0, 2],
        "normal_us": [0, 0, 2],
        "interface_payload_m": [0, 0, -0.1],
        "quat_payload_to_us_wxyz": [0, 0, 0, 1.0005]
      },
      "separation": { "t_sep_s": 50 }
    },
    {
      "name": "sat_b",
      "mass_kg": 5,
      "moi_kgm2": [0.05, 0.05, 0.04],
      "initial_lvlh": {
        "pos_m": [1, 2, 3],
        "vel_mps": [0.1, 0.2, 0.3],
        "quat_body_to_lvlh_wxyz": [0, 1, 0, 0],
        "rate_body_dps": [0, 0, 90]
      }
    }
  ]
})";

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// the base; its attachment quaternion has norm 1.0005 (within 1e-3 of 1: accepted, normalised)
json base() {
  return json::parse(kBase);
}

// replaces the one occurrence of `from` in text (REQUIREs that there is exactly one)
std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, "no '" << from << "' in " << text);
  REQUIRE_MESSAGE(text.find(from, at + 1) == std::string::npos, "'" << from << "' twice");
  return text.replace(at, from.size(), to);
}
std::string replace_once(const json& j, const std::string& from, const std::string& to) {
  return replace_once(j.dump(), from, to);
}

using Case = mast::test::LoaderCase;

void run_cases(const std::vector<Case>& cases) { mast::test::run_loader_cases(base, cases); }

json& us(json& j) {
  return j["upper_stage"];
}
json& orbit(json& j) {
  return j["upper_stage"]["initial"]["orbit"];
}
json& pl(json& j, int i) {
  return j["payloads"][i];
}

}  // namespace

TEST_CASE("loader: the valid base loads, in SI units") {
  const LoadResult r = load(base());
  REQUIRE_MESSAGE(r.ok(), all_errors(r));
  CHECK(r.errors.empty());
  const mast::Scenario& sc = *r.scenario;
  const double d2r = kDeg;

  CHECK(sc.schema_version == 1);
  CHECK(sc.name == "loader_base");
  CHECK(sc.description == "every key of schema v1");

  CHECK(sc.sim.t_end_s == 100.0);
  CHECK(sc.sim.output_dt_s == 5.0);
  CHECK(sc.sim.step.coast_dt_s == 0.5);
  CHECK(sc.sim.step.reference_dt_s == 0.25);
  CHECK(sc.sim.step.max_rotation_per_substep_rad == doctest::Approx(0.5 * d2r));
  CHECK(sc.sim.step.rectify_distance_m == 5000.0);
  CHECK(sc.sim.gravity.model == mast::GravityModel::kJ2);
  CHECK_FALSE(sc.sim.drag);
  CHECK(sc.sim.earth_angle_at_epoch_rad == doctest::Approx(kPi / 2));
  CHECK(sc.sim.gravity.earth.mu_m3ps2 == 3.986e14);
  CHECK(sc.sim.gravity.earth.radius_m == 6378000.0);
  CHECK(sc.sim.gravity.earth.j2 == 1.08e-3);
  CHECK(sc.sim.gravity.earth.j3 == -2.5e-6);
  CHECK(sc.sim.gravity.earth.rotation_rate_radps == 7.29e-5);

  const mast::UpperStageSpec& u = sc.upper_stage;
  CHECK(u.name == "us");
  CHECK(u.mass.mass_kg == 1000.0);
  CHECK(u.mass.cog_body_m.isApprox(mast::Vec3(0, 0, 1)));
  // poi_kgm2 = [Ixy, Ixz, Iyz] are the tensor's off-diagonal entries, used as given
  CHECK(u.mass.inertia_cog_kgm2(0, 0) == 1000.0);
  CHECK(u.mass.inertia_cog_kgm2(1, 1) == 1100.0);
  CHECK(u.mass.inertia_cog_kgm2(2, 2) == 900.0);
  CHECK(u.mass.inertia_cog_kgm2(0, 1) == 10.0);
  CHECK(u.mass.inertia_cog_kgm2(1, 0) == 10.0);
  CHECK(u.mass.inertia_cog_kgm2(0, 2) == -5.0);
  CHECK(u.mass.inertia_cog_kgm2(1, 2) == 3.0);
  CHECK(u.drag.cd == 2.0);
  CHECK(u.drag.area_m2 == 4.0);
  CHECK(u.initial_attitude_frame == mast::AttitudeFrame::kEci);
  CHECK(u.initial_quat_body_to_frame.w() == doctest::Approx(0.5));
  CHECK(u.initial_quat_body_to_frame.z() == doctest::Approx(0.5));
  CHECK(u.initial_rate_body_radps.isApprox(mast::Vec3(1, 2, 3) * d2r));

  // altitude -> semi-major axis over the scenario's own Earth radius; degrees -> radians
  const mast::OrbitalElements el = mast::state_to_elements(u.initial_eci, 3.986e14);
  CHECK(el.semi_major_axis_m == doctest::Approx(6378000.0 + 700000.0).epsilon(1e-9));
  CHECK(el.eccentricity == doctest::Approx(0.001).epsilon(1e-6));
  CHECK(el.inclination_rad == doctest::Approx(98 * d2r).epsilon(1e-9));
  CHECK(el.raan_rad == doctest::Approx(30 * d2r).epsilon(1e-9));
  CHECK(el.arg_perigee_rad == doctest::Approx(45 * d2r).epsilon(1e-6));
  CHECK(el.true_anomaly_rad == doctest::Approx(10 * d2r).epsilon(1e-6));
  const double a = 7078000.0, e = 0.001;
  CHECK(u.initial_eci.pos_m.norm() ==
        doctest::Approx(a * (1 - e * e) / (1 + e * std::cos(10 * d2r))).epsilon(1e-12));

  REQUIRE(sc.payloads.size() == 2);
  const mast::PayloadSpec& pa = sc.payloads[0];
  CHECK(pa.name == "sat_a");
  CHECK(pa.mass.mass_kg == 100.0);
  CHECK(pa.mass.inertia_cog_kgm2(0, 1) == doctest::Approx(0.1));
  CHECK(pa.drag.area_m2 == 1.0);
  REQUIRE(pa.attachment.has_value());
  CHECK_FALSE(pa.free_initial.has_value());
  CHECK(pa.attachment->point_us_m.isApprox(mast::Vec3(0, 0, 2)));
  CHECK(pa.attachment->normal_us.isApprox(mast::Vec3(0, 0, 1)));  // normalised
  CHECK(pa.attachment->interface_payload_m.isApprox(mast::Vec3(0, 0, -0.1)));
  CHECK(pa.attachment->quat_payload_to_us.norm() == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(pa.attachment->quat_payload_to_us.z() == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(pa.separation.t_sep_s == 50.0);

  const mast::PayloadSpec& pb = sc.payloads[1];
  CHECK(pb.name == "sat_b");
  REQUIRE(pb.free_initial.has_value());
  CHECK_FALSE(pb.attachment.has_value());
  CHECK(pb.free_initial->pos_lvlh_m.isApprox(mast::Vec3(1, 2, 3)));
  CHECK(pb.free_initial->vel_lvlh_mps.isApprox(mast::Vec3(0.1, 0.2, 0.3)));
  CHECK(pb.free_initial->quat_body_to_lvlh.x() == doctest::Approx(1.0));
  CHECK(pb.free_initial->rate_body_radps.isApprox(mast::Vec3(0, 0, kPi / 2)));
  // defaults of optional keys
  CHECK(pb.mass.cog_body_m.isZero());
  CHECK(pb.mass.inertia_cog_kgm2(0, 1) == 0.0);
  CHECK(pb.drag.cd == 2.2);
  CHECK(pb.drag.area_m2 == 0.0);
}

TEST_CASE("loader: defaults of a minimal scenario") {
  const json j = json::parse(R"({
    "schema_version": 1, "name": "minimal",
    "simulation": { "t_end_s": 10 },
    "upper_stage": { "mass_kg": 10, "moi_kgm2": [1, 1, 1],
                     "initial": { "orbit": { "altitude_m": 500000, "inclination_deg": 0 } } }
  })");
  const LoadResult r = load(j);
  REQUIRE_MESSAGE(r.ok(), all_errors(r));
  const mast::Scenario& sc = *r.scenario;
  const mast::EarthConstants earth;
  CHECK(sc.description.empty());
  CHECK(sc.payloads.empty());
  CHECK(sc.sim.output_dt_s == 10.0);
  CHECK(sc.sim.step.coast_dt_s == 1.0);
  CHECK(sc.sim.step.reference_dt_s == 0.5);
  CHECK(sc.sim.step.max_rotation_per_substep_rad == 0.01);
  CHECK(sc.sim.step.rectify_distance_m == 10000.0);
  CHECK(sc.sim.gravity.model == mast::GravityModel::kJ3);
  CHECK(sc.sim.gravity.earth.mu_m3ps2 == earth.mu_m3ps2);
  CHECK(sc.sim.gravity.earth.radius_m == earth.radius_m);
  CHECK(sc.sim.earth_angle_at_epoch_rad == 0.0);
  CHECK(sc.upper_stage.name == "upper_stage");
  CHECK(sc.upper_stage.initial_attitude_frame == mast::AttitudeFrame::kLvlh);
  CHECK(sc.upper_stage.initial_quat_body_to_frame.w() == 1.0);
  CHECK(sc.upper_stage.initial_rate_body_radps.isZero());
  CHECK(sc.upper_stage.mass.cog_body_m.isZero());
  // circular equatorial, true anomaly 0: on the ECI x axis at R + altitude
  CHECK(sc.upper_stage.initial_eci.pos_m.x() == doctest::Approx(earth.radius_m + 500000.0));
  CHECK(std::abs(sc.upper_stage.initial_eci.pos_m.y()) < 1e-6);
  CHECK(sc.upper_stage.initial_eci.vel_mps.norm() ==
        doctest::Approx(std::sqrt(earth.mu_m3ps2 / (earth.radius_m + 500000.0))));
}

TEST_CASE("loader: orbit alternatives (semi-major axis, argument of latitude, state_eci)") {
  SUBCASE("semi_major_axis_m and arg_latitude_deg") {
    json j = base();
    orbit(j).erase("altitude_m");
    orbit(j).erase("true_anomaly_deg");
    orbit(j)["semi_major_axis_m"] = 7000000.0;
    orbit(j)["arg_latitude_deg"] = 100.0;
    const LoadResult r = load(j);
    REQUIRE_MESSAGE(r.ok(), all_errors(r));
    const auto el = mast::state_to_elements(r.scenario->upper_stage.initial_eci, 3.986e14);
    CHECK(el.semi_major_axis_m == doctest::Approx(7000000.0).epsilon(1e-9));
    // argument of latitude = arg_perigee + true anomaly: 100 = 45 + 55
    CHECK(el.true_anomaly_rad == doctest::Approx(55 * kPi / 180).epsilon(1e-6));
  }
  SUBCASE("state_eci is taken as given") {
    json j = base();
    us(j)["initial"].erase("orbit");
    us(j)["initial"]["state_eci"] = {{"pos_m", {7000000.0, 1.0, 2.0}},
                                     {"vel_mps", {0.0, 7546.0, 10.0}}};
    const LoadResult r = load(j);
    REQUIRE_MESSAGE(r.ok(), all_errors(r));
    CHECK(r.scenario->upper_stage.initial_eci.pos_m.isApprox(mast::Vec3(7000000.0, 1.0, 2.0)));
    CHECK(r.scenario->upper_stage.initial_eci.vel_mps.isApprox(mast::Vec3(0.0, 7546.0, 10.0)));
  }
  SUBCASE("attitude frame lvlh") {
    json j = base();
    us(j)["initial"]["attitude"]["frame"] = "lvlh";
    const LoadResult r = load(j);
    REQUIRE_MESSAGE(r.ok(), all_errors(r));
    CHECK(r.scenario->upper_stage.initial_attitude_frame == mast::AttitudeFrame::kLvlh);
  }
  SUBCASE("gravity models") {
    for (const auto& [name, model] :
         {std::pair{"point_mass", mast::GravityModel::kPointMass},
          std::pair{"j2", mast::GravityModel::kJ2}, std::pair{"j3", mast::GravityModel::kJ3}}) {
      json j = base();
      j["simulation"]["environment"]["gravity_model"] = name;
      const LoadResult r = load(j);
      REQUIRE_MESSAGE(r.ok(), all_errors(r));
      CHECK(r.scenario->sim.gravity.model == model);
    }
  }
}

TEST_CASE("loader: the shipped scenario loads from its file") {
  const LoadResult r =
      mast::load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/separation_demo.json");
  REQUIRE_MESSAGE(r.ok(), all_errors(r));
  CHECK(r.scenario->payloads.size() == 6);
  CHECK(r.scenario->dispensers.size() == 1);
  CHECK(r.scenario->sim.gravity.model == mast::GravityModel::kJ3);
  // the CubeSats' times come from their sequence
  CHECK(r.scenario->payloads[3].separation.t_sep_s == 4750.0);
  CHECK(r.scenario->payloads[3].separation.sequence == "dispenser_a");
}

TEST_CASE("loader: files that cannot be read") {
  SUBCASE("missing file") {
    const LoadResult r = mast::load_scenario_file(std::string(MAST_BINARY_DIR) + "/no/such.json");
    CHECK_FALSE(r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].path.empty());
    CHECK(r.errors[0].message.find("no such file") != std::string::npos);
    CHECK(r.errors[0].message.find("no/such.json") != std::string::npos);
  }
  SUBCASE("directory") {
    const LoadResult r = mast::load_scenario_file(MAST_BINARY_DIR);
    CHECK_FALSE(r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].message.find("is a directory") != std::string::npos);
  }
  SUBCASE("an endless device is refused before a byte is read: only regular files are read") {
    if (!std::filesystem::exists("/dev/zero")) return;
    const LoadResult r = mast::load_scenario_file("/dev/zero");
    CHECK_FALSE(r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].message.find("it is a character device, not a regular file") !=
          std::string::npos);
  }
  SUBCASE("a file larger than the limit is refused") {
    const std::filesystem::path dir = std::filesystem::path(MAST_BINARY_DIR) / "test_tmp";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "loader_too_large.json").string();
    std::filesystem::remove(path);
    {
      std::ofstream f(path, std::ios::binary);
      f << ' ';
    }
    std::filesystem::resize_file(path, mast::kMaxScenarioBytes + 1);  // sparse
    const LoadResult r = mast::load_scenario_file(path);
    CHECK_FALSE(r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].message.find("too large (more than 67108864 bytes)") != std::string::npos);
    std::filesystem::remove(path);
  }
  SUBCASE("a file's text is loaded like the same text") {
    const std::filesystem::path dir = std::filesystem::path(MAST_BINARY_DIR) / "test_tmp";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "loader_bad_mass.json").string();
    json j = base();
    us(j)["mass_kg"] = -1;
    std::ofstream(path) << j.dump(2);
    const LoadResult r = mast::load_scenario_file(path);
    CHECK_ERROR(r, "/upper_stage/mass_kg", "must be > 0 (got -1)");
    CHECK(r.errors.size() == 1);
  }
}

TEST_CASE("loader: malformed JSON names line and column") {
  const std::string text = "{\n  \"schema_version\": 1,\n  \"name\": oops\n}\n";
  const LoadResult r = mast::load_scenario_text(text);
  CHECK_FALSE(r.ok());
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].path.empty());
  CHECK(r.errors[0].message.find("malformed JSON at line 3, column 11") != std::string::npos);
  CHECK(r.errors[0].message.find("syntax error") != std::string::npos);
  // nlohmann's own "[json.exception...]" prefix is not shown
  CHECK(r.errors[0].message.find("json.exception") == std::string::npos);

  for (const std::string& bad :
       {std::string(""), std::string("   \n\t"), std::string("{"), std::string("{\"a\": 1,}"),
        std::string("{} {}"), std::string("{\"a\": 1} x"), std::string("{'a': 1}"),
        std::string("{\"a\": 1 // comment\n}"), std::string("{\"a\": \"\xff\"}"),
        std::string("{\"a\": 01}"), std::string("{\"a\": .5}")}) {
    INFO("text: " << bad);
    const LoadResult rb = mast::load_scenario_text(bad);
    CHECK_FALSE(rb.ok());
    REQUIRE(rb.errors.size() == 1);
    CHECK(rb.errors[0].message.find("malformed JSON at line ") == 0);
  }
  // line counting over several lines
  const LoadResult r2 = mast::load_scenario_text("{\n\n\n\n  \"a\": [1, 2,, 3]\n}");
  REQUIRE(r2.errors.size() == 1);
  CHECK(r2.errors[0].message.find("line 5, column 14") != std::string::npos);
}

TEST_CASE("loader: NaN-like tokens are malformed JSON") {
  for (const char* token : {"NaN", "nan", "Infinity", "-Infinity", "inf", "-inf", "+1"}) {
    INFO("token: " << token);
    const LoadResult r = mast::load_scenario_text(
        replace_once(base(), "\"mass_kg\":1000", std::string("\"mass_kg\":") + token));
    CHECK_FALSE(r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].message.find("malformed JSON") == 0);
  }
}

TEST_CASE("loader: numbers that do not fit in a double are errors, not crashes") {
  // nlohmann reports these as out_of_range 406, not as a parse_error
  const std::string digits400 = "1" + std::string(400, '0');
  for (const std::string& number :
       {std::string("1e400"), std::string("-1e400"), digits400, std::string("1.5E+309")}) {
    INFO("number: " << number);
    const LoadResult r =
        mast::load_scenario_text(replace_once(base(), "\"mass_kg\":1000", "\"mass_kg\":" + number));
    CHECK_FALSE(r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK_ERROR(r, "/upper_stage/mass_kg", "is out of range");
    CHECK(r.errors[0].message.find("line 1") != std::string::npos);
  }
  // inside an array: the path names the element
  const LoadResult ra = mast::load_scenario_text(
      replace_once(base(), "\"moi_kgm2\":[10,11,9]", "\"moi_kgm2\":[10,1e999,9]"));
  CHECK_ERROR(ra, "/payloads/0/moi_kgm2/1", "number 1e999 is out of range");
  // an underflow parses as 0, which the rule then rejects
  const LoadResult ru =
      mast::load_scenario_text(replace_once(base(), "\"mass_kg\":1000", "\"mass_kg\":1e-400"));
  CHECK_ERROR(ru, "/upper_stage/mass_kg", "must be > 0 (got 0)");
  CHECK(ru.errors.size() == 1);
  // an integer beyond int64 for an integer key
  json j = base();
  j["schema_version"] = 18446744073709551615ull;
  const LoadResult rv = load(j);
  CHECK_ERROR(rv, "/schema_version", "out of range");
  CHECK(rv.errors.size() == 1);
}

TEST_CASE("loader: deep nesting is an error, not a crash") {
  SUBCASE("10000 nested arrays") {
    const std::string text = std::string(10000, '[') + std::string(10000, ']');
    const LoadResult r = mast::load_scenario_text(text);
    CHECK_FALSE(r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].message.find("nesting deeper than 64") != std::string::npos);
  }
  SUBCASE("10000 nested objects, unterminated") {
    std::string text;
    for (int i = 0; i < 10000; ++i) text += "{\"a\":";
    const LoadResult r = mast::load_scenario_text(text);
    CHECK_FALSE(r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].message.find("nesting deeper than 64") != std::string::npos);
  }
  SUBCASE("deep inside a scenario: the path says where") {
    const LoadResult r = mast::load_scenario_text(
        replace_once(base(), "\"description\":\"every key of schema v1\"",
                     "\"description\":" + std::string(100000, '[') + std::string(100000, ']')));
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].path.rfind("/description/0/0/", 0) == 0);
    CHECK(r.errors[0].message.find("nesting deeper than 64") != std::string::npos);
  }
  SUBCASE("64 levels are still read (and then checked)") {
    const std::string text = std::string(64, '[') + std::string(64, ']');
    const LoadResult r = mast::load_scenario_text(text);
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].message.find("must be a JSON object") != std::string::npos);
    const LoadResult r65 = mast::load_scenario_text(std::string(65, '[') + std::string(65, ']'));
    REQUIRE(r65.errors.size() == 1);
    CHECK(r65.errors[0].message.find("nesting deeper") != std::string::npos);
  }
}

TEST_CASE("loader: the root must be an object") {
  for (const char* text : {"[]", "[1, 2]", "\"scenario\"", "42", "true", "null"}) {
    INFO("text: " << text);
    const LoadResult r = mast::load_scenario_text(text);
    CHECK_FALSE(r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].path.empty());
    CHECK(r.errors[0].message.find("must be a JSON object") != std::string::npos);
  }
  const LoadResult r = mast::load_scenario_text("[1]");
  CHECK(r.errors[0].message.find("(got an array)") != std::string::npos);
}

TEST_CASE("loader: duplicate keys are errors, reported with the other errors") {
  SUBCASE("top level") {
    const LoadResult r = mast::load_scenario_text(
        replace_once(base(), "\"name\":\"loader_base\"", "\"name\":\"a\",\"name\":\"b\""));
    CHECK_ERROR(r, "/name", "duplicate key");
    CHECK(r.errors.size() == 1);
  }
  SUBCASE("inside a payload, and one more error elsewhere") {
    const std::string text = replace_once(base(), "\"mass_kg\":5", "\"mass_kg\":5,\"mass_kg\":6");
    const LoadResult r =
        mast::load_scenario_text(replace_once(text, "\"t_end_s\":100", "\"t_end_s\":-1"));
    CHECK_ERROR(r, "/payloads/1/mass_kg", "duplicate key");
    CHECK_ERROR(r, "/simulation/t_end_s", "must be > 0");
    CHECK(r.errors.size() == 2);
  }
  SUBCASE("keys are escaped as JSON Pointer tokens") {
    const LoadResult r = mast::load_scenario_text(
        replace_once(base(), "\"t_end_s\":100", "\"t_end_s\":100,\"a/b~\":1,\"a/b~\":2"));
    CHECK_ERROR(r, "/simulation/a~1b~0", "duplicate key");
    CHECK_ERROR(r, "/simulation/a~1b~0", "unknown key");
    CHECK(r.errors.size() == 2);
  }
}

TEST_CASE("loader: top level") {
  run_cases({
      {"schema_version missing", [](json& j) { j.erase("schema_version"); }, "/schema_version",
       "is required"},
      {"schema_version 2", [](json& j) { j["schema_version"] = 2; }, "/schema_version",
       "must be 1 (got 2)"},
      {"schema_version 0", [](json& j) { j["schema_version"] = 0; }, "/schema_version",
       "must be 1 (got 0)"},
      {"schema_version string", [](json& j) { j["schema_version"] = "1"; }, "/schema_version",
       "must be an integer (got a string)"},
      {"schema_version 1.0", [](json& j) { j["schema_version"] = 1.0; }, "/schema_version",
       "must be an integer (got 1.0)"},
      {"name missing", [](json& j) { j.erase("name"); }, "/name", "is required"},
      {"name empty", [](json& j) { j["name"] = ""; }, "/name", "must not be empty"},
      {"name number", [](json& j) { j["name"] = 3; }, "/name", "must be a string (got a number)"},
      {"description array", [](json& j) { j["description"] = json::array(); }, "/description",
       "must be a string (got an array)"},
      {"simulation missing", [](json& j) { j.erase("simulation"); }, "/simulation", "is required"},
      {"simulation array", [](json& j) { j["simulation"] = json::array(); }, "/simulation",
       "must be an object (got an array)"},
      {"upper_stage missing", [](json& j) { j.erase("upper_stage"); }, "/upper_stage",
       "is required"},
      {"upper_stage string", [](json& j) { j["upper_stage"] = "x"; }, "/upper_stage",
       "must be an object (got a string)"},
      {"payloads object", [](json& j) { j["payloads"] = json::object(); }, "/payloads",
       "must be an array (got an object)"},
      {"payload not an object", [](json& j) { j["payloads"].push_back(7); }, "/payloads/2",
       "must be an object (got a number)"},
      {"payload null", [](json& j) { j["payloads"][0] = nullptr; }, "/payloads/0",
       "must be an object (got null)"},
      {"unknown key", [](json& j) { j["payload"] = json::array(); }, "/payload", "unknown key"},
  });
  // the unknown-key message lists the keys that are known there
  json j = base();
  j["simulaton"] = 1;
  const LoadResult r = load(j);
  // (the list grows with the schema: check the start and the keys a typo is near)
  CHECK_ERROR(r, "/simulaton", "unknown key (known keys here: ");
  CHECK_ERROR(r, "/simulaton", "schema_version, ");
  CHECK_ERROR(r, "/simulaton", "simulation, upper_stage)");
}

TEST_CASE("loader: simulation") {
  auto sim = [](json& j) -> json& { return j["simulation"]; };
  run_cases({
      {"t_end_s missing", [&](json& j) { sim(j).erase("t_end_s"); }, "/simulation/t_end_s",
       "is required"},
      {"t_end_s zero", [&](json& j) { sim(j)["t_end_s"] = 0; }, "/simulation/t_end_s",
       "must be > 0 (got 0)"},
      {"t_end_s negative", [&](json& j) { sim(j)["t_end_s"] = -5; }, "/simulation/t_end_s",
       "must be > 0 (got -5)"},
      {"t_end_s too long", [&](json& j) { sim(j)["t_end_s"] = 2e7; }, "/simulation/t_end_s",
       "must be <= 10000000 s"},
      {"t_end_s string", [&](json& j) { sim(j)["t_end_s"] = "100"; }, "/simulation/t_end_s",
       "must be a number (got a string)"},
      {"t_end_s bool", [&](json& j) { sim(j)["t_end_s"] = true; }, "/simulation/t_end_s",
       "must be a number (got a boolean)"},
      {"output_dt_s zero", [&](json& j) { sim(j)["output_dt_s"] = 0; }, "/simulation/output_dt_s",
       "must be > 0"},
      {"output_dt_s too many samples",
       [&](json& j) {
         sim(j)["t_end_s"] = 1e6;
         sim(j)["output_dt_s"] = 1e-3;
         sim(j)["step"]["coast_dt_s"] = 1.0;
         sim(j)["step"]["reference_dt_s"] = 1.0;
       },
       "/simulation/output_dt_s", "more than 10000000 samples"},
      {"step not an object", [&](json& j) { sim(j)["step"] = 1; }, "/simulation/step",
       "must be an object (got a number)"},
      {"coast_dt_s too small", [&](json& j) { sim(j)["step"]["coast_dt_s"] = 0; },
       "/simulation/step/coast_dt_s", "must be in [1e-06, 60] (got 0)"},
      {"coast_dt_s too large", [&](json& j) { sim(j)["step"]["coast_dt_s"] = 61; },
       "/simulation/step/coast_dt_s", "must be in [1e-06, 60] (got 61)"},
      {"coast_dt_s too many steps",
       [&](json& j) {
         sim(j)["t_end_s"] = 1e6;
         sim(j)["step"]["coast_dt_s"] = 1e-3;
       },
       "/simulation/step/coast_dt_s", "more than 100000000 steps"},
      {"reference_dt_s too large", [&](json& j) { sim(j)["step"]["reference_dt_s"] = 11; },
       "/simulation/step/reference_dt_s", "must be in [1e-06, 10]"},
      {"reference_dt_s negative", [&](json& j) { sim(j)["step"]["reference_dt_s"] = -1; },
       "/simulation/step/reference_dt_s", "must be in [1e-06, 10]"},
      {"reference_dt_s too many steps",
       [&](json& j) {
         sim(j)["t_end_s"] = 1e6;
         sim(j)["step"]["coast_dt_s"] = 1.0;
         sim(j)["step"]["reference_dt_s"] = 1e-3;
       },
       "/simulation/step/reference_dt_s", "more than 100000000 steps"},
      {"max_rotation too large",
       [&](json& j) { sim(j)["step"]["max_rotation_per_substep_deg"] = 20; },
       "/simulation/step/max_rotation_per_substep_deg", "must be in [1e-06, 10]"},
      {"rectify_distance_m zero", [&](json& j) { sim(j)["step"]["rectify_distance_m"] = 0; },
       "/simulation/step/rectify_distance_m", "must be > 0"},
      {"unknown window_joint", [&](json& j) { sim(j)["step"]["window_joint"] = "fixed"; },
       "/simulation/step/window_joint", "must be one of rigid, ode (got \"fixed\")"},
      {"window_joint boolean", [&](json& j) { sim(j)["step"]["window_joint"] = true; },
       "/simulation/step/window_joint", "must be a string"},
      {"unknown key in step", [&](json& j) { sim(j)["step"]["bogus_dt_s"] = 0.01; },
       "/simulation/step/bogus_dt_s", "unknown key (known keys here: coast_dt_s,"},
      {"environment not an object", [&](json& j) { sim(j)["environment"] = "j3"; },
       "/simulation/environment", "must be an object (got a string)"},
      {"unknown gravity_model", [&](json& j) { sim(j)["environment"]["gravity_model"] = "J2"; },
       "/simulation/environment/gravity_model", "must be one of none, point_mass, j2, j3 (got \"J2\")"},
      {"gravity_model number", [&](json& j) { sim(j)["environment"]["gravity_model"] = 2; },
       "/simulation/environment/gravity_model", "must be a string"},
      {"unknown atmosphere", [&](json& j) { sim(j)["environment"]["atmosphere"] = {{"model", "msis"}}; },
       "/simulation/environment/atmosphere/model", "must be \"exponential\", \"harris_priester\" or \"nrlmsise00\""},
      {"bad epoch", [&](json& j) { j["epoch_utc"] = "21/06/2026"; }, "/epoch_utc",
       "must be a UTC time like"},
      {"drag string", [&](json& j) { sim(j)["environment"]["drag"] = "false"; },
       "/simulation/environment/drag", "must be true or false (got a string)"},
      {"earth rotation angle string",
       [&](json& j) { sim(j)["environment"]["earth_rotation_angle_at_epoch_deg"] = "0"; },
       "/simulation/environment/earth_rotation_angle_at_epoch_deg", "must be a number"},
      {"unknown key in environment", [&](json& j) { sim(j)["environment"]["bogus"] = true; },
       "/simulation/environment/bogus", "unknown key"},
      {"earth not an object", [&](json& j) { sim(j)["environment"]["earth"] = 1; },
       "/simulation/environment/earth", "must be an object"},
      {"mu zero", [&](json& j) { sim(j)["environment"]["earth"]["mu_m3ps2"] = 0; },
       "/simulation/environment/earth/mu_m3ps2", "must be > 0"},
      {"radius negative", [&](json& j) { sim(j)["environment"]["earth"]["radius_m"] = -1; },
       "/simulation/environment/earth/radius_m", "must be > 0"},
      {"j2 null", [&](json& j) { sim(j)["environment"]["earth"]["j2"] = nullptr; },
       "/simulation/environment/earth/j2", "must be a number (got null)"},
      {"j3 string", [&](json& j) { sim(j)["environment"]["earth"]["j3"] = "x"; },
       "/simulation/environment/earth/j3", "must be a number"},
      {"rotation rate array",
       [&](json& j) { sim(j)["environment"]["earth"]["rotation_rate_radps"] = {1}; },
       "/simulation/environment/earth/rotation_rate_radps", "must be a number (got an array)"},
      {"unknown key in earth", [&](json& j) { sim(j)["environment"]["earth"]["bogus_j4"] = 0; },
       "/simulation/environment/earth/bogus_j4", "unknown key"},
      {"unknown key in simulation", [&](json& j) { sim(j)["bogus_dt_s"] = 0.1; },
       "/simulation/bogus_dt_s", "unknown key"},
  });
}

TEST_CASE("loader: mass properties") {
  run_cases({
      {"mass missing", [](json& j) { us(j).erase("mass_kg"); }, "/upper_stage/mass_kg",
       "is required"},
      {"mass zero", [](json& j) { us(j)["mass_kg"] = 0; }, "/upper_stage/mass_kg",
       "must be > 0 (got 0)"},
      {"mass negative", [](json& j) { pl(j, 1)["mass_kg"] = -2.5; }, "/payloads/1/mass_kg",
       "must be > 0 (got -2.5)"},
      {"mass string", [](json& j) { us(j)["mass_kg"] = "1000"; }, "/upper_stage/mass_kg",
       "must be a number (got a string)"},
      {"cog two elements",
       [](json& j) {
         us(j)["cog_body_m"] = {0, 1};
       },
       "/upper_stage/cog_body_m", "must be an array of 3 numbers (got 2 elements)"},
      {"cog element string",
       [](json& j) {
         us(j)["cog_body_m"] = {0, "1", 2};
       },
       "/upper_stage/cog_body_m/1", "must be a number (got a string)"},
      {"cog number", [](json& j) { us(j)["cog_body_m"] = 1; }, "/upper_stage/cog_body_m",
       "must be an array of 3 numbers (got a number)"},
      {"moi missing", [](json& j) { pl(j, 0).erase("moi_kgm2"); }, "/payloads/0/moi_kgm2",
       "is required"},
      {"moi zero",
       [](json& j) {
         us(j)["moi_kgm2"] = {1000, 0, 900};
       },
       "/upper_stage/moi_kgm2", "every moment of inertia must be > 0 (got 0 at index 1)"},
      {"moi negative",
       [](json& j) {
         pl(j, 1)["moi_kgm2"] = {-1, 1, 1};
       },
       "/payloads/1/moi_kgm2", "must be > 0 (got -1 at index 0)"},
      {"moi four elements",
       [](json& j) {
         us(j)["moi_kgm2"] = {1, 1, 1, 1};
       },
       "/upper_stage/moi_kgm2", "must be an array of 3 numbers (got 4 elements)"},
      {"triangle inequality",
       [](json& j) {
         pl(j, 1)["moi_kgm2"] = {1, 1, 3};
       },
       "/payloads/1/moi_kgm2", "triangle inequality"},
      {"not positive definite",
       [](json& j) {
         pl(j, 1)["moi_kgm2"] = {1, 1, 1};
         pl(j, 1)["poi_kgm2"] = {1.5, 0, 0};
       },
       "/payloads/1/moi_kgm2", "must be positive definite"},
      {"poi makes the triangle fail",
       [](json& j) {
         pl(j, 1)["moi_kgm2"] = {1, 1, 1};
         pl(j, 1)["poi_kgm2"] = {0.9, 0, 0};
       },
       "/payloads/1/moi_kgm2", "triangle inequality"},
      {"poi wrong length",
       [](json& j) {
         us(j)["poi_kgm2"] = {1, 2};
       },
       "/upper_stage/poi_kgm2", "must be an array of 3 numbers"},
      {"cd zero", [](json& j) { us(j)["cd"] = 0; }, "/upper_stage/cd", "must be > 0"},
      {"drag area negative", [](json& j) { pl(j, 0)["drag_area_m2"] = -1; },
       "/payloads/0/drag_area_m2", "must be >= 0 (got -1)"},
  });
  // the inertia message says whether products of inertia took part
  json j = base();
  pl(j, 1)["moi_kgm2"] = {1, 1, 3};
  LoadResult r = load(j);
  CHECK_ERROR(r, "/payloads/1/moi_kgm2", "(1 + 1 < 3 kg m^2)");
  CHECK_FALSE(has_error(r, "/payloads/1/moi_kgm2", "with poi_kgm2"));
  pl(j, 1)["moi_kgm2"] = {1, 1, 1};
  pl(j, 1)["poi_kgm2"] = {0.9, 0, 0};
  r = load(j);
  CHECK_ERROR(r, "/payloads/1/moi_kgm2", "with poi_kgm2");
  // a flat plate (Izz = Ixx + Iyy) is on the boundary and is accepted
  j = base();
  pl(j, 1)["moi_kgm2"] = {1, 2, 3};
  CHECK(load(j).ok());
}

TEST_CASE("loader: upper stage and its initial state") {
  auto init = [](json& j) -> json& { return j["upper_stage"]["initial"]; };
  auto to_state_eci = [](json& j) {
    j["upper_stage"]["initial"].erase("orbit");
    j["upper_stage"]["initial"]["state_eci"] = {{"pos_m", {7000000.0, 0.0, 0.0}},
                                                {"vel_mps", {0.0, 7546.0, 0.0}}};
  };
  run_cases({
      {"name empty", [](json& j) { us(j)["name"] = ""; }, "/upper_stage/name", "must not be empty"},
      {"name number", [](json& j) { us(j)["name"] = 1; }, "/upper_stage/name", "must be a string"},
      {"initial missing", [&](json& j) { us(j).erase("initial"); }, "/upper_stage/initial",
       "is required"},
      {"initial array", [&](json& j) { us(j)["initial"] = json::array(); }, "/upper_stage/initial",
       "must be an object (got an array)"},
      {"neither orbit nor state_eci", [&](json& j) { init(j).erase("orbit"); },
       "/upper_stage/initial", "needs an initial orbit"},
      {"both orbit and state_eci",
       [&](json& j) {
         init(j)["state_eci"] = {{"pos_m", {7e6, 0, 0}}, {"vel_mps", {0, 7546, 0}}};
       },
       "/upper_stage/initial", "give either orbit or state_eci, not both"},
      {"orbit not an object", [&](json& j) { init(j)["orbit"] = 7e6; },
       "/upper_stage/initial/orbit", "must be an object (got a number)"},
      {"altitude and semi-major axis", [&](json& j) { orbit(j)["semi_major_axis_m"] = 7e6; },
       "/upper_stage/initial/orbit", "give exactly one of altitude_m and semi_major_axis_m"},
      {"neither altitude nor semi-major axis", [&](json& j) { orbit(j).erase("altitude_m"); },
       "/upper_stage/initial/orbit", "give exactly one of altitude_m and semi_major_axis_m"},
      {"semi-major axis negative",
       [&](json& j) {
         orbit(j).erase("altitude_m");
         orbit(j)["semi_major_axis_m"] = -7e6;
       },
       "/upper_stage/initial/orbit/semi_major_axis_m", "must be > 0 (got -7000000)"},
      {"altitude below the centre of the Earth", [&](json& j) { orbit(j)["altitude_m"] = -7e6; },
       "/upper_stage/initial/orbit/altitude_m", "(got -7000000)"},
      {"circular orbit below the surface", [&](json& j) { orbit(j)["altitude_m"] = -1000; },
       "/upper_stage/initial/orbit", "perigee is below the Earth's surface"},
      {"perigee below the surface",
       [&](json& j) {
         orbit(j)["altitude_m"] = 300000;
         orbit(j)["eccentricity"] = 0.1;
       },
       "/upper_stage/initial/orbit", "perigee is below the Earth's surface"},
      {"perigee below the scenario's own (larger) Earth radius",
       [&](json& j) {
         j["simulation"]["environment"]["earth"]["radius_m"] = 7.1e6;
         orbit(j).erase("altitude_m");
         orbit(j)["semi_major_axis_m"] = 7.0e6;
       },
       "/upper_stage/initial/orbit", "perigee is below the Earth's surface"},
      {"eccentricity 1", [&](json& j) { orbit(j)["eccentricity"] = 1.0; },
       "/upper_stage/initial/orbit/eccentricity", "must be in [0, 1) (got 1)"},
      {"eccentricity 1.5", [&](json& j) { orbit(j)["eccentricity"] = 1.5; },
       "/upper_stage/initial/orbit/eccentricity", "must be in [0, 1)"},
      {"eccentricity negative", [&](json& j) { orbit(j)["eccentricity"] = -0.1; },
       "/upper_stage/initial/orbit/eccentricity", "must be in [0, 1)"},
      {"inclination missing", [&](json& j) { orbit(j).erase("inclination_deg"); },
       "/upper_stage/initial/orbit/inclination_deg", "is required"},
      {"inclination 181", [&](json& j) { orbit(j)["inclination_deg"] = 181; },
       "/upper_stage/initial/orbit/inclination_deg", "must be in [0, 180] (got 181)"},
      {"inclination negative", [&](json& j) { orbit(j)["inclination_deg"] = -1; },
       "/upper_stage/initial/orbit/inclination_deg", "must be in [0, 180]"},
      {"raan string", [&](json& j) { orbit(j)["raan_deg"] = "0"; },
       "/upper_stage/initial/orbit/raan_deg", "must be a number"},
      {"arg_perigee null", [&](json& j) { orbit(j)["arg_perigee_deg"] = nullptr; },
       "/upper_stage/initial/orbit/arg_perigee_deg", "must be a number (got null)"},
      {"true anomaly and argument of latitude", [&](json& j) { orbit(j)["arg_latitude_deg"] = 0; },
       "/upper_stage/initial/orbit", "give at most one of true_anomaly_deg and arg_latitude_deg"},
      {"unknown key in orbit", [&](json& j) { orbit(j)["bogus_anomaly_deg"] = 0; },
       "/upper_stage/initial/orbit/bogus_anomaly_deg", "unknown key"},
      {"state_eci pos missing",
       [&](json& j) {
         to_state_eci(j);
         init(j)["state_eci"].erase("pos_m");
       },
       "/upper_stage/initial/state_eci/pos_m", "is required"},
      {"state_eci vel missing",
       [&](json& j) {
         to_state_eci(j);
         init(j)["state_eci"].erase("vel_mps");
       },
       "/upper_stage/initial/state_eci/vel_mps", "is required"},
      {"state_eci inside the Earth",
       [&](json& j) {
         to_state_eci(j);
         init(j)["state_eci"]["pos_m"] = {6e6, 0, 0};
       },
       "/upper_stage/initial/state_eci/pos_m", "is inside the Earth"},
      {"state_eci hyperbolic",
       [&](json& j) {
         to_state_eci(j);
         init(j)["state_eci"]["vel_mps"] = {0, 11000, 0};
       },
       "/upper_stage/initial/state_eci", "must be an elliptic orbit"},
      {"state_eci perigee below the surface",
       [&](json& j) {
         to_state_eci(j);
         init(j)["state_eci"]["vel_mps"] = {0, 6000, 0};
       },
       "/upper_stage/initial/state_eci", "perigee is below the Earth's surface"},
      {"state_eci falls straight down",
       [&](json& j) {
         to_state_eci(j);
         init(j)["state_eci"]["vel_mps"] = {0, 0, 0};
       },
       "/upper_stage/initial/state_eci", "must be an elliptic orbit"},
      {"unknown key in state_eci",
       [&](json& j) {
         to_state_eci(j);
         init(j)["state_eci"]["bogus_epoch"] = 0;
       },
       "/upper_stage/initial/state_eci/bogus_epoch", "unknown key"},
      {"attitude frame", [&](json& j) { init(j)["attitude"]["frame"] = "ecef"; },
       "/upper_stage/initial/attitude/frame", "must be \"eci\" or \"lvlh\" (got \"ecef\")"},
      {"zero-norm quaternion",
       [&](json& j) {
         init(j)["attitude"]["quat_body_to_frame_wxyz"] = {0, 0, 0, 0};
       },
       "/upper_stage/initial/attitude/quat_body_to_frame_wxyz",
       "must be a unit quaternion (w, x, y, z) (got norm 0)"},
      {"quaternion of norm 2",
       [&](json& j) {
         init(j)["attitude"]["quat_body_to_frame_wxyz"] = {2, 0, 0, 0};
       },
       "/upper_stage/initial/attitude/quat_body_to_frame_wxyz", "(got norm 2)"},
      {"quaternion with three elements",
       [&](json& j) {
         init(j)["attitude"]["quat_body_to_frame_wxyz"] = {1, 0, 0};
       },
       "/upper_stage/initial/attitude/quat_body_to_frame_wxyz",
       "must be an array of 4 numbers (got 3 elements)"},
      {"unknown key in attitude",
       [&](json& j) {
         init(j)["attitude"]["quat_wxyz"] = {1, 0, 0, 0};
       },
       "/upper_stage/initial/attitude/quat_wxyz", "unknown key"},
      {"rate wrong length",
       [&](json& j) {
         init(j)["rate_body_dps"] = {1, 2};
       },
       "/upper_stage/initial/rate_body_dps", "must be an array of 3 numbers"},
      {"unknown key in initial",
       [&](json& j) {
         init(j)["rate_body_radps"] = {0, 0, 0};
       },
       "/upper_stage/initial/rate_body_radps", "unknown key"},
      {"unknown key in upper_stage", [](json& j) { us(j)["bogus_modules"] = json::array(); },
       "/upper_stage/bogus_modules", "unknown key"},
  });
  // the alternative orbit form is a known key wherever one is given
  json j = base();
  init(j)["state_ecii"] = 1;
  CHECK_ERROR(load(j), "/upper_stage/initial/state_ecii", "orbit, rate_body_dps, state_eci");
}

TEST_CASE("loader: payloads") {
  run_cases({
      {"name missing", [](json& j) { pl(j, 0).erase("name"); }, "/payloads/0/name", "is required"},
      {"name empty", [](json& j) { pl(j, 1)["name"] = ""; }, "/payloads/1/name",
       "must not be empty"},
      {"name wrong type (one error, not two)", [](json& j) { pl(j, 1)["name"] = false; },
       "/payloads/1/name", "must be a string (got a boolean)"},
      {"duplicate payload names", [](json& j) { pl(j, 1)["name"] = "sat_a"; }, "/payloads/1/name",
       "duplicate body name \"sat_a\" (also at /payloads/0/name)"},
      {"payload named like the upper stage", [](json& j) { pl(j, 0)["name"] = "us"; },
       "/payloads/0/name", "duplicate body name \"us\" (also at /upper_stage/name)"},
      {"payload named like the upper stage's default name",
       [](json& j) {
         us(j).erase("name");
         pl(j, 1)["name"] = "upper_stage";
       },
       "/payloads/1/name", "also the upper stage's default name"},
      {"both attachment and initial_lvlh",
       [](json& j) {
         pl(j, 0)["initial_lvlh"] = {{"pos_m", {0, 0, 0}}};
       },
       "/payloads/0", "give exactly one of attachment, dispenser and initial_lvlh"},
      {"neither attachment nor initial_lvlh", [](json& j) { pl(j, 1).erase("initial_lvlh"); },
       "/payloads/1", "needs attachment or dispenser (with separation), or initial_lvlh"},
      {"separation on a free payload",
       [](json& j) {
         pl(j, 1)["separation"] = {{"t_sep_s", 1}};
       },
       "/payloads/1/separation", "applies to an attached payload only"},
      {"attachment not an object",
       [](json& j) {
         pl(j, 0)["attachment"] = {0, 0, 2};
       },
       "/payloads/0/attachment", "must be an object (got an array)"},
      {"point_us_m missing", [](json& j) { pl(j, 0)["attachment"].erase("point_us_m"); },
       "/payloads/0/attachment/point_us_m", "is required"},
      {"normal_us missing", [](json& j) { pl(j, 0)["attachment"].erase("normal_us"); },
       "/payloads/0/attachment/normal_us", "is required"},
      {"normal_us zero",
       [](json& j) {
         pl(j, 0)["attachment"]["normal_us"] = {0, 0, 0};
       },
       "/payloads/0/attachment/normal_us", "must be a non-zero vector"},
      {"interface point wrong length",
       [](json& j) { pl(j, 0)["attachment"]["interface_payload_m"] = json::array(); },
       "/payloads/0/attachment/interface_payload_m", "must be an array of 3 numbers (got 0"},
      {"attachment quaternion zero",
       [](json& j) {
         pl(j, 0)["attachment"]["quat_payload_to_us_wxyz"] = {0, 0, 0, 0};
       },
       "/payloads/0/attachment/quat_payload_to_us_wxyz", "must be a unit quaternion"},
      {"unknown key in attachment",
       [](json& j) {
         pl(j, 0)["attachment"]["normal"] = {0, 0, 1};
       },
       "/payloads/0/attachment/normal", "unknown key"},
      {"separation missing", [](json& j) { pl(j, 0).erase("separation"); },
       "/payloads/0/separation", "is required"},
      {"separation number", [](json& j) { pl(j, 0)["separation"] = 50; }, "/payloads/0/separation",
       "must be an object"},
      {"t_sep_s missing", [](json& j) { pl(j, 0)["separation"].erase("t_sep_s"); },
       "/payloads/0/separation/t_sep_s", "is required"},
      {"t_sep_s negative", [](json& j) { pl(j, 0)["separation"]["t_sep_s"] = -1; },
       "/payloads/0/separation/t_sep_s", "must be >= 0 (got -1)"},
      {"t_sep_s after t_end", [](json& j) { pl(j, 0)["separation"]["t_sep_s"] = 150; },
       "/payloads/0/separation/t_sep_s",
       "separation at 150 s (release at 150 s) must be before the end time /simulation/t_end_s = 100 s"},
      {"t_sep_s at t_end", [](json& j) { pl(j, 0)["separation"]["t_sep_s"] = 100; },
       "/payloads/0/separation/t_sep_s", "must be before the end time"},
      {"unknown key in separation",
       [](json& j) { pl(j, 0)["separation"]["bogus_type"] = "spring"; },
       "/payloads/0/separation/bogus_type", "unknown key"},
      {"initial_lvlh pos missing", [](json& j) { pl(j, 1)["initial_lvlh"].erase("pos_m"); },
       "/payloads/1/initial_lvlh/pos_m", "is required"},
      {"initial_lvlh vel wrong type", [](json& j) { pl(j, 1)["initial_lvlh"]["vel_mps"] = "0"; },
       "/payloads/1/initial_lvlh/vel_mps", "must be an array of 3 numbers (got a string)"},
      {"initial_lvlh quaternion",
       [](json& j) {
         pl(j, 1)["initial_lvlh"]["quat_body_to_lvlh_wxyz"] = {0.5, 0, 0, 0};
       },
       "/payloads/1/initial_lvlh/quat_body_to_lvlh_wxyz", "(got norm 0.5)"},
      {"initial_lvlh rate element bool",
       [](json& j) {
         pl(j, 1)["initial_lvlh"]["rate_body_dps"] = {0, true, 0};
       },
       "/payloads/1/initial_lvlh/rate_body_dps/1", "must be a number (got a boolean)"},
      {"unknown key in initial_lvlh", [](json& j) { pl(j, 1)["initial_lvlh"]["pos_lvlh_m"] = 0; },
       "/payloads/1/initial_lvlh/pos_lvlh_m", "unknown key"},
      {"unknown key in a payload", [](json& j) { pl(j, 1)["bogus_actuators"] = json::array(); },
       "/payloads/1/bogus_actuators", "unknown key"},
  });
  // a separation time is compared with the end time only when that is valid
  json j = base();
  j["simulation"]["t_end_s"] = -1;
  pl(j, 0)["separation"]["t_sep_s"] = 500;
  const LoadResult r = load(j);
  CHECK(r.errors.size() == 1);
  CHECK_ERROR(r, "/simulation/t_end_s", "must be > 0");
  // the known keys of a payload include both forms, whichever is given
  j = base();
  pl(j, 0)["initial_lvhl"] = 1;
  pl(j, 1)["atachment"] = 1;
  const LoadResult r2 = load(j);
  CHECK_ERROR(r2, "/payloads/0/initial_lvhl", "initial_lvlh");
  CHECK_ERROR(r2, "/payloads/1/atachment", "known keys here: attachment,");
}

TEST_CASE("loader: every error in a file is reported, not only the first") {
  json j = base();
  j["schema_version"] = 3;
  j["simulation"]["step"]["coast_dt_s"] = 0;
  j["simulation"]["environment"]["gravity_model"] = "egm96";
  us(j)["mass_kg"] = 0;
  us(j)["moi_kgm2"] = {1, 1, 3};
  us(j).erase("poi_kgm2");
  orbit(j)["eccentricity"] = 2;
  pl(j, 0)["separation"]["t_sep_s"] = 1000;
  pl(j, 0)["attachment"]["colour"] = "red";
  pl(j, 1)["name"] = "sat_a";
  pl(j, 1)["initial_lvlh"]["quat_body_to_lvlh_wxyz"] = {0, 0, 0, 0};
  j["extra"] = 1;
  const LoadResult r = load(j);
  CHECK_FALSE(r.ok());
  CHECK_ERROR(r, "/schema_version", "must be 1");
  CHECK_ERROR(r, "/simulation/step/coast_dt_s", "must be in");
  CHECK_ERROR(r, "/simulation/environment/gravity_model", "egm96");
  CHECK_ERROR(r, "/upper_stage/mass_kg", "must be > 0");
  CHECK_ERROR(r, "/upper_stage/moi_kgm2", "triangle inequality");
  CHECK_ERROR(r, "/upper_stage/initial/orbit/eccentricity", "must be in [0, 1)");
  CHECK_ERROR(r, "/payloads/0/separation/t_sep_s", "before the end time");
  CHECK_ERROR(r, "/payloads/0/attachment/colour", "unknown key");
  CHECK_ERROR(r, "/payloads/1/name", "duplicate body name");
  CHECK_ERROR(r, "/payloads/1/initial_lvlh/quat_body_to_lvlh_wxyz", "unit quaternion");
  CHECK_ERROR(r, "/extra", "unknown key");
  CHECK_MESSAGE(r.errors.size() == 11, all_errors(r));
}
