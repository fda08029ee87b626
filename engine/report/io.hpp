#pragma once
// Reading a run's or a campaign's files for the report: whole text files and JSON documents,
// with errors that name the file.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mast::report {

/// The whole file; throws std::runtime_error("cannot read PATH").
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// text parsed as JSON; throws std::runtime_error("WHAT: not valid JSON: ...").
inline nlohmann::ordered_json parse_json(const std::string& text, const std::string& what) {
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(what + ": not valid JSON: " + e.what());
  }
}

}  // namespace mast::report
