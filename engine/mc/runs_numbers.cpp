#include "mc/runs_numbers.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace mast {

namespace {

constexpr size_t kBlockBytes = 1 << 20;
constexpr size_t kMinBlockRows = 64;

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

// the lines of a file (a first pass, so that run and status are allocated once, at their size)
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

// appends rows to a table's scratch file, one block at a time: block b (rows b B .. b B + B - 1,
// B = block_rows) starts at value b B K (K kept columns), column k of it at b B K + k B (the
// last block, of m < B rows, at b B K + k m)
class BlockWriter {
 public:
  BlockWriter(RunsNumbers& t, size_t columns, size_t block_rows)
      : t_(t), k_(columns), b_(block_rows), buf_(block_rows * columns) {}
  void add(const std::vector<size_t>& cols, const std::vector<std::string>& fields) {
    for (size_t k = 0; k < k_; ++k) buf_[k * b_ + in_block_] = field_value(fields[cols[k + 3]]);
    if (++in_block_ == b_) flush();
  }
  void flush() {
    if (in_block_ == 0) return;
    // a short last block is written compactly (column k at k m)
    if (in_block_ < b_)
      for (size_t k = 1; k < k_; ++k)
        std::copy_n(buf_.begin() + static_cast<long>(k * b_), in_block_,
                    buf_.begin() + static_cast<long>(k * in_block_));
    if (k_ > 0)
      t_.file->write(static_cast<std::uint64_t>(blocks_) * b_ * k_, buf_.data(), in_block_ * k_);
    ++blocks_;
    in_block_ = 0;
  }

 private:
  RunsNumbers& t_;
  size_t k_, b_, in_block_ = 0, blocks_ = 0;
  std::vector<double> buf_;
};

size_t choose_block_rows(size_t block_rows, size_t kept) {
  if (block_rows > 0) return block_rows;
  return std::max(kMinBlockRows, kBlockBytes / (sizeof(double) * std::max<size_t>(kept, 1)));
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

std::vector<double> RunsNumbers::values(size_t c) const {
  if (c < 3 || c >= header.size()) return {};
  const size_t n = rows(), k = header.size() - 3, col = c - 3, b = block_rows;
  std::vector<double> v(n);
  for (size_t first = 0; first < n; first += b) {
    const size_t m = std::min(b, n - first);  // rows in this block
    file->read(static_cast<std::uint64_t>(first) * k + col * m, v.data() + first, m);
  }
  return v;
}

std::string RunsNumbers::scratch_dir() const { return file ? file->dir() : std::string(); }

RunsNumbers read_runs_csv_numbers(const std::string& path,
                                  const std::function<bool(const std::string&)>& keep,
                                  size_t block_rows) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  const size_t lines = count_lines(path);
  RunsNumbers t;
  std::vector<size_t> cols;
  std::unique_ptr<BlockWriter> writer;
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
      const size_t rows = lines > 0 ? lines - 1 : 0;
      t.run.reserve(rows);
      t.status.reserve(rows);
      t.file = std::make_shared<ScratchFile>(std::filesystem::path(path).parent_path().string());
      t.block_rows = choose_block_rows(block_rows, cols.size() - 3);
      writer = std::make_unique<BlockWriter>(t, cols.size() - 3, t.block_rows);
      header = false;
    } else {
      if (fields.size() != n_fields) break;  // a damaged row: keep what is before
      const Where where = [&] { return path + " line " + std::to_string(line_no); };
      t.run.push_back(parse_run(fields[0], where));
      t.status.push_back(parse_status(fields[2], where));
      writer->add(cols, fields);
    }
    t.complete_bytes = pos;
  }
  if (header) throw std::runtime_error(path + " has no header line");
  writer->flush();
  return t;
}

RunsNumbers runs_numbers(const RunsTable& t, const std::string& scratch_dir) {
  RunsNumbers n;
  n.header = t.header;
  n.complete_bytes = t.complete_bytes;
  std::error_code ec;
  n.file = std::make_shared<ScratchFile>(
      scratch_dir.empty() ? std::filesystem::temp_directory_path(ec).string() : scratch_dir);
  const size_t kept = t.header.size() >= 3 ? t.header.size() - 3 : 0;
  n.block_rows = choose_block_rows(0, kept);
  BlockWriter writer(n, kept, n.block_rows);
  std::vector<size_t> cols(t.header.size());
  for (size_t c = 0; c < cols.size(); ++c) cols[c] = c;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const Where where = [&] { return "row " + std::to_string(r); };
    n.run.push_back(parse_run(t.rows[r][0], where));
    n.status.push_back(parse_status(t.rows[r][2], where));
    writer.add(cols, t.rows[r]);
  }
  writer.flush();
  return n;
}

}  // namespace mast
