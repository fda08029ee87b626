#pragma once
// The worst-case search against a plain Monte Carlo campaign of the same size (worst_case_bench.cpp).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace mast::bench {

/// Runs a campaign of `simulations` runs and a worst-case search of as many simulations on
/// the scenario file for the metric (mast worst's --metric syntax), with `workers` processes
/// each; returns both worst values and their wall and CPU times.
nlohmann::ordered_json worst_case_vs_campaign(const std::string& scenario_path,
                                              const std::string& metric, int simulations,
                                              int workers, std::uint64_t seed);

}  // namespace mast::bench
