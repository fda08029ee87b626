// The run outputs (output/run_outputs.cpp) of a small two-payload run, read back and compared
// with the Simulation they came from and with quantities computed here: trajectory.csv has one
// row per body and sample and its last rows are the final state; pairs.csv lists only pairs
// closer than the report distance; separations.csv's dv is the norm of its components;
// summary.json's osculating semi-major axis is vis-viva's from its own position and velocity,
// its pairs and separations are the simulation's; streamed files go through NAME.part; a run
// that failed before its first step gets a summary with empty lists; actuator_forces.csv holds
// every recorded actuator force, read back to its 12 significant digits.

#include "output/run_outputs.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "mc/mc_scenarios.hpp"
#include "mc/runs_table.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) rows.push_back(split_csv_line(line));
  return rows;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

}  // namespace

TEST_CASE("run outputs: the files of a run read back as the simulation's state") {
  const fs::path dir = test::fresh_dir("output/run_outputs");
  const LoadResult r = load_scenario_text(test::small_campaign_scenario_json("", 30.0));
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  int samples = 0;
  {
    RunStreams streams(dir.string());
    // while the run goes, the streamed files are NAME.part
    CHECK(fs::exists(dir / "trajectory.csv.part"));
    CHECK(!fs::exists(dir / "trajectory.csv"));
    streams.attach(sim);
    sim.run_to_end();
    // count the samples: the trajectory's rows over the bodies
    streams.close();
    CHECK(!fs::exists(dir / "trajectory.csv.part"));
    CHECK(!fs::exists(dir / "pairs.csv.part"));
    samples = static_cast<int>(streams.trajectory.rows() / sim.body_count());
  }
  RunInfo info;
  info.wall_time_s = 0.5;
  write_run_files(dir.string(), sim, info);
  for (const char* f : {"events.csv", "separations.csv", "joint_loads.csv", "summary.json", "geometry.json"})
    CHECK(fs::exists(dir / f));

  // trajectory.csv: a header, bodies x samples rows, the last sample the final state
  const auto traj = csv_rows(test::read_text(dir / "trajectory.csv"));
  REQUIRE(traj.size() == 1 + static_cast<size_t>(samples * sim.body_count()));
  CHECK(traj[0][0] == "t_s");
  CHECK(traj[0].size() == 21);
  CHECK(samples >= 4);  // every 10 s over 30 s (and t = 0)
  for (int i = 0; i < sim.body_count(); ++i) {
    const auto& row = traj[traj.size() - static_cast<size_t>(sim.body_count()) + static_cast<size_t>(i)];
    const BodyStateEci s = sim.body_state_eci(i);
    INFO(sim.body_name(i));
    CHECK(row[1] == sim.body_name(i));
    CHECK(num(row[0]) == doctest::Approx(30.0));
    for (int k = 0; k < 3; ++k) {
      CHECK(std::abs(num(row[2 + static_cast<size_t>(k)]) - s.pos_eci_m[k]) <= 5e-7);  // %.6f
      CHECK(std::abs(num(row[5 + static_cast<size_t>(k)]) - s.vel_eci_mps[k]) <= 5e-10);
    }
    // a unit quaternion and the rate in deg/s
    double qn = 0.0;
    for (int k = 0; k < 4; ++k) qn += num(row[8 + static_cast<size_t>(k)]) * num(row[8 + static_cast<size_t>(k)]);
    CHECK(qn == doctest::Approx(1.0).epsilon(1e-10));
    CHECK(num(row[12]) == doctest::Approx(s.rate_body_radps.x() * 180.0 / M_PI).epsilon(1e-8));
  }

  // pairs.csv: every row closer than the report distance
  const auto pairs = csv_rows(test::read_text(dir / "pairs.csv"));
  REQUIRE(!pairs.empty());
  CHECK(pairs[0][3] == "cog_distance_m");
  for (size_t i = 1; i < pairs.size(); ++i)
    CHECK(num(pairs[i][3]) < r.scenario->collision.report_distance_m);

  // separations.csv: one row per payload, dv the norm of its ECI components
  const auto seps = csv_rows(test::read_text(dir / "separations.csv"));
  REQUIRE(seps.size() == 1 + sim.separations().size());
  REQUIRE(seps.size() == 3);
  for (size_t i = 1; i < seps.size(); ++i) {
    const double dv = num(seps[i][5]);
    CHECK(dv == doctest::Approx(std::hypot(num(seps[i][6]), num(seps[i][7]), num(seps[i][8]))).epsilon(1e-9));
    CHECK(dv == doctest::Approx(sim.separations()[i - 1].rel_vel_eci_mps.norm()).epsilon(1e-9));
    CHECK(num(seps[i][2]) >= num(seps[i][1]));  // released after the command
  }
  CHECK(seps[1][0] == "sat_a");

  // summary.json
  const nlohmann::json s = nlohmann::json::parse(test::read_text(dir / "summary.json"));
  CHECK(s["scenario"] == "mc_small");
  CHECK(s["status"] == "completed");
  CHECK(s["simulated_time_s"].get<double>() == doctest::Approx(30.0));
  CHECK(s["steps"] == sim.steps_taken());
  CHECK(s["real_time_factor"].get<double>() == doctest::Approx(sim.time_s() / 0.5));
  REQUIRE(s["bodies"].size() == static_cast<size_t>(sim.body_count()));
  const double mu = r.scenario->sim.gravity.earth.mu_m3ps2;
  for (const auto& b : s["bodies"]) {
    INFO(b["name"].get<std::string>());
    const auto p = b["pos_eci_m"].get<std::vector<double>>(), v = b["vel_eci_mps"].get<std::vector<double>>();
    const double rr = std::hypot(p[0], p[1], p[2]), vv = std::hypot(v[0], v[1], v[2]);
    // vis-viva: a = 1 / (2 / r - v^2 / mu)
    CHECK(b["osculating_elements"]["semi_major_axis_m"].get<double>() ==
          doctest::Approx(1.0 / (2.0 / rr - vv * vv / mu)).epsilon(1e-10));
    // a 600 km circular orbit, nearly
    CHECK(b["osculating_elements"]["eccentricity"].get<double>() < 1e-3);
    CHECK(b["osculating_elements"]["inclination_deg"].get<double>() == doctest::Approx(97.8).epsilon(1e-3));
  }
  CHECK(s["bodies"][0]["phase"] == "upper_stage");
  REQUIRE(s["separations"].size() == 2);
  CHECK(s["separations"][1]["payload"] == "nano_b");
  CHECK(s["separations"][1]["separation_velocity_mps"].get<double>() ==
        sim.separations()[1].rel_vel_eci_mps.norm());
  size_t active = 0;
  for (const PairState& p : sim.clearance().pairs()) active += p.active;
  CHECK(s["pairs"].size() == active);
  for (const auto& p : s["pairs"]) {
    CHECK(p["min_surface_distance_m"].get<double>() > 0.0);
    CHECK(p["t_min_surface_distance_s"].get<double>() >= p["monitored_from_s"].get<double>());
  }
  CHECK(s["pairs_with_collision_flags"]["geometry"] == 0);
  CHECK(s["events"].size() == sim.events().size());

  // events.csv: a header and one row per event
  const auto events = csv_rows(test::read_text(dir / "events.csv"));
  CHECK(events[0] == std::vector<std::string>{"t_s", "event", "body", "other", "detail"});
  CHECK(events.size() == 1 + sim.events().size());
  // joint_loads.csv: one row per recorded sample
  const auto loads = csv_rows(test::read_text(dir / "joint_loads.csv"));
  CHECK(loads.size() == 1 + sim.joint_loads().size());
  CHECK(!sim.joint_loads().empty());
}

TEST_CASE("run outputs: an abandoned stream stays NAME.part; a run that failed at t = 0") {
  const fs::path dir = test::fresh_dir("output/run_outputs_failed");
  {
    TrajectoryCsvWriter w((dir / "t.csv").string());
    w.abandon();
  }
  CHECK(fs::exists(dir / "t.csv.part"));
  CHECK(!fs::exists(dir / "t.csv"));
  CHECK_THROWS_AS(TrajectoryCsvWriter((dir / "no" / "t.csv").string()), std::runtime_error);

  const LoadResult r = load_scenario_text(test::small_campaign_scenario_json("", 30.0));
  REQUIRE(r.ok());
  RunInfo info;
  info.status = RunStatus::kNumericalFailure;
  info.message = "state at t = 0 breaks a limit";
  write_failed_run_files(dir.string(), *r.scenario, info);
  const nlohmann::json s = nlohmann::json::parse(test::read_text(dir / "summary.json"));
  CHECK(s["status"] == "numerical_failure");
  CHECK(s["message"] == info.message);
  CHECK(s["t_end_s"] == 30.0);
  CHECK(s["simulated_time_s"] == 0.0);
  CHECK(s["steps"] == 0);
  for (const char* key : {"bodies", "separations", "pairs", "requirements", "events"}) {
    INFO(key);
    CHECK(s[key].is_array());
    CHECK(s[key].empty());
  }
  CHECK(test::read_text(dir / "events.csv") == "t_s,event,body,other,detail\n");
  CHECK(std::string(run_status_name(RunStatus::kCollision)) == "collision");
  CHECK(std::string(run_status_name(RunStatus::kCompleted)) == "completed");
}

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
