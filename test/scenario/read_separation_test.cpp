// Tests of read_separation.cpp, the loader's separation keys (scenarios/SCHEMA.md): separation step keys, the upper
// stage's long axis, dispensers, CubeSats in slots, separation systems with actuators, and
// separation sequences. One bad scenario per rule, each checked for its JSON path, message
// and error count; then the valid base and its defaults, in SI units.

#include <doctest/doctest.h>

#include "scenario/loader_checks.hpp"

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "scenario/load_scenario.hpp"

using mast::test::all_errors;
using mast::test::has_error;
using mast::test::load;

namespace {

using mast::LoadResult;
using mast::Quat;
using mast::Vec3;
using nlohmann::json;

// a valid scenario with a dispenser of two slots, two CubeSats in a sequential sequence, a
// payload on two cosine springs, a payload on a stroke spring and a free flier
const char* const kBase = R"({
  "schema_version": 1,
  "name": "separation_base",
  "simulation": {
    "t_end_s": 100,
    "output_dt_s": 10,
    "step": { "separation_dt_s": 0.002, "pre_separation_window_s": 0.5 },
    "environment": { "gravity_model": "none" }
  },
  "upper_stage": {
    "name": "us",
    "mass_kg": 1000,
    "moi_kgm2": [1000, 1100, 900],
    "longitudinal_axis_body": [0, 0, 2],
    "initial": { "orbit": { "altitude_m": 700000, "inclination_deg": 98 } }
  },
  "dispensers": [
    {
      "name": "disp",
      "mass_kg": 10,
      "cog_body_m": [0, 0, 0.2],
      "moi_kgm2": [0.2, 0.2, 0.1],
      "mount": {
        "pos_us_m": [0, -1, 1],
        "quat_dispenser_to_us_wxyz": [0.7071067811865476, 0.7071067811865476, 0, 0]
      },
      "rail_axis": [0, 0, 2],
      "rail_length_m": 0.3,
      "slots_m": [[-0.05, 0.02, 0], [0.05, 0.02, 0]]
    }
  ],
  "payloads": [
    {
      "name": "big_sat",
      "mass_kg": 200,
      "moi_kgm2": [20, 21, 15],
      "attachment": {
        "point_us_m": [0, 0, 2],
        "normal_us": [0, 0, 1],
        "interface_radius_m": 0.4
      },
      "separation": {
        "t_sep_s": 10,
        "t_act_s": 0.01,
        "type": "longitudinal",
        "actuators": [
          { "model": "cosine", "pos_us_m": [0.3, 0, 2], "f_max_n": 500, "k_npm": 20000 },
          { "model": "cosine", "pos_us_m": [-0.3, 0, 2], "direction_us": [0, 0, 3],
            "f_max_n": 400, "k_npm": 20000, "release_mass_kg": 150, "t_impulse_s": 0.1 }
        ]
      }
    },
    {
      "name": "side_sat",
      "mass_kg": 40,
      "moi_kgm2": [3, 3.2, 2.5],
      "attachment": { "point_us_m": [0.9, 0, 1], "normal_us": [1, 0, 0] },
      "separation": {
        "t_sep_s": 20,
        "type": "lateral",
        "actuators": [ { "model": "stroke", "f_k_n": 300, "k_npm": 2000, "stroke_m": 0.05 } ]
      }
    },
    {
      "name": "cube_a",
      "mass_kg": 4,
      "moi_kgm2": [0.04, 0.04, 0.008],
      "dispenser": { "name": "disp", "slot": 0 },
      "separation": {
        "actuators": [ { "model": "stroke", "f_k_n": 40, "k_npm": 100, "stroke_m": 0.1 } ]
      }
    },
    {
      "name": "cube_b",
      "mass_kg": 4,
      "moi_kgm2": [0.04, 0.04, 0.008],
      "dispenser": {
        "name": "disp",
        "slot": 1,
        "interface_payload_m": [0, 0, -0.01],
        "quat_payload_to_dispenser_wxyz": [0, 0, 0, 1]
      },
      "separation": {
        "t_act_s": 0.5,
        "type": "lateral",
        "actuators": [ { "model": "cosine", "f_max_n": 20, "k_npm": 500 } ]
      }
    },
    {
      "name": "free",
      "mass_kg": 5,
      "moi_kgm2": [0.05, 0.05, 0.04],
      "initial_lvlh": { "pos_m": [0, 0, -20] }
    }
  ],
  "separation_sequences": [
    { "name": "cubes", "kind": "sequential", "payloads": ["cube_a", "cube_b"], "t_sep_s": [30, 40] }
  ]
})";

constexpr double kPi = std::numbers::pi;

json base() { return json::parse(kBase); }

using Case = mast::test::LoaderCase;

void run_cases(const std::vector<Case>& cases) { mast::test::run_loader_cases(base, cases); }

// loads a mutated base that must be valid
mast::Scenario load_ok(const std::function<void(json&)>& mutate) {
  return mast::test::load_ok(base, mutate);
}


json& step(json& j) { return j["simulation"]["step"]; }
json& disp(json& j) { return j["dispensers"][0]; }
json& pl(json& j, int i) { return j["payloads"][i]; }
json& sep(json& j, int i) { return j["payloads"][i]["separation"]; }
json& act(json& j, int i, int k) { return j["payloads"][i]["separation"]["actuators"][k]; }
json& seq(json& j) { return j["separation_sequences"][0]; }

const std::string kAct00 = "/payloads/0/separation/actuators/0";
const std::string kAct01 = "/payloads/0/separation/actuators/1";
const std::string kAct10 = "/payloads/1/separation/actuators/0";
const std::string kSeq = "/separation_sequences/0";

void check_vec(const Vec3& got, const Vec3& want) {
  INFO("got " << got.transpose() << ", want " << want.transpose());
  CHECK((got - want).norm() < 1e-12);
}

}  // namespace

TEST_CASE("load_separation: the valid base loads") {
  const LoadResult r = load(base());
  REQUIRE_MESSAGE(r.ok(), all_errors(r));
  CHECK(r.errors.empty());
}

TEST_CASE("load_separation: separation step keys and gravity none") {
  run_cases({
      {"separation_dt_s zero", [](json& j) { step(j)["separation_dt_s"] = 0; },
       "/simulation/step/separation_dt_s", "must be in [1e-05, 0.1] (got 0)"},
      {"separation_dt_s below 1e-5", [](json& j) { step(j)["separation_dt_s"] = 5e-6; },
       "/simulation/step/separation_dt_s", "must be in [1e-05, 0.1] (got 5e-06)"},
      {"separation_dt_s above 0.1", [](json& j) { step(j)["separation_dt_s"] = 0.2; },
       "/simulation/step/separation_dt_s", "must be in [1e-05, 0.1] (got 0.2)"},
      {"separation_dt_s not a number", [](json& j) { step(j)["separation_dt_s"] = "1ms"; },
       "/simulation/step/separation_dt_s", "must be a number (got a string)"},
      {"separation_dt_s too coarse for a spring impulse",
       [](json& j) { step(j)["separation_dt_s"] = 0.1; }, "/simulation/step/separation_dt_s",
       "must resolve every spring impulse in at least 10 steps: 0.1 s is too long for the "
       "0.157079632679 s impulse of /payloads/0/separation/actuators/0 (use <= 0.0157079632679 s)"},
      {"pre_separation_window_s negative",
       [](json& j) { step(j)["pre_separation_window_s"] = -1; },
       "/simulation/step/pre_separation_window_s", "must be in [0, 60] (got -1)"},
      {"pre_separation_window_s above 60",
       [](json& j) { step(j)["pre_separation_window_s"] = 61; },
       "/simulation/step/pre_separation_window_s", "must be in [0, 60] (got 61)"},
      {"gravity model is case-sensitive",
       [](json& j) { j["simulation"]["environment"]["gravity_model"] = "None"; },
       "/simulation/environment/gravity_model",
       "must be one of none, point_mass, j2, j3 (got \"None\")"},
  });
  const mast::Scenario sc = load_ok([](json&) {});
  CHECK(sc.sim.step.separation_dt_s == 0.002);
  CHECK(sc.sim.step.pre_separation_window_s == 0.5);
  CHECK(sc.sim.gravity.model == mast::GravityModel::kNone);
  // the ends of the ranges are accepted
  const mast::Scenario lo = load_ok([](json& j) {
    step(j)["separation_dt_s"] = 1e-5;
    step(j)["pre_separation_window_s"] = 0;
  });
  CHECK(lo.sim.step.separation_dt_s == 1e-5);
  CHECK(lo.sim.step.pre_separation_window_s == 0.0);
  // (0.1 s resolves cosine impulses and strokes of 1 s or more: the base's cosine springs made
  // soft, k = 1 N/m, and its stroke springs weak, 0.01 N over 0.05 m: 20 s)
  const mast::Scenario hi = load_ok([](json& j) {
    step(j)["separation_dt_s"] = 0.1;
    step(j)["pre_separation_window_s"] = 60;
    for (auto& p : j["payloads"])
      if (p.contains("separation") && p["separation"].contains("actuators"))
        for (auto& a : p["separation"]["actuators"]) {
          if (a.value("model", "cosine") == "cosine") {
            a["k_npm"] = 1;
            a.erase("t_impulse_s");
          } else {
            a["f_k_n"] = 0.01;
            a["k_npm"] = 0;
          }
        }
  });
  CHECK(hi.sim.step.separation_dt_s == 0.1);
  CHECK(hi.sim.step.pre_separation_window_s == 60.0);
  // defaults
  const mast::Scenario def = load_ok([](json& j) { j["simulation"].erase("step"); });
  CHECK(def.sim.step.separation_dt_s == 1e-3);
  CHECK(def.sim.step.pre_separation_window_s == 1.0);
}

TEST_CASE("load_separation: the upper stage's long axis sets longitudinal and lateral") {
  run_cases({
      {"long axis zero",
       [](json& j) {
         j["upper_stage"]["longitudinal_axis_body"] = {0, 0, 0};
       },
       "/upper_stage/longitudinal_axis_body", "must be a non-zero vector"},
      {"long axis wrong length",
       [](json& j) {
         j["upper_stage"]["longitudinal_axis_body"] = {0, 1};
       },
       "/upper_stage/longitudinal_axis_body", "must be an array of 3 numbers (got 2 elements)"},
      // along x, the top payload is lateral and the side payload longitudinal
      {"long axis along x: both given types are wrong",
       [](json& j) {
         j["upper_stage"]["longitudinal_axis_body"] = {1, 0, 0};
       },
       "/payloads/0/separation/type",
       "is \"longitudinal\" but the attachment normal is 90 deg from the upper stage's long axis "
       "(longitudinal: within 45 deg)",
       2},
  });
  const mast::Scenario sc = load_ok([](json&) {});
  check_vec(sc.upper_stage.longitudinal_axis_body, Vec3::UnitZ());  // normalised
  const mast::Scenario def =
      load_ok([](json& j) { j["upper_stage"].erase("longitudinal_axis_body"); });
  check_vec(def.upper_stage.longitudinal_axis_body, Vec3::UnitZ());
  // without type keys the type follows the axis
  const mast::Scenario x = load_ok([](json& j) {
    j["upper_stage"]["longitudinal_axis_body"] = {-1, 0, 0};
    for (int i = 0; i < 4; ++i) sep(j, i).erase("type");
  });
  CHECK(x.payloads[0].separation.type == mast::SeparationType::kLateral);
  CHECK(x.payloads[1].separation.type == mast::SeparationType::kLongitudinal);  // |cos| counts
  CHECK(x.payloads[2].separation.type == mast::SeparationType::kLateral);
  CHECK(x.payloads[3].separation.type == mast::SeparationType::kLateral);
}

TEST_CASE("load_separation: dispensers") {
  run_cases({
      {"dispensers not an array", [](json& j) { j["dispensers"] = json::object(); },
       "/dispensers", "must be an array (got an object)", 3},
      {"dispenser not an object", [](json& j) { j["dispensers"][0] = 1; }, "/dispensers/0",
       "must be an object (got a number)", 3},
      {"name missing (its CubeSats cannot find it)", [](json& j) { disp(j).erase("name"); },
       "/dispensers/0/name", "is required", 3},
      {"name empty", [](json& j) { disp(j)["name"] = ""; }, "/dispensers/0/name",
       "must not be empty", 3},
      {"duplicate dispenser names",
       [](json& j) { j["dispensers"].push_back(j["dispensers"][0]); }, "/dispensers/1/name",
       "duplicate dispenser name \"disp\""},
      {"mass zero", [](json& j) { disp(j)["mass_kg"] = 0; }, "/dispensers/0/mass_kg",
       "must be > 0 (got 0)"},
      {"moi missing", [](json& j) { disp(j).erase("moi_kgm2"); }, "/dispensers/0/moi_kgm2",
       "is required"},
      {"moi not physical",
       [](json& j) {
         disp(j)["moi_kgm2"] = {0.1, 0.1, 0.3};
       },
       "/dispensers/0/moi_kgm2", "triangle inequality"},
      // a broken mount leaves the identity rotation: the rails point along +z, so cube_b's
      // given "lateral" is reported too
      {"mount missing", [](json& j) { disp(j).erase("mount"); }, "/dispensers/0/mount",
       "is required", 2},
      {"mount position missing", [](json& j) { disp(j)["mount"].erase("pos_us_m"); },
       "/dispensers/0/mount/pos_us_m", "is required"},
      {"mount quaternion not unit",
       [](json& j) {
         disp(j)["mount"]["quat_dispenser_to_us_wxyz"] = {1, 1, 0, 0};
       },
       "/dispensers/0/mount/quat_dispenser_to_us_wxyz", "must be a unit quaternion", 2},
      {"unknown key in mount", [](json& j) { disp(j)["mount"]["pos_m"] = 1; },
       "/dispensers/0/mount/pos_m", "unknown key"},
      {"rail axis zero",
       [](json& j) {
         disp(j)["rail_axis"] = {0, 0, 0};
       },
       "/dispensers/0/rail_axis", "must be a non-zero vector"},
      {"rail_length_m zero", [](json& j) { disp(j)["rail_length_m"] = 0; },
       "/dispensers/0/rail_length_m", "must be > 0 (got 0)"},
      {"rail_length_m negative", [](json& j) { disp(j)["rail_length_m"] = -0.3; },
       "/dispensers/0/rail_length_m", "must be > 0 (got -0.3)"},
      {"rail_length_m missing", [](json& j) { disp(j).erase("rail_length_m"); },
       "/dispensers/0/rail_length_m", "is required"},
      // its CubeSats are not reported again (no slot can be valid)
      {"slots_m empty", [](json& j) { disp(j)["slots_m"] = json::array(); },
       "/dispensers/0/slots_m", "needs at least one slot"},
      {"slots_m missing", [](json& j) { disp(j).erase("slots_m"); }, "/dispensers/0/slots_m",
       "is required"},
      {"slots_m not an array", [](json& j) { disp(j)["slots_m"] = 2; }, "/dispensers/0/slots_m",
       "must be an array (got a number)"},
      {"a slot of two numbers",
       [](json& j) {
         disp(j)["slots_m"][1] = {0.05, 0.02};
       },
       "/dispensers/0/slots_m/1", "must be an array of 3 numbers"},
      {"unknown key in a dispenser", [](json& j) { disp(j)["rail_len_m"] = 0.3; },
       "/dispensers/0/rail_len_m", "unknown key"},
  });
  const mast::Scenario sc = load_ok([](json&) {});
  REQUIRE(sc.dispensers.size() == 1);
  const mast::DispenserSpec& d = sc.dispensers[0];
  CHECK(d.name == "disp");
  CHECK(d.mass.mass_kg == 10.0);
  check_vec(d.mass.cog_body_m, Vec3(0, 0, 0.2));
  check_vec(d.mount.pos_m, Vec3(0, -1, 1));
  CHECK(d.mount.quat_child_to_parent.angularDistance(
            Quat(std::sqrt(0.5), std::sqrt(0.5), 0, 0)) < 1e-12);
  check_vec(d.rail_axis, Vec3::UnitZ());  // normalised
  CHECK(d.rail_length_m == 0.3);
  REQUIRE(d.slots_m.size() == 2);
  check_vec(d.slots_m[1], Vec3(0.05, 0.02, 0));
  // defaults: identity mount rotation, rail along +z
  const mast::Scenario def = load_ok([](json& j) {
    disp(j)["mount"].erase("quat_dispenser_to_us_wxyz");
    disp(j).erase("rail_axis");
    sep(j, 3).erase("type");
  });
  CHECK(def.dispensers[0].mount.quat_child_to_parent.angularDistance(Quat::Identity()) < 1e-12);
  check_vec(def.dispensers[0].rail_axis, Vec3::UnitZ());
  // no dispensers at all, when no payload needs one
  const mast::Scenario none = load_ok([](json& j) {
    j.erase("dispensers");
    j.erase("separation_sequences");
    j["payloads"].erase(3);
    j["payloads"].erase(2);
  });
  CHECK(none.dispensers.empty());
}

TEST_CASE("load_separation: a CubeSat in a dispenser slot") {
  run_cases({
      // the CubeSat has no slot: it is not reported again in its sequence
      {"unknown dispenser", [](json& j) { pl(j, 2)["dispenser"]["name"] = "nope"; },
       "/payloads/2/dispenser/name", "unknown dispenser \"nope\" (dispensers: disp)"},
      {"unknown dispenser, none defined",
       [](json& j) {
         j.erase("dispensers");
         j["payloads"].erase(3);
         seq(j)["payloads"] = {"cube_a"};
         seq(j)["t_sep_s"] = {30};
       },
       "/payloads/2/dispenser/name", "unknown dispenser \"disp\" (dispensers: none)"},
      {"slot past the last", [](json& j) { pl(j, 2)["dispenser"]["slot"] = 2; },
       "/payloads/2/dispenser/slot", "must be in [0, 1] (dispenser \"disp\" has 2 slots)"},
      {"slot negative", [](json& j) { pl(j, 3)["dispenser"]["slot"] = -1; },
       "/payloads/3/dispenser/slot", "must be in [0, 1]"},
      {"slot not an integer", [](json& j) { pl(j, 2)["dispenser"]["slot"] = 1.5; },
       "/payloads/2/dispenser/slot", "must be an integer (got 1.5)"},
      {"slot missing", [](json& j) { pl(j, 2)["dispenser"].erase("slot"); },
       "/payloads/2/dispenser/slot", "is required"},
      {"dispenser name missing", [](json& j) { pl(j, 2)["dispenser"].erase("name"); },
       "/payloads/2/dispenser/name", "is required"},
      {"dispenser not an object", [](json& j) { pl(j, 2)["dispenser"] = "disp"; },
       "/payloads/2/dispenser", "must be an object (got a string)"},
      {"payload quaternion not unit",
       [](json& j) {
         pl(j, 3)["dispenser"]["quat_payload_to_dispenser_wxyz"] = {0, 0, 0, 2};
       },
       "/payloads/3/dispenser/quat_payload_to_dispenser_wxyz", "must be a unit quaternion"},
      {"unknown key in dispenser", [](json& j) { pl(j, 2)["dispenser"]["rail"] = 0; },
       "/payloads/2/dispenser/rail", "unknown key"},
      {"dispenser and attachment",
       [](json& j) {
         pl(j, 2)["attachment"] = {{"point_us_m", {0, 0, 0}}, {"normal_us", {0, 0, 1}}};
       },
       "/payloads/2", "give exactly one of attachment, dispenser and initial_lvlh"},
      {"a CubeSat without actuators", [](json& j) { sep(j, 2).erase("actuators"); },
       "/payloads/2/separation/actuators",
       "a CubeSat needs at least one actuator (the dispenser spring) to leave its rail"},
      {"a CubeSat with an empty actuator list",
       [](json& j) { sep(j, 3)["actuators"] = json::array(); },
       "/payloads/3/separation/actuators", "a CubeSat needs at least one actuator"},
      {"a CubeSat's type is derived from its rail",
       [](json& j) { sep(j, 3)["type"] = "longitudinal"; }, "/payloads/3/separation/type",
       "is \"longitudinal\" but the attachment normal is 90 deg"},
      {"a CubeSat's actuator outside the default interface radius (0.5 m)",
       [](json& j) {
         act(j, 3, 0)["pos_us_m"] = {-0.6, -1, 1.02};
       },
       "/payloads/3/separation/actuators/0/pos_us_m",
       "is outside the interface: 0.65 m from the attachment point, interface radius 0.5 m"},
  });

  const mast::Scenario sc = load_ok([](json&) {});
  const Quat q_du(std::sqrt(0.5), std::sqrt(0.5), 0, 0);  // +90 deg about x: y -> z, z -> -y
  const mast::PayloadSpec& a = sc.payloads[2];
  REQUIRE(a.attachment);
  REQUIRE(a.rail);
  CHECK(a.dispenser == "disp");
  CHECK(a.slot == 0);
  // attachment point = mount + rotated slot; normal = rotated rail axis
  check_vec(a.attachment->point_us_m, Vec3(0, -1, 1) + q_du * Vec3(-0.05, 0.02, 0));
  check_vec(a.attachment->point_us_m, Vec3(-0.05, -1, 1.02));
  check_vec(a.attachment->normal_us, Vec3(0, -1, 0));
  check_vec(a.attachment->interface_payload_m, Vec3::Zero());
  CHECK(a.attachment->quat_payload_to_us.angularDistance(q_du) < 1e-12);
  CHECK(a.attachment->interface_radius_m == 0.5);
  check_vec(a.rail->axis_us, Vec3(0, -1, 0));
  CHECK(a.rail->length_m == 0.3);
  CHECK(a.separation.type == mast::SeparationType::kLateral);
  // the actuator defaults to the attachment point and pushes along the rail
  REQUIRE(a.separation.actuators.size() == 1);
  check_vec(a.separation.actuators[0].pos_us_m, a.attachment->point_us_m);
  check_vec(a.separation.actuators[0].direction_us, Vec3(0, -1, 0));

  const mast::PayloadSpec& b = sc.payloads[3];
  REQUIRE(b.attachment);
  CHECK(b.slot == 1);
  check_vec(b.attachment->point_us_m, Vec3(0.05, -1, 1.02));
  check_vec(b.attachment->interface_payload_m, Vec3(0, 0, -0.01));
  // payload -> dispenser -> upper stage
  CHECK(b.attachment->quat_payload_to_us.angularDistance(q_du * Quat(0, 0, 0, 1)) < 1e-12);
  CHECK(b.separation.t_act_s == 0.5);
  // a CubeSat's cosine spring: release mass = the CubeSat's mass
  REQUIRE(b.separation.actuators.size() == 1);
  CHECK(b.separation.actuators[0].release_mass_kg == 4.0);
  CHECK(b.separation.actuators[0].t_impulse_s ==
        doctest::Approx(0.5 * kPi * std::sqrt(4.0 / 500.0)));

  // free and plainly attached payloads are not in a dispenser
  CHECK_FALSE(sc.payloads[0].rail);
  CHECK(sc.payloads[0].dispenser.empty());
  CHECK(sc.payloads[0].slot == -1);
  CHECK_FALSE(sc.payloads[4].attachment);
}

TEST_CASE("load_separation: attachment interface and separation keys") {
  run_cases({
      {"interface_radius_m zero",
       [](json& j) { pl(j, 0)["attachment"]["interface_radius_m"] = 0; },
       "/payloads/0/attachment/interface_radius_m", "must be > 0 (got 0)"},
      {"interface_radius_m negative",
       [](json& j) { pl(j, 0)["attachment"]["interface_radius_m"] = -1; },
       "/payloads/0/attachment/interface_radius_m", "must be > 0 (got -1)"},
      // both actuators sit at 0.3 m
      {"interface smaller than the actuator ring",
       [](json& j) { pl(j, 0)["attachment"]["interface_radius_m"] = 0.2; },
       kAct00 + "/pos_us_m",
       "is outside the interface: 0.3 m from the attachment point, interface radius 0.2 m", 2},
      {"t_act_s negative", [](json& j) { sep(j, 0)["t_act_s"] = -0.01; },
       "/payloads/0/separation/t_act_s", "must be >= 0 (got -0.01)"},
      {"t_act_s not a number", [](json& j) { sep(j, 0)["t_act_s"] = "10ms"; },
       "/payloads/0/separation/t_act_s", "must be a number (got a string)"},
      // a broken t_sep_s is not reported again as missing
      {"t_sep_s not a number", [](json& j) { sep(j, 0)["t_sep_s"] = "10"; },
       "/payloads/0/separation/t_sep_s", "must be a number (got a string)"},
      {"t_sep_s missing, no sequence", [](json& j) { sep(j, 0).erase("t_sep_s"); },
       "/payloads/0/separation/t_sep_s",
       "is required (or name the payload in a separation sequence)"},
      {"separation after the end", [](json& j) { sep(j, 1)["t_sep_s"] = 150; },
       "/payloads/1/separation/t_sep_s",
       "separation at 150 s (release at 150 s) must be before the end time "
       "/simulation/t_end_s = 100 s"},
      {"release just after the end", [](json& j) { sep(j, 0)["t_sep_s"] = 99.995; },
       "/payloads/0/separation/t_sep_s",
       "separation at 99.995 s (release at 100.005 s) must be before the end time"},
      {"release exactly at the end",
       [](json& j) {
         sep(j, 1)["t_sep_s"] = 99;
         sep(j, 1)["t_act_s"] = 1;
       },
       "/payloads/1/separation/t_sep_s", "separation at 99 s (release at 100 s)"},
      {"t_sep + t_act past the end",
       [](json& j) {
         sep(j, 0)["t_sep_s"] = 99;
         sep(j, 0)["t_act_s"] = 1.5;
       },
       "/payloads/0/separation/t_sep_s", "separation at 99 s (release at 100.5 s)"},
      {"type unknown", [](json& j) { sep(j, 0)["type"] = "axial"; },
       "/payloads/0/separation/type",
       "must be \"longitudinal\" or \"lateral\" (got \"axial\")"},
      {"type lateral for a longitudinal normal", [](json& j) { sep(j, 0)["type"] = "lateral"; },
       "/payloads/0/separation/type",
       "is \"lateral\" but the attachment normal is 0 deg from the upper stage's long axis "
       "(longitudinal: within 45 deg)"},
      {"type longitudinal for a lateral normal",
       [](json& j) { sep(j, 1)["type"] = "longitudinal"; }, "/payloads/1/separation/type",
       "is \"longitudinal\" but the attachment normal is 90 deg"},
      {"type lateral for a normal 30 deg off the axis",
       [](json& j) {
         pl(j, 1)["attachment"]["normal_us"] = {0.5, 0, std::sqrt(0.75)};
         sep(j, 1).erase("actuators");
       },
       "/payloads/1/separation/type", "is \"lateral\" but the attachment normal is 30 deg"},
      {"type lateral for an aft-facing normal (180 deg counts as along the axis)",
       [](json& j) {
         pl(j, 0)["attachment"]["normal_us"] = {0, 0, -1};
         sep(j, 0)["type"] = "lateral";
         sep(j, 0).erase("actuators");
       },
       "/payloads/0/separation/type", "is \"lateral\" but the attachment normal is 0 deg"},
      {"actuators not an array", [](json& j) { sep(j, 0)["actuators"] = json::object(); },
       "/payloads/0/separation/actuators", "must be an array (got an object)"},
      {"actuator not an object", [](json& j) { act(j, 0, 0) = 3; }, kAct00,
       "must be an object (got a number)"},
      {"unknown key in separation", [](json& j) { sep(j, 0)["springs"] = json::array(); },
       "/payloads/0/separation/springs", "unknown key"},
  });
  const mast::Scenario sc = load_ok([](json&) {});
  CHECK(sc.payloads[0].attachment->interface_radius_m == 0.4);
  CHECK(sc.payloads[1].attachment->interface_radius_m == 0.5);  // default
  const mast::SeparationSpec& s0 = sc.payloads[0].separation;
  CHECK(s0.t_sep_s == 10.0);
  CHECK(s0.t_act_s == 0.01);
  CHECK(s0.type == mast::SeparationType::kLongitudinal);
  CHECK(s0.sequence.empty());
  CHECK(sc.payloads[1].separation.t_act_s == 0.0);  // default
  CHECK(sc.payloads[1].separation.type == mast::SeparationType::kLateral);
  // a plainly attached payload needs no actuator (a rigid release)
  const mast::Scenario rigid = load_ok([](json& j) { sep(j, 1).erase("actuators"); });
  CHECK(rigid.payloads[1].separation.actuators.empty());
  // the last release before the end is fine
  const mast::Scenario late = load_ok([](json& j) { sep(j, 0)["t_sep_s"] = 99.9; });
  CHECK(late.payloads[0].separation.t_sep_s == 99.9);
  // a type derived at 30 deg from the axis: longitudinal
  const mast::Scenario tilted = load_ok([](json& j) {
    pl(j, 1)["attachment"]["normal_us"] = {0.5, 0, std::sqrt(0.75)};
    sep(j, 1).erase("type");
    sep(j, 1).erase("actuators");
  });
  CHECK(tilted.payloads[1].separation.type == mast::SeparationType::kLongitudinal);
}

TEST_CASE("load_separation: actuators") {
  run_cases({
      {"model missing", [](json& j) { act(j, 0, 0).erase("model"); }, kAct00 + "/model",
       "is required"},
      // the model's keys are not checked against the wrong model
      {"model unknown", [](json& j) { act(j, 1, 0)["model"] = "spring"; }, kAct10 + "/model",
       "must be \"cosine\" or \"stroke\" (got \"spring\")"},
      {"model is case-sensitive", [](json& j) { act(j, 0, 1)["model"] = "Cosine"; },
       kAct01 + "/model", "(got \"Cosine\")"},
      {"outside the interface radius",
       [](json& j) {
         act(j, 0, 0)["pos_us_m"] = {0.45, 0, 2};
       },
       kAct00 + "/pos_us_m",
       "is outside the interface: 0.45 m from the attachment point, interface radius 0.4 m"},
      {"off the interface plane",
       [](json& j) {
         act(j, 0, 0)["pos_us_m"] = {0.3, 0, 2.02};
       },
       kAct00 + "/pos_us_m", "is off the interface plane by 0.02 m (tolerance 0.01 m)"},
      {"off the plane, below it",
       [](json& j) {
         act(j, 1, 0)["pos_us_m"] = {0.88, 0, 1};
       },
       kAct10 + "/pos_us_m", "is off the interface plane by -0.02 m"},
      {"position wrong length",
       [](json& j) {
         act(j, 0, 0)["pos_us_m"] = {0.3, 0};
       },
       kAct00 + "/pos_us_m", "must be an array of 3 numbers (got 2 elements)"},
      {"direction zero",
       [](json& j) {
         act(j, 0, 1)["direction_us"] = {0, 0, 0};
       },
       kAct01 + "/direction_us", "must be a non-zero vector"},
      {"direction pointing inward",
       [](json& j) {
         act(j, 0, 1)["direction_us"] = {0, 0, -1};
       },
       kAct01 + "/direction_us",
       "must push the payload outward (its dot product with the attachment normal is <= 0)"},
      {"direction in the interface plane",
       [](json& j) {
         act(j, 1, 0)["direction_us"] = {0, 1, 0};
       },
       kAct10 + "/direction_us", "must push the payload outward"},
      {"cosine k zero", [](json& j) { act(j, 0, 0)["k_npm"] = 0; }, kAct00 + "/k_npm",
       "must be > 0 (got 0)"},
      {"cosine k missing", [](json& j) { act(j, 0, 0).erase("k_npm"); }, kAct00 + "/k_npm",
       "is required"},
      {"stroke k negative", [](json& j) { act(j, 1, 0)["k_npm"] = -1; }, kAct10 + "/k_npm",
       "must be >= 0 (got -1)"},
      {"stroke k missing", [](json& j) { act(j, 1, 0).erase("k_npm"); }, kAct10 + "/k_npm",
       "is required"},
      {"f_max_n zero", [](json& j) { act(j, 0, 0)["f_max_n"] = 0; }, kAct00 + "/f_max_n",
       "must be > 0 (got 0)"},
      {"f_max_n negative", [](json& j) { act(j, 0, 0)["f_max_n"] = -500; }, kAct00 + "/f_max_n",
       "must be > 0 (got -500)"},
      {"f_max_n missing", [](json& j) { act(j, 0, 0).erase("f_max_n"); }, kAct00 + "/f_max_n",
       "is required"},
      {"release_mass_kg zero", [](json& j) { act(j, 0, 1)["release_mass_kg"] = 0; },
       kAct01 + "/release_mass_kg", "must be > 0 (got 0)"},
      {"t_impulse_s zero", [](json& j) { act(j, 0, 1)["t_impulse_s"] = 0; },
       kAct01 + "/t_impulse_s", "must be > 0 (got 0)"},
      // pi/2 sqrt(150 / 20000) = 0.136 s
      {"t_impulse_s longer than a quarter period",
       [](json& j) { act(j, 0, 1)["t_impulse_s"] = 0.2; }, kAct01 + "/t_impulse_s",
       "is longer than a quarter period pi/2 sqrt(m/k) = 0.136"},
      {"t_impulse_s of 61 s", [](json& j) { act(j, 0, 1)["t_impulse_s"] = 61; },
       kAct01 + "/t_impulse_s", "is longer than a quarter period"},
      // the default quarter period of a very soft spring: pi/2 sqrt(200 / 0.01) = 222 s
      {"default impulse longer than 60 s", [](json& j) { act(j, 0, 0)["k_npm"] = 0.01; },
       kAct00 + "/t_impulse_s", "impulse lasts 222.14", 1},
      {"f_k_n zero", [](json& j) { act(j, 1, 0)["f_k_n"] = 0; }, kAct10 + "/f_k_n",
       "must be > 0 (got 0)"},
      {"f_k_n negative", [](json& j) { act(j, 1, 0)["f_k_n"] = -300; }, kAct10 + "/f_k_n",
       "must be > 0 (got -300)"},
      {"f_k_n missing", [](json& j) { act(j, 1, 0).erase("f_k_n"); }, kAct10 + "/f_k_n",
       "is required"},
      {"stroke_m zero", [](json& j) { act(j, 1, 0)["stroke_m"] = 0; }, kAct10 + "/stroke_m",
       "must be > 0 (got 0)"},
      {"stroke_m negative", [](json& j) { act(j, 1, 0)["stroke_m"] = -0.05; },
       kAct10 + "/stroke_m", "must be > 0 (got -0.05)"},
      {"stroke_m missing", [](json& j) { act(j, 1, 0).erase("stroke_m"); }, kAct10 + "/stroke_m",
       "is required"},
      // 300 N - 2000 N/m * 0.2 m = -100 N
      {"end force F_k - k L_f negative", [](json& j) { act(j, 1, 0)["stroke_m"] = 0.2; },
       kAct10 + "/stroke_m",
       "the spring force F_k - k L_f would be negative at the end of the stroke (-100 N)"},
      {"f_max_n on a stroke actuator", [](json& j) { act(j, 1, 0)["f_max_n"] = 300; },
       kAct10 + "/f_max_n", "applies to cosine actuators only"},
      {"release_mass_kg on a stroke actuator",
       [](json& j) { act(j, 1, 0)["release_mass_kg"] = 40; }, kAct10 + "/release_mass_kg",
       "applies to cosine actuators only"},
      {"t_impulse_s on a stroke actuator", [](json& j) { act(j, 1, 0)["t_impulse_s"] = 0.1; },
       kAct10 + "/t_impulse_s", "applies to cosine actuators only"},
      {"f_k_n on a cosine actuator", [](json& j) { act(j, 0, 0)["f_k_n"] = 300; },
       kAct00 + "/f_k_n", "applies to stroke actuators only"},
      {"stroke_m on a cosine actuator", [](json& j) { act(j, 0, 0)["stroke_m"] = 0.05; },
       kAct00 + "/stroke_m", "applies to stroke actuators only"},
      {"unknown key in an actuator", [](json& j) { act(j, 0, 0)["f_n"] = 1; },
       kAct00 + "/f_n", "unknown key"},
  });
  // two errors in one actuator are both reported
  json j = base();
  act(j, 0, 0)["f_max_n"] = -1;
  act(j, 0, 0)["stroke_m"] = 0.05;
  const LoadResult r = load(j);
  CHECK_ERROR(r, kAct00 + "/f_max_n", "must be > 0");
  CHECK_ERROR(r, kAct00 + "/stroke_m", "applies to stroke actuators only");
  CHECK(r.errors.size() == 2);
}

TEST_CASE("load_separation: actuator values and defaults, in SI units") {
  const mast::Scenario sc = load_ok([](json&) {});
  const auto& acts = sc.payloads[0].separation.actuators;
  REQUIRE(acts.size() == 2);
  // cosine with every default: release mass = payload mass, t_impulse = pi/2 sqrt(m/k),
  // direction = attachment normal
  const mast::ActuatorSpec& c0 = acts[0];
  CHECK(c0.model == mast::ActuatorModel::kCosine);
  check_vec(c0.pos_us_m, Vec3(0.3, 0, 2));
  check_vec(c0.direction_us, Vec3::UnitZ());
  CHECK(c0.f_max_n == 500.0);
  CHECK(c0.k_npm == 20000.0);
  CHECK(c0.release_mass_kg == 200.0);
  CHECK(c0.t_impulse_s == doctest::Approx(0.5 * kPi * std::sqrt(200.0 / 20000.0)).epsilon(1e-14));
  // cosine with everything given (the direction is normalised)
  const mast::ActuatorSpec& c1 = acts[1];
  check_vec(c1.direction_us, Vec3::UnitZ());
  CHECK(c1.f_max_n == 400.0);
  CHECK(c1.release_mass_kg == 150.0);
  CHECK(c1.t_impulse_s == 0.1);
  // stroke: the cosine keys stay unset; position defaults to the attachment point
  REQUIRE(sc.payloads[1].separation.actuators.size() == 1);
  const mast::ActuatorSpec& s = sc.payloads[1].separation.actuators[0];
  CHECK(s.model == mast::ActuatorModel::kStroke);
  check_vec(s.pos_us_m, Vec3(0.9, 0, 1));
  check_vec(s.direction_us, Vec3::UnitX());
  CHECK(s.f_k_n == 300.0);
  CHECK(s.k_npm == 2000.0);
  CHECK(s.stroke_m == 0.05);
  CHECK(s.f_max_n == 0.0);
  CHECK(s.t_impulse_s == 0.0);

  const mast::Scenario edge = load_ok([](json& j) {
    // a release mass sets the default impulse
    act(j, 0, 1).erase("t_impulse_s");
    // exactly a quarter period is accepted
    act(j, 0, 0)["t_impulse_s"] = 0.5 * kPi * std::sqrt(200.0 / 20000.0);
    // a tilted push, still outward
    act(j, 0, 0)["direction_us"] = {1, 0, 1};
    // within the plane tolerance, and on the interface's rim
    act(j, 0, 1)["pos_us_m"] = {-0.4, 0, 2.005};
    // a constant-force stroke spring, ending at exactly zero force is fine too
    act(j, 1, 0)["k_npm"] = 0;
    act(j, 2, 0)["stroke_m"] = 0.4;  // 40 N - 100 N/m * 0.4 m = 0
  });
  const auto& e = edge.payloads[0].separation.actuators;
  CHECK(e[1].t_impulse_s == doctest::Approx(0.5 * kPi * std::sqrt(150.0 / 20000.0)));
  check_vec(e[0].direction_us, Vec3(1, 0, 1).normalized());
  check_vec(e[1].pos_us_m, Vec3(-0.4, 0, 2.005));
  CHECK(edge.payloads[1].separation.actuators[0].k_npm == 0.0);
  CHECK(edge.payloads[2].separation.actuators[0].stroke_m == 0.4);
}

TEST_CASE("load_separation: separation sequences") {
  run_cases({
      {"sequences not an array", [](json& j) { j["separation_sequences"] = json::object(); },
       "/separation_sequences", "must be an array (got an object)", 3},
      {"sequence not an object", [](json& j) { seq(j) = "cubes"; }, kSeq,
       "must be an object (got a string)", 3},
      {"name missing", [](json& j) { seq(j).erase("name"); }, kSeq + "/name", "is required"},
      {"kind missing", [](json& j) { seq(j).erase("kind"); }, kSeq + "/kind", "is required"},
      // t_sep_s is not checked against a kind that is not known
      {"kind unknown", [](json& j) { seq(j)["kind"] = "staggered"; }, kSeq + "/kind",
       "must be \"sequential\" or \"simultaneous\" (got \"staggered\")"},
      {"payloads missing (its payloads have no time)", [](json& j) { seq(j).erase("payloads"); },
       kSeq + "/payloads", "is required", 3},
      {"payloads empty",
       [](json& j) {
         seq(j)["payloads"] = json::array();
         seq(j)["t_sep_s"] = json::array();
       },
       kSeq + "/payloads", "must name at least one payload", 3},
      {"a payload that is not a name",
       [](json& j) {
         seq(j)["payloads"][0] = 2;
       },
       kSeq + "/payloads/0", "must be a payload name (a string)", 2},
      {"unknown payload",
       [](json& j) {
         seq(j)["payloads"].push_back("ghost");
         seq(j)["t_sep_s"].push_back(50);
       },
       kSeq + "/payloads/2", "unknown payload \"ghost\""},
      {"a free payload",
       [](json& j) {
         seq(j)["payloads"].push_back("free");
         seq(j)["t_sep_s"].push_back(50);
       },
       kSeq + "/payloads/2", "payload \"free\" is not attached (it has initial_lvlh)"},
      {"a payload in two sequences",
       [](json& j) {
         j["separation_sequences"].push_back(
             {{"name", "again"}, {"kind", "simultaneous"}, {"payloads", {"cube_a"}},
              {"t_sep_s", 50}});
       },
       "/separation_sequences/1/payloads/0", "payload \"cube_a\" is already in sequence \"cubes\""},
      {"a payload twice in one sequence",
       [](json& j) {
         seq(j)["payloads"].push_back("cube_a");
         seq(j)["t_sep_s"].push_back(50);
       },
       kSeq + "/payloads/2", "payload \"cube_a\" is already in sequence \"cubes\""},
      {"a payload with its own t_sep_s",
       [](json& j) {
         j["separation_sequences"].push_back(
             {{"name", "top"}, {"kind", "simultaneous"}, {"payloads", {"big_sat"}},
              {"t_sep_s", 50}});
       },
       "/separation_sequences/1/payloads/0",
       "payload \"big_sat\" gives its own separation/t_sep_s; a payload's time comes from one "
       "place"},
      {"a CubeSat with its own t_sep_s", [](json& j) { sep(j, 2)["t_sep_s"] = 5; },
       kSeq + "/payloads/0", "payload \"cube_a\" gives its own separation/t_sep_s"},
      {"sequential times decreasing",
       [](json& j) {
         seq(j)["t_sep_s"] = {40, 30};
       },
       kSeq + "/t_sep_s/1", "sequential times must increase (30 after 40)"},
      {"sequential times equal",
       [](json& j) {
         seq(j)["t_sep_s"] = {30, 30};
       },
       kSeq + "/t_sep_s/1", "sequential times must increase (30 after 30)"},
      {"sequential time negative",
       [](json& j) {
         seq(j)["t_sep_s"] = {-1, 40};
       },
       kSeq + "/t_sep_s/0", "must be >= 0 (got -1)"},
      {"sequential time not a number",
       [](json& j) {
         seq(j)["t_sep_s"] = {30, "40"};
       },
       kSeq + "/t_sep_s/1", "must be a number"},
      {"fewer times than payloads",
       [](json& j) {
         seq(j)["t_sep_s"] = {30};
       },
       kSeq + "/t_sep_s", "needs one time per payload (1 times for 2 payloads)"},
      {"more times than payloads",
       [](json& j) {
         seq(j)["t_sep_s"] = {30, 40, 50};
       },
       kSeq + "/t_sep_s", "needs one time per payload (3 times for 2 payloads)"},
      {"sequential t_sep_s a number", [](json& j) { seq(j)["t_sep_s"] = 30; }, kSeq + "/t_sep_s",
       "must be an array (got a number)"},
      {"sequential t_sep_s missing", [](json& j) { seq(j).erase("t_sep_s"); }, kSeq + "/t_sep_s",
       "is required"},
      {"simultaneous t_sep_s an array", [](json& j) { seq(j)["kind"] = "simultaneous"; },
       kSeq + "/t_sep_s", "must be a number (got an array)"},
      {"simultaneous t_sep_s negative",
       [](json& j) {
         seq(j)["kind"] = "simultaneous";
         seq(j)["t_sep_s"] = -5;
       },
       kSeq + "/t_sep_s", "must be >= 0 (got -5)"},
      // the end-time check names the sequence's time, and the payload
      {"sequential time at the end",
       [](json& j) {
         seq(j)["t_sep_s"] = {30, 100};
       },
       kSeq + "/t_sep_s/1",
       "payload \"cube_b\": separation at 100 s (release at 100.5 s) must be before the end "
       "time /simulation/t_end_s = 100 s"},
      {"sequential time + t_act past the end",
       [](json& j) {
         seq(j)["t_sep_s"] = {30, 99.7};
       },
       kSeq + "/t_sep_s/1", "payload \"cube_b\": separation at 99.7 s (release at 100.2 s)"},
      {"simultaneous time past the end, both payloads",
       [](json& j) {
         seq(j)["kind"] = "simultaneous";
         seq(j)["t_sep_s"] = 120;
       },
       kSeq + "/t_sep_s", "payload \"cube_a\": separation at 120 s (release at 120 s)", 2},
      {"unknown key in a sequence", [](json& j) { seq(j)["times_s"] = {1, 2}; },
       kSeq + "/times_s", "unknown key"},
  });

  // the sequence's times are set on its payloads
  const mast::Scenario sc = load_ok([](json&) {});
  CHECK(sc.payloads[2].separation.t_sep_s == 30.0);
  CHECK(sc.payloads[3].separation.t_sep_s == 40.0);
  CHECK(sc.payloads[2].separation.sequence == "cubes");
  CHECK(sc.payloads[3].separation.sequence == "cubes");
  CHECK(sc.payloads[0].separation.sequence.empty());
  // the order of the payloads array, not the scenario order
  const mast::Scenario rev = load_ok([](json& j) {
    seq(j)["payloads"] = {"cube_b", "cube_a"};
  });
  CHECK(rev.payloads[3].separation.t_sep_s == 30.0);
  CHECK(rev.payloads[2].separation.t_sep_s == 40.0);
  // simultaneous: one time for all; a plain payload may join a sequence too
  const mast::Scenario sim = load_ok([](json& j) {
    sep(j, 1).erase("t_sep_s");
    seq(j)["kind"] = "simultaneous";
    seq(j)["payloads"].push_back("side_sat");
    seq(j)["t_sep_s"] = 25;
  });
  for (int i : {1, 2, 3}) {
    CHECK(sim.payloads[i].separation.t_sep_s == 25.0);
    CHECK(sim.payloads[i].separation.sequence == "cubes");
  }
  // an unnamed sequence is reported by its index
  const mast::Scenario anon = load_ok([](json& j) { seq(j)["name"] = ""; });
  CHECK(anon.payloads[2].separation.sequence == "#0");
  // without sequences, CubeSats give their own times
  const mast::Scenario own = load_ok([](json& j) {
    j.erase("separation_sequences");
    sep(j, 2)["t_sep_s"] = 30;
    sep(j, 3)["t_sep_s"] = 30;
  });
  CHECK(own.payloads[2].separation.t_sep_s == 30.0);
  CHECK(own.payloads[3].separation.sequence.empty());
  // a CubeSat whose dispenser is wrong is reported once, not again in its sequence; the other
  // member still gets its time
  json j = base();
  pl(j, 2)["dispenser"]["slot"] = 7;
  const LoadResult r = load(j);
  CHECK(r.errors.size() == 1);
  CHECK_ERROR(r, "/payloads/2/dispenser/slot", "must be in [0, 1]");
}
