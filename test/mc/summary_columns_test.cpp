// The campaign summary reads only the columns it needs (read_runs_csv_columns): the same
// mc_summary.json as from the whole table, whatever the scratch file's block size, a truncated
// last line dropped as read_runs_csv does.

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "mc/campaign.hpp"
#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

TEST_CASE("campaign summary: from the summary's columns alone, equal to the whole table's") {
  const fs::path dir = test::fresh_dir("mc/summary_columns");
  const LoadResult r = load_scenario_text(test::small_campaign_scenario_json(R"([
    {"target": "*", "parameter": "mass_kg", "sigma": 0.03, "relative": true},
    {"target": "*", "parameter": "t_sep_s", "sigma": 0.5, "truncate_sigma": 3},
    {"target": "nano_*", "parameter": "f_k_n", "sigma": 0.05, "relative": true}])", 40.0));
  REQUIRE(r.ok());
  CampaignOptions o;
  o.scenario_path = "(test)";
  o.seed = 5;
  o.run_begin = 0;
  o.run_end = 12;
  o.out_dir = (dir / "c").string();
  run_campaign(r.scenario, o);
  const std::string runs = (dir / "c" / "runs.csv").string();
  const CampaignInfo info = read_campaign_info((dir / "c").string());
  const RunsTable full = read_runs_csv(runs);
  const RunsTable part = read_runs_csv_columns(runs, [](const std::string& name) {
    return name.find(".min_surface_m") != std::string::npos || name.find(".sep_vel_mps") != std::string::npos ||
           name.find(".tip_off_dps") != std::string::npos || name.rfind("any_", 0) == 0 ||
           name.find("rejections") != std::string::npos;
  });
  REQUIRE(part.rows.size() == 12);
  CHECK(part.header.size() < full.header.size());
  CHECK(part.header[0] == "run");
  CHECK(part.header[2] == "status");
  CHECK(part.complete_bytes == full.complete_bytes);
  const std::string expected = campaign_summary_json(runs_numbers(full), info, "d");
  const RunsNumbers numbers = read_runs_csv_numbers(runs, [](const std::string& name) {
    return name.find(".min_surface_m") != std::string::npos || name.find(".sep_vel_mps") != std::string::npos ||
           name.find(".tip_off_dps") != std::string::npos || name.rfind("any_", 0) == 0 ||
           name.find("rejections") != std::string::npos;
  });
  REQUIRE(numbers.rows() == 12);
  CHECK(numbers.header == part.header);
  CHECK(numbers.complete_bytes == full.complete_bytes);
  CHECK(campaign_summary_json(numbers, info, "d") == expected);
  // the same from a scratch file of blocks of 5 rows (the last one short) and of 1 row
  for (size_t block_rows : {size_t{5}, size_t{1}}) {
    const RunsNumbers blocks = read_runs_csv_numbers(runs, [](const std::string&) { return true; }, block_rows);
    CHECK(campaign_summary_json(blocks, info, "d") == expected);
    CHECK(campaign_summary_json(blocks, info, "d", &r.scenario->requirements) ==
          campaign_summary_json(runs_numbers(full), info, "d", &r.scenario->requirements));
  }
  CHECK(campaign_summary_json(runs_numbers(part), info, "d") == expected);
  // what run_campaign wrote is the same summary
  CHECK(test::read_text(dir / "c" / "mc_summary.json") ==
        campaign_summary_json(runs_numbers(full), info, (dir / "c").string(), &r.scenario->requirements));
  // the numbers are the fields' values (17 significant digits: exact), the statuses and runs
  const RunsNumbers all_columns = runs_numbers(full);
  for (size_t row = 0; row < full.rows.size(); ++row) {
    CHECK(numbers.run[row] == std::stoll(full.rows[row][0]));
    CHECK(mc_status_name(numbers.status[row]) == full.rows[row][2]);
    for (size_t c = 3; c < numbers.header.size(); ++c) {
      const std::string& f = full.rows[row][static_cast<size_t>(all_columns.column(numbers.header[c]))];
      const double x = numbers.values(c)[row];
      if (f.empty()) CHECK(std::isnan(x));
      else CHECK(x == std::strtod(f.c_str(), nullptr));
    }
  }
  // a truncated last line is dropped, as by read_runs_csv
  const std::string text = test::read_text(runs);
  test::write_text(dir / "cut.csv", text.substr(0, text.size() - 7));
  const RunsTable cut = read_runs_csv_columns((dir / "cut.csv").string(), [](const std::string&) { return false; });
  CHECK(cut.rows.size() == 11);
  CHECK(cut.header.size() == 3);
  CHECK(cut.complete_bytes == read_runs_csv((dir / "cut.csv").string()).complete_bytes);
  const RunsNumbers cut_numbers = read_runs_csv_numbers((dir / "cut.csv").string(), [](const std::string&) { return false; });
  CHECK(cut_numbers.rows() == 11);
  CHECK(cut_numbers.complete_bytes == cut.complete_bytes);
  // a status that is not one is an error, not a silent row
  std::string bad = text;
  const size_t at = bad.find(",ok,");
  REQUIRE(at != std::string::npos);
  bad.replace(at, 4, ",OK?,");
  test::write_text(dir / "bad.csv", bad);
  CHECK_THROWS_WITH_AS(read_runs_csv_numbers((dir / "bad.csv").string(), [](const std::string&) { return true; }),
                       doctest::Contains("status 'OK?'"), std::runtime_error);
}
