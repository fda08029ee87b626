// The bad-input catalogue: malformed scenarios, each run through the command line (`mast
// check`, and `mast run` for every one of them too), each exiting 2 with the expected JSON path
// and message on stderr and no sanitizer report (under `make test-asan` the mast binary is
// instrumented, and a report would change its exit status and print "Sanitizer"/"runtime
// error"). Most cases are one mutation of scenarios/separation_demo.json; the others are raw
// text or not a file at all. The inputs are left in build/test_tmp/robustness/catalogue/ (the
// fuzzer's seed corpus takes them, see `make fuzz`).

#include <doctest/doctest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double kRefusalWallLimitS = 120.0;
#else
constexpr double kRefusalWallLimitS = 20.0;
#endif

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using mast::test::fresh_dir;
using mast::test::read_text;
using mast::test::write_text;
using mast::test::sh_quote;
using Cli = mast::test::CliResult;
using mast::test::run_mast;


const std::string& demo_text() {
  static const std::string t =
      read_text(fs::path(MAST_SOURCE_DIR) / "scenarios" / "separation_demo.json");
  return t;
}
json demo() { return json::parse(demo_text()); }

// the demo's text with the first occurrence of `what` replaced
std::string demo_replaced(const std::string& what, const std::string& with) {
  std::string t = demo_text();
  const auto at = t.find(what);
  REQUIRE_MESSAGE(at != std::string::npos, what);
  return t.replace(at, what.size(), with);
}

// a box of edge a at the payload's CoG side of its interface
json box(double a, double z) {
  return json::array({{{"type", "box"}, {"size_m", {a, a, a}}, {"pos_m", {0, 0, z}}}});
}

/// One malformed input: its text (or a path that is not a regular file), the JSON path of the
/// error ("" for the whole file) and a fragment of the message.
struct BadInput {
  std::string name;
  std::function<std::string()> text;
  std::string path;
  std::string fragment;
  /// Not a file to write: the scenario argument as given (a directory, /dev/zero, ...).
  std::string special;
};

BadInput mutation(std::string name, std::function<void(json&)> f, std::string path,
                  std::string fragment) {
  return {std::move(name),
          [f] {
            json j = demo();
            f(j);
            return j.dump(2);
          },
          std::move(path), std::move(fragment), ""};
}

BadInput raw(std::string name, std::function<std::string()> text, std::string path,
             std::string fragment) {
  return {std::move(name), std::move(text), std::move(path), std::move(fragment), ""};
}

// a FIFO that no process writes to (made by the catalogue test): a scenario or AOCS file that
// is one would block a plain open() for ever
std::string fifo_path() {
  return (fs::path(MAST_BINARY_DIR) / "test_tmp" / "robustness" / "catalogue_fifo").string();
}

std::vector<BadInput> catalogue() {
  std::vector<BadInput> c;
  // --- not JSON, or not a scenario file at all ---------------------------------------------
  c.push_back(raw("empty_file", [] { return std::string(); }, "", "malformed JSON"));
  c.push_back(raw("whitespace_only", [] { return std::string(" \n\t\n"); }, "", "malformed JSON"));
  c.push_back(raw("truncated", [] { return demo_text().substr(0, demo_text().size() / 2); }, "",
                  "malformed JSON"));
  c.push_back(raw("trailing_comma", [] { return demo_replaced("\"name\": \"table4_separation_demo\",",
                                                              "\"name\": \"x\",,"); },
                  "", "malformed JSON at line 3"));
  c.push_back(raw("comment", [] { return "// a comment\n" + demo_text(); }, "",
                  "malformed JSON at line 1"));
  c.push_back(raw("single_quotes", [] { return demo_replaced("\"table4_separation_demo\"",
                                                             "'table4_separation_demo'"); },
                  "", "malformed JSON at line 3"));
  c.push_back(raw("binary_junk", [] {
                    std::mt19937 g(7);
                    std::string s(4096, '\0');
                    for (char& ch : s) ch = static_cast<char>(g() & 0xff);
                    s[0] = '\x9c';  // not a JSON start
                    return s;
                  },
                  "", "malformed JSON at line 1"));
  c.push_back(raw("nul_in_string", [] { return demo_replaced("table4_separation_demo",
                                                             std::string("tab\0le", 6)); },
                  "", "malformed JSON at line 3"));
  c.push_back(raw("bad_utf8_in_name", [] { return demo_replaced("table4_separation_demo",
                                                                "table\xff\xfe"); },
                  "", "malformed JSON at line 3"));
  c.push_back(raw("nan_literal", [] { return demo_replaced("\"mass_kg\": 1200", "\"mass_kg\": NaN"); },
                  "", "malformed JSON"));
  c.push_back(raw("infinity_literal",
                  [] { return demo_replaced("\"mass_kg\": 1200", "\"mass_kg\": Infinity"); }, "",
                  "malformed JSON"));
  c.push_back(raw("number_overflow",
                  [] { return demo_replaced("\"mass_kg\": 1200", "\"mass_kg\": 1e400"); },
                  "/upper_stage/mass_kg", "number 1e400 is out of range"));
  c.push_back(raw("negative_overflow",
                  [] { return demo_replaced("\"t_end_s\": 6000", "\"t_end_s\": -2e308"); },
                  "/simulation/t_end_s", "is out of range"));
  c.push_back(raw("duplicate_key", [] { return demo_replaced("\"name\": \"table4_separation_demo\",",
                                                             "\"name\": \"a\", \"name\": \"b\","); },
                  "/name", "duplicate key"));
  c.push_back(raw("deeply_nested", [] {
                    return demo_replaced("\"description\":",
                                         "\"deep\": " + std::string(100, '[') +
                                             std::string(100, ']') + ", \"description\":");
                  },
                  "/deep" + [] {
                    std::string p;
                    for (int i = 0; i < 63; ++i) p += "/0";
                    return p;
                  }(),
                  "JSON nesting deeper than 64 levels"));
  c.push_back(raw("top_level_array", [] { return "[" + demo_text() + "]"; }, "",
                  "the scenario must be a JSON object { ... } (got an array)"));
  c.push_back({"directory", nullptr, "", "it is a directory", "<dir>"});
  c.push_back({"missing_file", nullptr, "", "no such file", "<missing>"});
  // not regular files: refused before a byte is read (a FIFO without a writer would block the
  // open for ever; /dev/zero would stream)
  c.push_back({"dev_null", nullptr, "", "it is a character device, not a regular file", "/dev/null"});
  c.push_back({"dev_zero_endless", nullptr, "", "it is a character device, not a regular file",
               "/dev/zero"});
  c.push_back({"fifo_without_writer", nullptr, "", "it is a FIFO, not a regular file", "<fifo>"});

  // --- types, missing and unknown keys -----------------------------------------------------
  c.push_back(mutation("schema_version_string", [](json& j) { j["schema_version"] = "1"; },
                       "/schema_version", "must be an integer (got a string)"));
  c.push_back(mutation("schema_version_2", [](json& j) { j["schema_version"] = 2; },
                       "/schema_version", "must be 1 (got 2)"));
  c.push_back(mutation("missing_name", [](json& j) { j.erase("name"); }, "/name", "is required"));
  c.push_back(mutation("missing_simulation", [](json& j) { j.erase("simulation"); }, "/simulation",
                       "is required"));
  c.push_back(mutation("missing_moi", [](json& j) { j["payloads"][0].erase("moi_kgm2"); },
                       "/payloads/0/moi_kgm2", "is required"));
  c.push_back(mutation("upper_stage_array", [](json& j) { j["upper_stage"] = json::array(); },
                       "/upper_stage", "must be an object (got an array)"));
  c.push_back(mutation("unknown_top_key", [](json& j) { j["colour"] = "red"; }, "/colour",
                       "unknown key"));
  c.push_back(mutation("unknown_actuator_key",
                       [](json& j) { j["payloads"][0]["separation"]["actuators"][1]["preload"] = 1; },
                       "/payloads/0/separation/actuators/1/preload", "unknown key"));
  c.push_back(mutation("mass_string", [](json& j) { j["upper_stage"]["mass_kg"] = "1200"; },
                       "/upper_stage/mass_kg", "must be a number (got a string)"));
  c.push_back(mutation("vector_two_elements",
                       [](json& j) { j["upper_stage"]["initial"]["rate_body_dps"] = {5, 0.1}; },
                       "/upper_stage/initial/rate_body_dps", "must be an array of 3 numbers (got 2"));
  c.push_back(mutation("vector_element_null",
                       [](json& j) { j["payloads"][0]["cog_body_m"][2] = nullptr; },
                       "/payloads/0/cog_body_m/2", "must be a number (got null)"));
  c.push_back(mutation("payloads_object", [](json& j) { j["payloads"] = json::object(); },
                       "/payloads", "must be an array (got an object)"));
  c.push_back(mutation("payload_number", [](json& j) { j["payloads"][5] = 5; }, "/payloads/5",
                       "must be an object (got a number)"));
  c.push_back(mutation("drag_string",
                       [](json& j) { j["simulation"]["environment"]["drag"] = "yes"; },
                       "/simulation/environment/drag", "must be true or false (got a string)"));
  c.push_back(mutation("gravity_model_unknown",
                       [](json& j) { j["simulation"]["environment"]["gravity_model"] = "moon"; },
                       "/simulation/environment/gravity_model", "must be one of none, point_mass"));
  c.push_back(mutation("epoch_not_a_date", [](json& j) { j["epoch_utc"] = "2026-02-30T00:00:00Z"; },
                       "/epoch_utc", "on a real calendar date"));

  // --- numbers: huge, tiny, out of range ---------------------------------------------------
  c.push_back(mutation("t_end_huge", [](json& j) { j["simulation"]["t_end_s"] = 1e300; },
                       "/simulation/t_end_s", "must be <= 10000000 s (got 1e+300)"));
  c.push_back(mutation("t_end_zero", [](json& j) { j["simulation"]["t_end_s"] = 0; },
                       "/simulation/t_end_s", "must be > 0 (got 0)"));
  c.push_back(mutation("output_dt_tiny", [](json& j) { j["simulation"]["output_dt_s"] = 1e-9; },
                       "/simulation/output_dt_s", "gives more than 10000000 samples"));
  c.push_back(mutation("separation_step_100s",
                       [](json& j) { j["simulation"]["step"]["separation_dt_s"] = 100; },
                       "/simulation/step/separation_dt_s", "must be in [1e-05, 0.1] (got 100)"));
  c.push_back(mutation("separation_step_coarse",
                       [](json& j) { j["simulation"]["step"]["separation_dt_s"] = 0.05; },
                       "/simulation/step/separation_dt_s",
                       "must resolve every spring impulse in at least 10 steps: 0.05 s is too long"));
  c.push_back(mutation("coast_step_zero",
                       [](json& j) { j["simulation"]["step"]["coast_dt_s"] = 0; },
                       "/simulation/step/coast_dt_s", "must be in [1e-06, 60] (got 0)"));
  c.push_back(mutation("too_many_steps", [](json& j) {
                         j["simulation"]["t_end_s"] = 1e7;
                         j["simulation"]["output_dt_s"] = 1000;
                         j["simulation"]["step"]["coast_dt_s"] = 1e-5;
                       },
                       "/simulation/step/coast_dt_s", "gives more than 100000000 steps"));
  c.push_back(mutation("mass_huge", [](json& j) { j["payloads"][0]["mass_kg"] = 1e300; },
                       "/payloads/0/mass_kg", "must be <= 1000000000 kg (got 1e+300)"));
  c.push_back(mutation("moi_huge", [](json& j) { j["upper_stage"]["moi_kgm2"] = {1e300, 1e300, 1e300}; },
                       "/upper_stage/moi_kgm2", "must be <= 1e+12 kg m^2 in magnitude (got 1e+300)"));
  c.push_back(mutation("position_huge",
                       [](json& j) { j["payloads"][0]["attachment"]["point_us_m"] = {0, 0, 1e200}; },
                       "/payloads/0/attachment/point_us_m", "must be within 1000 m"));

  // --- physics -----------------------------------------------------------------------------
  c.push_back(mutation("mass_zero", [](json& j) { j["upper_stage"]["mass_kg"] = 0; },
                       "/upper_stage/mass_kg", "must be > 0 (got 0)"));
  c.push_back(mutation("mass_negative", [](json& j) { j["payloads"][0]["mass_kg"] = -250; },
                       "/payloads/0/mass_kg", "must be > 0 (got -250)"));
  c.push_back(mutation("moi_zero", [](json& j) { j["payloads"][1]["moi_kgm2"] = {3, 0, 2.5}; },
                       "/payloads/1/moi_kgm2", "every moment of inertia must be > 0 (got 0 at index 1)"));
  c.push_back(mutation("inertia_triangle", [](json& j) { j["payloads"][0]["moi_kgm2"] = {1, 1, 5}; },
                       "/payloads/0/moi_kgm2", "triangle inequality"));
  c.push_back(mutation("inertia_not_positive_definite", [](json& j) {
                         j["payloads"][4]["moi_kgm2"] = {1, 1, 1};
                         j["payloads"][4]["poi_kgm2"] = {1, 0, 0};
                       },
                       "/payloads/4/moi_kgm2", "positive definite"));
  c.push_back(mutation("quaternion_zero_norm", [](json& j) {
                         j["upper_stage"]["initial"]["attitude"]["quat_body_to_frame_wxyz"] = {0, 0, 0, 0};
                       },
                       "/upper_stage/initial/attitude/quat_body_to_frame_wxyz",
                       "must be a unit quaternion (w, x, y, z) (got norm 0)"));
  c.push_back(mutation("normal_zero",
                       [](json& j) { j["payloads"][0]["attachment"]["normal_us"] = {0, 0, 0}; },
                       "/payloads/0/attachment/normal_us", "must be a non-zero vector"));
  c.push_back(mutation("orbit_inside_earth", [](json& j) {
                         j["upper_stage"]["initial"]["orbit"]["altitude_m"] = -100000;
                       },
                       "/upper_stage/initial/orbit", "perigee is below the Earth's surface"));
  c.push_back(mutation("state_inside_earth", [](json& j) {
                         j["upper_stage"]["initial"].erase("orbit");
                         j["upper_stage"]["initial"]["state_eci"] = {{"pos_m", {6e6, 0, 0}},
                                                                     {"vel_mps", {0, 7500, 0}}};
                       },
                       "/upper_stage/initial/state_eci/pos_m", "is inside the Earth"));
  c.push_back(mutation("eccentricity_one",
                       [](json& j) { j["upper_stage"]["initial"]["orbit"]["eccentricity"] = 1; },
                       "/upper_stage/initial/orbit/eccentricity", "must be in [0, 1) (got 1)"));
  c.push_back(mutation("hyperbolic_state", [](json& j) {
                         j["upper_stage"]["initial"].erase("orbit");
                         j["upper_stage"]["initial"]["state_eci"] = {{"pos_m", {7.2e6, 0, 0}},
                                                                     {"vel_mps", {0, 12000, 0}}};
                       },
                       "/upper_stage/initial/state_eci", "must be an elliptic orbit"));
  c.push_back(mutation("inclination_200",
                       [](json& j) { j["upper_stage"]["initial"]["orbit"]["inclination_deg"] = 200; },
                       "/upper_stage/initial/orbit/inclination_deg", "must be in [0, 180]"));

  // --- the separation plan -----------------------------------------------------------------
  c.push_back(mutation("separation_after_end",
                       [](json& j) { j["payloads"][0]["separation"]["t_sep_s"] = 7000; },
                       "/payloads/0/separation/t_sep_s",
                       "separation at 7000 s (release at 7000.01 s) must be before the end time"));
  c.push_back(mutation("sequence_time_after_end",
                       [](json& j) { j["separation_sequences"][0]["t_sep_s"][1] = 6500; },
                       "/separation_sequences/0/t_sep_s/1", "must be before the end time"));
  c.push_back(mutation("separation_negative",
                       [](json& j) { j["payloads"][1]["separation"]["t_sep_s"] = -1; },
                       "/payloads/1/separation/t_sep_s", "must be >= 0 (got -1)"));
  c.push_back(mutation("missing_t_sep",
                       [](json& j) { j["payloads"][1]["separation"].erase("t_sep_s"); },
                       "/payloads/1/separation/t_sep_s", "is required"));
  c.push_back(mutation("actuator_model_unknown", [](json& j) {
                         j["payloads"][0]["separation"]["actuators"][0]["model"] = "rocket";
                       },
                       "/payloads/0/separation/actuators/0/model", "must be \"cosine\" or \"stroke\""));
  c.push_back(mutation("unknown_dispenser",
                       [](json& j) { j["payloads"][2]["dispenser"]["name"] = "nowhere"; },
                       "/payloads/2/dispenser/name", "unknown dispenser \"nowhere\""));
  c.push_back(mutation("dispenser_slot_out_of_range",
                       [](json& j) { j["payloads"][3]["dispenser"]["slot"] = 7; },
                       "/payloads/3/dispenser/slot", "must be in [0, 1]"));
  c.push_back(mutation("attached_and_free", [](json& j) {
                         j["payloads"][4]["attachment"] = j["payloads"][0]["attachment"];
                       },
                       "/payloads/4", "give exactly one of attachment, dispenser and initial_lvlh"));
  c.push_back(mutation("neither_attached_nor_free",
                       [](json& j) { j["payloads"][5].erase("initial_lvlh"); }, "/payloads/5",
                       "needs attachment or dispenser (with separation), or initial_lvlh"));
  c.push_back(mutation("overlapping_payloads", [](json& j) {
                         // a twin of mini_sat on the same interface: both 0.8 m boxes
                         j["payloads"][0]["shapes"] = box(0.8, 0.5);
                         json twin = j["payloads"][0];
                         twin["name"] = "mini_twin";
                         twin["separation"]["t_sep_s"] = 1400;
                         j["payloads"].push_back(twin);
                       },
                       "/payloads/0", "overlaps payload \"mini_twin\" at t = 0"));
  c.push_back(mutation("payload_inside_structure", [](json& j) {
                         j["upper_stage"]["shapes"] = json::array(
                             {{{"type", "cylinder"}, {"radius_m", 1.0}, {"height_m", 3.6},
                               {"pos_m", {0, 0, 0.2}}}});
                         j["payloads"][0]["shapes"] = box(0.6, -0.2);
                       },
                       "/payloads/0", "overlaps the upper stage's structure at t = 0"));
  c.push_back(mutation("duplicate_payload_names",
                       [](json& j) { j["payloads"][1]["name"] = "mini_sat"; }, "/payloads/1/name",
                       "duplicate body name \"mini_sat\" (also at /payloads/0/name)"));
  c.push_back(mutation("payload_named_like_upper_stage",
                       [](json& j) { j["payloads"][4]["name"] = "upper_stage"; }, "/payloads/4/name",
                       "duplicate body name \"upper_stage\""));
  c.push_back(mutation("empty_name", [](json& j) { j["payloads"][4]["name"] = ""; },
                       "/payloads/4/name", "must not be empty"));
  c.push_back(mutation("ten_thousand_payloads", [](json& j) {
                         const json flier = j["payloads"][5];
                         j["payloads"] = json::array();
                         for (int i = 0; i < 10000; ++i) {
                           json p = flier;
                           p["name"] = "flier_" + std::to_string(i);
                           p["initial_lvlh"]["pos_m"] = {0, 0, -20.0 - i};
                           j["payloads"].push_back(p);
                         }
                         j.erase("separation_sequences");
                       },
                       "/payloads", "holds 10000 payloads; at most 1000 are allowed"));
  c.push_back(mutation("thousand_payloads_of_64_spheres", [](json& j) {
                         // within the per-body limits, but 2e9 pairs of shapes to compare
                         json flier = j["payloads"][5];
                         flier["shapes"] = json::array();
                         for (int k = 0; k < 64; ++k)
                           flier["shapes"].push_back({{"type", "sphere"}, {"radius_m", 0.05},
                                                      {"pos_m", {0.1 * (k % 4), 0.1 * (k / 4 % 4), 0.1 * (k / 16)}}});
                         j["payloads"] = json::array();
                         for (int i = 0; i < 1000; ++i) {
                           json p = flier;
                           p["name"] = "flier_" + std::to_string(i);
                           p["initial_lvlh"]["pos_m"] = {0, 0, -20.0 - i};
                           j["payloads"].push_back(p);
                         }
                         j.erase("separation_sequences");
                       },
                       "/payloads", "pairs of shapes (at most 1000000 are allowed"));
  c.push_back(mutation("too_many_shapes", [](json& j) {
                         json shapes = json::array();
                         for (int i = 0; i < 100; ++i)
                           shapes.push_back({{"type", "sphere"}, {"radius_m", 0.01},
                                             {"pos_m", {0, 0, 0.02 * i}}});
                         j["payloads"][4]["shapes"] = shapes;
                       },
                       "/payloads/4/shapes", "holds 100 shapes; at most 64 are allowed"));
  c.push_back(mutation("aocs_file_empty_name", [](json& j) { j["aocs"] = {{"file", ""}}; },
                       "/aocs/file", "must not be empty"));
  c.push_back(mutation("aocs_file_directory", [](json& j) { j["aocs"] = {{"file", "/tmp"}}; },
                       "/aocs/file", "the AOCS file /tmp is a directory"));
  c.push_back(mutation("aocs_file_missing", [](json& j) { j["aocs"] = {{"file", "no_such_aocs.json"}}; },
                       "/aocs/file", "cannot open the AOCS file"));
  c.push_back(mutation("aocs_file_fifo", [](json& j) { j["aocs"] = {{"file", fifo_path()}}; },
                       "/aocs/file", "is a FIFO, not a regular file"));

  // --- names (issue 19: they become runs.csv column names and fill every output row) ------
  c.push_back(mutation("body_name_comma", [](json& j) { j["payloads"][0]["name"] = "a,b"; },
                       "/payloads/0/name",
                       "a body name may hold only ASCII letters, digits, '_' and '-' (got \"a,b\""));
  c.push_back(mutation("body_name_semicolon", [](json& j) { j["payloads"][1]["name"] = "a;b"; },
                       "/payloads/1/name", "a body name may hold only ASCII letters"));
  c.push_back(mutation("body_name_slash", [](json& j) { j["upper_stage"]["name"] = "upper_stage/x"; },
                       "/upper_stage/name", "character 12 \"/\""));
  c.push_back(mutation("body_name_dot", [](json& j) { j["payloads"][4]["name"] = "x.mass_kg"; },
                       "/payloads/4/name", "a body name may hold only ASCII letters"));
  c.push_back(mutation("body_name_space", [](json& j) { j["payloads"][4]["name"] = "free flier"; },
                       "/payloads/4/name", "a body name may hold only ASCII letters"));
  c.push_back(mutation("body_name_newline",
                       [](json& j) { j["payloads"][0]["name"] = "evil\nfake.json: /x: injected"; },
                       "/payloads/0/name", "(got \"evil\\nfake.json: /x: injected\""));
  c.push_back(mutation("body_name_one_megabyte",
                       [](json& j) { j["payloads"][0]["name"] = std::string(1 << 20, 'n'); },
                       "/payloads/0/name", "must be at most 64 characters long (got 1048576"));
  c.push_back(mutation("scenario_name_too_long", [](json& j) { j["name"] = std::string(129, 's'); },
                       "/name", "must be at most 128 characters long (got 129"));
  c.push_back(mutation("scenario_name_escape_code", [](json& j) { j["name"] = "demo\x1b[2J"; },
                       "/name", "must not hold control characters (got \"demo\\e[2J\")"));
  c.push_back(mutation("dispenser_name_too_long", [](json& j) {
                         j["dispensers"][0]["name"] = std::string(65, 'd');
                       },
                       "/dispensers/0/name", "must be at most 64 characters long (got 65"));
  c.push_back(mutation("two_cubesats_one_slot",
                       [](json& j) { j["payloads"][3]["dispenser"]["slot"] = 0; },
                       "/payloads/3/dispenser/slot",
                       "slot 0 of dispenser \"dispenser_a\" holds payload \"cubesat_1\" already"));

  // --- springs the separation step cannot resolve (issue 19: the energy was lost) -----------
  c.push_back(mutation("stroke_within_one_step", [](json& j) {
                         json& a = j["payloads"][1]["separation"]["actuators"][0];
                         a["f_k_n"] = 1e8;
                         a["k_npm"] = 0;
                         a["stroke_m"] = 0.1;
                       },
                       "/simulation/step/separation_dt_s",
                       "must resolve every stroke in at least 10 steps: 0.001 s is too long: the "
                       "stroke of /payloads/1/separation/actuators/0 ends after"));
  c.push_back(mutation("stroke_force_1e300", [](json& j) {
                         json& a = j["payloads"][1]["separation"]["actuators"][0];
                         a["f_k_n"] = 1e300;
                         a["k_npm"] = 0;
                       },
                       "/payloads/1/separation/actuators/0/f_k_n", "is too stiff to resolve"));

  // --- dispersion bounds -------------------------------------------------------------------
  c.push_back(mutation("truncate_sigma_tiny", [](json& j) {
                         j["dispersions"] = json::array({{{"target", "*"}, {"parameter", "mass_kg"},
                                                          {"sigma", 0.01}, {"relative", true},
                                                          {"truncate_sigma", 1e-300}}});
                       },
                       "/dispersions/0/truncate_sigma", "must be >= 0.1 (got 1e-300)"));
  return c;
}

// stderr holds a line "FILE: PATH: message" (or "FILE: message" for the whole file) whose
// message contains the fragment
bool has_error_line(const std::string& err, const std::string& file, const std::string& path,
                    const std::string& fragment) {
  std::istringstream in(err);
  std::string line;
  const std::string head = file + ": " + (path.empty() ? std::string() : path + ": ");
  while (std::getline(in, line)) {
    if (line.rfind(head, 0) != 0) continue;
    const std::string message = line.substr(head.size());
    if (path.empty() && message.rfind("/", 0) == 0) continue;  // a line with a path
    if (message.find(fragment) != std::string::npos) return true;
  }
  return false;
}

bool sanitizer_report(const std::string& err) {
  return err.find("Sanitizer") != std::string::npos ||
         err.find("runtime error:") != std::string::npos;
}

}  // namespace

TEST_CASE("bad-input catalogue: every case exits 2 with its JSON path and message") {
  const fs::path dir = fresh_dir("robustness/catalogue");
  fs::create_directories(dir / "a_directory.json");
  fs::remove(fifo_path());
  REQUIRE(mkfifo(fifo_path().c_str(), 0600) == 0);
  const std::vector<BadInput> cases = catalogue();
  CHECK(cases.size() >= 40);
  MESSAGE("bad-input catalogue: " << cases.size() << " cases");
  std::set<std::string> names;
  int index = 0;
  for (const BadInput& c : cases) {
    INFO("case " << index << ": " << c.name);
    CHECK(names.insert(c.name).second);
    std::string file;
    if (c.special == "<dir>")
      file = (dir / "a_directory.json").string();
    else if (c.special == "<missing>")
      file = (dir / "no_such_file.json").string();
    else if (c.special == "<fifo>")
      file = fifo_path();
    else if (!c.special.empty())
      file = c.special;
    else {
      char prefix[8];
      std::snprintf(prefix, sizeof prefix, "%02d_", index);
      file = (dir / (prefix + c.name + ".json")).string();
      write_text(file, c.text());
    }
    ++index;
    const std::string expected =
        file + ": " + (c.path.empty() ? std::string() : c.path + ": ") + "..." + c.fragment + "...";
    const auto t0 = std::chrono::steady_clock::now();
    const Cli check = run_mast("check " + sh_quote(file), dir);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(check.status == 2);
    CHECK_MESSAGE(has_error_line(check.err, file, c.path, c.fragment),
                  "expected: " << expected << "\ngot:\n" << check.err);
    CHECK_FALSE(sanitizer_report(check.err));
    CHECK(check.out.find("ok") == std::string::npos);
    // bounded work even for the largest inputs (10,000 payloads, 64 MiB of zeros): a refusal
    // that took minutes would be a runaway, not a measurement (20 s; 120 s under the
    // sanitizers, where case 75 took 26.6 s at load 10 in make test-asan)
    CHECK_MESSAGE(wall < kRefusalWallLimitS, "mast check took " << wall << " s");

    // mast run refuses the same input with the same message, and writes no outputs
    const fs::path out = dir / ("run_out_" + c.name);
    const Cli run = run_mast("run " + sh_quote(file) + " --quiet --out " + sh_quote(out.string()), dir);
    CHECK(run.status == 2);
    CHECK_MESSAGE(has_error_line(run.err, file, c.path, c.fragment),
                  "expected: " << expected << "\ngot:\n" << run.err);
    CHECK_FALSE(sanitizer_report(run.err));
    CHECK_FALSE(fs::exists(out / "summary.json"));
  }
}

TEST_CASE("bad-input catalogue: an empty payload list is a valid coast of the upper stage") {
  // payloads: [] (or no payloads key) is valid: the upper stage coasts alone; documented in
  // scenarios/SCHEMA.md. Its dispenser stays empty.
  const fs::path dir = fresh_dir("robustness/empty_payloads");
  json j = demo();
  j["payloads"] = json::array();
  j.erase("separation_sequences");
  j["simulation"]["t_end_s"] = 60;
  write_text(dir / "coast.json", j.dump(2));
  const Cli check = run_mast("check " + sh_quote((dir / "coast.json").string()), dir);
  CHECK_MESSAGE(check.status == 0, check.err);
  CHECK(check.out.find("1 bodies (upper stage + 0 payloads") != std::string::npos);
  const Cli run = run_mast("run " + sh_quote((dir / "coast.json").string()) + " --quiet --out " +
                               sh_quote((dir / "out").string()),
                           dir);
  REQUIRE_MESSAGE(run.status == 0, run.err);
  const json summary = json::parse(read_text(dir / "out" / "summary.json"));
  CHECK(summary["status"] == "completed");
  CHECK(summary["bodies"].size() == 1);
  CHECK(summary["simulated_time_s"] == 60.0);
  CHECK_FALSE(sanitizer_report(run.err));
}
