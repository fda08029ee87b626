// The free-flight stage with free bodies on their own clocks (issue 16) against the global
// clock (every free body propagated over every run step in the relative frame, as before),
// and the independence of a free body's motion from how the run is cut into steps.

#include <doctest/doctest.h>

#include <vector>

#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

using namespace mast;

namespace {

std::shared_ptr<const Scenario> load_shipped(const char* file, double t_end_s) {
  const LoadResult r = load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/" + file);
  REQUIRE(r.ok());
  auto sc = std::make_shared<Scenario>(*r.scenario);
  sc->sim.t_end_s = t_end_s;
  return sc;
}

std::vector<BodyStateEci> final_states(std::shared_ptr<const Scenario> sc, bool global_clock,
                                       double host_step_s = 0.0) {
  SimulationOptions o;
  o.free_bodies_on_global_clock = global_clock;
  Simulation sim(sc, o);
  if (host_step_s > 0.0) {
    for (double t = host_step_s; t < sc->sim.t_end_s; t += host_step_s) sim.advance_to(t);
  }
  sim.run_to_end();
  std::vector<BodyStateEci> out;
  for (int b = 0; b < sim.body_count(); ++b) out.push_back(sim.body_state_eci(b));
  return out;
}

}  // namespace

TEST_CASE("own clocks agree with the global clock within 1e-5 m on separation_demo") {
  // separation_demo: four separations (springs, a rail), two free fliers from t = 0, J3, 6000
  // s. The two propagations differ in formulation (absolute node steps of 1 s with dense
  // output, against relative RK4 over every run step): both are ~1e-10 m per step, so the
  // difference stays at the micrometre level over the run; 1e-5 m leaves room for the
  // separations' own sensitivity (a velocity difference of 1e-9 m/s over 5000 s is 5e-6 m).
  auto sc = load_shipped("separation_demo.json", 6000.0);
  const auto own = final_states(sc, false), global = final_states(sc, true);
  REQUIRE(own.size() == global.size());
  double worst_pos = 0, worst_vel = 0, worst_rate = 0;
  for (size_t b = 0; b < own.size(); ++b) {
    worst_pos = std::max(worst_pos, (own[b].pos_eci_m - global[b].pos_eci_m).norm());
    worst_vel = std::max(worst_vel, (own[b].vel_eci_mps - global[b].vel_eci_mps).norm());
    worst_rate =
        std::max(worst_rate, (own[b].rate_body_radps - global[b].rate_body_radps).norm());
  }
  MESSAGE("own vs global clock after 6000 s: " << worst_pos << " m, " << worst_vel << " m/s, "
                                               << worst_rate << " rad/s");
  CHECK(worst_pos < 1e-5);
  CHECK(worst_vel < 1e-8);
  CHECK(worst_rate < 1e-9);
  // and they are not the same computation (the test would pass vacuously otherwise)
  CHECK(worst_pos > 0.0);
}

TEST_CASE("a free body's motion does not depend on how the run is cut into steps") {
  // separation_demo to 1400 s: the free fliers are free from t = 0 and the mini-satellite from
  // its release at 1300 s; a host calling advance_to every 0.37 s or 7.3 s cuts the run's steps
  // elsewhere, the free bodies' nodes stay on their grid: bit-identical free bodies
  auto sc = load_shipped("separation_demo.json", 1400.0);
  const auto once = final_states(sc, false);
  for (double h : {0.37, 7.3}) {
    CAPTURE(h);
    const auto cut = final_states(sc, false, h);
    for (size_t b = 0; b < once.size(); ++b) {
      CAPTURE(b);
      CHECK((cut[b].pos_eci_m - once[b].pos_eci_m).norm() < 1e-9);
      CHECK((cut[b].vel_eci_mps - once[b].vel_eci_mps).norm() < 1e-12);
    }
  }
}
