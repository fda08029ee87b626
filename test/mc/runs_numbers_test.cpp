// runs.csv read as numbers (mc/runs_numbers.hpp): the kept columns' values exactly as written,
// NaN for empty and non-numeric fields, a truncated or damaged last line dropped, a bad
// status or run index an error naming the line; the columns read back from the scratch file's
// blocks equal the text's values whatever the block size.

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
  CHECK(t.values(4)[0] == 0.1);  // 17 significant digits read back exactly
  CHECK(t.values(6)[0] == -2.5e-7);
  CHECK(std::isnan(t.values(4)[1]));  // empty
  CHECK(std::isnan(t.values(6)[1]));  // not a number
  CHECK(std::isnan(t.values(6)[2]));
  CHECK(t.values(4)[2] == 1e300);
  CHECK(std::isnan(t.values(3)[0]));  // the message is no number
  CHECK(t.column("nope") == -1);
  CHECK(t.values(0).empty());  // run, seed and status are not in the scratch file
  CHECK(t.values(7).empty());  // no such column

  // only what keep selects, besides run, seed and status
  const RunsNumbers k = read_runs_csv_numbers((dir / "r.csv").string(),
                                              [](const std::string& n) { return n == "x"; });
  CHECK(k.header == std::vector<std::string>{"run", "seed", "status", "x"});
  CHECK(k.values(3)[0] == -2.5e-7);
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

TEST_CASE("runs numbers: columns read back across blocks, a short last block, nothing left on disk") {
  const fs::path dir = test::fresh_dir("mc/runs_numbers_blocks");
  // 23 rows of 4 numeric columns: value (row, column) = row * 10 + column + 0.25, with holes
  std::string text = "run,seed,status,a,b,c,d\n";
  for (int r = 0; r < 23; ++r) {
    text += std::to_string(100 + r) + ",1," + (r % 5 == 4 ? "collision" : "ok");
    for (int c = 0; c < 4; ++c)
      text += "," + ((r + c) % 7 == 3 ? std::string() : std::to_string(r * 10 + c) + ".25");
    text += "\n";
  }
  test::write_text(dir / "r.csv", text);
  for (size_t block_rows : {size_t{1}, size_t{3}, size_t{5}, size_t{23}, size_t{40}, size_t{0}}) {
    INFO("block_rows " << block_rows);
    const RunsNumbers t = read_runs_csv_numbers((dir / "r.csv").string(), keep_all, block_rows);
    REQUIRE(t.rows() == 23);
    for (size_t c = 3; c < 7; ++c) {
      const std::vector<double> v = t.values(c);
      REQUIRE(v.size() == 23);
      for (size_t r = 0; r < 23; ++r) {
        if ((r + c - 3) % 7 == 3)
          CHECK(std::isnan(v[r]));
        else
          CHECK(v[r] == static_cast<double>(r * 10 + (c - 3)) + 0.25);
      }
    }
    CHECK(t.run[22] == 122);
    CHECK(t.status[4] == McStatus::kCollision);
    // only b and d kept: the layout has two columns
    const RunsNumbers k = read_runs_csv_numbers(
        (dir / "r.csv").string(), [](const std::string& n) { return n == "b" || n == "d"; },
        block_rows);
    CHECK(k.values(4)[20] == 203.25);
    CHECK(k.values(3)[21] == 211.25);
  }
  // the scratch files were unlinked as soon as they were made: only r.csv is in the directory
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().filename() != "r.csv";
  CHECK(files == 0);
}
