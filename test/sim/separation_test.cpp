// Separation: fixed joints, actuators, rails, hand-overs (engine level; DESIGN.md "Separation").

#include <doctest/doctest.h>

#include <cmath>

#include "sim/actuators.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

constexpr double kUsMass = 1000.0;
constexpr double kPlMass = 100.0;

// upper stage (CoG at its origin) and one payload attached at (0, 0, 1) with its CoG 0.5 m
// above the interface: the interface normal passes through both CoGs
std::shared_ptr<Scenario> two_body_scenario(GravityModel model = GravityModel::kNone) {
  auto sc = test::single_body_scenario(test::table4_elements(), model, 20.0);
  sc->sim.output_dt_s = 1.0;
  sc->upper_stage.mass.mass_kg = kUsMass;
  sc->upper_stage.mass.inertia_cog_kgm2 = inertia_from_moi_poi({900, 1000, 1100}, {5, -3, 2});
  PayloadSpec p;
  p.name = "payload";
  p.mass.mass_kg = kPlMass;
  p.mass.cog_body_m = Vec3(0, 0, 0.5);
  p.mass.inertia_cog_kgm2 = inertia_from_moi_poi({10, 12, 8}, {0, 0, 0});
  AttachmentSpec a;
  a.point_us_m = Vec3(0, 0, 1);
  a.normal_us = Vec3::UnitZ();
  p.attachment = a;
  p.separation.t_sep_s = 5.0;
  sc->payloads.push_back(p);
  return sc;
}

ActuatorSpec cosine(double f_max, double k, const Vec3& pos = Vec3(0, 0, 1)) {
  ActuatorSpec a;
  a.model = ActuatorModel::kCosine;
  a.pos_us_m = pos;
  a.direction_us = Vec3::UnitZ();
  a.f_max_n = f_max;
  a.k_npm = k;
  a.release_mass_kg = kPlMass;
  a.t_impulse_s = 0.5 * kPi * std::sqrt(kPlMass / k);
  return a;
}

ActuatorSpec stroke(double f_k, double k, double l_f) {
  ActuatorSpec a;
  a.model = ActuatorModel::kStroke;
  a.pos_us_m = Vec3(0, 0, 1);
  a.direction_us = Vec3::UnitZ();
  a.f_k_n = f_k;
  a.k_npm = k;
  a.stroke_m = l_f;
  return a;
}

constexpr double kMuRed = kUsMass * kPlMass / (kUsMass + kPlMass);

Vec3 rel_velocity(const Simulation& s) {
  return s.body_state_eci(1).vel_eci_mps - s.body_state_eci(0).vel_eci_mps;
}

}  // namespace

TEST_CASE("cosine spring: relative velocity = impulse / mu_red, momentum conserved") {
  auto sc = two_body_scenario();
  const ActuatorSpec a = cosine(800.0, 2.0e4);
  sc->payloads[0].separation.actuators = {a};
  Simulation sim(sc);
  sim.advance_to(4.0);
  const Momentum m0 = sim.total_momentum();
  const Vec3 v_us0 = sim.body_state_eci(0).vel_eci_mps, v_pl0 = sim.body_state_eci(1).vel_eci_mps;
  sim.run_to_end();
  REQUIRE(sim.separations().size() == 1);
  CHECK(sim.payload_phase(1) == PayloadPhase::kFree);
  CHECK(!sim.body_in_ode(0));
  const double expected = cosine_total_impulse_ns(a) / kMuRed;
  const double measured = rel_velocity(sim).norm();
  MESSAGE("cosine: dv_rel " << measured << " m/s, impulse/mu_red " << expected
                            << ", relative error " << std::abs(measured - expected) / expected);
  CHECK(std::abs(measured - expected) / expected < 1e-3);
  const Vec3 dv_us = sim.body_state_eci(0).vel_eci_mps - v_us0;
  const Vec3 dv_pl = sim.body_state_eci(1).vel_eci_mps - v_pl0;
  const double scale = kUsMass * dv_us.norm() + kPlMass * dv_pl.norm();
  const Momentum m1 = sim.total_momentum();
  MESSAGE("linear momentum change / scale " << (m1.linear_kgmps - m0.linear_kgmps).norm() / scale
                                            << "; m1 dv1 + m2 dv2 = "
                                            << (kUsMass * dv_us + kPlMass * dv_pl).norm());
  CHECK((m1.linear_kgmps - m0.linear_kgmps).norm() < 1e-9 * scale);
  CHECK((kUsMass * dv_us + kPlMass * dv_pl).norm() < 1e-9 * scale);
  // along the normal, no tip-off (the line of action passes through both CoGs)
  const SeparationResult& r = sim.separations()[0];
  CHECK(r.rel_vel_attachment_mps.z() == doctest::Approx(expected).epsilon(1e-3));
  CHECK(r.rate_body_radps.norm() < 1e-9);
  CHECK(r.t_release_s == 5.0);
  // free one step after the impulse ends (the last half kick of the leapfrog)
  CHECK(r.t_free_s == doctest::Approx(5.0 + a.t_impulse_s + sc->sim.step.separation_dt_s).epsilon(1e-12));
}

TEST_CASE("stroke spring: relative velocity = sqrt(2E / mu_red)") {
  auto sc = two_body_scenario();
  const ActuatorSpec a = stroke(500.0, 4000.0, 0.05);
  sc->payloads[0].separation.actuators = {a};
  Simulation sim(sc);
  sim.run_to_end();
  REQUIRE(sim.separations().size() == 1);
  const double expected = std::sqrt(2.0 * stroke_energy_j(a) / kMuRed);
  const double measured = rel_velocity(sim).norm();
  MESSAGE("stroke: dv_rel " << measured << " m/s, sqrt(2E/mu_red) " << expected
                            << ", relative error " << std::abs(measured - expected) / expected);
  CHECK(std::abs(measured - expected) / expected < 5e-3);
}

TEST_CASE("actuator offset from the CoG: tip-off = angular impulse / inertia") {
  auto sc = two_body_scenario();
  const double d = 0.2;  // lateral offset along x
  const ActuatorSpec a = cosine(30.0, 2.0e4, Vec3(d, 0, 1));
  sc->payloads[0].separation.actuators = {a};
  Simulation sim(sc);
  sim.run_to_end();
  REQUIRE(sim.separations().size() == 1);
  // torque about the payload CoG: r x F with r = (d, 0, -0.5), F = (0, 0, F): -d F about y
  const double expected = cosine_total_impulse_ns(a) * d / 12.0;
  const Vec3 w = sim.separations()[0].rate_body_radps;
  MESSAGE("tip-off " << w.transpose() << " rad/s, expected " << -expected << " about y");
  CHECK(w.y() == doctest::Approx(-expected).epsilon(0.01));
  CHECK(std::abs(w.x()) < 1e-3 * expected);
}

TEST_CASE("four symmetric actuators: no tip-off, same dv as one of four times the force") {
  auto one = two_body_scenario();
  one->payloads[0].separation.actuators = {cosine(1200.0, 2.0e4)};
  auto four = two_body_scenario();
  for (const Vec3& p : {Vec3(0.3, 0, 1), Vec3(-0.3, 0, 1), Vec3(0, 0.3, 1), Vec3(0, -0.3, 1)})
    four->payloads[0].separation.actuators.push_back(cosine(300.0, 2.0e4, p));
  Simulation s1(one), s4(four);
  s1.run_to_end();
  s4.run_to_end();
  const Vec3 w = s4.separations()[0].rate_body_radps;
  MESSAGE("four actuators: tip-off " << w.norm() << " rad/s; dv " << rel_velocity(s4).norm()
                                     << " vs " << rel_velocity(s1).norm());
  CHECK(w.norm() < 1e-9);
  CHECK(rel_velocity(s4).norm() == doctest::Approx(rel_velocity(s1).norm()).epsilon(1e-9));
}

TEST_CASE("rail: exit time and velocity of the 1-D spring solution; motion only along the rail") {
  auto sc = two_body_scenario();
  PayloadSpec& p = sc->payloads[0];
  p.mass.mass_kg = 4.0;  // a 3U CubeSat
  p.mass.cog_body_m = Vec3(0, 0, 0.17);
  p.mass.inertia_cog_kgm2 = inertia_from_moi_poi({0.04, 0.04, 0.008}, {0, 0, 0});
  p.rail = RailSpec{Vec3::UnitZ(), 0.34};
  const ActuatorSpec a = stroke(40.0, 100.0, 0.1);
  p.separation.actuators = {a};
  Simulation sim(sc);
  sim.advance_to(5.0);
  const double mu = kUsMass * 4.0 / (kUsMass + 4.0);
  const double w = std::sqrt(a.k_npm / mu);
  // x(t) = F_k/k (1 - cos wt) until x = L_f, then constant velocity
  const double t_lf = std::acos(1.0 - a.stroke_m * a.k_npm / a.f_k_n) / w;
  const double v_f = std::sqrt(2.0 * stroke_energy_j(a) / mu);
  const double t_exit = t_lf + (0.34 - a.stroke_m) / v_f;
  double worst_lateral = 0.0;
  const Vec3 attach = Vec3(0, 0, 1);
  while (sim.payload_phase(1) != PayloadPhase::kFree && sim.time_s() < 10.0) {
    sim.step();
    const Vec3 base = sim.body_point_eci(0, attach);
    const Vec3 tip = sim.body_point_eci(1, Vec3::Zero());
    const Vec3 axis = sim.body_state_eci(0).quat_body_to_eci * Vec3::UnitZ();
    const Vec3 d = tip - base;
    if (sim.payload_phase(1) == PayloadPhase::kReleased)
      worst_lateral = std::max(worst_lateral, (d - d.dot(axis) * axis).norm());
  }
  REQUIRE(sim.separations().size() == 1);
  const double t_exit_sim = sim.separations()[0].t_rail_exit_s - 5.0;
  const double v_sim = rel_velocity(sim).norm();
  MESSAGE("rail exit after " << t_exit_sim << " s (analytic " << t_exit << "), velocity " << v_sim
                             << " m/s (analytic " << v_f << "), lateral deviation "
                             << worst_lateral << " m");
  CHECK(t_exit_sim == doctest::Approx(t_exit).epsilon(5e-3));
  CHECK(v_sim == doctest::Approx(v_f).epsilon(5e-3));
  CHECK(worst_lateral < 1e-6);
  bool saw_rail_exit = false;
  for (const Event& e : sim.events()) saw_rail_exit |= e.kind == EventKind::kRailExit;
  CHECK(saw_rail_exit);
}

TEST_CASE("rail on a spinning upper stage, tilted: the CubeSat moves only along the rail") {
  auto sc = two_body_scenario(GravityModel::kJ3);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  PayloadSpec& p = sc->payloads[0];
  p.mass.mass_kg = 4.0;
  p.mass.cog_body_m = Vec3(0.01, -0.02, 0.17);
  p.mass.inertia_cog_kgm2 = inertia_from_moi_poi({0.04, 0.042, 0.008}, {0.001, 0, 0});
  const Vec3 axis = Vec3(1, 0.3, 0.5).normalized();
  p.attachment->point_us_m = Vec3(0.8, 0.2, 0.5);
  p.attachment->normal_us = axis;
  p.attachment->quat_payload_to_us = Quat::FromTwoVectors(Vec3::UnitZ(), axis);
  p.rail = RailSpec{axis, 0.34};
  ActuatorSpec a = stroke(40.0, 100.0, 0.1);
  a.pos_us_m = p.attachment->point_us_m;
  a.direction_us = axis;
  p.separation.actuators = {a};
  Simulation sim(sc);
  double worst_lateral = 0.0, travel = 0.0;
  while (sim.payload_phase(1) != PayloadPhase::kFree && sim.time_s() < 10.0) {
    sim.step();
    if (sim.payload_phase(1) != PayloadPhase::kReleased) continue;
    const Vec3 d = sim.body_point_eci(1, Vec3::Zero()) - sim.body_point_eci(0, p.attachment->point_us_m);
    const Vec3 ax = sim.body_state_eci(0).quat_body_to_eci * axis;
    travel = std::max(travel, d.dot(ax));
    worst_lateral = std::max(worst_lateral, (d - d.dot(ax) * ax).norm());
  }
  MESSAGE("spinning, tilted rail: lateral deviation " << worst_lateral << " m over " << travel
                                                      << " m of travel");
  CHECK(travel > 0.3);
  CHECK(worst_lateral < 1e-6);
}

TEST_CASE("spinning upper stage: payload stays on its attachment; joint loads then zero") {
  auto sc = two_body_scenario(GravityModel::kJ3);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->payloads[0].attachment->point_us_m = Vec3(0.4, -0.2, 1.0);
  sc->payloads[0].separation.actuators = {cosine(800.0, 2.0e4, Vec3(0.4, -0.2, 1.0))};
  Simulation sim(sc);
  double worst = 0.0;
  const AttachmentSpec& a = *sc->payloads[0].attachment;
  while (sim.time_s() < 5.0) {
    sim.step();
    if (!sim.body_attached(1)) break;
    const Vec3 d = sim.body_point_eci(1, a.interface_payload_m) - sim.body_point_eci(0, a.point_us_m);
    worst = std::max(worst, d.norm());
  }
  MESSAGE("largest distance between interface and attachment point while attached " << worst
                                                                                   << " m");
  CHECK(worst < 1e-6);
  sim.run_to_end();
  bool loaded_before = false, zero_after = true;
  int n_before = 0, n_after = 0;
  for (const JointLoadSample& s : sim.joint_loads()) {
    if (s.joint_active) {
      ++n_before;
      loaded_before |= s.force_body_n.norm() > 1e-3;
    } else {
      ++n_after;
      zero_after &= s.force_body_n == Vec3::Zero() && s.torque_interface_body_nm == Vec3::Zero();
    }
  }
  CHECK(n_before > 100);
  CHECK(n_after > 10);
  CHECK(loaded_before);
  CHECK(zero_after);
}

TEST_CASE("hand-overs conserve momentum (1e-12); the whole separation conserves it (1e-9)") {
  auto sc = two_body_scenario();
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->upper_stage.mass.cog_body_m = Vec3(0.02, 0.01, -0.3);
  sc->payloads[0].attachment->point_us_m = Vec3(0.3, 0.1, 1.0);
  sc->payloads[0].separation.actuators = {cosine(800.0, 2.0e4, Vec3(0.3, 0.1, 1.0))};
  Simulation sim(sc);
  // the payload rides in the composite through its (rigid) window and enters ODE at its release
  const double t_release = 5.0 + sc->payloads[0].separation.t_act_s;
  sim.advance_to(t_release - 0.5);
  auto rel_change = [](const Momentum& a, const Momentum& b) {
    return std::pair((a.linear_kgmps - b.linear_kgmps).norm(),
                     (a.angular_kgm2ps - b.angular_kgm2ps).norm() / a.angular_kgm2ps.norm());
  };
  // composite -> released: the step that ends on the release
  Momentum m0 = sim.total_momentum();
  sim.advance_to(t_release);
  CHECK(sim.body_in_ode(1));
  Momentum m1 = sim.total_momentum();
  auto [dl1, da1] = rel_change(m0, m1);
  // released ... free: the whole separation through ODE
  while (sim.payload_phase(1) != PayloadPhase::kFree) sim.step();
  Momentum m2 = sim.total_momentum();
  const double scale = kPlMass * rel_velocity(sim).norm();
  auto [dl2, da2] = rel_change(m1, m2);
  // jointed/released -> free: the step in which the payload leaves ODE is a plain hand-over
  MESSAGE("composite->released: |dp| " << dl1 << " kg m/s, dL/L " << da1
                                      << "; through the separation: |dp|/scale " << dl2 / scale
                                      << ", dL/L " << da2);
  CHECK(dl1 < 1e-12 * scale);
  CHECK(da1 < 1e-12);
  CHECK(dl2 < 1e-9 * scale);
  CHECK(da2 < 1e-9);
}

TEST_CASE("simultaneous and sequential separations from one upper stage") {
  auto sc = two_body_scenario();
  sc->sim.t_end_s = 30.0;
  PayloadSpec base = sc->payloads[0];
  base.separation.actuators = {cosine(400.0, 2.0e4)};
  sc->payloads.clear();
  const Vec3 points[3] = {Vec3(1, 0, 0), Vec3(-0.5, 0.866, 0), Vec3(-0.5, -0.866, 0)};
  for (int i = 0; i < 3; ++i) {
    PayloadSpec p = base;
    p.name = "lat_" + std::to_string(i);
    p.attachment->point_us_m = points[i];
    p.attachment->normal_us = points[i];
    p.separation.t_sep_s = 10.0;  // simultaneous
    p.separation.actuators[0].pos_us_m = points[i];
    p.separation.actuators[0].direction_us = points[i];
    sc->payloads.push_back(p);
  }
  for (int i = 0; i < 2; ++i) {
    PayloadSpec p = base;
    p.name = "seq_" + std::to_string(i);
    p.attachment->point_us_m = Vec3(0.3 * i, 0, 1);
    p.separation.actuators[0].pos_us_m = Vec3(0.3 * i, 0, 1);
    p.separation.t_sep_s = 15.0 + 5.0 * i;  // sequential
    sc->payloads.push_back(p);
  }
  Simulation sim(sc);
  sim.run_to_end();
  REQUIRE(sim.separations().size() == 5);
  for (const SeparationResult& r : sim.separations()) {
    const PayloadSpec& p = sc->payloads[r.body - 1];
    CHECK(r.t_release_s == p.separation.t_sep_s);
    CHECK(r.rel_vel_eci_mps.norm() > 0.1);
  }
  // the three simultaneous lateral payloads leave symmetrically: the stage keeps no net dv
  // from them beyond the sequential ones' (each lateral dv has the same magnitude)
  const double v0 = sim.separations()[0].rel_vel_attachment_mps.z();
  for (int i = 1; i < 3; ++i)
    CHECK(sim.separations()[i].rel_vel_attachment_mps.z() == doctest::Approx(v0).epsilon(1e-3));
  CHECK(!sim.body_in_ode(0));
}

TEST_CASE("jointed on a spinning stage: rigid relative velocity, whatever the stops") {
  // regression: a sliver of an ODE step before a stop once let the joint's error correction
  // inject 0.5 m/s of relative velocity; advance_to lands on arbitrary times (since 0.3.0 it
  // takes no sliver: a time inside an ODE step is interpolated within the run's own step, so
  // the last time stays clear of the release at 5 s, which the step across it would reach)
  auto sc = two_body_scenario(GravityModel::kJ3);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->payloads[0].attachment->point_us_m = Vec3(0.4, -0.2, 1.0);
  Simulation sim(sc);
  double worst = 0.0;
  for (double t : {4.1, 4.3333333, 4.5, 4.77777, 4.9984}) {
    sim.advance_to(t);
    REQUIRE(sim.payload_phase(1) == PayloadPhase::kJointed);
    const BodyStateEci us = sim.body_state_eci(0), pl = sim.body_state_eci(1);
    const Vec3 w = us.quat_body_to_eci * us.rate_body_radps;
    const Vec3 rigid = w.cross(pl.pos_eci_m - us.pos_eci_m);
    worst = std::max(worst, (pl.vel_eci_mps - us.vel_eci_mps - rigid).norm());
  }
  MESSAGE("largest non-rigid relative velocity on the joint " << worst << " m/s");
  CHECK(worst < 1e-4);
}
