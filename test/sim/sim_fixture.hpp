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

/// Gravity off; a 60 kg payload on the side of a 900 kg stage, its CoG 1.1 m out on the stage's
/// x axis, its axes turned 90 deg about y (its z along the stage's x); window from 0.5 s to 2.5 s,
/// release at 2.51 s; the stage spinning at spin_dps about its z axis
inline std::string side_payload_scenario(double spin_dps) {
  return R"({
  "schema_version": 1, "name": "side_payload",
  "simulation": {"t_end_s": 3, "output_dt_s": 1,
                 "step": {"coast_dt_s": 1.0, "separation_dt_s": 0.001,
                          "pre_separation_window_s": 2.0},
                 "environment": {"gravity_model": "none"}},
  "upper_stage": {"name": "upper_stage", "mass_kg": 900, "moi_kgm2": [400, 420, 300],
                  "shapes": [{"type": "box", "size_m": [1.6, 1.6, 2.0]}],
                  "initial": {"orbit": {"altitude_m": 600000, "eccentricity": 0,
                                        "inclination_deg": 97.8, "raan_deg": 0,
                                        "arg_latitude_deg": 0},
                              "attitude": {"frame": "eci", "quat_body_to_frame_wxyz": [1, 0, 0, 0]},
                              "rate_body_dps": [0, 0, )" +
         std::to_string(spin_dps) + R"(]}},
  "payloads": [
    {"name": "side_sat", "mass_kg": 60, "cog_body_m": [0, 0, 0.3], "moi_kgm2": [3, 3, 2],
     "shapes": [{"type": "box", "size_m": [0.5, 0.5, 0.6], "pos_m": [0, 0, 0.3]}],
     "attachment": {"point_us_m": [0.8, 0, 0], "normal_us": [1, 0, 0],
                    "quat_payload_to_us_wxyz": [0.7071067811865476, 0, 0.7071067811865476, 0]},
     "separation": {"t_sep_s": 2.5, "t_act_s": 0.01, "actuators": [
       {"model": "cosine", "pos_us_m": [0.8, 0, 0], "f_max_n": 100, "k_npm": 6000}]}}]
})";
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
