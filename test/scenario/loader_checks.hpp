#pragma once
// Shared by the loader tests: load a JSON document, look for an error by path and message,
// and run a table of one-mutation-each bad inputs against a valid base.

#include <doctest/doctest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/load_scenario.hpp"

namespace mast::test {

inline LoadResult load(const nlohmann::json& j) { return load_scenario_text(j.dump()); }

/// Every error of a result, one per line ("  (no errors)" when there are none).
inline std::string all_errors(const LoadResult& r) {
  std::string s;
  for (const auto& d : r.errors) s += "  " + format_diagnostic(d) + "\n";
  return s.empty() ? "  (no errors)\n" : s;
}

/// Loads scenario text that must load (its errors are printed when it does not).
inline std::shared_ptr<const Scenario> load_text_ok(const std::string& text) {
  const LoadResult r = load_scenario_text(text);
  REQUIRE_MESSAGE(r.ok(), all_errors(r));
  return r.scenario;
}

/// The first message recorded at exactly this path, or "" when there is none.
inline std::string message_at(const std::vector<Diagnostic>& ds, const std::string& path) {
  for (const Diagnostic& d : ds)
    if (d.path == path) return d.message;
  return "";
}

/// True when an error at exactly this path contains the fragment.
inline bool has_error(const LoadResult& r, const std::string& path, const std::string& fragment) {
  for (const auto& d : r.errors)
    if (d.path == path && d.message.find(fragment) != std::string::npos) return true;
  return false;
}

/// One mutation of a valid base, the error it must produce, and how many errors in all.
struct LoaderCase {
  std::string what;
  std::function<void(nlohmann::json&)> mutate;
  std::string path;
  std::string fragment;
  std::size_t count = 1;
};

}  // namespace mast::test

#define CHECK_ERROR(r, path, fragment)                                                 \
  CHECK_MESSAGE(::mast::test::has_error(r, path, fragment),                            \
                "expected " << path << ": ..." << fragment << "...; got\n"             \
                            << ::mast::test::all_errors(r))

namespace mast::test {

/// Loads a mutated copy of base() that must be valid, and returns its scenario.
inline Scenario load_ok(const std::function<nlohmann::json()>& base,
                        const std::function<void(nlohmann::json&)>& mutate) {
  nlohmann::json j = base();
  mutate(j);
  const LoadResult r = load(j);
  REQUIRE_MESSAGE(r.ok(), all_errors(r));
  return *r.scenario;
}

/// Runs every case against a fresh copy of base(): not ok, the expected error, the count.
inline void run_loader_cases(const std::function<nlohmann::json()>& base,
                             const std::vector<LoaderCase>& cases) {
  for (const LoaderCase& c : cases) {
    INFO("case: " << c.what);
    nlohmann::json j = base();
    c.mutate(j);
    const LoadResult r = load(j);
    CHECK_FALSE(r.ok());
    CHECK(r.scenario == nullptr);
    CHECK_ERROR(r, c.path, c.fragment);
    CHECK_MESSAGE(r.errors.size() == c.count, "errors:\n" << all_errors(r));
  }
}

}  // namespace mast::test
