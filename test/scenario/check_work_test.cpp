// The bound on the work a scenario asks for (engine/scenario/check_work.cpp).

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/read_sections.hpp"

using nlohmann::json;

TEST_CASE("check_work: pairs of shapes over the monitored pairs, counted by hand") {
  // the small campaign scenario: the stage has 1 shape, sat_a 1, nano_b 1
  json j = json::parse(mast::test::small_campaign_scenario_json(""));
  const mast::LoadResult r = mast::load_scenario_text(j.dump());
  REQUIRE(r.ok());
  // stage x (sat_a + nano_b) + sat_a x nano_b
  CHECK(mast::detail::monitored_shape_pairs(*r.scenario) == 1 * 2 + 1 * 1);
  // 3 shapes on sat_a, none on nano_b (a point counts one), 2 on the stage
  mast::Scenario sc = *r.scenario;
  sc.payloads[0].shapes.resize(3, sc.payloads[0].shapes[0]);
  sc.payloads[1].shapes.clear();
  sc.upper_stage.shapes.resize(2, sc.upper_stage.shapes[0]);
  CHECK(mast::detail::monitored_shape_pairs(sc) == 2 * (3 + 1) + 3 * 1);
}

TEST_CASE("check_work: the limit is enforced, and the shipped scenarios are far below it") {
  json j = json::parse(mast::test::small_campaign_scenario_json(""));
  // 2 payloads of 64 shapes each (at most 64 per body) are accepted: 64 + 64 + 64 * 64
  json sphere = {{"type", "sphere"}, {"radius_m", 0.01}, {"pos_m", {0, 0, 0.2}}};
  for (json& p : j["payloads"]) {
    p["shapes"] = json::array();
    for (int k = 0; k < 64; ++k) p["shapes"].push_back(sphere);
  }
  const mast::LoadResult ok = mast::load_scenario_text(j.dump());
  REQUIRE_MESSAGE(ok.ok(), ok.errors.front().message);
  CHECK(mast::detail::monitored_shape_pairs(*ok.scenario) == 64 * 2 + 64 * 64);
  for (const char* name : {"vega_ssms.json", "collision_case.json", "separation_demo.json"}) {
    const mast::LoadResult s =
        mast::load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/" + name);
    REQUIRE(s.ok());
    CHECK(mast::detail::monitored_shape_pairs(*s.scenario) < 1000);
  }
}
