// The digest of every input a load read: a campaign keeps it to notice an edited file.

#include "scenario/input_digest.hpp"

#include <map>
#include <utility>

#include "core/text_digest.hpp"

namespace mast {

std::string inputs_digest(const std::string& scenario_text,
                          const std::vector<LoadedFile>& referenced_files) {
  std::string d = text_digest(scenario_text);
  for (const LoadedFile& f : referenced_files) d += "|" + f.path + "=" + f.digest;
  return d;
}

namespace {

// the parts of an inputs_digest: the scenario's digest, then path -> digest
std::pair<std::string, std::map<std::string, std::string>> digest_parts(const std::string& d) {
  std::pair<std::string, std::map<std::string, std::string>> out;
  std::size_t start = 0;
  bool first = true;
  while (start <= d.size()) {
    const std::size_t bar = d.find('|', start);
    const std::string part = d.substr(start, bar == std::string::npos ? bar : bar - start);
    if (first) {
      out.first = part;
      first = false;
    } else {
      const std::size_t eq = part.rfind('=');
      out.second[part.substr(0, eq)] = eq == std::string::npos ? "" : part.substr(eq + 1);
    }
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  return out;
}

}  // namespace

std::string changed_inputs_text(const std::string& before, const std::string& now) {
  if (before == now) return "";
  const auto a = digest_parts(before), b = digest_parts(now);
  std::string text;
  if (a.first != b.first) text += ": the scenario file changed";
  for (const auto& [path, digest] : a.second) {
    const auto it = b.second.find(path);
    if (it == b.second.end())
      text += ": the file " + path + " is no longer read";
    else if (it->second != digest)
      text += ": the file " + path + " changed";
  }
  for (const auto& [path, digest] : b.second)
    if (a.second.count(path) == 0) text += ": the file " + path + " is read now";
  return text.empty() ? ": the inputs changed" : text;
}

}  // namespace mast
