#pragma once
// The inputs of a load (the scenario file and every file it names) and one digest of them all.

#include <string>
#include <vector>

namespace mast {

/// A file the scenario names (its AOCS file), as the loader read it.
struct LoadedFile {
  /// The path the loader opened (resolved against the scenario's directory).
  std::string path;
  /// text_digest of its bytes.
  std::string digest;
};

/// One digest of every input of a load: text_digest(scenario_text), then "|path=digest" for
/// each referenced file. A campaign keeps it (campaign.json) to notice an edited input.
std::string inputs_digest(const std::string& scenario_text,
                          const std::vector<LoadedFile>& referenced_files);
/// What differs between two inputs_digest values, as text to append to a message: "" when
/// they are equal, else ": the scenario file changed" and/or ": the file PATH changed" (or was
/// added or removed).
std::string changed_inputs_text(const std::string& before, const std::string& now);

}  // namespace mast
