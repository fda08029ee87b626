// runs.csv read as numbers (mc/runs_numbers.hpp): the kept columns' values exactly as written,
// NaN for empty and non-numeric fields, a truncated or damaged last line dropped, a bad
// status or run index an error naming the line.

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "mc/runs_numbers.hpp"
#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

namespace {
const char* kHeader = "run,seed,status,message,a.min_surface_m,b.flags,x\n";
bool keep_all(const std::string&) { return true; }
}  // namespace

TEST_CASE("runs numbers: values, NaN for empty fields, the kept columns only") {
  const fs::path dir = test::fresh_dir("mc/runs_numbers");
  const std::string text = std::string(kHeader) +
                           "7,123,ok,,0.10000000000000001,3,-2.5e-07\n"
                           "8,124,collision,hit,,,abc\n"
                           "9,125,numerical_failure,nan in step,1e300,0,\n";
  test::write_text(dir / "r.csv", text);
  const RunsNumbers t = read_runs_csv_numbers((dir / "r.csv").string(), keep_all);
  REQUIRE(t.rows() == 3);
  CHECK(t.complete_bytes == text.size());
  CHECK(t.run == std::vector<std::int64_t>{7, 8, 9});
  CHECK(t.status[1] == McStatus::kCollision);
  CHECK(t.failed(2));
  CHECK(!t.failed(0));
  const long a = t.column("a.min_surface_m"), x = t.column("x");
  REQUIRE(a == 4);
  REQUIRE(x == 6);
  CHECK(t.at(0, 4) == 0.1);  // 17 significant digits read back exactly
  CHECK(t.at(0, 6) == -2.5e-7);
  CHECK(std::isnan(t.at(1, 4)));  // empty
  CHECK(std::isnan(t.at(1, 6)));  // not a number
  CHECK(std::isnan(t.at(2, 6)));
  CHECK(t.at(2, 4) == 1e300);
  CHECK(std::isnan(t.at(0, 3)));  // the message is no number
  CHECK(t.column("nope") == -1);

  // only what keep selects, besides run, seed and status
  const RunsNumbers k = read_runs_csv_numbers((dir / "r.csv").string(),
                                              [](const std::string& n) { return n == "x"; });
  CHECK(k.header == std::vector<std::string>{"run", "seed", "status", "x"});
  CHECK(k.at(0, 3) == -2.5e-7);
}

TEST_CASE("runs numbers: truncated and damaged rows end the table; bad rows are errors") {
  const fs::path dir = test::fresh_dir("mc/runs_numbers_bad");
  const std::string good = std::string(kHeader) + "0,1,ok,,1,0,2\n";
  test::write_text(dir / "cut.csv", good + "1,2,ok,,1,0");  // no newline
  CHECK(read_runs_csv_numbers((dir / "cut.csv").string(), keep_all).rows() == 1);
  CHECK(read_runs_csv_numbers((dir / "cut.csv").string(), keep_all).complete_bytes == good.size());
  test::write_text(dir / "short.csv", good + "1,2,ok\n2,3,ok,,1,0,2\n");  // too few fields
  CHECK(read_runs_csv_numbers((dir / "short.csv").string(), keep_all).rows() == 1);
  test::write_text(dir / "status.csv", good + "1,2,fine,,1,0,2\n");
  CHECK_THROWS_WITH_AS(read_runs_csv_numbers((dir / "status.csv").string(), keep_all),
                       doctest::Contains("line 3: status 'fine'"), std::runtime_error);
  test::write_text(dir / "run.csv", good + "1x,2,ok,,1,0,2\n");
  CHECK_THROWS_WITH_AS(read_runs_csv_numbers((dir / "run.csv").string(), keep_all),
                       doctest::Contains("run index '1x'"), std::runtime_error);
  test::write_text(dir / "header.csv", "a,b,c\n");
  CHECK_THROWS_AS(read_runs_csv_numbers((dir / "header.csv").string(), keep_all), std::runtime_error);
  test::write_text(dir / "empty.csv", "");
  CHECK_THROWS_WITH_AS(read_runs_csv_numbers((dir / "empty.csv").string(), keep_all),
                       doctest::Contains("no header"), std::runtime_error);
  CHECK_THROWS_AS(read_runs_csv_numbers((dir / "missing.csv").string(), keep_all), std::runtime_error);
}
