#include "sim/aocs_timeline.hpp"

#include <sstream>

#include "core/frames.hpp"
#include "sim/body_state.hpp"

namespace mast {

void apply_attitude_command(const SimModel& m, SimData& d, int index) {
  d.aocs.attitude_cmd = m.scenario.aocs.attitude[static_cast<size_t>(index)];
  add_event(d, EventKind::kAttitudeMode, 0, EventVariant::kNone,
            static_cast<int>(d.aocs.attitude_cmd.mode));
}

void start_burn(const SimModel& m, SimData& d, int index) {
  const OrbitCommand& cmd = m.scenario.aocs.orbit[static_cast<size_t>(index)];
  AocsState& a = d.aocs;
  if (a.burn >= 0) end_burn(m, d);
  a.burn = index;
  a.burn_dv_achieved_eci_mps.setZero();
  const double f = m.scenario.aocs.thrust_n;
  if (cmd.mode == OrbitMode::kBoost) {
    a.burn_end_s = d.t_s + cmd.duration_s;
    add_event(d, EventKind::kManoeuvreStart, 0, EventVariant::kBoost, index,
              {f, cmd.duration_s});
  } else {
    // a finite burn along the commanded change; it lasts |dv| m / F
    const BodyStateEci us = body_state_eci(d, 0);
    const Vec3 dv = cmd.dv_frame == DeltaVFrame::kLvlh
                        ? Vec3(dcm_lvlh_to_eci(us.pos_eci_m, us.vel_eci_mps) * cmd.dv_mps)
                        : cmd.dv_mps;
    a.burn_dir_eci = dv.normalized();
    a.burn_end_s = d.t_s + dv.norm() * control_inertial(m, d).mass_kg / f;
    add_event(d, EventKind::kManoeuvreStart, 0, EventVariant::kDeltaV, index,
              {dv.norm(), a.burn_end_s - d.t_s});
  }
  schedule_action(d, a.burn_end_s, ActionKind::kBurnEnd, 0, index);
}

void end_burn(const SimModel& /*m*/, SimData& d) {
  add_event(d, EventKind::kManoeuvreEnd, 0, EventVariant::kNone, d.aocs.burn,
            {d.aocs.burn_dv_achieved_eci_mps.norm()});
  d.aocs.burn = -1;
  d.aocs.thrust_eci_n.setZero();
}

}  // namespace mast
