#pragma once
// summary.json's re-approaches: per monitored pair, every local minimum of its surface distance
// below collision/report_distance_m (sim/reapproach.hpp), with the orbit it falls in and the
// clearance requirement checked on it.

#include <nlohmann/json.hpp>

#include "sim/simulation.hpp"

namespace mast {

/// Period of the upper stage's initial orbit, s (0 when the orbit is not closed).
double initial_orbit_period_s(const Scenario& sc);

/// The re-approaches of pair p, in time order: t_s, surface_distance_m, surface_exact,
/// relative_speed_mps, orbit (1 during the first orbital period after the pair's monitoring
/// started, 2 during the second, ...) and, with a min_clearance_m requirement, min_clearance_pass.
nlohmann::json reapproaches_json(const Simulation& sim, const PairState& p);

}  // namespace mast
