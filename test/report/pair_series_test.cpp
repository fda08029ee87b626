// The run page's pair series (report/pair_series.hpp): pairs.csv merged with pair_samples.csv,
// and on vega_ssms's close fly-by (micro_1 / micro_3) one minimum everywhere: summary.json's,
// the refined fly-by minimum and the plotted one.

#include "report/pair_series.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "output/run_outputs.hpp"
#include "report/report.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mast;
using json = nlohmann::json;

json page_data(const std::string& html) {
  const std::string open = "<script id=\"mast-data\" type=\"application/json\">";
  const auto a = html.find(open);
  REQUIRE(a != std::string::npos);
  const auto b = html.find("</script>", a + open.size());
  return json::parse(html.substr(a + open.size(), b - a - open.size()));
}

}  // namespace

TEST_CASE("vega_ssms: the plotted minimum is the summary's and the refined fly-by's") {
  const fs::path dir = test::fresh_dir("report/pair_series_vega");
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/vega_ssms.json");
  REQUIRE(r.ok());
  {
    RunStreams streams(dir.string());
    Simulation sim(r.scenario);
    streams.attach(sim);
    sim.run_to_end();
    streams.close();
    write_run_files(dir.string(), sim, RunInfo{});
  }
  const json summary = json::parse(test::read_text(dir / "summary.json"));
  json entry;
  for (const json& p : summary["pairs"])
    if (p["body_a"] == "micro_1" && p["body_b"] == "micro_3") entry = p;
  REQUIRE(entry.is_object());
  const double d_min = entry["min_surface_distance_m"], t_min = entry["t_min_surface_distance_s"];
  // the refined fly-by minimum is the pair's minimum
  CHECK(entry["flyby_refined_min_distance_m"].get<double>() == d_min);
  CHECK(entry["flyby_refined_time_s"].get<double>() == t_min);

  // the merged series: time order, one sample per time, the minimum at its time
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < r.scenario->payloads.size() + 1; ++i)
    index[i == 0 ? r.scenario->upper_stage.name : r.scenario->payloads[i - 1].name] = i;
  const report::Trajectory tr = report::read_trajectory((dir / "trajectory.csv").string(), {});
  const auto all = report::read_pair_series(dir.string(), index, tr);
  const auto it = all.find({index["micro_1"], index["micro_3"]});
  REQUIRE(it != all.end());
  const report::PairSeries& s = it->second;
  for (std::size_t k = 1; k < s.t.size(); ++k) CHECK(s.t[k - 1] < s.t[k]);
  const auto k_min =
      static_cast<std::size_t>(std::min_element(s.surf.begin(), s.surf.end()) - s.surf.begin());
  CHECK(s.surf[k_min] == d_min);
  CHECK(s.t[k_min] == t_min);
  CHECK(s.kind[k_min] == 2);  // refined
  // pairs.csv alone starts at 3560 s; merged, the series has the monitor's checks around
  // the minimum (within 0.3 s either side) and from the flag's rise at 3550.23 s
  CHECK(s.t[k_min - 1] > t_min - 0.3);
  CHECK(s.t[k_min + 1] < t_min + 0.3);
  CHECK(s.t.front() < entry["first_flag_time_s"]["flyby"].get<double>());
  int within_60 = 0;
  for (double t : s.t) within_60 += std::abs(t - t_min) <= 60.0;
  MESSAGE(s.t.size() << " samples, " << within_60 << " within 60 s of the minimum");
  CHECK(within_60 > 100);
  const auto kept = report::pair_series_kept(s);
  CHECK(std::find(kept.begin(), kept.end(), k_min) != kept.end());

  // the page: the plotted minimum (6 decimals) at its time (10 digits)
  report::ReportOptions opt;
  fs::create_directories(dir / "js/three");
  fs::create_directories(dir / "js/chart.js");
  test::write_text(dir / "js/three/three.min.js", "var THREE={};");
  test::write_text(dir / "js/chart.js/chart.min.js", "var Chart=function(){};");
  opt.js_dir = (dir / "js").string();
  report::write_report(dir.string(), opt);
  const json page = page_data(test::read_text(dir / "report.html"));
  bool found = false;
  for (const json& p : page["pairs"]) {
    if (page["bodies"][p["a"].get<int>()]["name"] != "micro_1" ||
        page["bodies"][p["b"].get<int>()]["name"] != "micro_3")
      continue;
    found = true;
    double m = 1e9, tm = 0;
    for (std::size_t k = 0; k < p["surf"].size(); ++k)
      if (p["surf"][k].is_number() && p["surf"][k].get<double>() < m)
        m = p["surf"][k], tm = p["t"][k];
    CHECK(std::abs(m - d_min) <= 5e-7);
    CHECK(std::abs(tm - t_min) <= 1e-6);
    CHECK(p["kind"].size() == p["t"].size());
  }
  CHECK(found);
}
