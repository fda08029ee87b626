// mc_summary.json from a runs table written by hand (mc/campaign_summary.cpp): the run counts,
// the draw rejections, the collision kinds and their Clopper-Pearson intervals (checked against
// binomial tail sums), the close fly-bys apart, per-pair clearance percentiles (type 7, worked
// out by hand), the separation statistics, the worst runs in order (ties in run order, the
// first pair on a tie within a run), partial against complete, and which columns the summary
// reads.

#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mc/campaign.hpp"
#include "mc/campaign_files.hpp"
#include "mc/runs_numbers.hpp"
#include "scenario/scenario.hpp"

using namespace mast;

namespace {

// P(X >= k) and P(X <= k) for X ~ Binomial(n, p), summed term by term
double binom_at_least(int k, int n, double p) {
  double s = 0.0;
  for (int i = k; i <= n; ++i)
    s += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                  i * std::log(p) + (n - i) * std::log1p(-p));
  return s;
}
double binom_at_most(int k, int n, double p) { return 1.0 - binom_at_least(k + 1, n, p); }

// columns: run, seed, status, message, t_end_s, inertia_rejections, other_rejections, a.mass_kg,
// any_geometry, any_constant_spheres, any_growing_spheres, any_flyby, s/a (min, t, flags),
// s/b (min, t, flags), a.sep_vel_mps, a.tip_off_dps
RunsTable hand_table() {
  RunsTable t;
  t.header = {"run", "seed", "status", "message", "t_end_s", "inertia_rejections",
              "other_rejections", "a.mass_kg", "any_geometry", "any_constant_spheres",
              "any_growing_spheres", "any_flyby", "s/a.min_surface_m", "s/a.t_min_surface_s",
              "s/a.flags", "s/b.min_surface_m", "s/b.t_min_surface_s", "s/b.flags",
              "a.sep_vel_mps", "a.tip_off_dps"};
  auto row = [&](const std::string& run, const std::string& status, const std::string& ri,
                 const std::string& ro, const std::string& mass, const std::string& g,
                 const std::string& c, const std::string& gr, const std::string& fly,
                 const std::string& sa, const std::string& sb, const std::string& v,
                 const std::string& tip) {
    t.rows.push_back({run, "9", status, status == "numerical_failure" ? "nan in step" : "",
                      "100", ri, ro, mass, g, c, gr, fly, sa, "5", "", sb, "6", "", v, tip});
  };
  row("100", "ok", "0", "1", "10.1", "0", "0", "0", "0", "0.30", "0.50", "1.0", "2.0");
  row("101", "collision", "1", "0", "10.2", "1", "0", "0", "0", "0.05", "0.40", "1.1", "2.5");
  row("102", "ok", "0", "0", "9.9", "0", "0", "0", "1", "0.20", "0.20", "0.9", "3.0");
  row("103", "numerical_failure", "0", "2", "", "", "", "", "", "", "", "", "");
  row("104", "ok", "0", "0", "10.0", "0", "1", "0", "0", "0.25", "0.15", "1.2", "1.0");
  row("105", "collision", "0", "0", "10.3", "1", "0", "1", "0", "0.05", "0.60", "1.05", "4.0");
  row("106", "ok", "2", "0", "9.8", "0", "0", "0", "0", "0.40", "", "0.95", "1.5");
  row("107", "ok", "0", "0", "10.05", "0", "0", "0", "0", "0.35", "0.45", "1.15", "2.2");
  return t;
}

CampaignInfo info_of(std::int64_t begin, std::int64_t end) {
  CampaignInfo i;
  i.scenario_path = "/x/s.json";
  i.scenario_digest = "abc";
  i.seed = 9;
  i.run_begin = begin;
  i.run_end = end;
  return i;
}

}  // namespace

TEST_CASE("campaign summary: counts, collision kinds and intervals, close fly-bys apart") {
  const nlohmann::json s =
      nlohmann::json::parse(campaign_summary_json(runs_numbers(hand_table()), info_of(100, 110), "D"));
  CHECK(s["scenario"] == "/x/s.json");
  CHECK(s["seed"] == 9);
  // 8 of the 10 planned runs: partial
  CHECK(s["status"] == "partial");
  CHECK(s["runs_planned"] == 10);
  CHECK(s["runs"]["done"] == 8);
  CHECK(s["runs"]["ok"] == 5);
  CHECK(s["runs"]["stopped_by_collision"] == 2);
  CHECK(s["runs"]["failed"] == 1);
  CHECK(s["runs"]["first_run"] == 100);
  CHECK(s["runs"]["last_run"] == 107);
  CHECK(s["draw_rejections"]["inertia"] == 3);  // 1 + 2
  CHECK(s["draw_rejections"]["other"] == 3);    // 1 + 2 (the failed run's too)
  // over the 7 runs that did not fail: geometry in 101 and 105, constant spheres in 104,
  // growing spheres in 105; any of the three: 101, 104, 105
  const auto& p = s["collision_probability"];
  CHECK(p["geometry"]["runs"] == 2);
  CHECK(p["geometry"]["of"] == 7);
  CHECK(p["geometry"]["p"].get<double>() == doctest::Approx(2.0 / 7.0));
  CHECK(p["constant_spheres"]["runs"] == 1);
  CHECK(p["growing_spheres"]["runs"] == 1);
  CHECK(p["any_collision"]["runs"] == 3);
  // Clopper-Pearson: P(X >= k | lo) = 0.025 and P(X <= k | hi) = 0.025
  for (const char* kind : {"geometry", "constant_spheres", "any_collision"}) {
    INFO(kind);
    const int k = p[kind]["runs"].get<int>();
    const double lo = p[kind]["ci95_lo"], hi = p[kind]["ci95_hi"];
    CHECK(binom_at_least(k, 7, lo) == doctest::Approx(0.025).epsilon(1e-6));
    CHECK(binom_at_most(k, 7, hi) == doctest::Approx(0.025).epsilon(1e-6));
  }
  // the fly-by of run 102 is a close approach, not a collision kind
  CHECK(s["close_approaches"]["flyby"]["runs"] == 1);
  CHECK(s["close_approaches"]["flyby"]["of"] == 7);
  CHECK(!p.contains("flyby"));
  // zero collisions in 1109 runs would be needed for p <= 0.27 % at 95 %
  CHECK(s["claim"]["runs_needed_with_zero_collisions"] == 1109);
  CHECK(s["claim"]["met"] == false);
  // no requirements given: no requirements or sensitivity sections
  CHECK(!s.contains("requirements"));
  CHECK(!s.contains("sensitivity"));
  // complete when every planned run is there
  const nlohmann::json c =
      nlohmann::json::parse(campaign_summary_json(runs_numbers(hand_table()), info_of(100, 108), "D"));
  CHECK(c["status"] == "complete");
}

TEST_CASE("campaign summary: pair percentiles, separations and the worst runs in order") {
  const nlohmann::json s =
      nlohmann::json::parse(campaign_summary_json(runs_numbers(hand_table()), info_of(100, 108), "D"));
  REQUIRE(s["clearance"].size() == 2);
  // s/a over the 7 runs with a value: sorted 0.05 0.05 0.20 0.25 0.30 0.35 0.40
  const auto& a = s["clearance"][0];
  CHECK(a["pair"] == "s/a");
  CHECK(a["min_surface_m"]["n"] == 7);
  CHECK(a["min_surface_m"]["min"] == 0.05);
  CHECK(a["min_surface_m"]["max"] == 0.40);
  CHECK(a["min_surface_m"]["p50"] == 0.25);
  CHECK(a["min_surface_m"]["mean"].get<double>() == doctest::Approx(1.60 / 7.0));
  {
    const double m = 1.60 / 7.0;
    double ss = 0.0;
    for (double x : {0.05, 0.05, 0.20, 0.25, 0.30, 0.35, 0.40}) ss += (x - m) * (x - m);
    CHECK(a["min_surface_m"]["sigma"].get<double>() == doctest::Approx(std::sqrt(ss / 6.0)));
  }
  CHECK(a["run_of_min"] == 101);  // 101 and 105 tie: the first
  // s/b over 6 runs (106 never monitored): sorted 0.15 0.20 0.40 0.45 0.50 0.60; type 7:
  // h = 5 q, so p1 = 0.15 + 0.05 * 0.05, p5 = 0.15 + 0.25 * 0.05, p50 = 0.40 + 0.5 * 0.05
  const auto& b = s["clearance"][1];
  CHECK(b["pair"] == "s/b");
  CHECK(b["min_surface_m"]["n"] == 6);
  CHECK(b["min_surface_m"]["p1"].get<double>() == doctest::Approx(0.1525));
  CHECK(b["min_surface_m"]["p5"].get<double>() == doctest::Approx(0.1625));
  CHECK(b["min_surface_m"]["p50"].get<double>() == doctest::Approx(0.425));
  CHECK(b["run_of_min"] == 104);
  // separations: no percentiles
  REQUIRE(s["separations"].size() == 1);
  const auto& sep = s["separations"][0];
  CHECK(sep["payload"] == "a");
  CHECK(sep["sep_vel_mps"]["n"] == 7);
  CHECK(sep["sep_vel_mps"]["min"] == 0.9);
  CHECK(sep["sep_vel_mps"]["max"] == 1.2);
  CHECK(sep["sep_vel_mps"]["mean"].get<double>() == doctest::Approx(7.35 / 7.0));
  CHECK(!sep["sep_vel_mps"].contains("p50"));
  CHECK(sep["tip_off_dps"]["min"] == 1.0);
  CHECK(sep["tip_off_dps"]["max"] == 4.0);
  // the worst runs by the run's least clearance: 101 and 105 (0.05, s/a, in run order), 104
  // (0.15, s/b), 102 (0.20 on both pairs: the first pair), 100, 107, 106; 103 measured nothing
  const auto& w = s["worst_runs"];
  const std::vector<int> runs{101, 105, 104, 102, 100, 107, 106};
  const std::vector<std::string> pairs{"s/a", "s/a", "s/b", "s/a", "s/a", "s/a", "s/a"};
  REQUIRE(w.size() == runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    CHECK(w[i]["run"] == runs[i]);
    CHECK(w[i]["pair"] == pairs[i]);
  }
  CHECK(w[0]["status"] == "collision");
  CHECK(w[2]["min_surface_m"] == 0.15);
  CHECK(w[2]["replay"] == "mast replay D --run 104");
}

TEST_CASE("campaign summary: at most 10 worst runs; an empty table; the columns it reads") {
  RunsTable t;
  t.header = {"run", "seed", "status", "p/q.min_surface_m"};
  for (int i = 0; i < 14; ++i)  // values 14, 13, ..., 1 m
    t.rows.push_back({std::to_string(i), "1", "ok", std::to_string(14 - i)});
  const nlohmann::json s = nlohmann::json::parse(campaign_summary_json(runs_numbers(t), info_of(0, 14), "D"));
  REQUIRE(s["worst_runs"].size() == 10);
  for (int i = 0; i < 10; ++i) CHECK(s["worst_runs"][i]["run"] == 13 - i);
  CHECK(s["clearance"][0]["min_surface_m"]["max"] == 14.0);

  RunsTable none;
  none.header = t.header;
  const nlohmann::json e = nlohmann::json::parse(campaign_summary_json(runs_numbers(none), info_of(0, 5), "D"));
  CHECK(e["runs"]["done"] == 0);
  CHECK(e["status"] == "partial");
  CHECK(e["collision_probability"]["any_collision"]["ci95_lo"] == 0.0);
  CHECK(e["collision_probability"]["any_collision"]["ci95_hi"] == 1.0);
  CHECK(e["clearance"].empty());
  CHECK(e["worst_runs"].empty());

  // the summary reads all but the message, the end time and the pairs' times and flags
  CHECK(!summary_column("message"));
  CHECK(!summary_column("t_end_s"));
  CHECK(!summary_column("s/a.t_min_surface_s"));
  CHECK(!summary_column("s/a.flags"));
  CHECK(summary_column("s/a.min_surface_m"));
  CHECK(summary_column("a.mass_kg"));
  CHECK(summary_column("any_flyby"));
  CHECK(summary_column("inertia_rejections"));
}
