#pragma once
// A campaign's runs.csv as numbers, for mc_summary.json: run index, status and the kept columns
// as doubles (8 bytes per value, column by column), not as text. The text of a row is ~1.7 KB
// as fields; a 100,000-run summary held it all (133-174 MB). NaN stands for an empty field or
// one that is not a number (a pair never monitored, a run whose draws failed).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mc/runs_table.hpp"

namespace mast {

struct RunsNumbers {
  /// The kept columns' names; run, seed and status are always the first three.
  std::vector<std::string> header;
  /// Per row: the run index and its status.
  std::vector<std::int64_t> run;
  std::vector<McStatus> status;
  /// values[c][r]: column c of row r (empty for run, seed and status).
  std::vector<std::vector<double>> values;
  /// Bytes of the file that hold the header and the complete rows.
  std::uint64_t complete_bytes = 0;

  size_t rows() const { return run.size(); }
  double at(size_t row, size_t column) const { return values[column][row]; }
  /// The index of a column, -1 when it is not kept.
  long column(const std::string& name) const;
  bool failed(size_t row) const { return status[row] == McStatus::kNumericalFailure; }
};

/// A field as a number: NaN when empty or not wholly a number.
double field_value(const std::string& field);

/// Streams runs.csv, keeping run, seed, status and the columns for which keep(name) is true,
/// and the complete rows as read_runs_csv does (a truncated or damaged last line is dropped).
/// Throws std::runtime_error when the file cannot be read, has no header, or a kept row has a
/// status or run index that is not one.
RunsNumbers read_runs_csv_numbers(const std::string& path,
                                  const std::function<bool(const std::string&)>& keep);
/// The same from a table read as text (all its columns).
RunsNumbers runs_numbers(const RunsTable& t);

}  // namespace mast
