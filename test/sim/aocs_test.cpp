// The upper stage's AOCS: detumbling, attitude holds, slews, burns (paper §3.5, Table 2).

#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/frames.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

std::shared_ptr<Scenario> stage(GravityModel g, double t_end) {
  auto sc = test::single_body_scenario(test::table4_elements(), g, t_end);
  sc->sim.output_dt_s = 1.0;
  sc->upper_stage.mass.mass_kg = 1700.0;
  sc->upper_stage.mass.inertia_cog_kgm2 = inertia_from_moi_poi({4800, 4850, 900}, {10, -20, 5});
  sc->aocs.enabled = true;
  sc->aocs.torque_limit_nm = Vec3(200, 200, 200);
  return sc;
}

AttitudeCommand cmd(double t, AttitudeMode m, const Quat& q = Quat::Identity()) {
  AttitudeCommand c;
  c.t_s = t;
  c.mode = m;
  c.quat_ref = q;
  return c;
}

double lvlh_error_deg(const Simulation& sim, const Quat& ref_body_to_lvlh) {
  const BodyStateEci s = sim.body_state_eci(0);
  const Quat lvlh(dcm_lvlh_to_eci(s.pos_eci_m, s.vel_eci_mps));
  return attitude_error_rad(s.quat_body_to_eci, lvlh * ref_body_to_lvlh).norm() * kRadToDeg;
}

}  // namespace

TEST_CASE("detumbling from [5, 0.1, 0.2] deg/s: the time a first-order analysis predicts") {
  auto sc = stage(GravityModel::kJ3, 1000.0);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->aocs.rate_time_constant_s = 60.0;
  sc->aocs.attitude = {cmd(0.0, AttitudeMode::kDetumble)};
  Simulation sim(sc);
  double t_below = -1.0, worst_torque_ratio = 0.0;
  while (!sim.finished()) {
    sim.step();
    const Vec3& tq = sim.aocs_torque_body_nm();
    worst_torque_ratio = std::max(worst_torque_ratio, tq.cwiseAbs().cwiseQuotient(sc->aocs.torque_limit_nm).maxCoeff());
    if (t_below < 0 && sim.body_state_eci(0).rate_body_radps.norm() * kRadToDeg < 0.01)
      t_below = sim.time_s();
  }
  // w' = -w / tau exactly (the gyroscopic term is compensated): |w| = |w0| exp(-t / tau)
  const double predicted = 60.0 * std::log(std::sqrt(25.0 + 0.01 + 0.04) / 0.01);
  MESSAGE("below 0.01 deg/s after " << t_below << " s, predicted " << predicted
                                    << " s; largest torque / limit " << worst_torque_ratio);
  CHECK(t_below == doctest::Approx(predicted).epsilon(0.10));
  CHECK(worst_torque_ratio <= 1.0);
}

TEST_CASE("detumbling under torque saturation never exceeds the limits and still converges") {
  auto sc = stage(GravityModel::kJ3, 3000.0);
  sc->upper_stage.initial_rate_body_radps = Vec3(5, 0.1, 0.2) * kDegToRad;
  sc->aocs.torque_limit_nm = Vec3(2, 2, 2);
  sc->aocs.attitude = {cmd(0.0, AttitudeMode::kDetumble)};
  Simulation sim(sc);
  bool within = true;
  while (!sim.finished()) {
    sim.step();
    within &= (sim.aocs_torque_body_nm().cwiseAbs() - sc->aocs.torque_limit_nm).maxCoeff() <= 1e-12;
  }
  CHECK(within);
  CHECK(sim.body_state_eci(0).rate_body_radps.norm() * kRadToDeg < 0.01);
}

TEST_CASE("LVLH hold and ECI hold: steady-state pointing error below 0.05 deg") {
  const Quat ref(Eigen::AngleAxisd(10 * kDegToRad, Vec3(1, 2, 3).normalized()));
  for (AttitudeMode mode : {AttitudeMode::kLvlhHold, AttitudeMode::kEciHold}) {
    CAPTURE(std::string(attitude_mode_name(mode)));
    auto sc = stage(GravityModel::kJ3, 2000.0);
    sc->upper_stage.initial_attitude_frame = AttitudeFrame::kLvlh;
    sc->upper_stage.initial_rate_body_radps = Vec3(0.2, -0.1, 0.1) * kDegToRad;
    sc->aocs.attitude = {cmd(0.0, mode, ref)};
    Simulation sim(sc);
    double worst = 0.0;
    while (!sim.finished()) {
      sim.step();
      if (sim.time_s() < 1000.0) continue;
      const BodyStateEci s = sim.body_state_eci(0);
      const double err = mode == AttitudeMode::kLvlhHold
                             ? lvlh_error_deg(sim, ref)
                             : attitude_error_rad(s.quat_body_to_eci, ref).norm() * kRadToDeg;
      worst = std::max(worst, err);
    }
    MESSAGE(std::string(attitude_mode_name(mode)) << ": steady-state pointing error up to " << worst << " deg");
    CHECK(worst < 0.05);
  }
}

TEST_CASE("60 deg slew about LVLH y: overshoot no larger than the gains predict") {
  auto sc = stage(GravityModel::kJ3, 1500.0);
  sc->upper_stage.initial_attitude_frame = AttitudeFrame::kLvlh;
  sc->aocs.damping_ratio = 0.6;
  sc->aocs.natural_frequency_radps = 0.03;
  sc->aocs.torque_limit_nm = Vec3(1e4, 1e4, 1e4);
  const Quat target(Eigen::AngleAxisd(60 * kDegToRad, Vec3::UnitY()));
  sc->aocs.attitude = {cmd(0.0, AttitudeMode::kLvlhHold), cmd(100.0, AttitudeMode::kLvlhHold, target)};
  Simulation sim(sc);
  double overshoot = 0.0, settled_err = 0.0;
  while (!sim.finished()) {
    sim.step();
    if (sim.time_s() <= 100.0) continue;
    const BodyStateEci s = sim.body_state_eci(0);
    const Quat lvlh(dcm_lvlh_to_eci(s.pos_eci_m, s.vel_eci_mps));
    // the rotation from the body to the target, about the slew axis (body y ~ LVLH y)
    const Vec3 e = attitude_error_rad(s.quat_body_to_eci, lvlh * target);
    // before the target is reached e.y < 0 (body short of 60 deg); beyond it e.y > 0
    overshoot = std::max(overshoot, e.y() * kRadToDeg);
    if (sim.time_s() > 1300.0) settled_err = std::max(settled_err, e.norm() * kRadToDeg);
  }
  const double zeta = 0.6;
  const double predicted = 60.0 * std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta));
  MESSAGE("overshoot " << overshoot << " deg, second-order prediction " << predicted
                       << " deg; error after settling " << settled_err << " deg");
  CHECK(overshoot <= 1.05 * predicted + 0.05);
  CHECK(overshoot >= 0.5 * predicted);
  CHECK(settled_err < 0.05);
}

TEST_CASE("delta-v burn: achieved dv within 0.1%, semi-major axis change as Gauss predicts") {
  auto sc = stage(GravityModel::kPointMass, 400.0);
  OrbitCommand burn;
  burn.t_s = 100.0;
  burn.mode = OrbitMode::kDeltaV;
  burn.dv_mps = Vec3(1.0, 0.0, 0.0);  // along-track (LVLH x on a circular orbit)
  burn.dv_frame = DeltaVFrame::kLvlh;
  sc->aocs.orbit = {burn};
  auto sc0 = std::make_shared<Scenario>(*sc);
  sc0->aocs.orbit.clear();
  Simulation sim(sc), ref(sc0);
  const double t_end_burn = 100.0 + 1.0 * 1700.0 / sc->aocs.thrust_n;
  sim.advance_to(t_end_burn + 1.0);
  ref.advance_to(t_end_burn + 1.0);
  const double mu = sc->sim.gravity.earth.mu_m3ps2;
  // achieved: the velocity difference to the same run without the burn
  const double dv = (sim.body_state_eci(0).vel_eci_mps - ref.body_state_eci(0).vel_eci_mps).norm();
  const BodyStateEci a = sim.body_state_eci(0), b = ref.body_state_eci(0);
  const double da = state_to_elements({a.pos_eci_m, a.vel_eci_mps}, mu).semi_major_axis_m -
                    state_to_elements({b.pos_eci_m, b.vel_eci_mps}, mu).semi_major_axis_m;
  const double a0 = sc->sim.gravity.earth.radius_m + 800e3;
  const double gauss = 2.0 * std::sqrt(a0 * a0 * a0 / mu) * 1.0;  // 2 dv / n
  MESSAGE("achieved dv " << dv << " m/s (command 1), da " << da << " m, Gauss " << gauss << " m");
  CHECK(dv == doctest::Approx(1.0).epsilon(1e-3));
  CHECK(da == doctest::Approx(gauss).epsilon(0.01));
  CHECK(sim.burn_dv_achieved_eci_mps().norm() == doctest::Approx(1.0).epsilon(1e-9));
  int starts = 0, ends = 0;
  for (const Event& e : sim.events()) {
    starts += e.kind == EventKind::kManoeuvreStart;
    ends += e.kind == EventKind::kManoeuvreEnd;
  }
  CHECK(starts == 1);
  CHECK(ends == 1);
}

TEST_CASE("boost: the momentum change equals thrust x duration (1e-6)") {
  auto sc = stage(GravityModel::kNone, 100.0);
  sc->upper_stage.initial_attitude_frame = AttitudeFrame::kEci;
  sc->upper_stage.initial_quat_body_to_frame = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 1, 0).normalized()));
  OrbitCommand boost;
  boost.t_s = 10.25;
  boost.mode = OrbitMode::kBoost;
  boost.duration_s = 12.5;
  sc->aocs.orbit = {boost};
  Simulation sim(sc);
  const Momentum m0 = sim.total_momentum();
  sim.run_to_end();
  const Momentum m1 = sim.total_momentum();
  const Vec3 expected = sc->aocs.thrust_n * 12.5 *
                        (sc->upper_stage.initial_quat_body_to_frame * sc->aocs.engine_axis_body);
  const double rel = (m1.linear_kgmps - m0.linear_kgmps - expected).norm() / expected.norm();
  MESSAGE("boost momentum change relative error " << rel);
  CHECK(rel < 1e-6);
}

TEST_CASE("sensing noise: seeded, reproducible, and it shows in the pointing") {
  auto sc = stage(GravityModel::kJ3, 1500.0);
  sc->upper_stage.initial_attitude_frame = AttitudeFrame::kLvlh;
  sc->aocs.attitude = {cmd(0.0, AttitudeMode::kLvlhHold)};
  sc->aocs.attitude_noise_rad = 0.01 * kDegToRad;
  sc->aocs.rate_noise_radps = 0.0001 * kDegToRad;
  auto other_seed = std::make_shared<Scenario>(*sc);
  other_seed->aocs.noise_seed = 2;
  Simulation a(sc), b(sc), c(other_seed);
  double worst = 0.0;
  while (!a.finished()) {
    a.step();
    b.step();
    c.step();
    if (a.time_s() > 500.0) worst = std::max(worst, lvlh_error_deg(a, Quat::Identity()));
  }
  MESSAGE("pointing error with 0.01 deg attitude noise: up to " << worst << " deg");
  CHECK(a.body_state_eci(0).quat_body_to_eci.coeffs() == b.body_state_eci(0).quat_body_to_eci.coeffs());
  CHECK(a.body_state_eci(0).quat_body_to_eci.coeffs() != c.body_state_eci(0).quat_body_to_eci.coeffs());
  CHECK(worst > 1e-4);   // the noise is seen: exact sensing holds to 1e-3 deg
  CHECK(worst < 0.05);   // and filtered by the loop
}

TEST_CASE("AOCS input errors") {
  const std::string base = R"({
    "schema_version": 1, "name": "aocs_test", "simulation": {"t_end_s": 1000},
    "upper_stage": {"mass_kg": 1000, "moi_kgm2": [500, 500, 300],
      "initial": {"orbit": {"altitude_m": 800000, "inclination_deg": 98.7}}},
    "aocs": {"controller": {"natural_frequency_radps": 0.05},
      "attitude": [{"t_s": 0, "mode": "detumble"}, {"t_s": 500, "mode": "lvlh_hold"}],
      "orbit": [{"t_s": 600, "mode": "boost", "duration_s": 10}]}})";
  using nlohmann::json;
  REQUIRE(load_scenario_text(base).ok());
  struct Case {
    const char* name;
    void (*mutate)(json&);
    const char* path;
    const char* fragment;
  };
  const Case cases[] = {
      {"unknown mode", [](json& j) { j["aocs"]["attitude"][1]["mode"] = "sun_point"; },
       "/aocs/attitude/1/mode", "unknown attitude mode \"sun_point\""},
      {"overlapping modes", [](json& j) { j["aocs"]["attitude"][1]["t_s"] = 0; },
       "/aocs/attitude/1/t_s", "increasing time order, one mode at a time"},
      {"negative gain", [](json& j) { j["aocs"]["controller"]["natural_frequency_radps"] = -1; },
       "/aocs/controller/natural_frequency_radps", "must be > 0"},
      {"controller rate zero", [](json& j) { j["aocs"]["controller"]["rate_hz"] = 0; },
       "/aocs/controller/rate_hz", "must be in (0, 1000] Hz (got 0)"},
      {"controller rate too high", [](json& j) { j["aocs"]["controller"]["rate_hz"] = 5000; },
       "/aocs/controller/rate_hz", "must be in (0, 1000] Hz"},
      {"zero torque limit", [](json& j) { j["aocs"]["controller"]["torque_limit_nm"] = {1, 0, 1}; },
       "/aocs/controller/torque_limit_nm", "every torque limit must be > 0"},
      {"command after the end", [](json& j) { j["aocs"]["attitude"][1]["t_s"] = 2000; },
       "/aocs/attitude/1/t_s", "must be in [0, t_end_s = 1000) s"},
      {"burn past the end", [](json& j) { j["aocs"]["orbit"][0]["duration_s"] = 900; },
       "/aocs/orbit/0/t_s", "must lie within the run"},
      {"overlapping burns",
       [](json& j) { j["aocs"]["orbit"].push_back({{"t_s", 605}, {"mode", "boost"}, {"duration_s", 1}}); },
       "/aocs/orbit/1/t_s", "overlaps the previous manoeuvre"},
      {"unknown orbit mode", [](json& j) { j["aocs"]["orbit"][0]["mode"] = "plane_change"; },
       "/aocs/orbit/0/mode", "unknown orbit mode"},
      {"zero delta-v",
       [](json& j) { j["aocs"]["orbit"][0] = {{"t_s", 600}, {"mode", "delta_v"}, {"dv_mps", {0, 0, 0}}}; },
       "/aocs/orbit/0/dv_mps", "must be a non-zero velocity change"},
      {"spin without rate", [](json& j) { j["aocs"]["attitude"][1] = {{"t_s", 500}, {"mode", "spin"}}; },
       "/aocs/attitude/1/rate_body_dps", "is required"},
      {"quaternion of another mode",
       [](json& j) { j["aocs"]["attitude"][0]["quat_body_to_eci_wxyz"] = {1, 0, 0, 0}; },
       "/aocs/attitude/0/quat_body_to_eci_wxyz", "unknown key"},
      {"missing file", [](json& j) { j["aocs"] = {{"file", "no_such_aocs.json"}}; }, "/aocs/file",
       "cannot open the AOCS file"},
  };
  for (const Case& c : cases) {
    CAPTURE(std::string(c.name));
    json j = json::parse(base);
    c.mutate(j);
    const LoadResult r = load_scenario_text(j.dump());
    REQUIRE_FALSE(r.ok());
    bool found = false;
    std::string all;
    for (const auto& d : r.errors) {
      found |= d.path == c.path && d.message.find(c.fragment) != std::string::npos;
      all += "\n  " + format_diagnostic(d);
    }
    CHECK_MESSAGE(found, "expected " << c.path << ": " << c.fragment << all);
  }
}
