// The AOCS stage: the upper stage's attitude controller is a discrete controller on its own
// clock (flight software at a fixed rate, /aocs/controller/rate_hz): at each tick k / rate_hz
// it senses, computes its torque and holds it until the next tick (zero-order hold). The
// schedule stops the steps on the ticks, so the torque does not depend on how a run is cut
// into steps (outputs, events, a host). The thrust of a burn acts along the body-fixed engine
// axis (boost) or a fixed ECI direction (delta-v) from the step start.

#include <cmath>

#include "sim/aocs.hpp"
#include "sim/body_state.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

SensedState sense(const SimModel& m, SimData& d) {
  const RigidState& us = control_state(m, d);
  const CartesianState ref = d.ref.state();
  SensedState s{us.quat_body_to_eci, us.rate_body_radps, ref.pos_m + us.pos_m,
                ref.vel_mps + us.vel_mps};
  const AocsSpec& aocs = m.scenario.aocs;
  if (aocs.attitude_noise_rad > 0.0 || aocs.rate_noise_radps > 0.0) {
    // six standard normals per sensing, in this order (portable: the same on every library)
    DrawEngine& rng = d.aocs.noise;
    Vec3 da, dw;
    for (int k = 0; k < 3; ++k) da[k] = rng.normal();
    for (int k = 0; k < 3; ++k) dw[k] = rng.normal();
    const Vec3 rot = aocs.attitude_noise_rad * da;
    if (rot.norm() > 0.0)
      s.quat_body_to_eci =
          s.quat_body_to_eci * Quat(Eigen::AngleAxisd(rot.norm(), rot.normalized()));
    s.rate_body_radps += aocs.rate_noise_radps * dw;
  }
  return s;
}

}  // namespace

namespace {

// tick k of the controller's clock, s
double tick_time_s(const AocsSpec& a, double k) { return k / a.rate_hz; }

// the tick t_s is on (within 1e-9 of a period: a time reached another way, e.g. an output time
// 3 * 0.1, is the tick 3 / 10), or -1
double tick_at(const AocsSpec& a, double t_s) {
  const double k = std::nearbyint(t_s * a.rate_hz);
  return std::abs(tick_time_s(a, k) - t_s) <= 1e-9 / a.rate_hz ? k : -1.0;
}

}  // namespace

double aocs_next_tick_s(const SimModel& m, const SimData& d) {
  const AocsSpec& a = m.scenario.aocs;
  // the torque changes only on ticks: none needed while it is zero and the mode is coast
  if (!a.enabled ||
      (d.aocs.attitude_cmd.mode == AttitudeMode::kCoast && d.aocs.torque_body_nm.isZero(0.0)))
    return INFINITY;
  double k = std::floor(d.t_s * a.rate_hz) + 1.0;
  if (tick_time_s(a, k) - d.t_s <= 1e-9 / a.rate_hz) k += 1.0;
  return tick_time_s(a, k);
}

void aocs_tick(const SimModel& m, SimData& d) {
  const AocsSpec& spec = m.scenario.aocs;
  if (!spec.enabled || tick_at(spec, d.t_s) < 0.0) return;
  // sense, the control law, and the torque held until the next tick (the error is predicted to
  // the middle of the hold)
  AocsState& a = d.aocs;
  a.torque_body_nm = a.attitude_cmd.mode == AttitudeMode::kCoast
                         ? Vec3::Zero()
                         : attitude_torque_nm(spec, a.attitude_cmd, sense(m, d),
                                              control_inertial(m, d).inertia_kgm2,
                                              1.0 / spec.rate_hz);
}

void aocs_loads(const SimModel& m, SimData& d) {
  const AocsSpec& spec = m.scenario.aocs;
  if (!spec.enabled) return;
  AocsState& a = d.aocs;
  const RigidState& us = control_state(m, d);
  a.thrust_eci_n.setZero();
  if (a.burn < 0) return;
  const OrbitCommand& cmd = spec.orbit[static_cast<size_t>(a.burn)];
  const double f = spec.thrust_n;
  if (cmd.mode == OrbitMode::kBoost)
    a.thrust_eci_n = f * (us.quat_body_to_eci * spec.engine_axis_body);
  else
    a.thrust_eci_n = f * a.burn_dir_eci;
}

void aocs_after_step(const SimModel& m, SimData& d, double t0, double t1) {
  AocsState& a = d.aocs;
  if (a.burn >= 0)
    a.burn_dv_achieved_eci_mps += a.thrust_eci_n * ((t1 - t0) / control_inertial(m, d).mass_kg);
}

}  // namespace mast
