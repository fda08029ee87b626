// validate(): the rules about a scenario's values, each violation with its JSON path.

#include "scenario/validate.hpp"

#include <doctest/doctest.h>

#include <string>

#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"

using namespace mast;

namespace {

std::shared_ptr<const Scenario> shipped(const char* name) {
  const LoadResult r = load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/" + name);
  REQUIRE(r.ok());
  return r.scenario;
}

using test::message_at;

}  // namespace

TEST_CASE("validate: every shipped scenario the loader accepts obeys the rules") {
  for (const char* name : {"vega_ssms.json", "separation_demo.json", "collision_case.json",
                           "single_separation.json"})
    CHECK_MESSAGE(validate(*shipped(name)).empty(), name);
}

TEST_CASE("validate: a broken value is named by its JSON path and its rule") {
  const auto base = shipped("vega_ssms.json");
  Scenario sc = *base;
  REQUIRE(!sc.payloads.empty());
  sc.payloads[0].mass.mass_kg = -3.0;
  CHECK(message_at(validate(sc), "/payloads/0/mass_kg") == "must be > 0 (got -3)");

  sc = *base;
  sc.sim.t_end_s = 2e7;
  CHECK(message_at(validate(sc), "/simulation/t_end_s").find("must be <= 10000000 s") == 0);

  sc = *base;
  sc.upper_stage.mass.inertia_cog_kgm2(0, 0) = 1e-3;  // breaks the triangle inequality
  CHECK(!message_at(validate(sc), "/upper_stage/moi_kgm2").empty());

  sc = *base;
  sc.sim.step.separation_dt_s = 0.5;
  CHECK(message_at(validate(sc), "/simulation/step/separation_dt_s").find("[1e-05, 0.1]") !=
        std::string::npos);

  sc = *base;
  sc.aocs.enabled = true;
  sc.aocs.damping_ratio = 0.0;
  CHECK(message_at(validate(sc), "/aocs/controller/damping_ratio") == "must be > 0 (got 0)");
}

TEST_CASE("validate: actuator rules (stroke force at the end of the stroke, quarter period)") {
  ActuatorSpec stroke;
  stroke.model = ActuatorModel::kStroke;
  stroke.k_npm = 1000.0;
  stroke.f_k_n = 50.0;
  stroke.stroke_m = 0.04;
  Diagnostics ok;
  validate_actuator(stroke, "/a", ok);
  CHECK(ok.empty());
  stroke.stroke_m = 0.06;  // F_k - k L = -10 N
  Diagnostics bad;
  validate_actuator(stroke, "/a", bad);
  REQUIRE(bad.items().size() == 1);
  CHECK(bad.items()[0].path == "/a/stroke_m");

  ActuatorSpec cosine;
  cosine.model = ActuatorModel::kCosine;
  cosine.k_npm = 1e4;
  cosine.f_max_n = 100.0;
  cosine.release_mass_kg = 100.0;
  cosine.t_impulse_s = 0.157;  // quarter period pi/2 sqrt(100/1e4) = 0.1571 s
  Diagnostics c_ok;
  validate_actuator(cosine, "/c", c_ok);
  CHECK(c_ok.empty());
  cosine.t_impulse_s = 0.2;
  Diagnostics c_bad;
  validate_actuator(cosine, "/c", c_bad);
  REQUIRE(c_bad.items().size() == 1);
  CHECK(c_bad.items()[0].message.find("quarter period") != std::string::npos);
}

TEST_CASE("validate: a release after the end is a timeline rule, not a rule of validate()") {
  Scenario sc = *shipped("single_separation.json");
  REQUIRE(!sc.payloads.empty());
  REQUIRE(sc.payloads[0].attachment.has_value());
  // a run shortened before the release is valid (the release does not happen)
  sc.sim.t_end_s = 0.5 * sc.payloads[0].separation.t_sep_s;
  CHECK(validate(sc).empty());
  Diagnostics timeline;
  validate_release_before_end(sc, 0, timeline);
  REQUIRE(timeline.items().size() == 1);
  CHECK(timeline.items()[0].path == "/payloads/0/separation/t_sep_s");
}
