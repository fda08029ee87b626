// CsvLine (output/decimal_text.hpp) writes the same text as printf's %.Nf / %.Ng, which the
// run's CSV files used before: every output stays byte-identical.

#include "output/csv_line.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace mast;

namespace {

std::string printf_text(const char* fmt, int precision, double v) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, precision, v);
  return buf;
}

}  // namespace

TEST_CASE("CsvLine: the same text as printf for %.Nf and %.Ng") {
  std::vector<double> values = {0.0,     -0.0,     1.0,      -1.0,   0.5,     2.5,     1e-7,
                                -3e-12,  7178137.931381,   -1126.575278586,  1e20,   -1e300,
                                1e-310,  123456.0000005,   0.1234567895,     9.9999995,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::denorm_min()};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> ex(-20, 20);
  for (int i = 0; i < 5000; ++i) values.push_back(mant(rng) * std::pow(10.0, ex(rng)));
  int checked = 0;
  for (double v : values) {
    for (int p : {6, 9, 12}) {
      CsvLine l;
      l.fixed(v, p);
      CHECK_MESSAGE(l.str() == printf_text("%.*f", p, v), v);
      CsvLine g;
      g.general(v, p);
      CHECK_MESSAGE(g.str() == printf_text("%.*g", p, v), v);
      checked += 2;
    }
  }
  CHECK(checked == 6 * static_cast<int>(values.size()));
  // NaN: printf and to_chars both write "nan" (or "-nan")
  CsvLine n;
  n.fixed(std::numeric_limits<double>::quiet_NaN(), 6);
  CHECK(n.str().find("nan") != std::string::npos);
}

TEST_CASE("CsvLine: a row of fields, separators and integers, written and cleared") {
  CsvLine l;
  l.general(12.5, 9).sep().text("upper_stage").sep().integer(-42).sep().fixed(1.0 / 3.0, 6);
  l.sep('\n');
  CHECK(l.str() == "12.5,upper_stage,-42,0.333333\n");
  std::FILE* f = std::tmpfile();
  REQUIRE(f != nullptr);
  CHECK(l.write(f));
  CHECK(l.str().empty());
  CHECK(std::ftell(f) == 30);
  std::fclose(f);
}
