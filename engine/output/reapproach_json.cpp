#include "output/reapproach_json.hpp"

#include <cmath>

#include "core/orbital_elements.hpp"

namespace mast {

double initial_orbit_period_s(const Scenario& sc) {
  const double mu = sc.sim.gravity.earth.mu_m3ps2;
  const double a = state_to_elements(sc.upper_stage.initial_eci, mu).semi_major_axis_m;
  const double period = a > 0.0 ? orbital_period_s(a, mu) : 0.0;
  return std::isfinite(period) ? period : 0.0;
}

nlohmann::json reapproaches_json(const Simulation& sim, const PairState& p) {
  const double period = initial_orbit_period_s(sim.scenario());
  const auto& clearance = sim.scenario().requirements.min_clearance_m;
  nlohmann::json out = nlohmann::json::array();
  for (const Reapproach& r : p.reapproaches) {
    const double since_s = r.t_s - p.t_active_s;
    nlohmann::json e = {
        {"t_s", r.t_s},
        {"surface_distance_m", r.distance_m},
        {"surface_exact", r.exact},
        {"relative_speed_mps", r.rel_speed_mps},
        {"orbit", period > 0.0 ? static_cast<int>(std::floor(since_s / period)) + 1 : 1}};
    if (clearance) e["min_clearance_pass"] = r.distance_m >= *clearance;
    out.push_back(e);
  }
  return out;
}

}  // namespace mast
