#pragma once
// The rules for names in a scenario. A body's name becomes part of column names in runs.csv
// ("mini_sat.mass_kg", "upper_stage/mini_sat.min_surface_m") and of every row of the streamed
// outputs, so it is short and made of characters that cannot be confused with those
// separators; other names (modules, points, dispensers, sequences, the scenario) are bounded
// and free of control characters.

#include <cstddef>
#include <optional>
#include <string>

#include "scenario/json_object.hpp"

namespace mast {

/// Most characters of any name in a scenario (bodies, modules, attachment points, dispensers,
/// separation sequences).
constexpr std::size_t kMaxNameChars = 64;
/// Most characters of the scenario's own name (/name).
constexpr std::size_t kMaxScenarioNameChars = 128;

/// The rule a body name breaks ("" when it is valid): not empty, at most kMaxNameChars
/// characters, only ASCII letters, digits, '_' and '-'.
std::string body_name_violation(const std::string& name);
/// The rule another name breaks ("" when valid): not empty, at most max_chars bytes, no control
/// characters.
std::string name_violation(const std::string& name, std::size_t max_chars = kMaxNameChars);

/// Records the violation of name (if any) at o's key; returns whether the name is valid (true
/// for a missing one).
bool check_name(JsonObject& o, const std::string& key, const std::optional<std::string>& name,
                std::size_t max_chars = kMaxNameChars);
bool check_body_name(JsonObject& o, const std::string& key,
                     const std::optional<std::string>& name);

}  // namespace mast
