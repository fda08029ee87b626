#pragma once
// pair_samples.csv: the clearance monitor's own samples of each monitored pair around its
// events (sim/pair_samples.hpp), beside pairs.csv's output-rate rows.

#include <string>

#include "sim/simulation.hpp"

namespace mast {

/// The header of pair_samples.csv: t_s, body_a, body_b, kind (check, located, refined, swept),
/// surface_distance_m, surface_exact, cog_distance_m, relative_speed_mps, range_rate_mps
/// (empty where a located minimum has none), flags (CollisionFlag bits raised by then).
extern const char* const kPairSamplesCsvHeader;

/// Every monitored pair's kept samples, pair by pair in the monitor's order, each in time
/// order; numbers in the shortest form that reads back bit for bit.
std::string pair_samples_csv(const Simulation& sim);

}  // namespace mast
