// runs.csv (mc/runs_table.cpp): the columns a scenario fixes, a run's row with its draws
// written to the last bit, rows that do not depend on the runs simulated before them, and the
// reader that drops a truncated last line.

#include "mc/runs_table.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "mc/mc_scenarios.hpp"
#include "scenario/loader_checks.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

const char* const kDraws = R"([
  {"target": "*", "parameter": "mass_kg", "sigma": 0.02, "relative": true},
  {"target": "nano_b", "parameter": "stroke_m", "sigma": 0.002}])";

}  // namespace

TEST_CASE("runs.csv: the header the scenario fixes, and a row of exact values") {
  const auto sc = test::load_text_ok(test::small_campaign_scenario_json(kDraws, 30.0));
  const RunsLayout l = runs_layout(*sc);
  CHECK(l.draw_names == dispersion_value_names(*sc));
  CHECK(l.body_names == std::vector<std::string>{"upper_stage", "sat_a", "nano_b"});
  CHECK(l.separating == std::vector<int>{1, 2});
  REQUIRE(l.pairs.size() == 3);
  const std::vector<std::string> header = split_csv_line(runs_csv_header(l));
  CHECK(header.size() == 7 + l.draw_names.size() + 4 + 3 * l.pairs.size() + 2 * l.separating.size());
  CHECK(header[0] == "run");
  CHECK(header[2] == "status");
  CHECK(header[7] == "upper_stage.mass_kg");
  CHECK(header.back() == "nano_b.tip_off_dps");

  RunSimulator sim(l);
  const std::uint64_t seed = 42;
  const RunRow row = sim.run(*sc, seed, 3);
  CHECK(row.run == 3);
  CHECK(row.status == McStatus::kOk);
  const std::vector<std::string> f = split_csv_line(row.line);
  REQUIRE(f.size() == header.size());
  CHECK(f[0] == "3");
  CHECK(std::stoull(f[1]) == run_seed(seed, 3));
  CHECK(f[2] == "ok");
  // the drawn values, read back, are the draws themselves (17 significant digits)
  DrawRecord rec;
  apply_dispersions(*sc, seed, 3, rec);
  REQUIRE(rec.values.size() == l.draw_names.size());
  for (size_t i = 0; i < rec.values.size(); ++i) {
    INFO(rec.values[i].first);
    CHECK(header[7 + i] == rec.values[i].first);
    CHECK(std::strtod(f[7 + i].c_str(), nullptr) == rec.values[i].second);
  }

  // a run's row does not depend on the runs simulated before it with the same simulator
  RunSimulator fresh(l);
  sim.run(*sc, seed, 0);
  sim.run(*sc, seed, 7);
  CHECK(sim.run(*sc, seed, 3).line == fresh.run(*sc, seed, 3).line);
  CHECK(fresh.run(*sc, seed, 4).line != row.line);
}

TEST_CASE("runs.csv reader: complete rows only, and a clear error without a header") {
  const std::filesystem::path dir = test::fresh_dir("mc/runs_table");
  const std::string good = "run,seed,status\n0,1,ok\n1,2,ok\n";
  test::write_text(dir / "cut.csv", good + "2,3,o");  // a run cut off mid-line
  const RunsTable t = read_runs_csv((dir / "cut.csv").string());
  CHECK(t.header == std::vector<std::string>{"run", "seed", "status"});
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[1] == std::vector<std::string>{"1", "2", "ok"});
  CHECK(t.lines[0] == "0,1,ok\n");
  CHECK(t.complete_bytes == good.size());
  // a row with the wrong number of fields is not a run
  test::write_text(dir / "short.csv", good + "2,3\n");
  CHECK(read_runs_csv((dir / "short.csv").string()).rows.size() == 2);
  test::write_text(dir / "empty.csv", "");
  CHECK_THROWS_AS(read_runs_csv((dir / "empty.csv").string()), std::runtime_error);
  CHECK_THROWS_AS(read_runs_csv((dir / "none.csv").string()), std::runtime_error);
  // the streamed reader keeps run, seed, status and the columns asked for
  test::write_text(dir / "wide.csv", "run,seed,status,a,b\n0,1,ok,5,6\n");
  const RunsTable c = read_runs_csv_columns((dir / "wide.csv").string(),
                                            [](const std::string& n) { return n == "b"; });
  CHECK(c.header == std::vector<std::string>{"run", "seed", "status", "b"});
  REQUIRE(c.rows.size() == 1);
  CHECK(c.rows[0].back() == "6");
  CHECK(split_csv_line("a,,b,") == std::vector<std::string>{"a", "", "b", ""});
}
