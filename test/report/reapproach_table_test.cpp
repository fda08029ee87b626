// The run page's re-approach rows (report/reapproach_table.cpp): flattened over the pairs with
// the pair named, in time order, capped to the closest kMaxReapproachRows.

#include "report/reapproach_table.hpp"

#include <doctest/doctest.h>

#include <string>

using nlohmann::json;
using mast::report::kMaxReapproachRows;
using mast::report::reapproach_rows;

TEST_CASE("re-approach rows: every pair's minima, named and in time order") {
  const json summary = json::parse(R"({"pairs": [
    {"body_a": "upper_stage", "body_b": "sat_a", "reapproaches": [
      {"t_s": 300, "surface_distance_m": 4.0, "orbit": 1},
      {"t_s": 6100, "surface_distance_m": 2.0, "orbit": 2, "min_clearance_pass": true}]},
    {"body_a": "sat_a", "body_b": "nano_b"},
    {"body_a": "upper_stage", "body_b": "nano_b", "reapproaches": [
      {"t_s": 50, "surface_distance_m": 9.0, "orbit": 1}, "not an object"]}]})");
  const json rows = reapproach_rows(summary);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0]["t_s"] == 50);
  CHECK(rows[0]["pair"] == "upper_stage / nano_b");
  CHECK(rows[1]["t_s"] == 300);
  CHECK(rows[1]["pair"] == "upper_stage / sat_a");
  CHECK(rows[2]["t_s"] == 6100);
  CHECK(rows[2]["min_clearance_pass"] == true);
  CHECK(rows[2]["orbit"] == 2);
  // no pairs, or pairs of another shape: no rows, no throw
  CHECK(reapproach_rows(json::object()).empty());
  CHECK(reapproach_rows(json::parse(R"({"pairs": [1, "x", {"reapproaches": 3}]})")).empty());
}

TEST_CASE("re-approach rows: beyond the cap the closest are kept, still in time order") {
  json pairs = json::array();
  json ra = json::array();
  const int n = static_cast<int>(kMaxReapproachRows) + 100;
  // distances fall with time: the kept rows are the last kMaxReapproachRows
  for (int i = 0; i < n; ++i) ra.push_back({{"t_s", 10.0 * i}, {"surface_distance_m", 1000.0 - i}});
  pairs.push_back({{"body_a", "a"}, {"body_b", "b"}, {"reapproaches", ra}});
  const json rows = reapproach_rows({{"pairs", pairs}});
  REQUIRE(rows.size() == kMaxReapproachRows);
  CHECK(rows.front()["t_s"] == 10.0 * 100);
  CHECK(rows.back()["t_s"] == 10.0 * (n - 1));
  for (size_t i = 1; i < rows.size(); ++i)
    CHECK(rows[i - 1]["t_s"].get<double>() < rows[i]["t_s"].get<double>());
}
