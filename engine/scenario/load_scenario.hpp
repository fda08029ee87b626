#pragma once
// The scenario loader: JSON text (schema v1, scenarios/SCHEMA.md) -> validated Scenario.
// It reports every problem it finds, each with its JSON path and the rule.

#include <memory>
#include <string>
#include <vector>

#include "scenario/diagnostics.hpp"
#include "scenario/input_digest.hpp"
#include "scenario/scenario.hpp"

namespace mast {

/// The outcome of loading: a scenario when there are no errors, otherwise the errors.
struct LoadResult {
  std::shared_ptr<const Scenario> scenario;
  std::vector<Diagnostic> errors;
  /// load_scenario_file: the file's bytes as read (for a digest of what was loaded); empty
  /// otherwise.
  std::string text;
  /// Every other file the load read (the AOCS file), with its digest.
  std::vector<LoadedFile> referenced_files;
  bool ok() const { return scenario != nullptr; }
};

/// Largest scenario file accepted, bytes.
constexpr std::size_t kMaxScenarioBytes = 64u << 20;
/// Most payloads in a scenario (every pair of bodies is monitored: n^2 / 2 pairs).
constexpr std::size_t kMaxPayloads = 1000;
/// Most shapes of one body, module or dispenser.
constexpr std::size_t kMaxShapesPerBody = 64;

/// Parses and validates scenario text. base_dir resolves files the scenario names (its AOCS
/// file); "" means the working directory.
LoadResult load_scenario_text(const std::string& text, const std::string& base_dir = "");
/// Reads a file and loads it (errors for unreadable files, directories, oversize files). The
/// files it names are resolved from base_dir; "" means the file's own folder.
LoadResult load_scenario_file(const std::string& path, const std::string& base_dir = "");

}  // namespace mast
