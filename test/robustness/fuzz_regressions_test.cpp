// Every input the scenario fuzzer (fuzz/scenario_fuzz.cpp) ever stopped on, kept in
// test/robustness/fuzz_regressions/, goes through the same checks again: no crash (and, under
// `make test-asan`, no sanitizer report), a consistent result, well-formed errors, finite
// assembly (test/robustness/fuzz_check.hpp).

#include <doctest/doctest.h>

#include <filesystem>

#include "robustness/fuzz_check.hpp"
#include "test_support.hpp"

TEST_CASE("fuzz regressions: every stored input loads or fails cleanly") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(MAST_SOURCE_DIR) / "test" / "robustness" / "fuzz_regressions";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    INFO("input: " << e.path().filename().string());
    CHECK(mast::fuzz::check_scenario_text(mast::test::read_text(e.path()),
                                          std::string(MAST_SOURCE_DIR) + "/scenarios") == "");
    ++n;
  }
  MESSAGE(n << " fuzz regression inputs");
  CHECK(n >= 1);
}
