// The digest of every input a load read (scenario/input_digest.cpp).

#include "scenario/input_digest.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/text_digest.hpp"
#include "scenario/load_scenario.hpp"
#include "mc/mc_scenarios.hpp"
#include "test_support.hpp"

using namespace mast;
using mast::test::fresh_dir;
using mast::test::write_text;

TEST_CASE("input digest: the scenario's digest, then every file it read") {
  CHECK(inputs_digest("{}", {}) == text_digest("{}"));
  CHECK(inputs_digest("{}", {{"/a/aocs.json", "0123"}}) == text_digest("{}") + "|/a/aocs.json=0123");
}

TEST_CASE("input digest: the change names the file that changed") {
  const std::string before = inputs_digest("{}", {{"/a/aocs.json", "01"}});
  CHECK(changed_inputs_text(before, before).empty());
  CHECK(changed_inputs_text(before, inputs_digest("{}", {{"/a/aocs.json", "02"}})) ==
        ": the file /a/aocs.json changed");
  CHECK(changed_inputs_text(before, inputs_digest("{ }", {{"/a/aocs.json", "01"}})) ==
        ": the scenario file changed");
  CHECK(changed_inputs_text(before, inputs_digest("{}", {})) ==
        ": the file /a/aocs.json is no longer read");
  CHECK(changed_inputs_text(inputs_digest("{}", {}), before) ==
        ": the file /a/aocs.json is read now");
  // a campaign of before this digest (the scenario's alone) differs by the AOCS file
  CHECK(changed_inputs_text(text_digest("{}"), before) == ": the file /a/aocs.json is read now");
}

TEST_CASE("input digest: the loader returns the AOCS file it read, with its digest") {
  const std::filesystem::path dir = fresh_dir("input_digest_aocs");
  nlohmann::json j = nlohmann::json::parse(mast::test::small_campaign_scenario_json("", 30.0));
  j["aocs"] = {{"file", "aocs.json"}};
  const std::string aocs =
      R"({"controller": {"natural_frequency_radps": 0.05}, "attitude": [{"t_s": 0, "mode": "lvlh_hold"}]})";
  write_text(dir / "scenario.json", j.dump());
  write_text(dir / "aocs.json", aocs);
  const LoadResult r = load_scenario_file((dir / "scenario.json").string());
  REQUIRE(r.ok());
  REQUIRE(r.referenced_files.size() == 1);
  CHECK(r.referenced_files[0].path == (dir / "aocs.json").string());
  CHECK(r.referenced_files[0].digest == text_digest(aocs));
  // the same file named relative to the working directory has the same digest (a campaign
  // started with a relative path is replayed with the absolute one)
  const std::filesystem::path rel =
      std::filesystem::relative(dir / "scenario.json", std::filesystem::current_path());
  REQUIRE(rel.is_relative());
  const LoadResult r_rel = load_scenario_file(rel.string());
  REQUIRE(r_rel.ok());
  CHECK(inputs_digest(r_rel.text, r_rel.referenced_files) ==
        inputs_digest(r.text, r.referenced_files));
  // an inline AOCS reads no other file
  const LoadResult inline_aocs =
      load_scenario_text(mast::test::small_campaign_scenario_json("", 30.0));
  REQUIRE(inline_aocs.ok());
  CHECK(inline_aocs.referenced_files.empty());
}
