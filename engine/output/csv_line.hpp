#pragma once
// One CSV row built with std::to_chars (the same text as printf's "%.Nf" / "%.Ng" in the C
// locale, by the standard's definition of to_chars with a format and a precision, at a fraction
// of printf's cost: trajectory.csv of a one-day vega_ssms run has 181,000 rows of 21 numbers),
// then written with one fwrite. The buffer is kept between rows (no allocation per row).

#include <charconv>
#include <cstdio>
#include <string>

namespace mast {

class CsvLine {
 public:
  /// printf("%.*f", precision, v)
  CsvLine& fixed(double v, int precision) {
    return put(std::to_chars(tmp_, tmp_ + sizeof tmp_, v, std::chars_format::fixed, precision));
  }
  /// printf("%.*g", precision, v)
  CsvLine& general(double v, int precision) {
    return put(
        std::to_chars(tmp_, tmp_ + sizeof tmp_, v, std::chars_format::general, precision));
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
    // (a %.Nf of 1e308 needs 309 digits + N: tmp_ holds them; a failure would be a bug here)
    if (r.ec == std::errc()) row_.append(tmp_, r.ptr);
    else row_ += "nan";
    return *this;
  }
  char tmp_[400];
  std::string row_;
};

}  // namespace mast
