// libFuzzer target: the scenario loader and the assembly (`make fuzz`, docs/robustness.md).
// Built with clang and -fsanitize=fuzzer,address,undefined in build-fuzz/. Any crash, sanitizer
// report or broken invariant (test/robustness/fuzz_check.hpp) stops the fuzzer with the input
// saved; such an input goes to test/robustness/fuzz_regressions/ as a regression test.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "robustness/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // relative AOCS files resolve against the shipped scenarios (vega_ssms_aocs.json)
  const std::string bad = mast::fuzz::check_scenario_text(text, MAST_SOURCE_DIR "/scenarios");
  if (!bad.empty()) {
    std::fprintf(stderr, "scenario_fuzz: invariant broken: %s\n", bad.c_str());
    std::abort();
  }
  return 0;
}
