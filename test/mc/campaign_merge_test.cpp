// mast merge (mc/campaign_merge.cpp): shards of one campaign become the campaign one machine
// would have written, its summary included; shards that do not belong together are refused.

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "mc/mc_scenarios.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using mast::test::read_text;
using mast::test::sh_quote;
using nlohmann::json;

TEST_CASE("merge: shards of a scenario with an AOCS file keep its requirements in the summary") {
  // the summary's requirement section comes from the scenario when the campaign's digest (the
  // scenario and every file it reads) still matches it: with an AOCS file too
  const fs::path root = mast::test::fresh_dir("mc/merge_aocs");
  mast::test::write_text(root / "aocs.json", R"({
  "controller": {"natural_frequency_radps": 0.05, "damping_ratio": 0.9,
                 "rate_time_constant_s": 60, "torque_limit_nm": [20, 20, 20]},
  "attitude": [{"t_s": 0, "mode": "detumble"}]
})");
  json j = json::parse(mast::test::small_campaign_scenario_json(
      R"([{"target": "*", "parameter": "mass_kg", "sigma": 0.02, "relative": true}])", 30.0));
  j["aocs"] = {{"file", "aocs.json"}};
  j["requirements"] = {{"min_clearance_m", 0.01}, {"max_tip_off_rate_dps", 5}};
  const fs::path scenario = root / "scenario.json";
  mast::test::write_text(scenario, j.dump(1));
  const std::string common = "mc " + sh_quote(scenario.string()) + " --runs 6 --seed 5 --quiet";
  REQUIRE(mast::test::mast_exit_status(common + " --out " + sh_quote((root / "all").string())) == 0);
  REQUIRE(mast::test::mast_exit_status(common + " --runs-range 0:4 --out " +
                                       sh_quote((root / "a").string())) == 0);
  REQUIRE(mast::test::mast_exit_status(common + " --runs-range 4:6 --out " +
                                       sh_quote((root / "b").string())) == 0);
  const mast::test::CliResult m =
      mast::test::run_mast("merge " + sh_quote((root / "b").string()) + " " +
                               sh_quote((root / "a").string()) + " --out " +
                               sh_quote((root / "m").string()),
                           root);
  REQUIRE_MESSAGE(m.status == 0, m.err);
  CHECK(read_text(root / "m" / "runs.csv") == read_text(root / "all" / "runs.csv"));
  const json one = json::parse(read_text(root / "all" / "mc_summary.json"));
  const json merged = json::parse(read_text(root / "m" / "mc_summary.json"));
  REQUIRE(one.contains("requirements"));
  REQUIRE(merged.contains("requirements"));
  // the same, but for the directory the replay commands name
  auto text_in = [](const json& x, const fs::path& dir) {
    std::string t = x.dump();
    for (size_t at; (at = t.find(dir.string())) != std::string::npos;)
      t.replace(at, dir.string().size(), "DIR");
    return t;
  };
  CHECK(text_in(merged["requirements"], root / "m") == text_in(one["requirements"], root / "all"));
  CHECK(merged["requirements"]["verdict"] == one["requirements"]["verdict"]);
  CHECK(merged["runs"] == one["runs"]);
  CHECK(merged["clearance"] == one["clearance"]);

  // the AOCS file edited after the campaign: the requirements are no longer the campaign's,
  // so the merged summary leaves them out rather than judge with other inputs
  mast::test::write_text(root / "aocs.json", R"({
  "controller": {"natural_frequency_radps": 0.06, "damping_ratio": 0.9,
                 "rate_time_constant_s": 60, "torque_limit_nm": [20, 20, 20]},
  "attitude": [{"t_s": 0, "mode": "detumble"}]
})");
  const mast::test::CliResult m2 =
      mast::test::run_mast("merge " + sh_quote((root / "a").string()) + " " +
                               sh_quote((root / "b").string()) + " --out " +
                               sh_quote((root / "m2").string()),
                           root);
  REQUIRE_MESSAGE(m2.status == 0, m2.err);
  CHECK(read_text(root / "m2" / "runs.csv") == read_text(root / "all" / "runs.csv"));
  CHECK_FALSE(json::parse(read_text(root / "m2" / "mc_summary.json")).contains("requirements"));
}
