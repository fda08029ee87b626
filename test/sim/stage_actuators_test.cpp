// The actuators stage (sim/stage_actuators.cpp): the force each separation spring applies,
// as recorded in Simulation::actuator_forces(), against eq. 9's cosine law evaluated here
// (F_max cos(omega tau), omega = sqrt(k / m)), and the impulse delivered against its closed form;
// and the kicks of four cosine springs, symmetric about the axis through both CoGs (gravity off,
// no rotation), deliver their exact total impulse J = 4 F_max sin(w T) / w: the separation
// velocity is J (1/m + 1/M) along the axis, the momenta equal and opposite, no tip-off.

#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "scenario/load_scenario.hpp"
#include "sim/actuators.hpp"
#include "sim/simulation.hpp"

using namespace mast;

TEST_CASE("actuator forces: single_separation's two cosine springs follow F_max cos(omega tau)") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/single_separation.json");
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  sim.run_to_end();
  const PayloadSpec& p = r.scenario->payloads[0];
  const auto& acts = p.separation.actuators;
  REQUIRE(acts.size() == 2);
  const double t_release = p.separation.t_sep_s + p.separation.t_act_s;
  std::map<int, int> rows;
  std::map<int, double> last_impulse, peak;
  for (const ActuatorForceSample& s : sim.actuator_forces()) {
    REQUIRE(s.body == 1);
    REQUIRE(s.actuator >= 0);
    REQUIRE(s.actuator < 2);
    const ActuatorSpec& a = acts[static_cast<std::size_t>(s.actuator)];
    REQUIRE(a.model == ActuatorModel::kCosine);
    const double m = a.release_mass_kg > 0.0 ? a.release_mass_kg : p.mass.mass_kg;
    const double w = std::sqrt(a.k_npm / m);
    // the impulse is monotone and the force at a window wholly inside the impulse is the law
    // at the window's middle within the midpoint rule's bound F_max w^2 h^2 / 24 (h <= 1 ms)
    CHECK(s.impulse_ns >= last_impulse[s.actuator]);
    last_impulse[s.actuator] = s.impulse_ns;
    const double tau = s.t_s - t_release;
    CHECK(tau >= 0.0);
    const double h = 1e-3;
    if (tau + 0.5 * h <= a.t_impulse_s)
      CHECK(std::abs(s.force_n - a.f_max_n * std::cos(w * tau)) <=
            a.f_max_n * w * w * h * h / 24.0 + 1e-9);
    peak[s.actuator] = std::max(peak[s.actuator], s.force_n);
    ++rows[s.actuator];
  }
  for (int k = 0; k < 2; ++k) {
    const ActuatorSpec& a = acts[static_cast<std::size_t>(k)];
    const double m = a.release_mass_kg > 0.0 ? a.release_mass_kg : p.mass.mass_kg;
    const double w = std::sqrt(a.k_npm / m);
    // a quarter period by default: the whole impulse is F_max / w
    CHECK(a.t_impulse_s == doctest::Approx(0.5 * M_PI / w).epsilon(1e-12));
    MESSAGE("actuator " << k << ": " << rows[k] << " rows, peak " << peak[k] << " N (F_max "
                        << a.f_max_n << "), impulse " << last_impulse[k] << " N s (F_max / w "
                        << a.f_max_n / w << ")");
    CHECK(rows[k] >= static_cast<int>(a.t_impulse_s / 1e-3));
    CHECK(last_impulse[k] == doctest::Approx(a.f_max_n / w).epsilon(1e-9));
    // the first window is half a step long, its middle 0.25 ms after the release
    CHECK(peak[k] <= a.f_max_n);
    CHECK(peak[k] >= a.f_max_n * std::cos(w * 0.5e-3));
  }
}

TEST_CASE("actuator forces: none recorded when joint loads are off (a campaign run)") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/single_separation.json");
  REQUIRE(r.ok());
  SimulationOptions o;
  o.record_joint_loads = false;
  Simulation off(r.scenario, o), on(r.scenario);
  off.run_to_end();
  on.run_to_end();
  CHECK(off.actuator_forces().empty());
  CHECK(!on.actuator_forces().empty());
  // recording changes nothing of the run
  CHECK(off.separations()[0].rel_vel_eci_mps == on.separations()[0].rel_vel_eci_mps);
}

namespace {

const char* kScenario = R"({
  "schema_version": 1, "name": "four_springs",
  "simulation": {"t_end_s": 5, "output_dt_s": 1,
                 "step": {"coast_dt_s": 1.0, "separation_dt_s": 0.001,
                          "pre_separation_window_s": 0.5},
                 "environment": {"gravity_model": "none"}},
  "upper_stage": {"name": "upper_stage", "mass_kg": 900, "moi_kgm2": [400, 400, 300],
                  "shapes": [{"type": "box", "size_m": [1.6, 1.6, 2.0]}],
                  "initial": {"orbit": {"altitude_m": 600000, "eccentricity": 0,
                                        "inclination_deg": 97.8, "raan_deg": 0,
                                        "arg_latitude_deg": 0},
                              "attitude": {"frame": "eci", "quat_body_to_frame_wxyz": [1, 0, 0, 0]}}},
  "payloads": [
    {"name": "sat", "mass_kg": 150, "cog_body_m": [0, 0, 0.4], "moi_kgm2": [12, 12, 9],
     "shapes": [{"type": "box", "size_m": [0.6, 0.6, 0.8], "pos_m": [0, 0, 0.4]}],
     "attachment": {"point_us_m": [0, 0, 1.0], "normal_us": [0, 0, 1], "interface_radius_m": 0.3},
     "separation": {"t_sep_s": 1.0, "t_act_s": 0.01, "actuators": [
       {"model": "cosine", "pos_us_m": [0.25, 0, 1.0], "f_max_n": 400, "k_npm": 15000},
       {"model": "cosine", "pos_us_m": [-0.25, 0, 1.0], "f_max_n": 400, "k_npm": 15000},
       {"model": "cosine", "pos_us_m": [0, 0.25, 1.0], "f_max_n": 400, "k_npm": 15000},
       {"model": "cosine", "pos_us_m": [0, -0.25, 1.0], "f_max_n": 400, "k_npm": 15000}]}}]
})";

}  // namespace

TEST_CASE("four cosine springs: their exact impulse, equal and opposite, no tip-off") {
  const LoadResult r = load_scenario_text(kScenario);
  for (const Diagnostic& e : r.errors) MESSAGE(e.path << ": " << e.message);
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  const BodyStateEci us0 = sim.body_state_eci(0);
  sim.run_to_end();
  REQUIRE(sim.separations().size() == 1);
  const SeparationResult& s = sim.separations().front();
  const ActuatorSpec& a = r.scenario->payloads[0].separation.actuators[0];
  const double j = 4.0 * cosine_total_impulse_ns(a);
  const double m = 150.0, big_m = 900.0;
  const double dv = j * (1.0 / m + 1.0 / big_m);
  MESSAGE("impulse " << j << " N s: separation velocity " << s.rel_vel_eci_mps.norm()
                     << " m/s against " << dv << " m/s");
  // along the attachment normal (ECI z: the stage is not rotated)
  CHECK(s.rel_vel_attachment_mps.z() == doctest::Approx(dv).epsilon(1e-6));
  CHECK(std::hypot(s.rel_vel_attachment_mps.x(), s.rel_vel_attachment_mps.y()) < 1e-9 * dv);
  CHECK(s.rate_body_radps.norm() < 1e-9);
  // momentum: the stage recoils by J / M, the payload moves by J / m (gravity off)
  const BodyStateEci us1 = sim.body_state_eci(0), pl1 = sim.body_state_eci(1);
  const Vec3 dv_us = us1.vel_eci_mps - us0.vel_eci_mps, dv_pl = pl1.vel_eci_mps - us0.vel_eci_mps;
  CHECK((big_m * dv_us + m * dv_pl).norm() < 1e-9 * j);
  CHECK(dv_pl.z() * m == doctest::Approx(j).epsilon(1e-6));
  CHECK(sim.body_state_eci(0).rate_body_radps.norm() < 1e-9);
}
