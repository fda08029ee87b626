#pragma once
// A campaign's runs.csv as numbers, for mc_summary.json: the run index and status of every row
// in memory (9 bytes per run), and the kept columns as doubles in a scratch file
// (mc/scratch_file.hpp), read back one column at a time. So the summary of a campaign holds a
// few columns at once (8 bytes per run each) instead of the whole table: a 100,000-run
// single-separation summary held 26 columns (53 MB); a 100,000-run vega_ssms one would have held
// 259 (~200 MB). NaN stands for an empty field or one that is not a number (a pair never
// monitored, a run whose draws failed).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mc/runs_table.hpp"
#include "mc/scratch_file.hpp"

namespace mast {

struct RunsNumbers {
  /// The kept columns' names; run, seed and status are always the first three.
  std::vector<std::string> header;
  /// Per row: the run index and its status.
  std::vector<std::int64_t> run;
  std::vector<McStatus> status;
  /// Bytes of the file that hold the header and the complete rows.
  std::uint64_t complete_bytes = 0;

  size_t rows() const { return run.size(); }
  /// The index of a column, -1 when it is not kept.
  long column(const std::string& name) const;
  bool failed(size_t row) const { return status[row] == McStatus::kNumericalFailure; }
  /// Column c's values in row order, read from the scratch file (empty for run, seed and
  /// status). Throws std::runtime_error on an I/O error.
  std::vector<double> values(size_t c) const;
  /// The directory of the scratch file (a summary's own scratch files go there too).
  std::string scratch_dir() const;

  /// The file layout: blocks of block_rows rows, each block column after column.
  std::shared_ptr<ScratchFile> file;
  size_t block_rows = 0;
};

/// A field as a number: NaN when empty or not wholly a number.
double field_value(const std::string& field);

/// Streams runs.csv, keeping run, seed, status and the columns for which keep(name) is true,
/// and the complete rows as read_runs_csv does (a truncated or damaged last line is dropped).
/// The kept values go to a scratch file in the directory of path, in blocks of block_rows rows
/// (0: as many as fit 1 MiB, at least 64), so reading holds one block. Throws
/// std::runtime_error when the file cannot be read, has no header, a kept row has a status or
/// run index that is not one, or the scratch file cannot be written.
RunsNumbers read_runs_csv_numbers(const std::string& path,
                                  const std::function<bool(const std::string&)>& keep,
                                  size_t block_rows = 0);
/// The same from a table read as text (all its columns); the scratch file goes to scratch_dir
/// (empty: std::filesystem::temp_directory_path()).
RunsNumbers runs_numbers(const RunsTable& t, const std::string& scratch_dir = "");

}  // namespace mast
