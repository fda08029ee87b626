#pragma once
// A checked view of one JSON object: typed reads that record diagnostics (with JSON paths)
// instead of throwing, and a final check that every key was known.

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "scenario/diagnostics.hpp"

namespace mast {


class JsonObject {
 public:
  /// Views j at path. If j is not an object, records "must be an object" and reads nothing.
  JsonObject(const nlohmann::json& j, std::string path, Diagnostics& diag);
  /// A view that reads nothing (for a missing optional section).
  JsonObject(std::string path, Diagnostics& diag);

  bool valid() const { return json_ != nullptr; }
  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }
  Diagnostics& diagnostics() const { return *diag_; }
  std::string path_of(const std::string& key) const { return path_ + "/" + key; }
  void error(const std::string& key, const std::string& message) const;

  /// A finite number. Missing: error if required, else nullopt.
  std::optional<double> number(const std::string& key, bool required);
  /// A number with a default when missing.
  double number_or(const std::string& key, double fallback) {
    return number(key, false).value_or(fallback);
  }
  std::optional<std::int64_t> integer(const std::string& key, bool required);
  std::optional<std::string> string(const std::string& key, bool required);
  std::optional<bool> boolean(const std::string& key, bool required);
  /// An array of three finite numbers.
  std::optional<Vec3> vec3(const std::string& key, bool required);
  /// An array of four finite numbers (w, x, y, z) with norm within 1e-3 of 1, normalised.
  std::optional<Quat> quat_wxyz(const std::string& key, bool required);
  /// A nested object (an invalid view if missing; error if required).
  JsonObject object(const std::string& key, bool required);
  /// A nested array (nullptr if missing; error if required or not an array).
  const nlohmann::json* array(const std::string& key, bool required);

  /// Any value, unchecked (nullptr if missing): for a section another reader checks.
  const nlohmann::json* raw(const std::string& key) { return get(key, false); }

  /// Records an error for every key that no read asked for.
  void finish();

  /// Rule helpers: each records "must be ..." when the value breaks it, and returns whether it
  /// holds (true for a missing value).
  bool check_positive(const std::string& key, const std::optional<double>& v);
  bool check_non_negative(const std::string& key, const std::optional<double>& v);
  bool check_range(const std::string& key, const std::optional<double>& v, double lo, double hi);

 private:
  const nlohmann::json* get(const std::string& key, bool required);

  const nlohmann::json* json_ = nullptr;
  std::string path_;
  Diagnostics* diag_;
  std::set<std::string> seen_;
};

}  // namespace mast
