#pragma once
// The shape-distance micro-benchmark (issue 16 d, distance_bench.cpp): CPU time per
// shape_distance call on pairs apart, near contact, touching and overlapping.

#include <nlohmann/json.hpp>

namespace mast::bench {

/// Times shape_distance over fixed sets of random primitive pairs (`reps` timings of each
/// set, one core) and returns the median ns per call of each set and its largest error
/// against the set's exact distance.
nlohmann::ordered_json distance_cases(int reps);

}  // namespace mast::bench
