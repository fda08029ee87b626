// Reading the run outputs back (report/csv_reader.cpp): records, quoting, the streamed reader.

#include "report/csv_reader.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

TEST_CASE("split_csv_record undoes the quoting of the run outputs") {
  using report::split_csv_record;
  CHECK(split_csv_record("a,b,,c") == std::vector<std::string>{"a", "b", "", "c"});
  CHECK(split_csv_record("1,\"x, y\",\"say \"\"hi\"\"\"") ==
        std::vector<std::string>{"1", "x, y", "say \"hi\""});
  CHECK(split_csv_record("") == std::vector<std::string>{""});
  // the streamed reader: a quoted newline stays in its field, a truncated last record goes
  const fs::path dir = mast::test::fresh_dir("report/csv");
  mast::test::write_text(dir / "t.csv", "a,b\n1,\"x\ny\"\n2,3");
  report::CsvStream in((dir / "t.csv").string());
  CHECK(in.column("b") == 1);
  std::vector<std::string> row;
  REQUIRE(in.next(row));
  CHECK(row == std::vector<std::string>{"1", "x\ny"});
  CHECK(!in.next(row));
  mast::test::write_text(dir / "u.csv", "a,b\n1,2,3\n");
  report::CsvStream bad((dir / "u.csv").string());
  CHECK_THROWS_WITH(bad.next(row), doctest::Contains("u.csv:2: 3 fields, the header has 2"));
}
