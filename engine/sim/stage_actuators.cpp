// The actuators stage: each active separation actuator of a released payload kicks the
// payload and the upper stage, equal and opposite at the contact point, with the impulse its
// force law delivers over the step's leapfrog window.

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/actuators.hpp"
#include "sim/body_state.hpp"
#include "sim/stages.hpp"

namespace mast {

namespace {

void add_force_at(OdeWorld& w, Group& g, const Vec3& f, const Vec3& p) {
  w.add_force_at(g.ode_body, f, p);
  const Vec3 tq = (p - g.state.pos_m).cross(f);
  g.ode_torque_eci += tq;
  g.kick_force_eci_n += f;
  g.kick_torque_eci_nm += tq;
}

}  // namespace

void actuators_to_ode(const SimModel& m, SimData& d, OdeWorld& w, double t0, double t1) {
  const double h = t1 - t0;
  Group& us = d.groups[0];
  for (int b = 1; b < static_cast<int>(d.bodies.size()); ++b) {
    PayloadRuntime& pr = d.payloads[b];
    if (pr.phase != PayloadPhase::kReleased) continue;
    Group& pg = d.groups[d.bodies[b].group];
    const auto& specs = m.scenario.payloads[b - 1].separation.actuators;
    for (size_t k = 0; k < specs.size(); ++k) {
      ActuatorRuntime& ar = pr.actuators[k];
      if (!ar.active || ar.done) continue;
      const ActuatorSpec& a = specs[k];
      // leapfrog kick window: from where the last one ended to the middle of this step
      const double tau0 = ar.kicked_to_s;
      const double tau1 = t0 + 0.5 * h - ar.t_start_s;
      ar.kicked_to_s = tau1;
      const Vec3 p_us = world_point(us, ar.anchor_us_m);
      const Vec3 p_pl = world_point(pg, ar.anchor_pl_m);
      const Vec3 dir = us.state.quat_body_to_eci * a.direction_us;
      double impulse = 0.0;
      // the kick window, for the record: its middle (absolute) and length, s
      double t_mid = ar.t_start_s + 0.5 * (tau0 + tau1), span = tau1 - tau0;
      if (a.model == ActuatorModel::kCosine) {
        impulse = cosine_impulse_ns(a, tau0, tau1);
      } else {
        // the extension along the kick window, x(tau) = x + v tau + a tau^2 / 2 about the step
        // start (ODE's velocity is half a step old: v = xdot + a h / 2); the force at the
        // window's middle, the window cut where the extension reaches the final stroke
        const double x = (p_pl - p_us).dot(dir);
        const double xdot =
            (world_point_velocity(pg, ar.anchor_pl_m) - world_point_velocity(us, ar.anchor_us_m))
                .dot(dir);
        const double acc = stroke_force_n(a, x) * (1.0 / pg.mass.mass_kg + 1.0 / us.mass.mass_kg);
        const double v = xdot + 0.5 * h * acc;
        const double now = t0 - ar.t_start_s;
        const double ta = tau0 - now;
        double tb = tau1 - now;
        const double rest = a.stroke_m - x;
        const double disc = v * v + 2.0 * acc * rest;
        // the crossing time (negative when the stroke ended in the window's first half)
        if (disc >= 0.0 && v + std::sqrt(disc) > 0.0)
          tb = std::clamp(2.0 * rest / (v + std::sqrt(disc)), ta, tb);
        else if (rest <= 0.0)
          tb = ta;
        const double tm = 0.5 * (ta + tb);
        impulse = stroke_force_n(a, x + v * tm + 0.5 * acc * tm * tm) * (tb - ta);
        t_mid = t0 + tm, span = tb - ta;
        // the stroke ends inside this kick window: this was the last kick
        if (tb < tau1 - now) {
          ar.done = true;
          add_event(d, EventKind::kActuatorEnd, b, EventVariant::kStroke, static_cast<int>(k),
                    {a.stroke_m, t0 + tb});
        }
      }
      ar.impulse_ns += impulse;
      if (m.options.record_joint_loads && span > 0.0) {
        ActuatorForceSample s;
        s.t_s = t_mid;
        s.body = b;
        s.actuator = static_cast<int>(k);
        s.force_n = impulse / span;
        s.impulse_ns = ar.impulse_ns;
        d.actuator_forces.push_back(s);
      }
      // the pair acts at one point (the contact on the payload): no spurious net torque
      const Vec3 f = (impulse / h) * dir;
      add_force_at(w, pg, f, p_pl);
      add_force_at(w, us, -f, p_pl);
    }
  }
}

}  // namespace mast
