// Host-driven mode: the host prescribes the upper stage's state and the Simulation computes the
// payloads relative to it (the upper stage is kinematic).

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"
#include "sim/actuators.hpp"
#include "sim/simulation.hpp"

using namespace mast;

namespace {

std::shared_ptr<const Scenario> small_scenario(double t_end_s) {
  return test::load_text_ok(test::small_campaign_scenario_json("", t_end_s));
}

double angle_between(const Quat& a, const Quat& b) { return a.angularDistance(b); }

struct Sample {
  double t_s;
  std::vector<BodyStateEci> bodies;
};

double s0_radius(const std::vector<Sample>& rec) { return rec.front().bodies[0].pos_eci_m.norm(); }

}  // namespace

TEST_CASE("host-driven: fed the upper stage's own trajectory, the payloads follow the normal run") {
  // a normal run with two separations (cosine springs at 10 s, a stroke spring at 20 s) records
  // the upper stage's state after every step; a host-driven run prescribes exactly those states
  // at those times. The payloads see the same stage motion, so they move as in the normal run;
  // what differs is (i) the stage's state goes through ECI (ulp of 7e6 m = 9e-10 m; over a
  // 2 ms ODE step the chord velocity the kinematic stage gets is off by up to ~5e-7 m/s) and
  // (ii) the kinematic stage turns on the chord rotation over an ODE step, where ODE turned the
  // dynamic one with its first-order update (O(h^2 w^2) per step).
  const auto sc = small_scenario(40.0);
  // host-driven mode holds a payload in its window on ODE's fixed joint: so does the reference
  SimulationOptions o;
  o.ode_windows = true;
  Simulation normal(sc, o);
  std::vector<Sample> rec;
  while (!normal.finished()) {
    normal.step();
    Sample s{normal.time_s(), {}};
    for (int b = 0; b < normal.body_count(); ++b) s.bodies.push_back(normal.body_state_eci(b));
    rec.push_back(s);
  }
  REQUIRE(normal.separations().size() == 2);

  Simulation host(sc);
  host.set_host_driven(true);
  CHECK(host.host_driven());
  double max_dp = 0.0, max_dv = 0.0, max_da = 0.0, max_dw = 0.0;
  for (const Sample& s : rec) {
    host.prescribe_upper_stage(s.t_s, s.bodies[0]);
    host.advance_to(s.t_s);
    REQUIRE(host.time_s() == s.t_s);
    const BodyStateEci us = host.body_state_eci(0);
    CHECK((us.pos_eci_m - s.bodies[0].pos_eci_m).norm() < 1e-8);
    for (int b = 1; b < host.body_count(); ++b) {
      const BodyStateEci p = host.body_state_eci(b);
      const BodyStateEci& q = s.bodies[static_cast<size_t>(b)];
      max_dp = std::max(max_dp, (p.pos_eci_m - q.pos_eci_m).norm());
      max_dv = std::max(max_dv, (p.vel_eci_mps - q.vel_eci_mps).norm());
      max_da = std::max(max_da, angle_between(p.quat_body_to_eci, q.quat_body_to_eci));
      max_dw = std::max(max_dw, (p.rate_body_radps - q.rate_body_radps).norm());
    }
  }
  // (the conservative advancement near a close approach may split a step: its safe step
  // depends on the pair's state to the last bit)
  // (the normal run skips the coast grid times at which no check is due once every body is
  // moved by gravity alone; a host's stage is not, so its run takes them: counted here)
  const double coast = sc->sim.step.coast_dt_s;
  std::int64_t grid_steps = 0;
  double t_prev = 0.0;
  for (const Sample& s : rec) {
    const double h = s.t_s - t_prev;
    grid_steps += h > coast * (1.0 + 1e-9) ? static_cast<std::int64_t>(std::ceil(h / coast - 1e-9)) : 1;
    t_prev = s.t_s;
  }
  CHECK(host.steps_taken() <= grid_steps + 3);
  MESSAGE("host-driven vs normal run, payloads over 40 s: position " << max_dp << " m, velocity "
          << max_dv << " m/s, attitude " << max_da << " rad, rate " << max_dw << " rad/s");
  // the bound of (i): 3 ulps of the orbit radius over a 2 ms step (measured: 1x), and its
  // integral over the 30 s after the first separation; (ii) is far below (measured 1e-10 rad)
  const double r = s0_radius(rec);
  const double ulp = std::nextafter(r, 2.0 * r) - r;
  const double dv_bound = 3.0 * ulp / sc->sim.step.separation_dt_s;
  CHECK(max_dv < dv_bound);
  CHECK(max_dp < dv_bound * 30.0);
  CHECK(max_da < 1e-8);
  CHECK(max_dw < 1e-9);
  REQUIRE(host.separations().size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    const SeparationResult& a = host.separations()[i];
    const SeparationResult& b = normal.separations()[i];
    CHECK(a.t_free_s == b.t_free_s);
    CHECK((a.rel_vel_eci_mps - b.rel_vel_eci_mps).norm() < 1e-5 * b.rel_vel_eci_mps.norm());
  }
}

TEST_CASE("host-driven: a stage on a Kepler orbit with a constant spin carries its payloads") {
  // the upper stage is prescribed on a circular Kepler orbit with a constant body rate about a
  // fixed axis, every 2 s while MAST steps at 1 s (the steps in between interpolate): the
  // attached payloads' interface points stay exactly on their attachment points, their
  // orientation is the stage's times the attachment rotation, and the interpolated stage is
  // on the analytic trajectory (cubic Hermite error over 2 s: h^4 n^4 r / 384 ~ 4e-7 m)
  const auto sc = small_scenario(30.0);  // sat_a's window opens at 9.8 s, nano_b's at 19.8 s
  const double mu = sc->sim.gravity.earth.mu_m3ps2, r = 6.978e6, n = std::sqrt(mu / (r * r * r));
  const Vec3 w_body(0.01, 0.02, -0.015);
  const Quat q0 = Quat(0.9, 0.3, -0.3, 0.1).normalized();
  auto analytic = [&](double t) {
    BodyStateEci s;
    s.pos_eci_m = r * Vec3(std::cos(n * t), std::sin(n * t) * 0.6, std::sin(n * t) * 0.8);
    s.vel_eci_mps = r * n * Vec3(-std::sin(n * t), std::cos(n * t) * 0.6, std::cos(n * t) * 0.8);
    s.quat_body_to_eci = q0 * Quat(Eigen::AngleAxisd(w_body.norm() * t, w_body.normalized()));
    s.rate_body_radps = w_body;
    return s;
  };
  Simulation sim(sc);
  sim.set_host_driven(true);
  sim.prescribe_upper_stage(0.0, analytic(0.0));
  double worst_point = 0.0, worst_att = 0.0, worst_traj = 0.0, worst_spin = 0.0, worst_joint = 0.0;
  for (double t = 2.0; t <= 30.0; t += 2.0) {
    sim.prescribe_upper_stage(t, analytic(t));
    while (sim.time_s() < t) {
      sim.step();
      const BodyStateEci us = sim.body_state_eci(0), ex = analytic(sim.time_s());
      worst_traj = std::max(worst_traj, (us.pos_eci_m - ex.pos_eci_m).norm());
      worst_spin = std::max(worst_spin, angle_between(us.quat_body_to_eci, ex.quat_body_to_eci));
      for (int b = 1; b < sim.body_count(); ++b) {
        const AttachmentSpec& a = *sc->payloads[static_cast<size_t>(b - 1)].attachment;
        const double d = (sim.body_point_eci(b, a.interface_payload_m) -
                          sim.body_point_eci(0, a.point_us_m)).norm();
        if (sim.payload_phase(b) == PayloadPhase::kComposite) {
          worst_point = std::max(worst_point, d);
          worst_att = std::max(worst_att, angle_between(sim.body_state_eci(b).quat_body_to_eci,
                                                        us.quat_body_to_eci * a.quat_payload_to_us));
        } else if (sim.payload_phase(b) == PayloadPhase::kJointed) {
          worst_joint = std::max(worst_joint, d);
        }
      }
    }
  }
  MESSAGE("Kepler + spin: attachment points " << worst_point << " m, attitude " << worst_att
          << " rad, on the fixed joint " << worst_joint << " m; stage vs analytic " << worst_traj
          << " m, " << worst_spin << " rad");
  CHECK(worst_point < 1e-8);  // a few ulps of 7e6 m
  CHECK(worst_att < 1e-12);
  CHECK(worst_joint < 1e-6);
  CHECK(worst_traj < 1e-6);
  CHECK(worst_spin < 1e-12);
  CHECK(sim.separations().size() == 2);
}

TEST_CASE("host-driven: a kinematic stage gives a cosine-spring payload the impulse over its mass") {
  // no recoil of the (prescribed, infinitely massive) upper stage: dv = J / m_payload, where a
  // free stage would give J / mu with the reduced mass mu. The stage coasts without rotation.
  const auto sc = small_scenario(21.0);
  // (nano_b separates at 20 s: it stays attached)
  const Simulation nominal(sc);
  const BodyStateEci us0 = nominal.body_state_eci(0);
  const double mu = sc->sim.gravity.earth.mu_m3ps2;
  Simulation sim(sc);
  sim.set_host_driven(true);
  BodyStateEci s = us0;
  s.rate_body_radps.setZero();
  sim.prescribe_upper_stage(0.0, s);
  double t = 0.0;
  const double h = 0.002;
  while (sim.separations().empty() && t < 12.0) {
    // a Keplerian coast (a few RK4 steps of the point-mass field), the stage not turning
    const double t1 = std::min(12.0, t + h);
    for (int k = 0; k < 1; ++k) {
      auto acc = [&](const Vec3& p) { return Vec3(-mu * p / std::pow(p.norm(), 3)); };
      const double dt = t1 - t;
      const Vec3 p = s.pos_eci_m, v = s.vel_eci_mps;
      const Vec3 k1v = acc(p), k1p = v;
      const Vec3 k2v = acc(p + 0.5 * dt * k1p), k2p = v + 0.5 * dt * k1v;
      const Vec3 k3v = acc(p + 0.5 * dt * k2p), k3p = v + 0.5 * dt * k2v;
      const Vec3 k4v = acc(p + dt * k3p), k4p = v + dt * k3v;
      s.pos_eci_m = p + dt / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
      s.vel_eci_mps = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    t = t1;
    sim.prescribe_upper_stage(t, s);
    sim.advance_to(t);
  }
  REQUIRE(sim.separations().size() == 1);
  double j = 0.0;
  for (const ActuatorSpec& a : sc->payloads[0].separation.actuators) j += cosine_total_impulse_ns(a);
  const double dv = sim.separations()[0].rel_vel_attachment_mps.z();
  MESSAGE("kinematic stage: dv " << dv << " m/s, J/m " << j / 120.0 << " m/s");
  CHECK(dv == doctest::Approx(j / 120.0).epsilon(1e-4));
}

TEST_CASE("host-driven: errors") {
  const auto sc = small_scenario(30.0);
  Simulation sim(sc);
  BodyStateEci s = sim.body_state_eci(0);
  CHECK_THROWS_AS(sim.prescribe_upper_stage(1.0, s), std::logic_error);
  sim.set_host_driven(true);
  // without a prescription the stage does not move: no step is taken
  sim.step();
  CHECK(sim.time_s() == 0.0);
  BodyStateEci bad = s;
  bad.vel_eci_mps.x() = std::nan("");
  CHECK_THROWS_AS(sim.prescribe_upper_stage(1.0, bad), std::invalid_argument);
  bad = s;
  bad.quat_body_to_eci.coeffs() *= 1.001;
  CHECK_THROWS_AS(sim.prescribe_upper_stage(1.0, bad), std::invalid_argument);
  CHECK_THROWS_AS(sim.prescribe_upper_stage(std::numeric_limits<double>::infinity(), s),
                  std::invalid_argument);
  sim.prescribe_upper_stage(1.0, s);
  sim.advance_to(5.0);  // stops at the prescribed time
  CHECK(sim.time_s() == 1.0);
  CHECK_THROWS_AS(sim.prescribe_upper_stage(0.5, s), std::invalid_argument);
  CHECK_THROWS_AS(sim.set_host_driven(false), std::logic_error);
  // reset keeps the mode
  sim.reset();
  CHECK(sim.host_driven());
  CHECK(sim.prescribed_until_s() == 0.0);
  // not with the brute-force baseline
  SimulationOptions brute;
  brute.brute_force = true;
  Simulation b(sc, brute);
  CHECK_THROWS_AS(b.set_host_driven(true), std::logic_error);
  CHECK(!b.host_driven());
}
