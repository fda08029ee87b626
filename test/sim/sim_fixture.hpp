#pragma once
// What the stage tests share: a shipped scenario loaded, and a run's data assembled at t = 0
// from a scenario, for calling the stages (sim/stages.hpp) on (model(), d, w) directly.

#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <utility>

#include "scenario/load_scenario.hpp"
#include "sim/assemble.hpp"

namespace mast::test {

/// scenarios/FILE of the source tree, loaded (the test stops if it does not load).
inline std::shared_ptr<const Scenario> load_shipped(const std::string& file) {
  const LoadResult r = load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/" + file);
  for (const Diagnostic& e : r.errors) MESSAGE(e.path << ": " << e.message);
  REQUIRE(r.ok());
  return r.scenario;
}

/// A run's data at t = 0 (sim/assemble.hpp) with its own ODE world.
struct AssembledRun {
  std::shared_ptr<const Scenario> sc;
  SimulationOptions options;
  SimData d;
  OdeWorld w;
  explicit AssembledRun(std::shared_ptr<const Scenario> scenario) : sc(std::move(scenario)) {
    assemble(model(), d, w);
  }
  SimModel model() const { return {*sc, options}; }
};

}  // namespace mast::test
