// Worker threads (CampaignOptions::worker_threads; the C ABI's MAST_MC_THREADS): the same
// runs.csv as one worker and as worker processes, for 2 and 3 threads; a cancel keeps exactly
// the rows delivered before it; a stop request finishes the runs in progress and leaves rows
// in run order; resume completes both to the same bytes. Run under ThreadSanitizer by
// make test-tsan (mast_tests_mc).

#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "mc/campaign.hpp"
#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

namespace fs = std::filesystem;

constexpr const char* kDispersions = R"([
  {"target": "*", "parameter": "mass_kg", "sigma": 0.03, "relative": true},
  {"target": "*", "parameter": "cog_body_m", "sigma": 0.01},
  {"target": "*", "parameter": "t_sep_s", "sigma": 0.5, "truncate_sigma": 3},
  {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.05, "relative": true}])";

CampaignOptions options(const fs::path& out, int workers, bool threads) {
  CampaignOptions o;
  o.scenario_path = "(test)";
  o.scenario_digest = "0";
  o.seed = 21;
  o.run_begin = 0;
  o.run_end = 18;
  o.threads = workers;
  o.worker_threads = threads;
  o.out_dir = out.string();
  return o;
}

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

volatile std::sig_atomic_t g_stop = 0;

}  // namespace

TEST_CASE("worker threads: the same runs.csv as one worker and as processes") {
  const fs::path root = test::fresh_dir("mc/threads");
  const LoadResult r = load_scenario_text(test::small_campaign_scenario_json(kDispersions, 40.0));
  REQUIRE(r.ok());
  run_campaign(r.scenario, options(root / "one", 1, false));
  const std::string ref = test::read_text(root / "one" / "runs.csv");
  CHECK(lines(ref) == 19);
  run_campaign(r.scenario, options(root / "procs", 2, false));
  CHECK(test::read_text(root / "procs" / "runs.csv") == ref);
  for (int n : {2, 3}) {
    const fs::path dir = root / ("threads_" + std::to_string(n));
    const CampaignProgress p = run_campaign(r.scenario, options(dir, n, true));
    CHECK(p.done == 18);
    CHECK(test::read_text(dir / "runs.csv") == ref);
    CHECK(fs::exists(dir / "mc_summary.json"));
  }
}

TEST_CASE("worker threads: a cancel and a stop keep rows in run order; resume completes them") {
  const fs::path root = test::fresh_dir("mc/threads_stop");
  const LoadResult r = load_scenario_text(test::small_campaign_scenario_json(kDispersions, 40.0));
  REQUIRE(r.ok());
  run_campaign(r.scenario, options(root / "ref", 1, false));
  const std::string ref = test::read_text(root / "ref" / "runs.csv");

  // cancelled after 4 rows: exactly the header and rows 0..3, no summary
  CampaignOptions c = options(root / "cancel", 2, true);
  c.keep_going = [](const CampaignProgress& p) { return p.done < 4; };
  const CampaignProgress pc = run_campaign(r.scenario, c);
  CHECK(pc.cancelled);
  CHECK(pc.done == 4);
  const std::string cut = test::read_text(root / "cancel" / "runs.csv");
  CHECK(lines(cut) == 5);
  CHECK(ref.compare(0, cut.size(), cut) == 0);
  CHECK(!fs::exists(root / "cancel" / "mc_summary.json"));

  // a stop request after 2 rows (as SIGINT sets it): the runs in progress finish. (The request
  // is made from the parent's progress callback while the two threads go on: after 6 rows, a
  // parent held off the core under load let them finish all 18 runs; after 2 they would have to
  // run 16 more, ~50 times a run's length, before the parent sees the second row.)
  g_stop = 0;
  CampaignOptions s = options(root / "stop", 2, true);
  s.stop = &g_stop;
  s.progress = [](const CampaignProgress& p) {
    if (p.done == 2) g_stop = 1;
  };
  const CampaignProgress ps = run_campaign(r.scenario, s);
  CHECK(ps.interrupted);
  CHECK(ps.done >= 2);
  CHECK(ps.done < 18);
  const std::string part = test::read_text(root / "stop" / "runs.csv");
  CHECK(ref.compare(0, part.size(), part) == 0);
  CHECK(test::read_text(root / "stop" / "mc_summary.json").find("\"partial\"") != std::string::npos);

  for (const char* d : {"cancel", "stop"}) {
    CampaignOptions again = options(root / d, 3, true);
    again.resume = true;
    run_campaign(r.scenario, again);
    CHECK(test::read_text(root / d / "runs.csv") == ref);
  }
}
