#include "sim/simulation.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/frames.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

using namespace mast;
using mast::test::single_body_scenario;
using mast::test::table4_elements;

namespace {

PayloadSpec free_payload(const std::string& name, const Vec3& pos_lvlh, const Vec3& vel_lvlh) {
  PayloadSpec p;
  p.name = name;
  p.mass.mass_kg = 20.0;
  p.mass.inertia_cog_kgm2 = Mat3(Vec3(1.0, 1.2, 0.8).asDiagonal());
  FreeInitialSpec f;
  f.pos_lvlh_m = pos_lvlh;
  f.vel_lvlh_mps = vel_lvlh;
  p.free_initial = f;
  return p;
}

PayloadSpec attached_payload(const std::string& name, const Vec3& point_us, double t_sep) {
  PayloadSpec p;
  p.name = name;
  p.mass.mass_kg = 80.0;
  p.mass.cog_body_m = Vec3(0.05, -0.02, 0.4);
  p.mass.inertia_cog_kgm2 = inertia_from_moi_poi({6, 7, 5}, {0.2, -0.1, 0.05});
  AttachmentSpec a;
  a.point_us_m = point_us;
  a.normal_us = point_us.normalized();
  a.quat_payload_to_us = Quat(Eigen::AngleAxisd(0.4, Vec3(0.3, 1, 0).normalized()));
  p.attachment = a;
  p.separation.t_sep_s = t_sep;
  return p;
}

}  // namespace

TEST_CASE("relative motion: +1 m/s along-track vs two independent Kepler solutions") {
  auto sc = single_body_scenario(table4_elements(), GravityModel::kPointMass, 6000.0);
  sc->payloads.push_back(free_payload("chaser", Vec3::Zero(), Vec3(1.0, 0.0, 0.0)));
  Simulation sim(sc);
  const BodyStateEci us0 = sim.body_state_eci(0), p0 = sim.body_state_eci(1);
  sim.run_to_end();
  const double mu = sc->sim.gravity.earth.mu_m3ps2;
  const CartesianState us1 = kepler_propagate({us0.pos_eci_m, us0.vel_eci_mps}, 6000.0, mu);
  const CartesianState p1 = kepler_propagate({p0.pos_eci_m, p0.vel_eci_mps}, 6000.0, mu);
  const Vec3 sep_kepler = p1.pos_m - us1.pos_m;
  const Vec3 sep_sim = sim.body_state_eci(1).pos_eci_m - sim.body_state_eci(0).pos_eci_m;
  const double err = (sep_sim - sep_kepler).norm();
  MESSAGE("separation after 6000 s: " << sep_sim.norm() << " m; error vs Kepler " << err * 1e3
                                      << " mm; " << sim.rectifications() << " rectifications");
  CHECK(sep_kepler.norm() > 15e3);  // about 17 km (CW: 6 pi / n per orbit for 1 m/s)
  CHECK(err < 1e-3 + 1e-6 * sep_kepler.norm());
  // the absolute states, too
  CHECK((sim.body_state_eci(0).pos_eci_m - us1.pos_m).norm() < 1e-3);
  CHECK((sim.body_state_eci(1).pos_eci_m - p1.pos_m).norm() < 1e-3 + 1e-6 * sep_kepler.norm());
}

TEST_CASE("frame rectification leaves absolute states unchanged") {
  // after a separation the upper stage leaves the reference point; one run re-centres the
  // frame whenever it is 1 mm off, the other never
  auto sc = single_body_scenario(table4_elements(), GravityModel::kJ3, 3000.0);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->payloads.push_back(attached_payload("p", Vec3(0.3, 0.0, 1.8), 10.0));
  sc->payloads.push_back(free_payload("chaser", Vec3(5, 0, 0), Vec3(1.0, 0.2, -0.1)));
  auto sc_rect = std::make_shared<Scenario>(*sc);
  sc_rect->sim.step.rectify_distance_m = 1e-3;
  sc->sim.step.rectify_distance_m = 1e9;
  Simulation a(sc), b(sc_rect);
  a.run_to_end();
  b.run_to_end();
  CHECK(a.rectifications() == 0);
  // once re-centred, the free upper stage falls with the new reference point: one is enough
  CHECK(b.rectifications() == 1);
  double worst = 0.0;
  for (int i = 0; i < a.body_count(); ++i)
    worst = std::max(worst, (a.body_state_eci(i).pos_eci_m - b.body_state_eci(i).pos_eci_m).norm());
  MESSAGE(b.rectifications() << " rectifications; largest difference of ECI positions " << worst
                             << " m");
  CHECK(worst < 1e-6);
}

TEST_CASE("J2: mean RAAN drift over one day matches -1.5 n J2 (R/p)^2 cos i") {
  const OrbitalElements el = table4_elements();
  auto sc = single_body_scenario(el, GravityModel::kJ2, 86400.0);
  sc->sim.output_dt_s = 60.0;
  sc->sim.step.coast_dt_s = 10.0;
  std::vector<double> t, raan;
  Simulation sim(sc);
  const double mu = sc->sim.gravity.earth.mu_m3ps2;
  sim.set_sampler([&](const Simulation& s) {
    const BodyStateEci b = s.body_state_eci(0);
    double r = state_to_elements({b.pos_eci_m, b.vel_eci_mps}, mu).raan_rad;
    if (!raan.empty()) {
      while (r - raan.back() > kPi) r -= 2 * kPi;
      while (r - raan.back() < -kPi) r += 2 * kPi;
    }
    t.push_back(s.time_s());
    raan.push_back(r);
  });
  sim.run_to_end();
  // least-squares slope averages the short-period terms out
  const double n_pts = static_cast<double>(t.size());
  double st = 0, sr = 0, stt = 0, str = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sr += raan[i];
    stt += t[i] * t[i];
    str += t[i] * raan[i];
  }
  const double slope = (n_pts * str - st * sr) / (n_pts * stt - st * st);
  const EarthConstants& c = sc->sim.gravity.earth;
  const double a = el.semi_major_axis_m;
  const double n = std::sqrt(mu / (a * a * a));
  const double analytic = -1.5 * n * c.j2 * std::pow(c.radius_m / a, 2) * std::cos(el.inclination_rad);
  const double rel = std::abs(slope - analytic) / std::abs(analytic);
  MESSAGE("RAAN drift " << slope * kRadToDeg * 86400 << " deg/day, analytic "
                        << analytic * kRadToDeg * 86400 << " deg/day, relative error " << rel);
  CHECK(rel < 0.01);
  CHECK(slope > 0);  // sun-synchronous: eastward
}

TEST_CASE("separation hand-over conserves linear and angular momentum (1e-12)") {
  auto sc = single_body_scenario(table4_elements(), GravityModel::kJ3, 200.0);
  sc->upper_stage.mass.mass_kg = 1200;
  sc->upper_stage.mass.cog_body_m = Vec3(0.02, -0.01, 0.8);
  sc->upper_stage.mass.inertia_cog_kgm2 = inertia_from_moi_poi({1500, 1550, 1200}, {12, -8, 5});
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->payloads.push_back(attached_payload("a", Vec3(0.0, 0.0, 2.0), 150.0));
  sc->payloads.push_back(attached_payload("b", Vec3(1.0, 0.5, 1.0), 150.0));
  Simulation sim(sc);
  sim.advance_to(37.5);
  CHECK(sim.time_s() == 37.5);
  const Momentum m0 = sim.total_momentum();
  REQUIRE(sim.command_separation(2));
  const Momentum m1 = sim.total_momentum();
  // the relative frame rides on the composite, so its momentum is ~0: scale the linear
  // momentum by the sum of the bodies' momentum magnitudes after the split
  double scale = 0.0;
  for (int i = 0; i < sim.body_count(); ++i)
    scale += (i == 0 ? sc->upper_stage.mass.mass_kg : sc->payloads[i - 1].mass.mass_kg) *
             sim.body_state_relative(i).vel_mps.norm();
  REQUIRE(scale > 1.0);
  const double dl = (m1.linear_kgmps - m0.linear_kgmps).norm() / scale;
  const double da = (m1.angular_kgm2ps - m0.angular_kgm2ps).norm() / m0.angular_kgm2ps.norm();
  MESSAGE("hand-over: relative change of linear momentum " << dl << ", angular " << da);
  CHECK(dl < 1e-12);
  CHECK(da < 1e-12);
  CHECK(!sim.body_attached(2));
  CHECK(sim.body_attached(1));
  CHECK(!sim.command_separation(2));  // already free
  // the scheduled separation of "b" no longer happens; "a" separates at 150 s
  sim.run_to_end();
  REQUIRE(sim.separations().size() == 2);
  CHECK(sim.body_name(sim.separations()[0].body) == "b");
  CHECK(sim.separations()[0].t_release_s == 37.5);
  CHECK(sim.body_name(sim.separations()[1].body) == "a");
  CHECK(sim.separations()[1].t_release_s == 150.0);
  int commands = 0;
  for (const Event& e : sim.events()) commands += e.kind == EventKind::kSeparationCommand;
  CHECK(commands == 2);
}

TEST_CASE("an attached payload rides rigidly with the upper stage until its separation") {
  auto sc = single_body_scenario(table4_elements(), GravityModel::kJ3, 400.0);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->payloads.push_back(attached_payload("p", Vec3(0.3, 0.0, 1.8), 123.4));
  Simulation sim(sc);
  const PayloadSpec& p = sc->payloads[0];
  double worst = 0.0;
  std::set<double> sample_times;
  sim.set_sampler([&](const Simulation& s) {
    sample_times.insert(s.time_s());
    if (!s.body_attached(1)) return;
    // the payload's interface point coincides with the attachment point on the upper stage
    const BodyStateEci us = s.body_state_eci(0), pl = s.body_state_eci(1);
    const Vec3 us_origin = us.pos_eci_m - us.quat_body_to_eci * sc->upper_stage.mass.cog_body_m;
    const Vec3 pl_origin = pl.pos_eci_m - pl.quat_body_to_eci * p.mass.cog_body_m;
    const Vec3 point_us = us_origin + us.quat_body_to_eci * p.attachment->point_us_m;
    const Vec3 point_pl = pl_origin + pl.quat_body_to_eci * p.attachment->interface_payload_m;
    worst = std::max(worst, (point_us - point_pl).norm());
  });
  sim.run_to_end();
  // exactly rigid in the composite; on its ODE fixed joint in the pre-separation window
  CHECK(worst < 1e-6);
  // separation lands exactly on its time, and outputs on multiples of output_dt_s
  REQUIRE(sim.separations().size() == 1);
  CHECK(sim.separations()[0].t_release_s == 123.4);
  CHECK(sim.events()[0].kind == EventKind::kSeparationCommand);
  CHECK(sim.events()[0].t_s == 123.4);
  CHECK(sample_times.count(0.0) == 1);
  CHECK(sample_times.count(400.0) == 1);
  // after separation the payload has the composite's rigid velocity: omega x r, ~0.15 m/s
  const BodyStateEci us = sim.body_state_eci(0), pl = sim.body_state_eci(1);
  CHECK((pl.vel_eci_mps - us.vel_eci_mps).norm() > 0.05);
}

TEST_CASE("steps land exactly on event and output times; advance_to lands on any time") {
  auto sc = single_body_scenario(table4_elements(), GravityModel::kJ3, 100.0);
  sc->sim.output_dt_s = 2.5;
  sc->sim.step.coast_dt_s = 1.0;
  sc->payloads.push_back(attached_payload("p", Vec3(0, 0, 2), 33.3333));
  sc->sim.step.pre_separation_window_s = 0.0;  // no ODE window: coast steps only
  Simulation sim(sc);
  std::vector<double> samples;
  sim.set_sampler([&](const Simulation& s) { samples.push_back(s.time_s()); });
  sim.advance_to(17.123);
  CHECK(sim.time_s() == 17.123);
  sim.run_to_end();
  CHECK(sim.time_s() == 100.0);
  REQUIRE(samples.size() == 41);
  for (size_t i = 0; i < samples.size(); ++i)
    CHECK(samples[i] == doctest::Approx(2.5 * static_cast<double>(i)).epsilon(1e-15));
  CHECK(sim.events()[0].t_s == 33.3333);
  // 100 coast steps + 20 outputs off the 1 s grid (2.5, 7.5, ...) + the separation (the
  // advance_to(17.123) is looked ahead to: no step of the run ends there)
  CHECK(sim.steps_taken() == 121);
}

TEST_CASE("a run depends only on its scenario: reset reproduces it bit for bit") {
  auto sc = single_body_scenario(table4_elements(), GravityModel::kJ3, 500.0);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->payloads.push_back(attached_payload("p", Vec3(0.3, 0.0, 1.8), 100.0));
  sc->payloads.push_back(free_payload("f", Vec3(1, 2, 3), Vec3(0.1, 0, 0)));
  Simulation a(sc);
  a.run_to_end();
  std::vector<BodyStateEci> first;
  for (int i = 0; i < a.body_count(); ++i) first.push_back(a.body_state_eci(i));
  a.reset();
  CHECK(a.time_s() == 0.0);
  a.run_to_end();
  Simulation b(sc);
  b.run_to_end();
  for (int i = 0; i < a.body_count(); ++i) {
    CHECK(a.body_state_eci(i).pos_eci_m == first[i].pos_eci_m);
    CHECK(b.body_state_eci(i).pos_eci_m == first[i].pos_eci_m);
    CHECK(b.body_state_eci(i).quat_body_to_eci.coeffs() == first[i].quat_body_to_eci.coeffs());
  }
}

TEST_CASE("saving a run's state is a copy of its data: a restored run continues bit for bit") {
  auto sc = single_body_scenario(table4_elements(), GravityModel::kJ3, 500.0);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->payloads.push_back(attached_payload("p", Vec3(0.3, 0.0, 1.8), 100.0));
  sc->payloads.push_back(free_payload("f", Vec3(1, 2, 3), Vec3(0.1, 0, 0)));
  SimulationOptions o;
  o.ode_windows = true;
  Simulation sim(sc, o);
  const SimData at_start = sim.data();
  sim.advance_to(99.5);
  // the payload is in its window on ODE's fixed joint: the world is not part of the data
  REQUIRE(sim.body_in_ode(1));
  CHECK_THROWS_AS(sim.restore(at_start), std::logic_error);
  sim.advance_to(300.0);
  REQUIRE(sim.payload_phase(1) == PayloadPhase::kFree);
  REQUIRE(!sim.body_in_ode(0));
  const SimData saved = sim.data();
  sim.run_to_end();
  std::vector<BodyStateEci> first;
  for (int i = 0; i < sim.body_count(); ++i) first.push_back(sim.body_state_eci(i));
  const std::int64_t steps = sim.steps_taken();
  const size_t events = sim.events().size();
  sim.restore(saved);
  // (the run's own time: advance_to looks ahead from the step before a target between steps)
  CHECK(sim.time_s() == saved.t_s);
  CHECK(saved.t_s <= 300.0);
  CHECK(saved.t_s > 200.0);
  CHECK(sim.steps_taken() < steps);
  sim.run_to_end();
  CHECK(sim.steps_taken() == steps);
  CHECK(sim.events().size() == events);
  for (int i = 0; i < sim.body_count(); ++i) {
    CHECK(sim.body_state_eci(i).pos_eci_m == first[i].pos_eci_m);
    CHECK(sim.body_state_eci(i).vel_eci_mps == first[i].vel_eci_mps);
    CHECK(sim.body_state_eci(i).quat_body_to_eci.coeffs() == first[i].quat_body_to_eci.coeffs());
    CHECK(sim.body_state_eci(i).rate_body_radps == first[i].rate_body_radps);
  }
}

TEST_CASE("numerical failure: a runaway state stops the run naming body and time") {
  auto sc = single_body_scenario(table4_elements(), GravityModel::kJ3, 100.0);
  sc->payloads.push_back(free_payload("runaway", Vec3::Zero(), Vec3(2e5, 0, 0)));
  try {
    Simulation sim(sc);
    FAIL("no failure raised");
  } catch (const NumericalFailure& e) {
    CHECK(e.body() == "runaway");
    CHECK(e.t_s() == 0.0);
    CHECK(std::string(e.what()).find("velocity") != std::string::npos);
  }
}

TEST_CASE("initial attitude wrt LVLH: identity aligns the body with LVLH") {
  auto sc = single_body_scenario(table4_elements(), GravityModel::kJ3, 10.0);
  sc->upper_stage.initial_attitude_frame = AttitudeFrame::kLvlh;
  Simulation sim(sc);
  const BodyStateEci s = sim.body_state_eci(0);
  const Mat3 lvlh = dcm_lvlh_to_eci(s.pos_eci_m, s.vel_eci_mps);
  CHECK((s.quat_body_to_eci.toRotationMatrix() - lvlh).norm() < 1e-14);
}

TEST_CASE("steps longer than the coast step only while no body is kicked and no host load waits") {
  // single_separation: once the payload is free and far, every body is moved by gravity alone
  // and the run steps from one due check to the next (several coast steps). A host's load is
  // held over one step of the run (mast.h): a pending one keeps that step to the coast grid.
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/single_separation.json");
  REQUIRE(r.ok());
  const double coast = r.scenario->sim.step.coast_dt_s;
  Simulation free_run(r.scenario);
  free_run.advance_to(5.0);
  REQUIRE(free_run.payload_phase(1) == PayloadPhase::kFree);
  // the first step longer than the coast step, and where it starts
  double t_long = -1.0, longest = 0.0;
  while (!free_run.finished()) {
    const double t0 = free_run.time_s();
    free_run.step();
    const double h = free_run.time_s() - t0;
    if (h > coast * (1.0 + 1e-9) && t_long < 0.0) t_long = t0;
    longest = std::max(longest, h);
  }
  MESSAGE("longest step without host loads: " << longest << " s, the first from " << t_long
                                                << " s");
  REQUIRE(t_long > 0.0);
  CHECK(longest > 3.0 * coast);
  // the same run, a host's load on the payload just before that step: the step is one coast
  // step, and the load acts over it alone
  Simulation pushed(r.scenario);
  pushed.advance_to(t_long);
  REQUIRE(pushed.time_s() == t_long);
  pushed.add_host_load(1, Vec3(1e-3, 0.0, 0.0), Vec3::Zero());
  pushed.step();
  MESSAGE("the step with the host's load: " << pushed.time_s() - t_long << " s");
  CHECK(pushed.time_s() - t_long <= coast * (1.0 + 1e-9));
}

TEST_CASE("a body falling to the ground is found within a coast step when the steps are long") {
  // two payloads on a suborbital path, 3 km apart and at rest relative to each other, the upper
  // stage alone on its orbit without an AOCS: every body is moved by gravity alone and the run
  // steps from one due check to the next, but never farther than a body could fall to the
  // ground (its height, its inward speed, the gravity at the surface), so the impact is found
  // at the same time as with every coast grid time (the all-pairs run, which takes them all)
  std::string payloads;
  for (int i = 0; i < 2; ++i)
    payloads += std::string(i ? "," : "") + R"({"name": "faller_)" + std::to_string(i) +
                R"(", "mass_kg": 12, "moi_kgm2": [0.3, 0.35, 0.25],
        "shapes": [{"type": "box", "size_m": [0.4, 0.4, 0.5]}],
        "initial_lvlh": {"pos_m": [0, )" + std::to_string(3000 * i) +
                R"(, 2000], "vel_mps": [-150, 0, 120], "rate_body_dps": [0, 0, 0]}})";
  const std::string text =
      test::coast_scenario_text("falling", 3000, 600, "j2", 300000, 0, 51.6, 0, payloads);
  const LoadResult r = load_scenario_text(text);
  for (const Diagnostic& e : r.errors) MESSAGE(e.path << ": " << e.message);
  REQUIRE(r.ok());
  const auto impact = [&](const SimulationOptions& o, std::int64_t& steps) {
    Simulation sim(r.scenario, o);
    double t = -1.0;
    try {
      sim.run_to_end();
    } catch (const NumericalFailure& e) {
      t = e.t_s();
    }
    steps = sim.steps_taken();
    return t;
  };
  SimulationOptions every;
  every.all_pairs_every_update = true;
  std::int64_t steps_cal = 0, steps_all = 0;
  const double t_cal = impact(SimulationOptions{}, steps_cal);
  const double t_all = impact(every, steps_all);
  MESSAGE("impact at " << t_cal << " s in " << steps_cal << " steps; every grid time: " << t_all
                       << " s in " << steps_all << " steps");
  REQUIRE(t_all > 0.0);
  CHECK(t_cal == t_all);
  // (the case is not vacuous: the calendar's run took longer steps)
  CHECK(steps_cal < steps_all);
}
