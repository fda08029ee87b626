// The actuators stage (sim/stage_actuators.cpp): the force each separation spring applies,
// as recorded in Simulation::actuator_forces(), against eq. 9's cosine law evaluated here
// (F_max cos(omega tau), omega = sqrt(k / m)), and the impulse delivered against its closed form.

#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "scenario/load_scenario.hpp"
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
