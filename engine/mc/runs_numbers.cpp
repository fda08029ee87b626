#include "mc/runs_numbers.hpp"

#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace mast {

namespace {

// where: e.g. "runs.csv line 12" (made only for a message)
using Where = std::function<std::string()>;

McStatus parse_status(const std::string& s, const Where& where) {
  if (s == "ok") return McStatus::kOk;
  if (s == "collision") return McStatus::kCollision;
  if (s == "numerical_failure") return McStatus::kNumericalFailure;
  throw std::runtime_error(where() + ": status '" + s + "' is not ok, collision or numerical_failure");
}

std::int64_t parse_run(const std::string& s, const Where& where) {
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size())
    throw std::runtime_error(where() + ": run index '" + s + "' is not an integer");
  return v;
}

// appends the kept fields of one row (fields holds the whole row)
void add_row(RunsNumbers& t, const std::vector<size_t>& cols,
             const std::vector<std::string>& fields, const Where& where) {
  t.run.push_back(parse_run(fields[0], where));
  t.status.push_back(parse_status(fields[2], where));
  for (size_t k = 3; k < cols.size(); ++k) t.values[k].push_back(field_value(fields[cols[k]]));
}

// the lines of a file (a first pass, so that the columns are allocated once, at their size)
size_t count_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  size_t n = 0;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    const std::streamsize got = in.gcount();
    for (std::streamsize i = 0; i < got; ++i) n += buf[i] == '\n';
    if (!in) break;
  }
  return n;
}

}  // namespace

double field_value(const std::string& f) {
  if (f.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double x = std::strtod(f.c_str(), &end);
  return end == f.c_str() + f.size() ? x : std::numeric_limits<double>::quiet_NaN();
}

long RunsNumbers::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<long>(i);
  return -1;
}

RunsNumbers read_runs_csv_numbers(const std::string& path,
                                  const std::function<bool(const std::string&)>& keep) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  const size_t lines = count_lines(path);
  RunsNumbers t;
  std::vector<size_t> cols;
  size_t n_fields = 0, line_no = 0;
  std::string line;
  bool header = true;
  std::uint64_t pos = 0;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline: a truncated last line
    pos += line.size() + 1;
    ++line_no;
    const std::vector<std::string> fields = split_csv_line(line);
    if (header) {
      n_fields = fields.size();
      if (n_fields < 3 || fields[0] != "run" || fields[2] != "status")
        throw std::runtime_error(path + ": the header does not start with run,seed,status");
      for (size_t c = 0; c < fields.size(); ++c)
        if (c < 3 || keep(fields[c])) {
          cols.push_back(c);
          t.header.push_back(fields[c]);
        }
      t.values.resize(cols.size());
      const size_t rows = lines > 0 ? lines - 1 : 0;
      t.run.reserve(rows);
      t.status.reserve(rows);
      for (size_t k = 3; k < cols.size(); ++k) t.values[k].reserve(rows);
      header = false;
    } else {
      if (fields.size() != n_fields) break;  // a damaged row: keep what is before
      add_row(t, cols, fields, [&] { return path + " line " + std::to_string(line_no); });
    }
    t.complete_bytes = pos;
  }
  if (header) throw std::runtime_error(path + " has no header line");
  return t;
}

RunsNumbers runs_numbers(const RunsTable& t) {
  RunsNumbers n;
  n.header = t.header;
  n.values.resize(t.header.size());
  n.complete_bytes = t.complete_bytes;
  std::vector<size_t> cols(t.header.size());
  for (size_t c = 0; c < cols.size(); ++c) cols[c] = c;
  for (size_t r = 0; r < t.rows.size(); ++r)
    add_row(n, cols, t.rows[r], [&] { return "row " + std::to_string(r); });
  return n;
}

}  // namespace mast
