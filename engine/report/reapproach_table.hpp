#pragma once
// The run page's re-approach table and timeline marks: every local minimum of a pair's surface
// distance below the report distance (summary.json pairs[].reapproaches), flattened over the
// pairs, in time order.

#include <nlohmann/json.hpp>

namespace mast::report {

/// Rows kept for the page, the closest first when there are more.
constexpr std::size_t kMaxReapproachRows = 400;

/// One row per re-approach: pair, t_s, surface_distance_m, surface_exact, relative_speed_mps,
/// orbit and (with a clearance requirement) min_clearance_pass; in time order. At most
/// kMaxReapproachRows, keeping the closest.
nlohmann::json reapproach_rows(const nlohmann::json& summary);

}  // namespace mast::report
