#pragma once
// Input diagnostics: every problem the loader finds, each with its JSON path and the rule.

#include <string>
#include <vector>

namespace mast {

struct Diagnostic {
  /// JSON Pointer of the offending value ("/payloads/3/mass_kg"), or "" for the whole file.
  std::string path;
  /// The rule that fails, with the value found ("must be > 0 (got -1)").
  std::string message;
};

/// "path: message", or "message" for the whole file, with control characters escaped
/// (core/printable.hpp).
std::string format_diagnostic(const Diagnostic& d);

/// A number as messages show it (12 significant digits).
std::string format_number(double v);

class Diagnostics {
 public:
  void add(std::string path, std::string message) {
    items_.push_back({std::move(path), std::move(message)});
  }
  bool empty() const { return items_.empty(); }
  const std::vector<Diagnostic>& items() const { return items_; }

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace mast
