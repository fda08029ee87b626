// Sensitivity: ranks with ties, Student's t significance against closed forms, Spearman's rho
// against the textbook formula, and on a campaign a decisive parameter ranks first while one
// that cannot matter stays near zero.

#include "mc/sensitivity.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "mc/campaign.hpp"
#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

using namespace mast;
namespace fs = std::filesystem;

TEST_CASE("sensitivity: average ranks, Student's t p-values, Spearman's rho") {
  CHECK(average_ranks({3.0, 1.0, 2.0, 2.0}) == std::vector<double>{4.0, 1.0, 2.5, 2.5});
  CHECK(average_ranks({5.0, 5.0, 5.0}) == std::vector<double>{2.0, 2.0, 2.0});
  // df = 1 is the Cauchy distribution: P(|T| >= t) = 1 - (2/pi) atan(t)
  for (double t : {0.3, 1.0, 4.0})
    CHECK(student_t_two_sided_p(t, 1.0) == doctest::Approx(1.0 - 2.0 / M_PI * std::atan(t)).epsilon(1e-12));
  // df = 2: P(|T| >= t) = 1 - t / sqrt(2 + t^2)
  CHECK(student_t_two_sided_p(1.5, 2.0) == doctest::Approx(1.0 - 1.5 / std::sqrt(4.25)).epsilon(1e-12));
  // the tabulated 97.5% quantile of t with 10 degrees of freedom, 2.228139
  CHECK(student_t_two_sided_p(2.228139, 10.0) == doctest::Approx(0.05).epsilon(1e-5));
  CHECK(student_t_two_sided_p(0.0, 7.0) == doctest::Approx(1.0));
  // without ties, rho = 1 - 6 sum d^2 / (n (n^2 - 1))
  const std::vector<double> x = {1.1, 2.5, 0.3, 4.0, 3.3, 9.0, 7.7, 5.2};
  const std::vector<double> y = {10, 30, 20, 50, 70, 60, 80, 40};
  const std::vector<double> rx = average_ranks(x), ry = average_ranks(y);
  double d2 = 0.0;
  for (size_t i = 0; i < x.size(); ++i) d2 += (rx[i] - ry[i]) * (rx[i] - ry[i]);
  const double n = static_cast<double>(x.size());
  const RankCorrelation c = spearman(x, y);
  CHECK(c.defined);
  CHECK(c.rho == doctest::Approx(1.0 - 6.0 * d2 / (n * (n * n - 1.0))).epsilon(1e-12));
  // a monotone transform does not change it; a reversed one flips its sign
  std::vector<double> cubed, reversed;
  for (double v : x) cubed.push_back(v * v * v), reversed.push_back(-std::exp(v));
  CHECK(spearman(x, cubed).rho == doctest::Approx(1.0));
  CHECK(spearman(x, cubed).p == 0.0);
  CHECK(spearman(x, reversed).rho == doctest::Approx(-1.0));
  // a constant sample has no rank correlation
  CHECK_FALSE(spearman(x, std::vector<double>(x.size(), 2.0)).defined);
}

TEST_CASE("sensitivity: the spring force that sets a separation velocity ranks first") {
  const fs::path dir = test::fresh_dir("mc/sensitivity");
  // sat_a's springs set its separation velocity; nano_b leaves 10 s later and cannot change it
  const std::string disp = R"([
    {"target": "*", "parameter": "mass_kg", "sigma": 0.005, "relative": true},
    {"target": "sat_a", "parameter": "f_max_n", "sigma": 0.1, "relative": true},
    {"target": "nano_b", "parameter": "f_k_n", "sigma": 0.1, "relative": true}])";
  nlohmann::json j = nlohmann::json::parse(test::small_campaign_scenario_json(disp, 30.0));
  j["requirements"] = {{"min_separation_velocity_mps", 0.1}};
  const LoadResult r = load_scenario_text(j.dump());
  REQUIRE(r.ok());
  CampaignOptions o;
  o.scenario_path = "(test)";
  o.seed = 21;
  o.run_end = 40;
  o.threads = 2;
  o.out_dir = (dir / "c").string();
  run_campaign(r.scenario, o);
  const nlohmann::json s = nlohmann::json::parse(test::read_text(dir / "c" / "mc_summary.json"));
  REQUIRE(s.contains("sensitivity"));
  const nlohmann::json* sat = nullptr;
  for (const auto& m : s["sensitivity"]["metrics"])
    if (m["metric"] == "min_separation_velocity_mps" && m["target"] == "sat_a") sat = &m;
  REQUIRE(sat != nullptr);
  const auto& ps = (*sat)["parameters"];
  REQUIRE(ps.size() >= 2);
  MESSAGE(ps.dump(1));
  // first and second: the two springs of sat_a, positively, significant
  for (int k = 0; k < 2; ++k) {
    CHECK(ps[k]["parameter"].get<std::string>().rfind("sat_a.f_max_n[", 0) == 0);
    CHECK(ps[k]["rho"].get<double>() > 0.5);
    CHECK(ps[k]["p"].get<double>() < 1e-3);
  }
  // nano_b's spring: near zero (|rho| < 2.5 / sqrt(n - 1) ~ 0.4), not significant at 1%
  const nlohmann::json* nano = nullptr;
  for (const auto& p : ps)
    if (p["parameter"] == "nano_b.f_k_n[0]") nano = &p;
  REQUIRE(nano != nullptr);  // six drawn values: all are listed
  {
    CHECK(std::abs((*nano)["rho"].get<double>()) < 0.4);
    CHECK((*nano)["p"].get<double>() > 0.01);
  }
  // the run-level metric lists every drawn value
  for (const auto& m : s["sensitivity"]["metrics"])
    if (m["target"] == "worst") CHECK(m["parameters"].size() == s["sensitivity"]["parameters"]);
}
