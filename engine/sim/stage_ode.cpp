// The ODE stage: one dWorldStep of the bodies hosted in ODE, the exact advance of their spin
// angular momentum, and the joint loads read from ODE's feedback.

#include <string>
#include <utility>
#include <vector>

#include "sim/body_state.hpp"
#include "sim/host_driven.hpp"
#include "sim/ode_step_guard.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

void correct_ode_spin(const SimModel& m, SimData& d, OdeWorld& w, double h) {
  // ODE's rotation update is first order and lets a spinning system's angular momentum
  // drift (~1e-6 over an actuation at 1 ms steps). Every torque on an ODE body is known here:
  // the applied ones and the joints' (from their feedback, equal and opposite pairs), so the
  // spin angular momentum is advanced exactly, L += h * torque, and the body rate follows
  // from it with the new attitude. The system's angular momentum is then conserved.
  for (int b = 1; b < static_cast<int>(d.bodies.size()); ++b) {
    const PayloadRuntime& pr = d.payloads[b];
    Group& pg = d.groups[d.bodies[b].group];
    if (pr.fixed != kNoOde) {
      const JointFeedback fb = w.feedback(pr.fixed);
      d.groups[0].ode_torque_eci += fb.torque1_nm;
      pg.ode_torque_eci += fb.torque2_nm;
    }
    if (pr.slider != kNoOde) {
      const JointFeedback fb = w.feedback(pr.slider);
      d.groups[0].ode_torque_eci += fb.torque1_nm;
      pg.ode_torque_eci += fb.torque2_nm;
    }
  }
  for (size_t i = 0; i < d.groups.size(); ++i) {
    Group& g = d.groups[i];
    if (g.ode_body == kNoOde || (m.options.host_driven && i == 0)) continue;
    g.state = w.read_body(g.ode_body);
    const Vec3 spin = g.ode_spin_eci + h * g.ode_torque_eci;
    const Quat& q = g.state.quat_body_to_eci;
    g.state.rate_body_radps = g.inertial.inv_inertia_per_kgm2 * (q.conjugate() * spin);
    w.set_angular_velocity(g.ode_body, q * g.state.rate_body_radps);
  }
}

}  // namespace

void ode_begin_step(SimData& d) {
  for (Group& g : d.groups) {
    if (g.ode_body == kNoOde) continue;
    g.ode_spin_eci = spin_angular_momentum_eci(g.state, g.inertial.inertia_kgm2);
    g.ode_torque_eci.setZero();
    g.kick_force_eci_n.setZero();
    g.kick_torque_eci_nm.setZero();
  }
}

void ode_step(const SimModel& m, SimData& d, OdeWorld& w, double t0, double t1,
              const RigidState& host_t1) {
  if (m.options.host_driven) prepare_kinematic_stage(d, w, t0, t1, host_t1);
  // nothing non-finite may enter ODE (its errors cannot pass through dWorldStep)
  std::vector<std::pair<OdeBody, const std::string*>> in_ode;
  for (const Group& g : d.groups)
    if (g.ode_body != kNoOde && !g.members.empty())
      in_ode.emplace_back(g.ode_body, &body_name(m.scenario, g.members.front()));
  check_ode_step_inputs(w, in_ode, t0, t1 - t0);
  w.step(t1 - t0, m.scenario.sim.step.separation_dt_s);
  correct_ode_spin(m, d, w, t1 - t0);
  ++d.ode_steps;
}

void record_joint_loads(const SimModel& m, SimData& d, const OdeWorld& w, double t1) {
  // force on the payload and torque about its interface point, payload axes
  if (!m.options.record_joint_loads) return;
  for (int b = 1; b < static_cast<int>(d.bodies.size()); ++b) {
    const PayloadRuntime& pr = d.payloads[b];
    // (a rigid window's samples come from sim/stage_rigid_window.cpp)
    if (pr.phase == PayloadPhase::kJointed && pr.fixed == kNoOde) continue;
    if (pr.phase != PayloadPhase::kJointed && pr.phase != PayloadPhase::kReleased) continue;
    if (pr.early) continue;
    const Group& pg = d.groups[d.bodies[b].group];
    JointLoadSample s;
    s.t_s = t1;
    s.body = b;
    s.joint_active = pr.fixed != kNoOde;
    if (pr.fixed != kNoOde) {
      const JointFeedback fb = w.feedback(pr.fixed);
      const Vec3& f = fb.force2_n;
      const Vec3& t = fb.torque2_nm;
      const Vec3 p_if = world_point(pg, m.scenario.payloads[b - 1].attachment->interface_payload_m);
      const Quat q_inv = pg.state.quat_body_to_eci.conjugate();
      s.force_body_n = q_inv * f;
      s.torque_interface_body_nm = q_inv * (t + (pg.state.pos_m - p_if).cross(f));
    }
    d.joint_loads.push_back(s);
  }
}

}  // namespace mast
