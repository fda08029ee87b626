// The checks stage: a non-finite or runaway state, or a body below the Earth's surface, stops
// the run with a NumericalFailure that names the body; and the relative frame is re-centred
// when the upper composite drifts far.

#include <cmath>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "sim/body_state.hpp"
#include "sim/ground_check.hpp"
#include "sim/stages.hpp"

namespace mast {

void check_rotation(const std::string& who, double t_s, bool quat_finite,
                    const Vec3& rate_body_radps) {
  const bool finite = quat_finite && rate_body_radps.allFinite();
  if (finite && rate_body_radps.norm() <= kRunawayRate_radps) return;
  // (the message only when a check fails: this runs every step)
  std::ostringstream what;
  if (!finite)
    what << "non-finite state of " << who << " at t = " << t_s << " s";
  else
    what << "runaway body rate of " << who << " at t = " << t_s << " s: "
         << rate_body_radps.norm() << " rad/s (limit " << kRunawayRate_radps << " rad/s)";
  throw NumericalFailure(who, t_s, what.str());
}

void check_state(const SimModel& m, const SimData& d, double t_s) {
  // runs every step: the message is built only when a check fails
  auto fail = [t_s](const std::string& who, const auto&... parts) {
    std::ostringstream what;
    (what << ... << parts);
    throw NumericalFailure(who, t_s, what.str());
  };
  const CartesianState ref = d.ref.state();
  for (const Group& g : d.groups) {
    if (g.members.empty()) continue;
    const RigidState& s = g.state;
    const std::string& who = body_name(m.scenario, g.members.front());
    // (a free body on its own clock whose attitude is not asked for: its rotation is checked
    // at its clock's nodes, sim/stage_free_flight.cpp)
    const bool attitude = std::isnan(g.attitude_due_s);
    if (!s.pos_m.allFinite() || !s.vel_mps.allFinite() ||
        (attitude &&
         (!s.quat_body_to_eci.coeffs().allFinite() || !s.rate_body_radps.allFinite())))
      fail(who, "non-finite state of ", who, " at t = ", t_s, " s");
    if (s.pos_m.norm() > kRunawayPos_m)
      fail(who, "runaway position of ", who, " at t = ", t_s, " s: ", s.pos_m.norm(),
           " m from the reference point (limit ", kRunawayPos_m, " m)");
    if (s.vel_mps.norm() > kRunawayVel_mps)
      fail(who, "runaway velocity of ", who, " at t = ", t_s, " s: ", s.vel_mps.norm(),
           " m/s relative to the reference point (limit ", kRunawayVel_mps, " m/s)");
    if (attitude) check_rotation(who, t_s, true, s.rate_body_radps);
    check_above_ground(who, t_s, ref.pos_m + s.pos_m, m.scenario.sim.gravity.earth);
  }
  if (!ref.pos_m.allFinite() || !ref.vel_mps.allFinite() ||
      ref.pos_m.norm() < 0.1 * m.scenario.sim.gravity.earth.radius_m) {
    std::ostringstream what;
    what << "reference orbit failed at t = " << t_s << " s (radius " << ref.pos_m.norm() << " m)";
    throw NumericalFailure("reference", t_s, what.str());
  }
}

void rectify_if_needed(const SimModel& m, SimData& d, const OdeWorld& w) {
  // re-centre the relative frame on the upper composite: absolute states are unchanged
  // (not while bodies are in ODE: their positions live in the ODE world)
  if (w.body_count() > 0) return;
  const RigidState& anchor = d.groups[0].state;
  if (anchor.pos_m.norm() <= m.scenario.sim.step.rectify_distance_m) return;
  const Vec3 dx = anchor.pos_m, dv = anchor.vel_mps;
  d.ref.shift(dx, dv);
  for (Group& g : d.groups) {
    g.state.pos_m -= dx;
    g.state.vel_mps -= dv;
  }
  ++d.rectifications;
}

}  // namespace mast
