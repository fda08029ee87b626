#include "scenario/names.hpp"

#include "core/printable.hpp"

namespace mast {

namespace {

// the name as quoted in a message: escaped, and cut when long
std::string quoted(const std::string& name) { return "\"" + printable_excerpt(name, 40) + "\""; }

}  // namespace

std::string body_name_violation(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > kMaxNameChars)
    return "must be at most " + std::to_string(kMaxNameChars) + " characters long (got " +
           std::to_string(name.size()) + ": " + quoted(name) + ")";
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok)
      return "a body name may hold only ASCII letters, digits, '_' and '-' (got " +
             quoted(name) + ", character " + std::to_string(i + 1) + " \"" +
             printable(std::string(1, c)) + "\"): names become column names like " +
             "NAME.mass_kg and A/B.min_surface_m";
  }
  return "";
}

std::string name_violation(const std::string& name, std::size_t max_chars) {
  if (name.empty()) return "must not be empty";
  if (name.size() > max_chars)
    return "must be at most " + std::to_string(max_chars) + " characters long (got " +
           std::to_string(name.size()) + ": " + quoted(name) + ")";
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return "must not hold control characters (got " + quoted(name) + ")";
  return "";
}

bool check_name(JsonObject& o, const std::string& key, const std::optional<std::string>& name,
                std::size_t max_chars) {
  if (!name) return true;
  const std::string bad = name_violation(*name, max_chars);
  if (!bad.empty()) o.error(key, bad);
  return bad.empty();
}

bool check_body_name(JsonObject& o, const std::string& key,
                     const std::optional<std::string>& name) {
  if (!name) return true;
  const std::string bad = body_name_violation(*name);
  if (!bad.empty()) o.error(key, bad);
  return bad.empty();
}

}  // namespace mast
