// The AOCS stage: the upper stage's attitude control torque and orbit thrust, computed from
// the sensed state at the step start and held over the step (zero-order hold).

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

void aocs_loads(const SimModel& m, SimData& d, double hold_s) {
  // torque and thrust held over the coming step (zero-order hold)
  const AocsSpec& spec = m.scenario.aocs;
  if (!spec.enabled) return;
  AocsState& a = d.aocs;
  const RigidState& us = control_state(m, d);
  a.torque_body_nm = a.attitude_cmd.mode == AttitudeMode::kCoast
                         ? Vec3::Zero()
                         : attitude_torque_nm(spec, a.attitude_cmd, sense(m, d),
                                              control_inertial(m, d).inertia_kgm2, hold_s);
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
