// Readers of the collision-detection and clearance-requirement sections (paper §3.6).

#include <cmath>

#include "scenario/read_sections.hpp"

namespace mast::detail {

void read_collision(JsonObject& top, Scenario& sc) {
  JsonObject o = top.object("collision", false);
  CollisionSpec& c = sc.collision;
  auto positive = [&](const char* key, double& out) {
    const auto v = o.number(key, false);
    if (o.check_positive(key, v) && v) out = *v;
  };
  positive("threshold_m", c.threshold_m);
  c.continue_after_collision = o.boolean("continue_after_collision", false).value_or(false);
  const auto grace = o.number("sphere_grace_period_s", false);
  if (o.check_non_negative("sphere_grace_period_s", grace) && grace) c.sphere_grace_period_s = *grace;
  const auto growth = o.number("sphere_growth_mps", false);
  if (o.check_non_negative("sphere_growth_mps", growth) && growth) c.sphere_growth_mps = *growth;
  // the growth stops at this age; by default after one period of the initial orbit
  const auto cap = o.number("sphere_growth_cap_s", false);
  if (o.check_positive("sphere_growth_cap_s", cap) && cap) {
    c.sphere_growth_cap_s = *cap;
  } else if (!o.has("sphere_growth_cap_s")) {
    const double mu = sc.sim.gravity.earth.mu_m3ps2;
    const double a = state_to_elements(sc.upper_stage.initial_eci, mu).semi_major_axis_m;
    const double period = a > 0.0 ? orbital_period_s(a, mu) : 0.0;
    if (std::isfinite(period) && period > 0.0) c.sphere_growth_cap_s = period;
  }
  positive("flyby_distance_m", c.flyby_distance_m);
  const auto refine = o.number("refine_dt_s", false);
  if (o.check_range("refine_dt_s", refine, 1e-5, 1.0) && refine) c.refine_dt_s = *refine;
  positive("near_distance_m", c.near_distance_m);
  positive("report_distance_m", c.report_distance_m);
  const auto min_step = o.number("min_step_s", false);
  if (o.check_range("min_step_s", min_step, 1e-5, 1.0) && min_step) c.min_step_s = *min_step;
  if (c.threshold_m >= c.near_distance_m)
    o.error("threshold_m", "must be below near_distance_m (" + format_number(c.near_distance_m) +
                               " m), or contacts go unseen");
  o.finish();

  JsonObject r = top.object("requirements", false);
  RequirementsSpec& q = sc.requirements;
  const auto clearance = r.number("min_clearance_m", false);
  if (r.check_non_negative("min_clearance_m", clearance)) q.min_clearance_m = clearance;
  const auto v = r.number("min_separation_velocity_mps", false);
  if (r.check_non_negative("min_separation_velocity_mps", v)) q.min_separation_velocity_mps = v;
  const auto w = r.number("max_tip_off_rate_dps", false);
  if (r.check_positive("max_tip_off_rate_dps", w)) q.max_tip_off_rate_dps = w;
  r.finish();
}

}  // namespace mast::detail
