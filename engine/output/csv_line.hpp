#pragma once
// One CSV row built with fixed_text / general_text (output/decimal_text.hpp: the same text as
// printf's "%.Nf" / "%.Ng" in the C locale, at half std::to_chars's cost and a fraction of
// printf's: trajectory.csv of a one-day vega_ssms run has 181,000 rows of 19 numbers), then
// written with one fwrite. The buffer is kept between rows (no allocation per row).

#include <charconv>
#include <cstdio>
#include <string>

#include "output/decimal_text.hpp"

namespace mast {

class CsvLine {
 public:
  /// printf("%.*f", precision, v)
  CsvLine& fixed(double v, int precision) {
    row_.append(tmp_, fixed_text(tmp_, tmp_ + sizeof tmp_, v, precision));
    return *this;
  }
  /// printf("%.*g", precision, v)
  CsvLine& general(double v, int precision) {
    row_.append(tmp_, general_text(tmp_, tmp_ + sizeof tmp_, v, precision));
    return *this;
  }
  CsvLine& integer(long long v) { return put(std::to_chars(tmp_, tmp_ + sizeof tmp_, v)); }
  CsvLine& text(const std::string& s) {
    row_ += s;
    return *this;
  }
  CsvLine& sep(char c = ',') {
    row_ += c;
    return *this;
  }
  const std::string& str() const { return row_; }
  /// Appends the row to out and clears it.
  void append_to(std::string& out) {
    out += row_;
    row_.clear();
  }
  /// Writes the row and clears it; false when the write failed.
  bool write(std::FILE* f) {
    const bool ok = std::fwrite(row_.data(), 1, row_.size(), f) == row_.size();
    row_.clear();
    return ok;
  }

 private:
  CsvLine& put(std::to_chars_result r) {
    if (r.ec == std::errc())
      row_.append(tmp_, r.ptr);
    else
      row_ += "nan";
    return *this;
  }
  // (a %.Nf of 1e308 needs 309 digits + N: tmp_ holds them)
  char tmp_[400];
  std::string row_;
};

}  // namespace mast
