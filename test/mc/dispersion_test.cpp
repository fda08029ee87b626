// Dispersions: the loader section, seeded draws, their statistics and rules, and that every
// dispersed parameter reaches the simulation.

#include "mc/dispersion.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "mc/mc_scenarios.hpp"
#include "mc/runs_table.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"
#include "sim/simulation.hpp"

using namespace mast;

namespace {

using test::load_text_ok;

std::shared_ptr<const Scenario> load_ok(const std::string& dispersions) {
  return load_text_ok(test::small_campaign_scenario_json(dispersions));
}

std::vector<Diagnostic> load_errors(const std::string& dispersions) {
  return load_scenario_text(test::small_campaign_scenario_json(dispersions)).errors;
}

bool has_error(const std::vector<Diagnostic>& errors, const std::string& path,
               const std::string& fragment) {
  for (const Diagnostic& d : errors)
    if (d.path == path && d.message.find(fragment) != std::string::npos) return true;
  return false;
}

double value_of(const DrawRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.values)
    if (n == name) return v;
  FAIL("no drawn value " << name);
  return 0.0;
}

struct Moments {
  double mean = 0.0, sigma = 0.0;
};
Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  for (double v : x) m.sigma += (v - m.mean) * (v - m.mean);
  m.sigma = std::sqrt(m.sigma / static_cast<double>(x.size() - 1));
  return m;
}

}  // namespace

TEST_CASE("dispersions: seeds depend only on (campaign seed, run)") {
  const auto sc = load_ok(R"([
    {"target": "*", "parameter": "mass_kg", "sigma": 0.02, "relative": true},
    {"target": "*", "parameter": "cog_body_m", "sigma": 0.01}])");
  DrawRecord a, b, c, d;
  apply_dispersions(*sc, 42, 7, a);
  apply_dispersions(*sc, 42, 7, b);
  apply_dispersions(*sc, 42, 8, c);
  apply_dispersions(*sc, 43, 7, d);
  CHECK(a.seed == b.seed);
  CHECK(a.values == b.values);
  CHECK(a.seed != c.seed);
  CHECK(a.seed != d.seed);
  REQUIRE(a.values.size() == c.values.size());
  for (size_t i = 0; i < a.values.size(); ++i) {
    CHECK(a.values[i].first == c.values[i].first);
    CHECK(a.values[i].second != c.values[i].second);
    CHECK(a.values[i].second != d.values[i].second);
  }
  // the seed mixer has no trivial collisions over a range of runs
  std::map<std::uint64_t, int> seen;
  for (int i = 0; i < 10000; ++i) CHECK(seen[run_seed(42, i)]++ == 0);
}

TEST_CASE("dispersions: sample statistics of 10,000 draws, truncation by resampling") {
  const auto sc = load_ok(R"([
    {"target": "sat_a", "parameter": "mass_kg", "sigma": 5},
    {"target": "nano_b", "parameter": "mass_kg", "sigma": 2, "truncate_sigma": 1.5},
    {"target": "upper_stage", "parameter": "cog_body_m", "sigma": 0.5, "relative": true}])");
  constexpr int n = 10000;
  std::vector<double> m_a, m_b, cog_z;
  for (int i = 0; i < n; ++i) {
    DrawRecord r;
    const auto d = apply_dispersions(*sc, 2024, i, r);
    m_a.push_back(d->payloads[0].mass.mass_kg);
    m_b.push_back(d->payloads[1].mass.mass_kg);
    cog_z.push_back(d->upper_stage.mass.cog_body_m.z());
    CHECK(value_of(r, "sat_a.mass_kg") == d->payloads[0].mass.mass_kg);
    // relative to a zero nominal: no dispersion
    CHECK(d->upper_stage.mass.cog_body_m.x() == 0.0);
  }
  const double sn = std::sqrt(double(n));
  const Moments a = moments(m_a);
  CHECK(std::abs(a.mean - 120.0) < 3.0 * 5.0 / sn);
  CHECK(a.sigma == doctest::Approx(5.0).epsilon(0.03));
  const Moments z = moments(cog_z);
  CHECK(std::abs(z.mean - 0.1) < 3.0 * 0.05 / sn);
  CHECK(z.sigma == doctest::Approx(0.05).epsilon(0.03));
  // truncated at 1.5 sigma: nothing beyond, and the truncated normal's sigma
  // sigma_t = sigma sqrt(1 - 2 k phi(k) / (2 Phi(k) - 1)) = 0.74264 sigma at k = 1.5
  double worst = 0.0;
  for (double v : m_b) worst = std::max(worst, std::abs(v - 20.0));
  CHECK(worst <= 1.5 * 2.0);
  CHECK(worst > 1.4 * 2.0);
  const Moments b = moments(m_b);
  CHECK(std::abs(b.mean - 20.0) < 3.0 * 2.0 * 0.74264 / sn);
  CHECK(b.sigma == doctest::Approx(2.0 * 0.74264).epsilon(0.03));
}

TEST_CASE("dispersions: inertia stays physical, rejections are counted") {
  // 30% on moments whose triangle inequality has little margin, and large products
  const auto sc = load_ok(R"([
    {"target": "nano_b", "parameter": "moi_kgm2", "sigma": 0.3, "relative": true},
    {"target": "nano_b", "parameter": "poi_kgm2", "sigma": 0.1},
    {"target": "upper_stage", "parameter": "poi_kgm2", "sigma": 0.5, "relative": true}])");
  std::int64_t rejections = 0;
  for (int i = 0; i < 2000; ++i) {
    DrawRecord r;
    const auto d = apply_dispersions(*sc, 9, i, r);
    rejections += r.inertia_rejections;
    const Mat3& I = d->payloads[1].mass.inertia_cog_kgm2;
    CHECK(inertia_violation(I).empty());
    CHECK(inertia_violation(d->upper_stage.mass.inertia_cog_kgm2).empty());
    CHECK(I(0, 0) == value_of(r, "nano_b.moi_kgm2.xx"));
    CHECK(I(1, 2) == value_of(r, "nano_b.poi_kgm2.yz"));
    CHECK(I(2, 1) == I(1, 2));
  }
  CHECK(rejections > 100);
}

TEST_CASE("dispersions: times, forces and strokes obey their rules") {
  const auto sc = load_ok(R"([
    {"target": "*", "parameter": "t_sep_s", "sigma": 15},
    {"target": "*", "parameter": "t_act_s", "sigma": 0.05},
    {"target": "*", "parameter": "f_max_n", "sigma": 1.0, "relative": true},
    {"target": "*", "parameter": "f_k_n", "sigma": 150},
    {"target": "*", "parameter": "stroke_m", "sigma": 0.2},
    {"target": "*", "parameter": "mass_kg", "sigma": 100}])");
  std::int64_t rejected = 0;
  for (int i = 0; i < 2000; ++i) {
    DrawRecord r;
    const auto d = apply_dispersions(*sc, 5, i, r);
    rejected += r.other_rejections;
    for (const PayloadSpec& p : d->payloads) {
      CHECK(p.mass.mass_kg > 0.0);
      CHECK(p.separation.t_sep_s >= 0.0);
      CHECK(p.separation.t_act_s >= 0.0);
      CHECK(p.separation.t_sep_s + p.separation.t_act_s < d->sim.t_end_s);
      for (const ActuatorSpec& a : p.separation.actuators) {
        if (a.model == ActuatorModel::kCosine) {
          CHECK(a.f_max_n > 0.0);
        } else {
          CHECK(a.stroke_m > 0.0);
          CHECK(a.f_k_n > 0.0);
          CHECK(a.f_k_n - a.k_npm * a.stroke_m >= 0.0);
        }
      }
    }
    CHECK(d->upper_stage.mass.mass_kg > 0.0);
  }
  CHECK(rejected > 100);
}

TEST_CASE("dispersions reach the simulation") {
  const auto sc = load_ok(R"([
    {"target": "*", "parameter": "mass_kg", "sigma": 0.05, "relative": true},
    {"target": "*", "parameter": "moi_kgm2", "sigma": 0.05, "relative": true},
    {"target": "*", "parameter": "poi_kgm2", "sigma": 0.02},
    {"target": "*", "parameter": "cog_body_m", "sigma": 0.01},
    {"target": "*", "parameter": "t_sep_s", "sigma": 1.0, "truncate_sigma": 3},
    {"target": "*", "parameter": "t_act_s", "sigma": 0.005, "truncate_sigma": 1.5},
    {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.2, "relative": true},
    {"target": "nano_*", "parameter": "f_k_n", "sigma": 0.2, "relative": true},
    {"target": "nano_*", "parameter": "stroke_m", "sigma": 0.2, "relative": true}])");
  DrawRecord r;
  const auto d = apply_dispersions(*sc, 77, 3, r);
  Simulation sim(d);
  const std::vector<std::string> bodies{"upper_stage", "sat_a", "nano_b"};
  for (int b = 0; b < 3; ++b) {
    const std::string& n = bodies[static_cast<size_t>(b)];
    REQUIRE(sim.body_name(b) == n);
    const MassProperties& m = sim.body_mass(b);
    const MassProperties& m0 = (b == 0 ? static_cast<const BodySpec&>(sc->upper_stage)
                                       : sc->payloads[static_cast<size_t>(b - 1)]).mass;
    CHECK(m.mass_kg == doctest::Approx(value_of(r, n + ".mass_kg")).epsilon(1e-12));
    CHECK(m.mass_kg != doctest::Approx(m0.mass_kg).epsilon(1e-6));
    const char* ax[] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c) {
      CHECK(m.cog_body_m[c] == doctest::Approx(value_of(r, n + ".cog_body_m." + ax[c])).epsilon(1e-12));
      CHECK(m.cog_body_m[c] != m0.cog_body_m[c]);
    }
    const Mat3& I = m.inertia_cog_kgm2;
    CHECK(I(0, 0) == doctest::Approx(value_of(r, n + ".moi_kgm2.xx")).epsilon(1e-12));
    CHECK(I(1, 1) == doctest::Approx(value_of(r, n + ".moi_kgm2.yy")).epsilon(1e-12));
    CHECK(I(2, 2) == doctest::Approx(value_of(r, n + ".moi_kgm2.zz")).epsilon(1e-12));
    CHECK(I(0, 1) == doctest::Approx(value_of(r, n + ".poi_kgm2.xy")).epsilon(1e-12));
    CHECK(I(0, 2) == doctest::Approx(value_of(r, n + ".poi_kgm2.xz")).epsilon(1e-12));
    CHECK(I(1, 2) == doctest::Approx(value_of(r, n + ".poi_kgm2.yz")).epsilon(1e-12));
    CHECK(I(0, 0) != doctest::Approx(m0.inertia_cog_kgm2(0, 0)).epsilon(1e-6));
  }
  sim.run_to_end();
  REQUIRE(sim.separations().size() == 2);
  for (const SeparationResult& s : sim.separations()) {
    const std::string& n = bodies[static_cast<size_t>(s.body)];
    const SeparationSpec& s0 = sc->payloads[static_cast<size_t>(s.body - 1)].separation;
    CHECK(s.t_command_s == doctest::Approx(value_of(r, n + ".t_sep_s")).epsilon(1e-12));
    CHECK(s.t_command_s != doctest::Approx(s0.t_sep_s).epsilon(1e-6));
    CHECK(s.t_release_s - s.t_command_s ==
          doctest::Approx(value_of(r, n + ".t_act_s")).epsilon(1e-9));
    CHECK(s.t_release_s - s.t_command_s != doctest::Approx(s0.t_act_s).epsilon(1e-6));
  }

  // the springs: with only the spring dispersed, the change of the separation velocity along
  // the normal is the change of impulse (cosine: F_max / w) or of spring energy (stroke:
  // W = F_k L - k L^2 / 2) over the reduced mass
  const auto springs = load_ok(R"([
    {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.2, "relative": true},
    {"target": "nano_*", "parameter": "f_k_n", "sigma": 0.2, "relative": true},
    {"target": "nano_*", "parameter": "stroke_m", "sigma": 0.2, "relative": true}])");
  Simulation nominal(springs);
  nominal.run_to_end();
  DrawRecord rs;
  const auto ds = apply_dispersions(*springs, 77, 4, rs);
  Simulation dispersed(ds);
  dispersed.run_to_end();
  REQUIRE(nominal.separations().size() == 2);
  REQUIRE(dispersed.separations().size() == 2);
  const double m_us = 800.0;
  {
    const double mu = m_us * 120.0 / (m_us + 120.0);
    const double w = std::sqrt(20000.0 / 120.0);
    const double df = value_of(rs, "sat_a.f_max_n[0]") + value_of(rs, "sat_a.f_max_n[1]") - 1000.0;
    const double dv = dispersed.separations()[0].rel_vel_attachment_mps.z() -
                      nominal.separations()[0].rel_vel_attachment_mps.z();
    CHECK(std::abs(df) > 20.0);
    CHECK(dv == doctest::Approx(df / w / mu).epsilon(0.03));
  }
  {
    const double mu = m_us * 20.0 / (m_us + 20.0);
    auto v_of = [&](double fk, double l) { return std::sqrt(2.0 * (fk * l - 0.5 * 1000.0 * l * l) / mu); };
    const double v_nom = v_of(200.0, 0.05);
    const double v_disp = v_of(value_of(rs, "nano_b.f_k_n[0]"), value_of(rs, "nano_b.stroke_m[0]"));
    const double dv = dispersed.separations()[1].rel_vel_attachment_mps.z() -
                      nominal.separations()[1].rel_vel_attachment_mps.z();
    CHECK(std::abs(v_disp - v_nom) > 0.02);
    CHECK(dv == doctest::Approx(v_disp - v_nom).epsilon(0.05));
  }
}

namespace {

// the small campaign scenario with an AOCS, a payload free from the start, and dispersions
std::string with_aocs_and_free_payload(const std::string& dispersions, const std::string& aocs) {
  nlohmann::json j = nlohmann::json::parse(test::small_campaign_scenario_json(""));
  j["upper_stage"]["initial"]["attitude"] = {{"frame", "lvlh"},
                                             {"quat_body_to_frame_wxyz", {0.9, 0.3, -0.3, 0.1}}};
  j["aocs"] = nlohmann::json::parse(aocs);
  j["payloads"].push_back(nlohmann::json::parse(R"({
    "name": "free_c", "mass_kg": 5, "moi_kgm2": [0.1, 0.12, 0.08],
    "shapes": [{"type": "box", "size_m": [0.2, 0.2, 0.2]}],
    "initial_lvlh": {"pos_m": [0, 30, 0], "quat_body_to_lvlh_wxyz": [0.8, 0.6, 0, 0],
                     "rate_body_dps": [1, -2, 0.5]}})"));
  if (!dispersions.empty()) j["dispersions"] = nlohmann::json::parse(dispersions);
  return j.dump();
}

constexpr const char* kDetumbleAocs = R"({
  "controller": {"rate_time_constant_s": 40, "torque_limit_nm": [50, 50, 0.01]},
  "attitude": [{"t_s": 0, "mode": "detumble"}]})";

// the rotation vector (deg, body axes) taking orientation a to orientation b: b = a exp(rot)
Vec3 rotation_deg(const Quat& a, const Quat& b) {
  const Eigen::AngleAxisd aa(a.conjugate() * b);
  return aa.axis() * aa.angle() / kDegToRad;
}

}  // namespace

TEST_CASE("dispersions: initial attitude and rates reach the simulation") {
  const std::string disp = R"([
    {"target": "*", "parameter": "attitude_deg", "sigma": 2.0, "truncate_sigma": 3},
    {"target": "*", "parameter": "rate_body_dps", "sigma": 0.3}])";
  const auto sc = load_text_ok(with_aocs_and_free_payload(disp, kDetumbleAocs));
  DrawRecord r;
  const auto d = apply_dispersions(*sc, 31, 2, r);
  // the parameters apply to the upper stage and the free payload only
  CHECK(r.values.size() == 12);
  for (const auto& [n, v] : r.values) CHECK(n.rfind("sat_a", 0) != 0);
  Simulation nominal(sc), sim(d);
  const char* ax[] = {"x", "y", "z"};
  for (const std::string n : {"upper_stage", "free_c"}) {
    const int b = sim.body_index(n);
    const BodyStateEci s0 = nominal.body_state_eci(b), s = sim.body_state_eci(b);
    const Vec3 rot = rotation_deg(s0.quat_body_to_eci, s.quat_body_to_eci);
    for (int c = 0; c < 3; ++c) {
      const double drawn = value_of(r, n + ".attitude_deg." + ax[c]);
      CHECK(std::abs(drawn) > 1e-3);
      CHECK(rot[c] == doctest::Approx(drawn).epsilon(1e-9));
      const double rate = value_of(r, n + ".rate_body_dps." + ax[c]);
      CHECK(s.rate_body_radps[c] / kDegToRad == doctest::Approx(rate).epsilon(1e-12));
      CHECK(std::abs(rate - s0.rate_body_radps[c] / kDegToRad) > 1e-4);
    }
  }
  // relative has no meaning for a rotation
  const auto errs = load_scenario_text(with_aocs_and_free_payload(
      R"([{"target": "*", "parameter": "attitude_deg", "sigma": 0.1, "relative": true}])",
      kDetumbleAocs)).errors;
  CHECK(has_error(errs, "/dispersions/0/relative", "no nominal"));
  // AOCS gains need an AOCS
  CHECK(has_error(load_errors(R"([{"target": "*", "parameter": "aocs_damping_ratio", "sigma": 0.1}])"),
                  "/dispersions/0/parameter", "applies to none"));
}

TEST_CASE("dispersions: AOCS gains reach the simulation's controller") {
  // the controller's torque of its first tick (t = 0, held for 1 / rate_hz), from the live
  // simulation, equals the control law with the drawn gains (and not with the nominal ones)
  auto first_torque = [](const Simulation& s, const AocsSpec& aocs, const BodyStateEci& st) {
    const SensedState sensed{st.quat_body_to_eci, st.rate_body_radps, st.pos_eci_m, st.vel_eci_mps};
    return attitude_torque_nm(aocs, aocs.attitude.front(), sensed, s.body_mass(0).inertia_cog_kgm2,
                              1.0 / aocs.rate_hz);
  };
  // a scenario without attached payloads: the controlled composite is the upper stage alone
  auto stage_only = [](const std::string& aocs, const std::string& disp) {
    nlohmann::json j = nlohmann::json::parse(with_aocs_and_free_payload(disp, aocs));
    j["payloads"].erase(0);
    j["payloads"].erase(0);
    return j.dump();
  };
  SUBCASE("detumble: rate time constant and torque limit") {
    const auto sc = load_text_ok(stage_only(kDetumbleAocs, R"([
      {"target": "upper_stage", "parameter": "aocs_rate_time_constant_s", "sigma": 0.2, "relative": true},
      {"target": "upper_stage", "parameter": "aocs_torque_limit_nm", "sigma": 0.1, "relative": true}])"));
    DrawRecord r;
    const auto d = apply_dispersions(*sc, 5, 1, r);
    Simulation sim(d);
    const BodyStateEci st = sim.body_state_eci(0);
    const Vec3 tq = sim.aocs_torque_body_nm();
    const double tau = value_of(r, "upper_stage.aocs_rate_time_constant_s");
    const double lim_z = value_of(r, "upper_stage.aocs_torque_limit_nm.z");
    CHECK(std::abs(tau - 40.0) > 0.1);
    CHECK(std::abs(lim_z - 0.01) > 1e-5);
    // z saturates at the drawn limit
    CHECK(std::abs(tq.z()) == doctest::Approx(lim_z).epsilon(1e-12));
    AocsSpec drawn = sc->aocs;
    drawn.rate_time_constant_s = tau;
    drawn.torque_limit_nm = Vec3(value_of(r, "upper_stage.aocs_torque_limit_nm.x"),
                                 value_of(r, "upper_stage.aocs_torque_limit_nm.y"), lim_z);
    const Vec3 expect = first_torque(sim, drawn, st);
    const Vec3 nominal = first_torque(sim, sc->aocs, st);
    for (int c = 0; c < 3; ++c) CHECK(tq[c] == doctest::Approx(expect[c]).epsilon(1e-12));
    CHECK((tq - nominal).norm() > 1e-3 * tq.norm());
  }
  SUBCASE("eci_hold: natural frequency and damping ratio") {
    const auto sc = load_text_ok(stage_only(R"({
      "controller": {"natural_frequency_radps": 0.05, "damping_ratio": 0.8},
      "attitude": [{"t_s": 0, "mode": "eci_hold", "quat_body_to_eci_wxyz": [1, 0, 0, 0]}]})",
                                            R"([
      {"target": "upper_stage", "parameter": "aocs_natural_frequency_radps", "sigma": 0.1, "relative": true},
      {"target": "upper_stage", "parameter": "aocs_damping_ratio", "sigma": 0.1, "relative": true}])"));
    DrawRecord r;
    const auto d = apply_dispersions(*sc, 6, 0, r);
    Simulation sim(d);
    const BodyStateEci st = sim.body_state_eci(0);
    const Vec3 tq = sim.aocs_torque_body_nm();
    AocsSpec drawn = sc->aocs;
    drawn.natural_frequency_radps = value_of(r, "upper_stage.aocs_natural_frequency_radps");
    drawn.damping_ratio = value_of(r, "upper_stage.aocs_damping_ratio");
    const Vec3 expect = first_torque(sim, drawn, st);
    for (int c = 0; c < 3; ++c) CHECK(tq[c] == doctest::Approx(expect[c]).epsilon(1e-12));
    // each gain matters: the law with either one nominal gives another torque
    AocsSpec wn_nominal = drawn, zeta_nominal = drawn;
    wn_nominal.natural_frequency_radps = 0.05;
    zeta_nominal.damping_ratio = 0.8;
    CHECK((tq - first_torque(sim, wn_nominal, st)).norm() > 1e-3 * tq.norm());
    CHECK((tq - first_torque(sim, zeta_nominal, st)).norm() > 1e-3 * tq.norm());
  }
}

TEST_CASE("dispersions: statistics of attitude, rate and AOCS gain draws") {
  const auto sc = load_text_ok(with_aocs_and_free_payload(R"([
    {"target": "upper_stage", "parameter": "attitude_deg", "sigma": 1.5},
    {"target": "free_c", "parameter": "rate_body_dps", "sigma": 0.2},
    {"target": "upper_stage", "parameter": "aocs_rate_time_constant_s", "sigma": 0.1, "relative": true},
    {"target": "upper_stage", "parameter": "aocs_torque_limit_nm", "sigma": 5, "truncate_sigma": 2}])",
                                                           kDetumbleAocs));
  constexpr int n = 10000;
  std::vector<double> rot_y, rate_x, tau, lim_x;
  for (int i = 0; i < n; ++i) {
    DrawRecord r;
    const auto d = apply_dispersions(*sc, 2027, i, r);
    rot_y.push_back(rotation_deg(sc->upper_stage.initial_quat_body_to_frame,
                                 d->upper_stage.initial_quat_body_to_frame).y());
    rate_x.push_back(d->payloads[2].free_initial->rate_body_radps.x() / kDegToRad);
    tau.push_back(d->aocs.rate_time_constant_s);
    lim_x.push_back(d->aocs.torque_limit_nm.x());
  }
  const double sn = std::sqrt(double(n));
  const Moments a = moments(rot_y), w = moments(rate_x), t = moments(tau), l = moments(lim_x);
  CHECK(std::abs(a.mean) < 3.0 * 1.5 / sn);
  CHECK(a.sigma == doctest::Approx(1.5).epsilon(0.03));
  CHECK(std::abs(w.mean - 1.0) < 3.0 * 0.2 / sn);
  CHECK(w.sigma == doctest::Approx(0.2).epsilon(0.03));
  CHECK(std::abs(t.mean - 40.0) < 3.0 * 4.0 / sn);
  CHECK(t.sigma == doctest::Approx(4.0).epsilon(0.03));
  // truncated at 2 sigma: sigma_t = sigma sqrt(1 - 2 k phi(k) / (2 Phi(k) - 1)) = 0.87962 sigma
  double worst = 0.0;
  for (double v : lim_x) worst = std::max(worst, std::abs(v - 50.0));
  CHECK(worst <= 2.0 * 5.0);
  CHECK(l.sigma == doctest::Approx(5.0 * 0.87962).epsilon(0.03));
}

TEST_CASE("AOCS sensing noise: every run of a campaign gets its own, and a replay of run K "
          "reproduces it") {
  // only the AOCS noise varies between the runs (no dispersions)
  nlohmann::json j = nlohmann::json::parse(mast::test::small_campaign_scenario_json("", 40.0));
  j["aocs"] = {{"attitude", {{{"t_s", 0}, {"mode", "lvlh_hold"}}}},
               {"sensing", {{"attitude_noise_deg", 0.5}, {"rate_noise_dps", 0.05}, {"seed", 3}}}};
  const LoadResult r = load_scenario_text(j.dump());
  REQUIRE_MESSAGE(r.ok(), (r.errors.empty() ? "" : format_diagnostic(r.errors[0])));
  const RunsLayout layout = runs_layout(*r.scenario);
  // the row without its first two fields (run index, seed)
  auto outcome = [](const RunRow& row) {
    const std::vector<std::string> f = split_csv_line(row.line);
    return std::vector<std::string>(f.begin() + 2, f.end());
  };
  RunSimulator worker(layout);
  const RunRow run0 = worker.run(*r.scenario, 11, 0);
  const RunRow run1 = worker.run(*r.scenario, 11, 1);
  const RunRow run2 = worker.run(*r.scenario, 11, 2);
  CHECK(outcome(run0) != outcome(run1));
  CHECK(outcome(run1) != outcome(run2));
  // run 1 alone, in a fresh worker (as mast replay and the C ABI's draw K make it)
  RunSimulator replay(layout);
  CHECK(replay.run(*r.scenario, 11, 1).line == run1.line);
  // the drawn scenario's noise seed is the run's stream, not the file's
  DrawRecord draws;
  const auto drawn = apply_dispersions(*r.scenario, 11, 1, draws);
  CHECK(drawn->aocs.noise_seed == aocs_noise_seed(run_seed(11, 1)));
  CHECK(drawn->aocs.noise_seed != 3u);
}
