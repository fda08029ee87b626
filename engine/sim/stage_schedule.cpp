// The schedule stage: where the step starting now ends (the multi-rate policy).

#include <algorithm>
#include <cmath>
#include <limits>

#include "environment/ground.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

// a bound from below on the time before any body could reach the ground: the ellipsoid lies
// inside the sphere of the equatorial radius, which each body reaches from its height h above
// it no sooner than with its inward speed u and at most the gravity at the polar radius,
// h <= u T + g T^2 / 2
double time_to_ground_s(const SimModel& m, const SimData& d) {
  const EarthConstants& earth = m.scenario.sim.gravity.earth;
  const double r_polar = earth.radius_m * (1.0 - kWgs84Flattening);
  const double g = 1.01 * earth.mu_m3ps2 / (r_polar * r_polar);
  if (!(g > 0.0)) return std::numeric_limits<double>::infinity();
  const CartesianState ref = d.ref.state();
  double t = std::numeric_limits<double>::infinity();
  for (const Group& gr : d.groups) {
    if (gr.members.empty()) continue;
    const Vec3 r = ref.pos_m + gr.state.pos_m, v = ref.vel_mps + gr.state.vel_mps;
    const double rn = r.norm(), h = rn - earth.radius_m;
    if (!(h > 0.0)) return 0.0;
    const double u = std::max(0.0, -r.dot(v) / rn);
    t = std::min(t, (std::sqrt(u * u + 2.0 * g * h) - u) / g);
  }
  return t;
}

}  // namespace

double next_stop_time(const SimModel& m, const SimData& d, const OdeWorld& w, double t_limit) {
  const SimulationSpec& sim = m.scenario.sim;
  double t1 = std::min(t_limit, sim.t_end_s);
  if (!d.actions.empty()) t1 = std::min(t1, d.actions.begin()->t_s);
  // the AOCS's ticks (its torque changes there)
  t1 = std::min(t1, aocs_next_tick_s(m, d));
  t1 = std::min(t1, static_cast<double>(d.next_output_index) * sim.output_dt_s);
  if (w.body_count() > 0 || m.options.brute_force) {
    // fine steps of separation_dt_s (brute force: brute_force_dt_s throughout); near a stop,
    // one step of up to 1.5 dt or two equal ones, so that no sliver of a step is left (ODE's
    // constraint correction scales as 1/h)
    const double dt = m.options.brute_force ? m.options.brute_force_dt_s : sim.step.separation_dt_s;
    const double rest = t1 - d.t_s;
    if (rest <= 1.5 * dt) return t1;
    if (rest < 2.0 * dt) return d.t_s + 0.5 * rest;
    return d.t_s + dt;
  }
  // coast grid: multiples of the coast step
  const double dt = sim.step.coast_dt_s;
  double k = std::floor(d.t_s / dt) + 1.0;
  if (k * dt - d.t_s < 1e-9 * dt) k += 1.0;
  // close approaches: no monitored pair may touch within a step (conservative advancement)
  const double safe = std::max(d.clearance.safe_step_s(), m.scenario.collision.min_step_s);
  if (d.t_s + safe < std::min(t1, k * dt)) return d.t_s + safe;
  // every body moved by gravity alone (none is kicked) and no pair due before a later grid
  // time: the grid times between would check nothing (and bound no step: their safe step
  // would be unbounded), so the step goes on to the first grid time at or after the earliest
  // check due, where the run with every grid time would check it too
  // (a host's load pending for the coming step keeps it to the grid: the load is held over one
  // step of the run)
  const auto host_load = [&] {
    for (const ExternalLoads& h : d.host_loads)
      if (!h.force_eci_n.isZero(0.0) || !h.torque_body_nm.isZero(0.0)) return true;
    return false;
  };
  if (d.clearance.all_drift_free() && !m.options.host_driven && !host_load()) {
    const double due = d.clearance.next_due_s();
    if (due > k * dt) {
      // (no check scheduled at all: the other stops end the step)
      double k_due = std::numeric_limits<double>::infinity();
      if (std::isfinite(due)) {
        k_due = std::ceil(due / dt);
        while (k_due * dt < due) k_due += 1.0;
        while ((k_due - 1.0) * dt >= due) k_due -= 1.0;
      }
      // (and no farther than a body could fall to the ground: its impact is found within a
      // coast step, as with every grid time)
      const double k_ground = std::floor((d.t_s + time_to_ground_s(m, d)) / dt);
      k = std::max(k, std::min(k_due, k_ground));
    }
  }
  return std::min(t1, k * dt);
}

bool output_due(const SimModel& m, SimData& d) {
  const double dt_out = m.scenario.sim.output_dt_s;
  const bool output_time = d.t_s >= static_cast<double>(d.next_output_index) * dt_out;
  while (static_cast<double>(d.next_output_index) * dt_out <= d.t_s) ++d.next_output_index;
  return output_time;
}

}  // namespace mast
