// The rigid windows (sim/stage_rigid_window.cpp): a payload in its pre-separation window rides
// in the composite and its joint loads follow from the composite's motion. Against closed
// forms (a spinning composite: the centripetal force m w^2 d; a composite spun up by a host's
// torque: the tangential force m alpha d and the torque I_p alpha), and against ODE's fixed
// joint on the shipped single separation (the loads on the same 1 ms grid, the separation's
// outcome).

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

#include "sim_fixture.hpp"

using namespace mast;

namespace {

std::shared_ptr<const Scenario> load(const std::string& text) {
  const LoadResult r = load_scenario_text(text);
  for (const Diagnostic& e : r.errors) MESSAGE(e.path << ": " << e.message);
  REQUIRE(r.ok());
  return r.scenario;
}

// the payload's axes to the stage's: 90 deg about y
const Quat kPayloadToUs(0.7071067811865476, 0, 0.7071067811865476, 0);
constexpr double kM = 60.0, kBigM = 900.0, kXp = 1.1;
const double kXc = kM * kXp / (kM + kBigM);  // the composite's CoG on x
const double kD = kXp - kXc;                 // the payload's CoG from it

}  // namespace

TEST_CASE("rigid window: a spinning composite holds its payload with m w^2 d, no ODE") {
  const auto sc = load(test::side_payload_scenario(10.0));
  Simulation sim(sc);
  const double w = 10.0 * kDegToRad;
  sim.advance_to(2.4);  // in the window (0.5 s .. 2.5 s), before the command
  CHECK(sim.payload_phase(1) == PayloadPhase::kJointed);
  CHECK_FALSE(sim.body_in_ode(0));
  CHECK_FALSE(sim.body_in_ode(1));
  // the composite's z is a principal axis: the spin stays w about ECI z
  const BodyStateEci s = sim.body_state_eci(1);
  CHECK((s.quat_body_to_eci * s.rate_body_radps - Vec3(0, 0, w)).norm() < 1e-12 * w);
  sim.run_to_end();
  int samples = 0;
  double worst_f = 0.0, worst_t = 0.0, t_prev = 0.0;
  for (const JointLoadSample& j : sim.joint_loads()) {
    if (!j.joint_active) continue;
    // on the window's 1 ms grid from 0.5 s (the last at the release, 2.51 s)
    CHECK(std::abs(j.t_s - 0.5 - 1e-3 * std::round((j.t_s - 0.5) / 1e-3)) < 1e-9);
    if (samples > 0) CHECK(j.t_s - t_prev == doctest::Approx(1e-3).epsilon(1e-6));
    t_prev = j.t_s;
    ++samples;
    // toward the axis (the stage's -x, the payload's -z), m w^2 d; no torque about the
    // interface point (the force passes through it)
    const Vec3 f_us = kPayloadToUs * j.force_body_n;
    worst_f = std::max(worst_f, (f_us - Vec3(-kM * w * w * kD, 0, 0)).norm());
    worst_t = std::max(worst_t, j.torque_interface_body_nm.norm());
  }
  MESSAGE(samples << " samples; |F - m w^2 d| <= " << worst_f << " N (m w^2 d = "
                  << kM * w * w * kD << " N), |T| <= " << worst_t << " N m");
  CHECK(samples == 2010);
  CHECK(worst_f < 1e-9 * kM * w * w * kD);
  CHECK(worst_t < 1e-12);
}

TEST_CASE("rigid window: a host's torque on the stage spins up the composite, the joint carries m alpha d") {
  const auto sc = load(test::side_payload_scenario(0.0));
  Simulation sim(sc);
  const double tq = 50.0;  // N m about the stage's z, from 1 s on
  // the composite's inertia about z through its CoG: the stage's, the payload's own about its
  // CoG (its x axis along the stage's z: 3 kg m^2), and both CoGs' offsets
  const double izz = 300.0 + kBigM * kXc * kXc + 3.0 + kM * kD * kD;
  const double alpha = tq / izz;
  sim.advance_to(1.0);
  while (sim.time_s() < 2.5 - 1e-9) {
    sim.add_host_load(0, Vec3::Zero(), Vec3(0, 0, tq));
    sim.step();
  }
  int samples = 0;
  double worst_f = 0.0, worst_t = 0.0;
  for (const JointLoadSample& j : sim.joint_loads()) {
    if (!j.joint_active || j.t_s <= 1.0 || j.t_s > 2.5 + 1e-9) continue;
    ++samples;
    const double w = alpha * (j.t_s - 1.0);
    // tangential m alpha d, centripetal m w^2 d; the payload's own angular acceleration needs
    // I_p alpha about its CoG, and the force's moment about the interface point (0.3 m inboard
    // of the CoG along x) adds to it
    const Vec3 f_want(-kM * w * w * kD, kM * alpha * kD, 0);
    const Vec3 f_us = kPayloadToUs * j.force_body_n;
    const Vec3 t_cog_want(0, 0, 3.0 * alpha);
    const Vec3 t_want = t_cog_want + Vec3(0.3, 0, 0).cross(f_want);
    worst_f = std::max(worst_f, (f_us - f_want).norm());
    worst_t = std::max(worst_t, (kPayloadToUs * j.torque_interface_body_nm - t_want).norm());
  }
  MESSAGE(samples << " samples; |F - F_analytic| <= " << worst_f << " N (m alpha d = "
                  << kM * alpha * kD << " N), |T - T_analytic| <= " << worst_t << " N m");
  CHECK(samples >= 1499);
  // the composite's RK4 over 1 s steps and the samples' Hermite interpolant of its rate
  CHECK(worst_f < 1e-9 * kM * alpha * kD);
  CHECK(worst_t < 1e-9 * 3.0 * alpha);
}

TEST_CASE("rigid window vs ODE's fixed joint on the single separation: loads and outcome agree") {
  const auto sc = test::load_shipped("single_separation.json");
  SimulationOptions ode;
  ode.ode_windows = true;
  Simulation a(sc), b(sc, ode);
  a.run_to_end();
  b.run_to_end();
  std::map<long, const JointLoadSample*> by_ms;
  for (const JointLoadSample& j : b.joint_loads())
    if (j.joint_active) by_ms[std::lround(j.t_s * 1e3)] = &j;
  int common = 0, rigid = 0;
  double worst_f = 0.0, worst_t = 0.0, max_f = 0.0, max_t = 0.0;
  for (const JointLoadSample& j : a.joint_loads()) {
    if (!j.joint_active) continue;
    ++rigid;
    const auto it = by_ms.find(std::lround(j.t_s * 1e3));
    if (it == by_ms.end()) continue;
    ++common;
    CHECK(std::abs(it->second->t_s - j.t_s) < 1e-9);
    max_f = std::max(max_f, j.force_body_n.norm());
    max_t = std::max(max_t, j.torque_interface_body_nm.norm());
    // ODE's joint settles from its first step (its first sample is 1/20 of the load, then ERP
    // closes the gap within ~0.1 s)
    if (j.t_s < 0.1) continue;
    worst_f = std::max(worst_f, (j.force_body_n - it->second->force_body_n).norm());
    worst_t = std::max(worst_t, (j.torque_interface_body_nm - it->second->torque_interface_body_nm).norm());
  }
  MESSAGE(common << " common samples of " << rigid << "; after 0.1 s rigid vs ODE |dF| <= "
                 << worst_f << " N of " << max_f << " N, |dT| <= " << worst_t << " N m of " << max_t);
  CHECK(rigid == static_cast<int>(by_ms.size()));
  CHECK(common == rigid);
  // ODE's first-order joint against the exact loads (measured 7.3e-5 and 2.5e-4 of their
  // peaks); 1e-3 still catches every term of F_J: the smallest, the tidal one, is ~3 % here
  CHECK(worst_f < 1e-3 * max_f);
  CHECK(worst_t < 1e-3 * max_t);
  // the separation: the velocity and tip-off the springs give (ODE steps the same actuation)
  REQUIRE(a.separations().size() == 1);
  REQUIRE(b.separations().size() == 1);
  const SeparationResult &ra = a.separations()[0], &rb = b.separations()[0];
  MESSAGE("separation velocity " << (ra.rel_vel_eci_mps - rb.rel_vel_eci_mps).norm()
                                 << " m/s apart, tip-off "
                                 << (ra.rate_body_radps - rb.rate_body_radps).norm() * kRadToDeg
                                 << " deg/s; attachment drift " << ra.attachment_drift_m << " vs "
                                 << rb.attachment_drift_m << " m");
  CHECK((ra.rel_vel_eci_mps - rb.rel_vel_eci_mps).norm() < 1e-6 * ra.rel_vel_eci_mps.norm());
  CHECK((ra.rate_body_radps - rb.rate_body_radps).norm() * kRadToDeg < 1e-6);
  CHECK(ra.attachment_drift_m < 1e-12);
}
