#include "report/csv_reader.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mast::report {

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> split_csv_record(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(field));
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  out.push_back(std::move(field));
  return out;
}

CsvTable read_csv(const std::string& path) {
  CsvStream csv(path);
  CsvTable t;
  t.header = csv.header();
  std::vector<std::string> row;
  while (csv.next(row)) t.rows.push_back(row);
  return t;
}

namespace {

// one record: a line, and the following ones while a quote is open; false when the input
// ends before the record's newline
bool read_record(std::ifstream& in, std::string& record, std::size_t& line) {
  record.clear();
  std::string part;
  bool quoted = false;
  for (;;) {
    if (!std::getline(in, part)) return false;
    const bool had_newline = !in.eof();
    ++line;
    for (char c : part)
      if (c == '"') quoted = !quoted;
    record += part;
    if (!had_newline) return false;
    if (!quoted) return true;
    record += '\n';
  }
}

}  // namespace

CsvStream::CsvStream(const std::string& path) : in_(path, std::ios::binary), path_(path) {
  if (!in_) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::string rec;
  if (!read_record(in_, rec, line_)) throw std::runtime_error(path + " has no header line");
  header_ = split_csv_record(rec);
}

int CsvStream::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return static_cast<int>(i);
  return -1;
}

bool CsvStream::next(std::vector<std::string>& fields) {
  std::string rec;
  if (!read_record(in_, rec, line_)) return false;
  fields = split_csv_record(rec);
  if (fields.size() != header_.size())
    throw std::runtime_error(path_ + ":" + std::to_string(line_) + ": " +
                             std::to_string(fields.size()) + " fields, the header has " +
                             std::to_string(header_.size()));
  return true;
}

double csv_number(const std::string& field, const std::string& path, std::size_t line,
                  const std::string& column) {
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size())
    throw std::runtime_error(path + ":" + std::to_string(line) + ": column " + column +
                             ": not a number: '" + field + "'");
  return v;
}

}  // namespace mast::report
