// Numerical faults: a NaN, an infinity or a runaway state is caught at the end of the step that
// produced it, and the run stops with the body, the time and the quantity; `mast run` exits 3
// with summary.json saying numerical_failure; in a campaign a failed run is one row marked
// numerical_failure and the other runs go on.

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.hpp"
#include "mc/campaign.hpp"
#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Cli = mast::test::CliResult;
using mast::test::run_mast;

// a 600 km orbit, the upper stage alone, 100 s in 1 s steps
std::shared_ptr<Scenario> coast_scenario() {
  auto sc = test::single_body_scenario(test::table4_elements(), GravityModel::kPointMass, 100.0);
  sc->upper_stage.name = "stage";
  return sc;
}

struct Caught {
  bool thrown = false;
  std::string body, what;
  double t_s = -1.0;
};

// steps to 10 s, applies the load for one step, and runs on: returns what stopped it
Caught inject(const Vec3& force_eci_n, const Vec3& torque_body_nm) {
  Simulation sim(coast_scenario());
  sim.advance_to(10.0);
  REQUIRE(sim.time_s() == 10.0);
  Caught c;
  try {
    sim.add_host_load(0, force_eci_n, torque_body_nm);
    sim.step();
    sim.run_to_end();
  } catch (const NumericalFailure& e) {
    c.thrown = true;
    c.body = e.body();
    c.t_s = e.t_s();
    c.what = e.what();
  }
  return c;
}


}  // namespace

TEST_CASE("numerical faults: NaN, infinity and runaway states stop the run within one step") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // the step after 10 s ends at 11 s (coast step 1 s): the fault is caught there
  SUBCASE("a NaN force") {
    const Caught c = inject(Vec3(nan, 0, 0), Vec3::Zero());
    REQUIRE(c.thrown);
    CHECK(c.body == "stage");
    CHECK(c.t_s == 11.0);
    CHECK(c.what == "non-finite state of stage at t = 11 s");
  }
  SUBCASE("an infinite torque") {
    const Caught c = inject(Vec3::Zero(), Vec3(0, inf, 0));
    REQUIRE(c.thrown);
    CHECK(c.t_s == 11.0);
    CHECK(c.what.find("non-finite state of stage") == 0);
  }
  SUBCASE("a force that gives 1e6 m/s in one step") {
    // 1000 kg, 1 s: dv = F / m = 1e6 m/s, beyond the 1e5 m/s bound
    const Caught c = inject(Vec3(0, 1e9, 0), Vec3::Zero());
    REQUIRE(c.thrown);
    CHECK(c.t_s == 11.0);
    CHECK(c.what.find("runaway velocity of stage at t = 11 s") == 0);
    CHECK(c.what.find("(limit 100000 m/s)") != std::string::npos);
  }
  SUBCASE("a torque that gives 1e5 rad/s in one step") {
    // Izz = 1000 kg m^2 about z: dw = T / I dt = 1e5 rad/s, beyond the 1e4 rad/s bound
    const Caught c = inject(Vec3::Zero(), Vec3(0, 0, 1e8));
    REQUIRE(c.thrown);
    CHECK(c.t_s == 11.0);
    CHECK(c.what.find("runaway body rate of stage at t = 11 s") == 0);
  }
  SUBCASE("a bounded force is not a fault") {
    const Caught c = inject(Vec3(0, 1e3, 0), Vec3(0, 0, 1.0));
    CHECK_FALSE(c.thrown);
  }
}

TEST_CASE("numerical faults: mast run on an absurd spring exits 3 naming body, time, quantity") {
  const fs::path dir = test::fresh_dir("robustness/numerical_cli");
  // the two cosine springs of sat_a peak at 1e12 N: F_max sqrt(m/k) gives ~1e9 m/s to the
  // 120 kg payload, and the reaction throws the upper stage off, in the first 2 ms ODE step
  // after the release at 10.01 s; the upper composite's group is checked first
  json j = json::parse(test::small_campaign_scenario_json(""));
  for (auto& a : j["payloads"][0]["separation"]["actuators"]) a["f_max_n"] = 1e12;
  test::write_text(dir / "absurd_spring.json", j.dump(2));
  const Cli r = run_mast("run '" + (dir / "absurd_spring.json").string() + "' --out '" +
                             (dir / "out").string() + "'",
                         dir);
  CHECK(r.status == 3);
  CHECK_MESSAGE(r.err.find("mast run: numerical failure: runaway velocity of upper_stage at t = "
                           "10.012 s: ") != std::string::npos,
                r.err);
  CHECK(r.err.find("m/s relative to the reference point (limit 100000 m/s)") != std::string::npos);
  const json summary = json::parse(test::read_text(dir / "out" / "summary.json"));
  CHECK(summary["status"] == "numerical_failure");
  CHECK(summary["message"].get<std::string>().find("runaway velocity of upper_stage") == 0);
  // stopped at once: the end of the first ODE step after the release
  CHECK(summary["simulated_time_s"].get<double>() == doctest::Approx(10.012).epsilon(1e-12));
  // the streamed trajectory is complete up to the failure (renamed, not left as .part)
  CHECK(fs::exists(dir / "out" / "trajectory.csv"));
  CHECK_FALSE(fs::exists(dir / "out" / "trajectory.csv.part"));
}

TEST_CASE("numerical faults: in a campaign a failed run is recorded and the others go on") {
  const fs::path dir = test::fresh_dir("robustness/numerical_mc");
  // f_max_n of sat_a's two springs drawn with sigma 2e7 N: peaks of ~1e7 N (two springs that
  // differ) spin a body beyond 1e4 rad/s in one 2 ms step, smaller ones separate normally
  // (8 of the 12 runs fail with seed 3). The draws depend only on (seed, run), so which runs
  // fail is fixed. 21 s: the runs that do not fail spin fast (many substeps), so they are kept
  // short.
  const std::string text = test::small_campaign_scenario_json(
      R"([{"target": "sat_a", "parameter": "f_max_n", "sigma": 2e7}])", 21.0);
  test::write_text(dir / "scenario.json", text);
  const LoadResult r = load_scenario_file((dir / "scenario.json").string());
  REQUIRE(r.ok());
  CampaignOptions o;
  o.scenario_path = (dir / "scenario.json").string();
  o.scenario_digest = text_digest(text);
  o.seed = 3;
  o.run_begin = 0;
  o.run_end = 12;
  o.threads = 2;
  o.out_dir = (dir / "c").string();
  const CampaignProgress p = run_campaign(r.scenario, o);
  CHECK(p.done == 12);
  MESSAGE(p.failures << " of 12 runs failed numerically");
  CHECK(p.failures >= 1);
  CHECK(p.failures <= 11);
  std::istringstream rows(test::read_text(dir / "c" / "runs.csv"));
  std::string line;
  std::getline(rows, line);  // header
  int ok = 0, failed = 0, n = 0;
  while (std::getline(rows, line)) {
    INFO(line.substr(0, 160));
    CHECK(line.rfind(std::to_string(n) + ",", 0) == 0);
    ++n;
    if (line.find(",numerical_failure,") != std::string::npos) {
      ++failed;
      CHECK((line.find("upper_stage") != std::string::npos || line.find("sat_a") != std::string::npos));
      CHECK((line.find("runaway") != std::string::npos ||
             line.find("non-finite") != std::string::npos));
    } else {
      // (a run that does not fail separates, or its payload is shot into the stage)
      ok += line.find(",ok,") != std::string::npos || line.find(",collision,") != std::string::npos;
    }
  }
  CHECK(n == 12);
  CHECK(failed == p.failures);
  CHECK(ok + failed == 12);
  const json s = json::parse(test::read_text(dir / "c" / "mc_summary.json"));
  CHECK(s["status"] == "complete");
  CHECK(s["runs"]["failed"] == failed);
  CHECK(s["collision_probability"]["geometry"]["of"] == 12 - failed);
}
