#pragma once
// The rideshare benchmark of issue 16 (rideshare_bench.cpp): scenarios/rideshare_150.json and
// its first 50 payloads, CPU time per 6000 s run (medians), the pairs' calendar against every
// pair at every update.

#include <nlohmann/json.hpp>

namespace mast::bench {

/// Runs the rideshare of 50 and of 150 payloads `reps` times each (alternating, one core) and
/// once each with every pair checked at every update; returns the CPU medians, their ratio and
/// the comparison of the two monitors' minima and flags.
nlohmann::ordered_json rideshare_cases(int reps);

}  // namespace mast::bench
