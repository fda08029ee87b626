// The page data of a run directory (report/run_page.cpp), from a small two-payload run: the
// bodies with their separation times from summary.json, the pair table (closest first) and the
// closest approach to the stage, the free tracks' kept samples equal to trajectory.csv's
// positions relative to the stage, every trajectory sample within the position tolerance of
// the track's linear interpolation (computed here), the size budget coarsening the tolerance,
// and the geometry taken from the options when the directory has none.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mc/mc_scenarios.hpp"
#include "output/run_outputs.hpp"
#include "mc/runs_table.hpp"
#include "report/csv_reader.hpp"
#include "report/report.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// the small campaign scenario sampled every 0.5 s, run with the outputs of `mast run`
void run_small(const fs::path& dir) {
  json j = json::parse(test::small_campaign_scenario_json("", 30.0));
  j["simulation"]["output_dt_s"] = 0.5;
  const LoadResult r = load_scenario_text(j.dump());
  REQUIRE(r.ok());
  RunStreams streams(dir.string());
  Simulation sim(r.scenario);
  streams.attach(sim);
  sim.run_to_end();
  streams.close();
  write_run_files(dir.string(), sim, RunInfo{});
}

// trajectory.csv of one body: time -> position
struct Track {
  std::vector<double> t;
  std::vector<Vec3> p;
};
Track body_track(const std::vector<std::vector<std::string>>& rows, const std::string& name) {
  Track tr;
  for (size_t i = 1; i < rows.size(); ++i)
    if (rows[i][1] == name) {
      tr.t.push_back(std::stod(rows[i][0]));
      tr.p.emplace_back(std::stod(rows[i][2]), std::stod(rows[i][3]), std::stod(rows[i][4]));
    }
  return tr;
}

std::vector<std::vector<std::string>> read_rows(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(test::read_text(p));
  std::string line;
  while (std::getline(in, line)) rows.push_back(split_csv_line(line));
  return rows;
}

}  // namespace

TEST_CASE("run page: bodies, pairs and tracks from the run's files") {
  const fs::path dir = test::fresh_dir("report/run_page");
  run_small(dir);
  report::ReportOptions opt;
  report::ReportStats stats;
  const json page = json::parse(report::run_page_data(dir.string(), opt, &stats, 10'000'000));
  const json summary = json::parse(test::read_text(dir / "summary.json"));
  CHECK(page["kind"] == "run");
  CHECK(page["scenario"] == "mc_small");
  CHECK(page["status"] == "completed");
  CHECK(page["t_end_s"].get<double>() == doctest::Approx(30.0));
  REQUIRE(page["bodies"].size() == 3);
  CHECK(page["bodies"][0]["name"] == "upper_stage");
  CHECK(page["bodies"][0]["t_free_s"].is_null());
  for (size_t i = 0; i < 2; ++i) {
    const json& sep = summary["separations"][i];
    const json& b = page["bodies"][i + 1];
    CHECK(b["name"] == sep["payload"]);
    CHECK(b["t_free_s"] == sep["t_free_s"]);
    CHECK(b["t_release_s"] == sep["t_release_s"]);
    CHECK(b["t_command_s"] == sep["t_command_s"]);
  }
  // the pair table: no flags here, so by minimum surface distance; the closest to the stage
  const json& table = page["pair_table"];
  CHECK(table.size() == summary["pairs"].size());
  CHECK(page["pairs_monitored"] == summary["pairs"].size());
  double stage_min = INFINITY;
  for (const json& p : summary["pairs"])
    if (p["body_a"] == "upper_stage" || p["body_b"] == "upper_stage")
      stage_min = std::min(stage_min, p["min_surface_distance_m"].get<double>());
  for (size_t i = 1; i < table.size(); ++i)
    CHECK(table[i]["min_surface_distance_m"].get<double>() >= table[i - 1]["min_surface_distance_m"].get<double>());
  CHECK(page["closest"]["stage"]["min_surface_distance_m"].get<double>() == stage_min);
  CHECK(page["separations"] == summary["separations"]);

  // the free tracks: positions relative to the stage; kept samples are trajectory.csv's, and
  // interpolating between them reproduces every sample within the tolerance
  const auto rows = read_rows(dir / "trajectory.csv");
  const Track us = body_track(rows, "upper_stage");
  CHECK(stats.samples_in == us.t.size() * 3);
  CHECK(page["decimation"]["samples_in"] == stats.samples_in);
  CHECK(stats.samples_out <= stats.samples_in);
  CHECK(stats.tolerance_used.pos_m == opt.tolerance.pos_m);  // within the budget at once
  REQUIRE(page["tracks"].size() == 3);
  CHECK(page["tracks"][0].is_null());
  for (size_t b = 1; b < 3; ++b) {
    const std::string name = page["bodies"][b]["name"];
    INFO(name);
    const Track body = body_track(rows, name);
    const json& free = page["tracks"][b]["free"];
    REQUIRE(free.is_object());
    const auto t = free["t"].get<std::vector<double>>();
    const auto p = free["p"].get<std::vector<double>>();
    REQUIRE(p.size() == 3 * t.size());
    REQUIRE(t.size() >= 2);
    CHECK(t.size() < body.t.size());  // decimated: the free flight is nearly straight
    auto rel_at = [&](size_t k) { return body.p[k] - us.p[k]; };
    auto sample_of = [&](double time) {
      return static_cast<size_t>(std::lower_bound(body.t.begin(), body.t.end(), time - 1e-6) - body.t.begin());
    };
    for (size_t n = 0; n < t.size(); ++n) {
      const Vec3 want = rel_at(sample_of(t[n]));
      for (int i = 0; i < 3; ++i) CHECK(std::abs(p[3 * n + static_cast<size_t>(i)] - want[i]) <= 6e-5);  // 4 decimals
    }
    // every sample from the first kept one on, against the linear interpolation of the kept
    for (size_t k = sample_of(t.front()); k < body.t.size(); ++k) {
      const auto j = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), body.t[k] + 1e-9) - t.begin());
      if (j == 0 || j >= t.size()) continue;
      const double u = (body.t[k] - t[j - 1]) / (t[j] - t[j - 1]);
      Vec3 interp;
      for (int i = 0; i < 3; ++i)
        interp[i] = p[3 * (j - 1) + static_cast<size_t>(i)] +
                    u * (p[3 * j + static_cast<size_t>(i)] - p[3 * (j - 1) + static_cast<size_t>(i)]);
      CHECK((interp - rel_at(k)).norm() <= opt.tolerance.pos_m + 1e-4);
    }
  }
}

TEST_CASE("run page: the size budget coarsens the tolerance; geometry from the options") {
  const fs::path dir = test::fresh_dir("report/run_page_budget");
  run_small(dir);
  report::ReportOptions opt;
  opt.tolerance.pos_m = 1e-6;  // would keep (nearly) every sample
  report::ReportStats fine, coarse;
  report::run_page_data(dir.string(), opt, &fine, 100'000'000);
  report::run_page_data(dir.string(), opt, &coarse, 1);  // nothing fits: 20 doublings
  CHECK(coarse.tolerance_used.pos_m == doctest::Approx(1e-6 * std::pow(2.0, 20)));
  CHECK(coarse.samples_out < fine.samples_out);
  CHECK(fine.tolerance_used.pos_m == 1e-6);

  // without geometry.json: a clear error, or the geometry given in the options
  const std::string geometry = test::read_text(dir / "geometry.json");
  fs::remove(dir / "geometry.json");
  CHECK_THROWS_WITH_AS(report::run_page_data(dir.string(), report::ReportOptions{}, nullptr, 10'000'000),
                       doctest::Contains("geometry.json is missing"), std::runtime_error);
  report::ReportOptions with;
  with.geometry_json = geometry;
  const json page = json::parse(report::run_page_data(dir.string(), with, nullptr, 10'000'000));
  CHECK(page["bodies"].size() == 3);
  with.geometry_json = R"({"bodies": []})";
  CHECK_THROWS_WITH_AS(report::run_page_data(dir.string(), with, nullptr, 10'000'000),
                       doctest::Contains("no bodies"), std::runtime_error);
}
