// Run outputs (output/run_outputs.hpp): actuator_forces.csv holds every recorded actuator
// force, read back to its 12 significant digits.

#include "output/run_outputs.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "scenario/load_scenario.hpp"

using namespace mast;

TEST_CASE("actuator_forces.csv of vega_ssms: the header and every sample read back") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/vega_ssms.json");
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  sim.run_to_end();
  std::istringstream in(actuator_forces_csv(sim));
  std::string line;
  REQUIRE(std::getline(in, line));
  CHECK(line == "t_s,payload,actuator,force_n,impulse_ns");
  std::size_t n = 0;
  while (std::getline(in, line)) {
    REQUIRE(n < sim.actuator_forces().size());
    const ActuatorForceSample& s = sim.actuator_forces()[n++];
    std::istringstream f(line);
    std::string t, name, k, force, impulse;
    std::getline(f, t, ',');
    std::getline(f, name, ',');
    std::getline(f, k, ',');
    std::getline(f, force, ',');
    std::getline(f, impulse, ',');
    CHECK(std::abs(std::stod(t) - s.t_s) <= 1e-11 * std::abs(s.t_s));
    CHECK(name == sim.body_name(s.body));
    CHECK(std::stoi(k) == s.actuator);
    CHECK(std::abs(std::stod(force) - s.force_n) <= 1e-11 * std::abs(s.force_n) + 1e-300);
    CHECK(std::abs(std::stod(impulse) - s.impulse_ns) <= 1e-11 * std::abs(s.impulse_ns) + 1e-300);
  }
  CHECK(n == sim.actuator_forces().size());
  // every payload is pushed (vega_ssms: 20 payloads, all on springs)
  std::set<int> pushed;
  for (const ActuatorForceSample& s : sim.actuator_forces()) pushed.insert(s.body);
  MESSAGE(n << " rows, " << pushed.size() << " payloads");
  CHECK(pushed.size() == r.scenario->payloads.size());
}
