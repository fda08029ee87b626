#pragma once
// A small reader of the run outputs' CSV files (RFC 4180 quoting: a field with a comma, a quote
// or a newline is quoted, quotes doubled).

#include <fstream>
#include <string>
#include <vector>

namespace mast::report {

/// A CSV file read back: the header's names and the rows' fields.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Index of a column by name, or -1.
  int column(const std::string& name) const;
};

/// Splits one CSV record (without its newline) into fields, undoing the quoting.
std::vector<std::string> split_csv_record(const std::string& line);

/// Reads a CSV file record by record, without holding it (for trajectory.csv).
class CsvStream {
 public:
  /// Opens path and reads the header; throws std::runtime_error if it cannot.
  explicit CsvStream(const std::string& path);
  const std::vector<std::string>& header() const { return header_; }
  int column(const std::string& name) const;
  /// The next complete record (false at the end; a truncated last record is dropped); a
  /// record whose field count differs from the header's throws, naming the line.
  bool next(std::vector<std::string>& fields);
  /// Line number of the record last returned.
  std::size_t line() const { return line_; }

 private:
  std::ifstream in_;
  std::string path_;
  std::vector<std::string> header_;
  std::size_t line_ = 0;
};

/// Reads a CSV file; rows whose field count differs from the header's are an error (a
/// truncated last line is dropped). Throws std::runtime_error naming the file and line.
CsvTable read_csv(const std::string& path);

/// The field as a number; throws std::runtime_error naming the file, line and column.
double csv_number(const std::string& field, const std::string& path, std::size_t line,
                  const std::string& column);

}  // namespace mast::report
