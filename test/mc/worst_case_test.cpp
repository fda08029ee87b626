// The worst-case search: its points written as scenario files load to exactly the intended
// values (and a campaign run's draws map back to its point); the search is the same with one
// or two workers; it finds a worse tip-off than the nominal run and than a campaign of as many
// runs; mast worst's file reproduces its value exactly under mast run.

#include "mc/worst_case.hpp"

#include <doctest/doctest.h>

#include "dynamics/mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "core/constants.hpp"
#include "mc/campaign.hpp"
#include "mc/dispersion.hpp"
#include "mc/mc_scenarios.hpp"
#include "mc/runs_table.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

namespace {

constexpr const char* kDispersions = R"([
  {"target": "*", "parameter": "mass_kg", "sigma": 0.02, "relative": true, "truncate_sigma": 3},
  {"target": "*", "parameter": "moi_kgm2", "sigma": 0.05, "relative": true, "truncate_sigma": 3},
  {"target": "*", "parameter": "cog_body_m", "sigma": 0.01, "truncate_sigma": 3},
  {"target": "*", "parameter": "t_sep_s", "sigma": 0.05, "truncate_sigma": 3},
  {"target": "*", "parameter": "t_act_s", "sigma": 0.002, "truncate_sigma": 2},
  {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.1, "relative": true, "truncate_sigma": 3},
  {"target": "nano_b", "parameter": "f_k_n", "sigma": 0.05, "relative": true},
  {"target": "nano_b", "parameter": "stroke_m", "sigma": 0.05, "relative": true},
  {"target": "upper_stage", "parameter": "rate_body_dps", "sigma": 0.05},
  {"target": "upper_stage", "parameter": "attitude_deg", "sigma": 0.5}])";

std::string scenario_json(double t_end_s = 30.0) {
  nlohmann::json j = nlohmann::json::parse(test::small_campaign_scenario_json(kDispersions, t_end_s));
  j["requirements"] = {{"max_tip_off_rate_dps", 2.0}, {"min_clearance_m", 0.01}};
  return j.dump(1);
}

std::shared_ptr<const Scenario> load(const std::string& text) {
  const LoadResult r = load_scenario_text(text);
  for (const Diagnostic& d : r.errors) MESSAGE(format_diagnostic(d));
  REQUIRE(r.ok());
  return r.scenario;
}

}  // namespace

TEST_CASE("worst-case space: a point written as a scenario file loads to its values exactly") {
  const std::string text = scenario_json();
  const auto sc = load(text);
  const SearchSpace space(sc, text, "");
  const auto& axes = space.axes();
  // every drawn value of the campaign is an axis (the names of runs.csv)
  CHECK(axes.size() == dispersion_value_names(*sc).size());
  // at z = 0 the file is the nominal scenario without dispersions
  const auto nominal = load(space.scenario_text(std::vector<double>(axes.size(), 0.0), ""));
  CHECK(nominal->dispersions.entries.empty());
  CHECK(nominal->payloads[0].mass.mass_kg == sc->payloads[0].mass.mass_kg);
  CHECK(nominal->upper_stage.initial_rate_body_radps == sc->upper_stage.initial_rate_body_radps);
  // one axis at a time: the loaded value is nominal + sigma z (the quantity's own key)
  std::map<std::string, double> seen;
  for (size_t i = 0; i < axes.size(); ++i) {
    std::vector<double> z(axes.size(), 0.0);
    z[i] = 1.7;
    const auto d = load(space.scenario_text(z, ""));
    const SearchAxis& a = axes[i];
    const double want = a.nominal + a.sigma * 1.7;
    const BodySpec& b = a.body == 0 ? static_cast<const BodySpec&>(d->upper_stage)
                                    : static_cast<const BodySpec&>(d->payloads[static_cast<size_t>(a.body - 1)]);
    double got = NAN;
    switch (a.parameter) {
      case DispersedParameter::kMassKg: got = b.mass.mass_kg; break;
      case DispersedParameter::kMoiKgm2: got = b.mass.inertia_cog_kgm2(a.component, a.component); break;
      case DispersedParameter::kCogBodyM: got = b.mass.cog_body_m[a.component]; break;
      case DispersedParameter::kTSepS: got = d->payloads[static_cast<size_t>(a.body - 1)].separation.t_sep_s; break;
      case DispersedParameter::kTActS: got = d->payloads[static_cast<size_t>(a.body - 1)].separation.t_act_s; break;
      case DispersedParameter::kFMaxN:
        got = d->payloads[static_cast<size_t>(a.body - 1)].separation.actuators[static_cast<size_t>(a.component)].f_max_n;
        break;
      case DispersedParameter::kFkN:
        got = d->payloads[static_cast<size_t>(a.body - 1)].separation.actuators[static_cast<size_t>(a.component)].f_k_n;
        break;
      case DispersedParameter::kStrokeM:
        got = d->payloads[static_cast<size_t>(a.body - 1)].separation.actuators[static_cast<size_t>(a.component)].stroke_m;
        break;
      case DispersedParameter::kRateBodyDps: got = d->upper_stage.initial_rate_body_radps[a.component] / kDegToRad; break;
      case DispersedParameter::kAttitudeDeg: {
        // the rotation from the nominal attitude: 1.7 sigma about the axis's body axis
        const Quat dq = sc->upper_stage.initial_quat_body_to_frame.conjugate() * d->upper_stage.initial_quat_body_to_frame;
        const Eigen::AngleAxisd aa(dq);
        got = aa.angle() / kDegToRad * aa.axis()[a.component];
        CHECK(got == doctest::Approx(want).epsilon(1e-9));
        continue;
      }
      default: break;
    }
    INFO(a.name);
    CHECK(got == doctest::Approx(want).epsilon(1e-13));
    seen[a.name] = got;
  }
  CHECK(seen.size() + 3 == axes.size());  // the three attitude components are checked apart
  // a payload's dispersed mass keeps its cosine springs' release mass as loaded
  std::vector<double> z(axes.size(), 0.0);
  for (size_t i = 0; i < axes.size(); ++i)
    if (axes[i].name == "sat_a.mass_kg") z[i] = 2.0;
  const auto heavy = load(space.scenario_text(z, ""));
  CHECK(heavy->payloads[0].mass.mass_kg > sc->payloads[0].mass.mass_kg);
  CHECK(heavy->payloads[0].separation.actuators[0].release_mass_kg ==
        sc->payloads[0].separation.actuators[0].release_mass_kg);
}

TEST_CASE("worst-case space: the rules of the draws bound the search; an unphysical inertia is scaled back") {
  nlohmann::json j = nlohmann::json::parse(scenario_json());
  // a flat sat_a: +15 % on Ixx with -15 % on Iyy and Izz breaks the triangle inequality
  j["payloads"][0]["moi_kgm2"] = {12.0, 13.0, 1.5};
  j["payloads"][1]["separation"].erase("t_act_s");  // nano_b's t_act_s is 0: it can only grow
  const std::string text = j.dump();
  const auto sc = load(text);
  const SearchSpace space(sc, text, "");
  const auto& axes = space.axes();
  std::vector<double> z(axes.size(), 0.0);
  size_t xx = 0;
  for (size_t i = 0; i < axes.size(); ++i) {
    const SearchAxis& a = axes[i];
    if (a.name == "nano_b.t_act_s") CHECK(a.lower == 0.0);
    if (a.name == "sat_a.mass_kg") CHECK(a.lower == -3.0);
    if (a.name == "sat_a.moi_kgm2.xx") xx = i, z[i] = 3.0;
    if (a.name == "sat_a.moi_kgm2.yy" || a.name == "sat_a.moi_kgm2.zz") z[i] = -3.0;
  }
  const auto d = load(space.scenario_text(z, ""));  // loads: the tensor was made physical
  const double ixx = d->payloads[0].mass.inertia_cog_kgm2(0, 0);
  CHECK(ixx > 12.0);
  CHECK(ixx < axes[xx].nominal + 3.0 * axes[xx].sigma);
  CHECK(inertia_violation(d->payloads[0].mass.inertia_cog_kgm2).empty());
  // every axis at its lower end or its upper end at once: still a valid file
  for (size_t i = 0; i < axes.size(); ++i) z[i] = i % 2 ? axes[i].lower : axes[i].bound;
  load(space.scenario_text(z, ""));
  for (size_t i = 0; i < axes.size(); ++i) z[i] = i % 2 ? axes[i].bound : axes[i].lower;
  load(space.scenario_text(z, ""));
}

TEST_CASE("worst-case space: a campaign run's draws map back to its point") {
  const std::string text = scenario_json();
  const auto sc = load(text);
  const SearchSpace space(sc, text, "");
  DrawRecord rec;
  const auto drawn_sc = apply_dispersions(*sc, 5, 3, rec);
  std::map<std::string, double> drawn(rec.values.begin(), rec.values.end());
  const auto back = load(space.scenario_text(space.z_of(drawn), ""));
  CHECK(back->payloads[0].mass.mass_kg == doctest::Approx(drawn_sc->payloads[0].mass.mass_kg).epsilon(1e-13));
  CHECK(back->payloads[1].separation.actuators[0].f_k_n ==
        doctest::Approx(drawn_sc->payloads[1].separation.actuators[0].f_k_n).epsilon(1e-13));
  CHECK(back->payloads[0].separation.t_sep_s == doctest::Approx(drawn_sc->payloads[0].separation.t_sep_s).epsilon(1e-13));
  CHECK(back->upper_stage.initial_quat_body_to_frame.angularDistance(drawn_sc->upper_stage.initial_quat_body_to_frame) < 1e-12);
}

TEST_CASE("worst-case space: a separation time set by a sequence") {
  nlohmann::json j = nlohmann::json::parse(scenario_json());
  // both payloads in one simultaneous sequence, without times of their own
  j["payloads"][0]["separation"].erase("t_sep_s");
  j["payloads"][1]["separation"].erase("t_sep_s");
  j["separation_sequences"] = nlohmann::json::parse(R"([{"name": "both", "kind": "simultaneous",
                                                          "payloads": ["sat_a", "nano_b"], "t_sep_s": 10}])");
  const std::string text = j.dump();
  const auto sc = load(text);
  const SearchSpace space(sc, text, "");
  std::vector<double> z(space.axes().size(), 0.0);
  for (size_t i = 0; i < z.size(); ++i)
    if (space.axes()[i].parameter == DispersedParameter::kTSepS) z[i] = space.axes()[i].body == 1 ? 2.0 : -1.0;
  const auto d = load(space.scenario_text(z, ""));
  CHECK(d->payloads[0].separation.t_sep_s == doctest::Approx(10.0 + 2.0 * 0.05));
  CHECK(d->payloads[1].separation.t_sep_s == doctest::Approx(10.0 - 1.0 * 0.05));
}

TEST_CASE("worst-case search: deterministic for any worker count, worse than nominal and than a campaign") {
  const fs::path dir = test::fresh_dir("mc/worst_case");
  const std::string text = scenario_json(25.0);
  const auto sc = load(text);
  const SearchSpace space(sc, text, "");
  WorstCaseOptions o;
  o.metric = *parse_metric("max_tip_off_rate_dps:sat_a");
  o.evaluations = 40;
  o.seed = 4;
  o.starts = 2;
  o.scratch_dir = (dir / "s").string();
  o.threads = 1;
  const WorstCaseResult one = search_worst_case(space, o);
  o.threads = 2;
  const WorstCaseResult two = search_worst_case(space, o);
  REQUIRE(one.trace.size() == two.trace.size());
  CHECK(one.trace.size() <= 40);
  for (size_t i = 0; i < one.trace.size(); ++i) {
    CHECK(one.trace[i].z == two.trace[i].z);
    CHECK(one.trace[i].objective == two.trace[i].objective);
  }
  CHECK(one.best == two.best);
  CHECK(one.scenario_text == two.scenario_text);
  // the first evaluation is the nominal (start 0 starts at z = 0): the worst case is worse
  const WorstEvaluation& best = one.trace[one.best];
  CHECK(one.trace[0].z == std::vector<double>(space.axes().size(), 0.0));
  CHECK(best.value > one.trace[0].value);
  // and worse than the worst of a campaign of as many runs
  CampaignOptions c;
  c.scenario_path = "(test)";
  c.seed = 4;
  c.run_end = 40;
  c.threads = 2;
  c.out_dir = (dir / "mc").string();
  run_campaign(sc, c);
  const RunsTable t = read_runs_csv((dir / "mc" / "runs.csv").string());
  double mc_worst = 0.0;
  for (const auto& row : t.rows) mc_worst = std::max(mc_worst, metric_value(t.header, row, o.metric));
  MESSAGE("tip-off of sat_a: nominal " << one.trace[0].value << ", campaign of 40 worst " << mc_worst
                                       << ", search of 40 worst " << best.value);
  CHECK(best.value > mc_worst);
}

TEST_CASE("mast worst: the worst case file reproduces its value under mast run") {
  const fs::path dir = test::fresh_dir("mc/worst_cli");
  const fs::path sc = dir / "scenario.json";
  test::write_text(sc, scenario_json(25.0));
  const test::CliResult r = test::run_mast("worst " + test::sh_quote(sc.string()) +
                                               " --metric max_tip_off_rate_dps --evaluations 12 --seed 2 --threads 2 --out " +
                                               test::sh_quote((dir / "w").string()),
                                           dir);
  MESSAGE(r.out << r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json s = nlohmann::json::parse(test::read_text(dir / "w" / "worst_summary.json"));
  CHECK(s["evaluations"] == 12);
  CHECK(s["limit"] == 2.0);
  const double worst = s["worst_value"];
  const test::CliResult run = test::run_mast("run " + test::sh_quote((dir / "w" / "worst_case.json").string()) +
                                                 " --quiet --out " + test::sh_quote((dir / "run").string()),
                                             dir);
  REQUIRE(run.status == 0);
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(dir / "run" / "summary.json"));
  bool found = false;
  for (const auto& q : summary["requirements"])
    if (q["requirement"] == "max_tip_off_rate_dps") {
      found = true;
      CHECK(q["worst_value"].get<double>() == worst);  // bit for bit
    }
  CHECK(found);
  // the trace has one row per evaluation and a column per searched value
  const std::string trace = test::read_text(dir / "w" / "worst_trace.csv");
  CHECK(std::count(trace.begin(), trace.end(), '\n') == 13);
  CHECK(trace.find("sat_a.f_max_n[0]") != std::string::npos);
  // --from: the starts begin at a campaign's worst runs for the metric (the first evaluation
  // of start 0 is the worst run's point)
  REQUIRE(test::mast_exit_status("mc " + test::sh_quote(sc.string()) + " --runs 4 --seed 9 --threads 2 --out " +
                                 test::sh_quote((dir / "mc").string())) == 0);
  const test::CliResult f = test::run_mast("worst " + test::sh_quote(sc.string()) +
                                               " --metric tip_off --evaluations 6 --threads 2 --from " +
                                               test::sh_quote((dir / "mc").string()) + " --out " +
                                               test::sh_quote((dir / "wf").string()),
                                           dir);
  REQUIRE(f.status == 0);
  const nlohmann::json sf = nlohmann::json::parse(test::read_text(dir / "wf" / "worst_summary.json"));
  CHECK(sf["started_from"].get<std::string>().find("run ") != std::string::npos);
  const RunsTable mc = read_runs_csv((dir / "mc" / "runs.csv").string());
  const MetricSpec tip = *parse_metric("tip_off");
  double mc_worst = 0.0;
  for (const auto& row : mc.rows) mc_worst = std::max(mc_worst, metric_value(mc.header, row, tip));
  const RunsTable tr = read_runs_csv((dir / "wf" / "worst_trace.csv").string());
  REQUIRE(!tr.rows.empty());
  // the campaign run re-evaluated from its file: the same tip-off within rounding of z
  CHECK(std::strtod(tr.rows[0][5].c_str(), nullptr) == doctest::Approx(mc_worst).epsilon(1e-6));
  CHECK(sf["worst_value"].get<double>() >= std::strtod(tr.rows[0][5].c_str(), nullptr));
  // another scenario's campaign is refused
  CHECK(test::mast_exit_status("worst " + test::sh_quote((dir / "w" / "worst_case.json").string()) +
                               " --metric tip_off --evaluations 4 --from " + test::sh_quote((dir / "mc").string()) +
                               " --out " + test::sh_quote((dir / "wx").string())) == 2);
  // bad input: an unknown metric is a usage error, an unknown target invalid input
  CHECK(test::mast_exit_status("worst " + test::sh_quote(sc.string()) + " --metric speed --evaluations 3") == 64);
  CHECK(test::mast_exit_status("worst " + test::sh_quote(sc.string()) + " --metric tip_off:nobody --evaluations 3 --out " +
                               test::sh_quote((dir / "x").string())) == 2);
}
