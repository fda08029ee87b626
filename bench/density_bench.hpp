#pragma once
// The NRLMSISE-00 density micro-benchmark (issue 16, density_bench.cpp): CPU time per
// density_kgpm3 call of the model along a day of random positions.

#include <nlohmann/json.hpp>

namespace mast::bench {

/// Times density_kgpm3 (NRLMSISE-00, daily Ap and 3-hour ap; and the same with
/// nrlmsise00_uncached, the model without its cache) over fixed sets of random
/// positions from 150 to 1000 km at times spread over one day (`reps` timings of each set, one
/// core) and returns the median ns per call of each set.
nlohmann::ordered_json density_cases(int reps);

}  // namespace mast::bench
