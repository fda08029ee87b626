// Tests of read_aocs (scenarios/SCHEMA.md, AOCS): the controller, engine, sensing and the two
// timelines arrive in the Scenario in SI units (degrees turned into radians, the engine axis
// normalised), the section in a file of its own gives the same AocsSpec and records the file
// and its digest, and every bad entry is reported at its path with its rule (the manoeuvre's
// duration checked with |dv| m / F computed here).

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/constants.hpp"
#include "core/text_digest.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"
#include "test_support.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// a stage of 1000 kg (the composite's mass at t = 0) and a full AOCS section
const char* const kBase = R"({
  "schema_version": 1,
  "name": "aocs_base",
  "simulation": { "t_end_s": 500 },
  "upper_stage": {
    "mass_kg": 1000,
    "moi_kgm2": [1000, 1100, 900],
    "initial": { "orbit": { "altitude_m": 700000, "inclination_deg": 98 } }
  },
  "aocs": {
    "controller": { "natural_frequency_radps": 0.08, "damping_ratio": 0.7,
                    "rate_time_constant_s": 30, "rate_hz": 4, "torque_limit_nm": [10, 20, 30] },
    "engine": { "thrust_n": 500, "axis_body": [0, 0, -2] },
    "sensing": { "attitude_noise_deg": 0.5, "rate_noise_dps": 0.01, "seed": 77 },
    "attitude": [
      { "t_s": 0, "mode": "coast" },
      { "t_s": 10, "mode": "detumble" },
      { "t_s": 50, "mode": "spin", "rate_body_dps": [0, 0, 3] },
      { "t_s": 100, "mode": "eci_hold", "quat_body_to_eci_wxyz": [0, 1, 0, 0] },
      { "t_s": 200, "mode": "lvlh_hold", "quat_body_to_lvlh_wxyz": [0.6, 0, 0.8, 0.0004] }
    ],
    "orbit": [
      { "t_s": 20, "mode": "boost", "duration_s": 5 },
      { "t_s": 300, "mode": "delta_v", "dv_mps": [3, 4, 0], "frame": "eci" },
      { "t_s": 400, "mode": "delta_v", "dv_mps": [0, 1, 0] }
    ]
  }
})";

json base() { return json::parse(kBase); }

}  // namespace

TEST_CASE("read_aocs: the values arrive in SI units") {
  const mast::Scenario s = mast::test::load_ok(base, [](json&) {});
  const mast::AocsSpec& a = s.aocs;
  CHECK(a.enabled);
  CHECK(a.natural_frequency_radps == 0.08);
  CHECK(a.damping_ratio == 0.7);
  CHECK(a.rate_time_constant_s == 30.0);
  CHECK(a.rate_hz == 4.0);
  CHECK(a.torque_limit_nm == mast::Vec3(10, 20, 30));
  CHECK(a.thrust_n == 500.0);
  CHECK(a.engine_axis_body == mast::Vec3(0, 0, -1));  // normalised
  CHECK(a.attitude_noise_rad == doctest::Approx(0.5 * M_PI / 180.0).epsilon(1e-12));
  CHECK(a.rate_noise_radps == doctest::Approx(0.01 * M_PI / 180.0).epsilon(1e-12));
  CHECK(a.noise_seed == 77u);
  REQUIRE(a.attitude.size() == 5);
  CHECK(a.attitude[0].mode == mast::AttitudeMode::kCoast);
  CHECK(a.attitude[1].mode == mast::AttitudeMode::kDetumble);
  CHECK(a.attitude[1].t_s == 10.0);
  CHECK(a.attitude[2].mode == mast::AttitudeMode::kSpin);
  CHECK(a.attitude[2].rate_body_radps.z() == doctest::Approx(3.0 * M_PI / 180.0).epsilon(1e-12));
  CHECK(a.attitude[3].mode == mast::AttitudeMode::kEciHold);
  CHECK(a.attitude[3].quat_ref.x() == 1.0);  // 180 deg about x
  CHECK(a.attitude[4].mode == mast::AttitudeMode::kLvlhHold);
  // normalised (its norm is 1 + 8e-8)
  CHECK(a.attitude[4].quat_ref.norm() == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(a.attitude[4].quat_ref.y() == doctest::Approx(0.8 / std::sqrt(1.0 + 0.0004 * 0.0004)).epsilon(1e-14));
  REQUIRE(a.orbit.size() == 3);
  CHECK(a.orbit[0].mode == mast::OrbitMode::kBoost);
  CHECK(a.orbit[0].duration_s == 5.0);
  CHECK(a.orbit[1].mode == mast::OrbitMode::kDeltaV);
  CHECK(a.orbit[1].dv_mps == mast::Vec3(3, 4, 0));
  CHECK(a.orbit[1].dv_frame == mast::DeltaVFrame::kEci);
  CHECK(a.orbit[2].dv_frame == mast::DeltaVFrame::kLvlh);  // the default frame

  // the defaults of a bare section
  const mast::Scenario d = mast::test::load_ok(base, [](json& j) { j["aocs"] = json::object(); });
  CHECK(d.aocs.enabled);
  CHECK(d.aocs.natural_frequency_radps == 0.05);
  CHECK(d.aocs.damping_ratio == 0.9);
  CHECK(d.aocs.thrust_n == 2450.0);
  CHECK(d.aocs.engine_axis_body == mast::Vec3::UnitZ());
  CHECK(d.aocs.attitude.empty());
  // no section: no AOCS
  const mast::Scenario none = mast::test::load_ok(base, [](json& j) { j.erase("aocs"); });
  CHECK(!none.aocs.enabled);
}

TEST_CASE("read_aocs: the section in a file of its own") {
  const fs::path dir = mast::test::fresh_dir("scenario/read_aocs");
  json j = base();
  const json section = j["aocs"];
  mast::test::write_text(dir / "aocs.json", section.dump(1));
  j["aocs"] = {{"file", "aocs.json"}};
  const mast::LoadResult r = mast::load_scenario_text(j.dump(), dir.string());
  REQUIRE_MESSAGE(r.ok(), mast::test::all_errors(r));
  const mast::Scenario inline_sc = mast::test::load_ok(base, [](json&) {});
  const mast::AocsSpec& a = r.scenario->aocs;
  const mast::AocsSpec& b = inline_sc.aocs;
  CHECK(a.natural_frequency_radps == b.natural_frequency_radps);
  CHECK(a.torque_limit_nm == b.torque_limit_nm);
  CHECK(a.noise_seed == b.noise_seed);
  REQUIRE(a.attitude.size() == b.attitude.size());
  for (size_t i = 0; i < a.attitude.size(); ++i) {
    CHECK(a.attitude[i].t_s == b.attitude[i].t_s);
    CHECK(a.attitude[i].mode == b.attitude[i].mode);
    CHECK(a.attitude[i].quat_ref.coeffs() == b.attitude[i].quat_ref.coeffs());
  }
  REQUIRE(a.orbit.size() == b.orbit.size());
  CHECK(a.orbit[1].dv_mps == b.orbit[1].dv_mps);
  // the file and its digest are recorded (a campaign notices an edited AOCS file)
  REQUIRE(r.referenced_files.size() == 1);
  CHECK(r.referenced_files[0].path == fs::absolute(dir / "aocs.json").lexically_normal().string());
  CHECK(r.referenced_files[0].digest == mast::text_digest(mast::test::read_text(dir / "aocs.json")));

  // errors inside the file carry its name; a missing file names where it looked
  json bad = section;
  bad["controller"]["damping_ratio"] = -1;
  mast::test::write_text(dir / "bad.json", bad.dump());
  j["aocs"] = {{"file", "bad.json"}};
  const mast::LoadResult rb = mast::load_scenario_text(j.dump(), dir.string());
  CHECK_ERROR(rb, "/aocs/file:bad.json/controller/damping_ratio", "must be > 0");
  j["aocs"] = {{"file", "nope.json"}};
  const mast::LoadResult rm = mast::load_scenario_text(j.dump(), dir.string());
  CHECK_ERROR(rm, "/aocs/file", "cannot open the AOCS file");
  CHECK_ERROR(rm, "/aocs/file", "nope.json");
  j["aocs"] = {{"file", "."}};
  CHECK_ERROR(mast::load_scenario_text(j.dump(), dir.string()), "/aocs/file", "is a directory");
  mast::test::write_text(dir / "broken.json", "{\"controller\": ");
  j["aocs"] = {{"file", "broken.json"}};
  CHECK_FALSE(mast::load_scenario_text(j.dump(), dir.string()).ok());
  // nothing but the file in the section
  j["aocs"] = {{"file", "aocs.json"}, {"engine", json::object()}};
  CHECK_ERROR(mast::load_scenario_text(j.dump(), dir.string()), "/aocs/engine", "unknown key");
}

TEST_CASE("read_aocs: bad entries are reported at their path with their rule") {
  using mast::test::LoaderCase;
  // the delta-v burn of 1 m/s at 400 s lasts 1 m/s * 1000 kg / 500 N = 2 s
  const double burn_s = 1.0 * 1000.0 / 500.0;
  CHECK(burn_s == 2.0);
  const std::vector<LoaderCase> cases = {
      {"zero natural frequency", [](json& j) { j["aocs"]["controller"]["natural_frequency_radps"] = 0; },
       "/aocs/controller/natural_frequency_radps", "must be > 0"},
      {"negative damping", [](json& j) { j["aocs"]["controller"]["damping_ratio"] = -0.1; },
       "/aocs/controller/damping_ratio", "must be > 0"},
      {"zero rate time constant", [](json& j) { j["aocs"]["controller"]["rate_time_constant_s"] = 0; },
       "/aocs/controller/rate_time_constant_s", "must be > 0"},
      {"a zero torque limit", [](json& j) { j["aocs"]["controller"]["torque_limit_nm"] = {1, 0, 1}; },
       "/aocs/controller/torque_limit_nm", "every torque limit must be > 0"},
      {"unknown controller key", [](json& j) { j["aocs"]["controller"]["kp"] = 1; },
       "/aocs/controller/kp", "unknown key"},
      {"zero thrust", [](json& j) { j["aocs"]["engine"]["thrust_n"] = 0; }, "/aocs/engine/thrust_n",
       "must be > 0"},
      {"zero engine axis", [](json& j) { j["aocs"]["engine"]["axis_body"] = {0, 0, 0}; },
       "/aocs/engine/axis_body", "non-zero vector"},
      {"negative attitude noise", [](json& j) { j["aocs"]["sensing"]["attitude_noise_deg"] = -1; },
       "/aocs/sensing/attitude_noise_deg", "must be >= 0"},
      {"negative seed", [](json& j) { j["aocs"]["sensing"]["seed"] = -3; }, "/aocs/sensing/seed",
       "must be >= 0"},
      {"unknown attitude mode", [](json& j) { j["aocs"]["attitude"][1]["mode"] = "hover"; },
       "/aocs/attitude/1/mode", "unknown attitude mode \"hover\""},
      {"a mode's parameter under another mode",
       [](json& j) { j["aocs"]["attitude"][1]["rate_body_dps"] = {0, 0, 1}; },
       "/aocs/attitude/1/rate_body_dps", "unknown key"},
      {"a command at t_end", [](json& j) { j["aocs"]["attitude"][4]["t_s"] = 500; },
       "/aocs/attitude/4/t_s", "must be in [0, t_end_s = 500) s"},
      {"commands out of order", [](json& j) { j["aocs"]["attitude"][2]["t_s"] = 10; },
       "/aocs/attitude/2/t_s", "increasing time order"},
      // (its duration_s is then an unknown key too)
      {"unknown orbit mode", [](json& j) { j["aocs"]["orbit"][0]["mode"] = "coast"; },
       "/aocs/orbit/0/mode", "unknown orbit mode \"coast\"", 2},
      {"not a unit quaternion", [](json& j) { j["aocs"]["attitude"][3]["quat_body_to_eci_wxyz"] = {2, 0, 0, 0}; },
       "/aocs/attitude/3/quat_body_to_eci_wxyz", "must be a unit quaternion"},
      {"zero boost duration", [](json& j) { j["aocs"]["orbit"][0]["duration_s"] = 0; },
       "/aocs/orbit/0/duration_s", "must be > 0"},
      {"zero delta-v", [](json& j) { j["aocs"]["orbit"][1]["dv_mps"] = {0, 0, 0}; },
       "/aocs/orbit/1/dv_mps", "non-zero velocity change"},
      {"unknown frame", [](json& j) { j["aocs"]["orbit"][1]["frame"] = "body"; },
       "/aocs/orbit/1/frame", "must be \"eci\" or \"lvlh\""},
      // 400 s + 2 s reaches beyond an end at 401.5 s
      {"a burn past the end", [](json& j) { j["simulation"]["t_end_s"] = 401.5; },
       "/aocs/orbit/2/t_s", "must lie within the run"},
      // the boost from 20 s runs to 25 s: a burn at 24 s overlaps it
      {"overlapping manoeuvres", [](json& j) { j["aocs"]["orbit"][1]["t_s"] = 24; },
       "/aocs/orbit/1/t_s", "overlaps the previous manoeuvre, which runs until 25 s"},
      {"an empty file name", [](json& j) { j["aocs"] = {{"file", ""}}; }, "/aocs/file",
       "must not be empty"},
  };
  mast::test::run_loader_cases(base, cases);
  // the burn just fits before an end at 402.5 s (400 + 2 < 402.5)
  const mast::Scenario fits =
      mast::test::load_ok(base, [](json& j) { j["simulation"]["t_end_s"] = 402.5; });
  CHECK(fits.aocs.orbit.size() == 3);
}
