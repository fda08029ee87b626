// campaign.json written and read back (mc/campaign_info.cpp).

#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include "mc/campaign.hpp"
#include "mc/campaign_files.hpp"
#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

TEST_CASE("campaign info: campaign.json reads back what was written, to the last bit") {
  const fs::path dir = test::fresh_dir("campaign_info/roundtrip");
  CampaignInfo c;
  c.scenario_path = "/a/b c/scenario.json";
  c.scenario_digest = "5fc2f4c09272d917|/a/b c/aocs.json=dbbe4dcb9734c59c";
  c.seed = std::numeric_limits<std::uint64_t>::max();  // beyond a double's 53 bits
  c.run_begin = 1000000000000LL;
  c.run_end = 1000000000007LL;
  test::write_text(dir / "campaign.json", campaign_json(c));
  const CampaignInfo r = read_campaign_info(dir.string());
  CHECK(r.scenario_path == c.scenario_path);
  CHECK(r.scenario_digest == c.scenario_digest);
  CHECK(r.seed == c.seed);
  CHECK(r.run_begin == c.run_begin);
  CHECK(r.run_end == c.run_end);
}

TEST_CASE("campaign info: a missing or broken campaign.json is a clear error naming it") {
  const fs::path dir = test::fresh_dir("campaign_info/broken");
  CHECK_THROWS_WITH(read_campaign_info(dir.string()), doctest::Contains("not a campaign directory"));
  test::write_text(dir / "campaign.json", R"({"format": "mast-mc-1", "scenario": "x"})");
  CHECK_THROWS_WITH(read_campaign_info(dir.string()),
                    doctest::Contains((dir / "campaign.json").string().c_str()));
  test::write_text(dir / "campaign.json", "{not json");
  CHECK_THROWS_WITH(read_campaign_info(dir.string()), doctest::Contains("campaign.json"));
}
