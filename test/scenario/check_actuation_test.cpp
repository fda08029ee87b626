// The separation step must resolve every spring (engine/scenario/check_actuation.cpp): the
// stroke duration against the analytic k = 0 case and an independent numerical integration,
// and the rule that refuses a stroke ending within a few steps.

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/load_scenario.hpp"
#include "scenario/read_sections.hpp"
#include "test_support.hpp"

namespace {

using nlohmann::json;

// time for m x'' = F - k x to carry x from 0 (at rest) to L, by RK4 with a small step and a
// linear interpolation of the crossing
double integrated_stroke_s(double f, double k, double L, double m) {
  const double period = k > 0.0 ? 2.0 * M_PI * std::sqrt(m / k) : 1e300;
  const double t_guess = std::min(std::sqrt(2.0 * m * L / f), period / 4.0);
  const double h = t_guess / 2e5;
  double x = 0.0, v = 0.0, t = 0.0;
  auto acc = [&](double xx) { return (f - k * xx) / m; };
  while (x < L) {
    const double x0 = x;
    const double k1x = v, k1v = acc(x);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x);
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
    if (x >= L) return t - h + h * (L - x0) / (x - x0);
  }
  return t;
}

}  // namespace

TEST_CASE("check_actuation: stroke duration, analytic and integrated") {
  using mast::detail::stroke_duration_s;
  // k = 0: constant force, x = F t^2 / (2 m)
  CHECK(stroke_duration_s(1e9, 0.0, 0.1, 250.0) == doctest::Approx(std::sqrt(2 * 250 * 0.1 / 1e9)).epsilon(1e-12));
  // springs of the shipped scenarios and extremes of k L / F (up to 1: the force reaches 0 at L)
  struct Case { double f, k, L, m; };
  for (const Case& c : {Case{300, 2000, 0.06, 60}, Case{40, 100, 0.1, 4}, Case{200, 1000, 0.05, 20},
                        Case{100, 999.9, 0.1, 10}, Case{1, 1e-7, 0.1, 1}}) {
    INFO("F " << c.f << " k " << c.k << " L " << c.L << " m " << c.m);
    CHECK(stroke_duration_s(c.f, c.k, c.L, c.m) ==
          doctest::Approx(integrated_stroke_s(c.f, c.k, c.L, c.m)).epsilon(1e-5));
  }
}

TEST_CASE("check_actuation: a stroke that ends within a few separation steps is refused") {
  json j = json::parse(mast::test::read_text(std::filesystem::path(MAST_SOURCE_DIR) / "scenarios" /
                                             "single_separation.json"));
  // the spring: 1e8 J over 0.1 m, which the midpoint rule turned into 196 m/s
  j.erase("dispersions");  // they disperse the cosine springs
  j["payloads"][0]["separation"]["actuators"] =
      json::array({{{"model", "stroke"}, {"f_k_n", 1e9}, {"k_npm", 0}, {"stroke_m", 0.1}}});
  const mast::LoadResult bad = mast::load_scenario_text(j.dump());
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.errors[0].path == "/simulation/step/separation_dt_s");
  CHECK(bad.errors[0].message.find("must resolve every stroke in at least 10 steps") == 0);
  // the step it proposes is accepted
  const auto use = bad.errors[0].message.find("(use <= ");
  REQUIRE(use != std::string::npos);
  const double proposed = std::stod(bad.errors[0].message.substr(use + 8));
  j["simulation"]["step"]["separation_dt_s"] = proposed;
  const mast::LoadResult good = mast::load_scenario_text(j.dump());
  CHECK_MESSAGE(good.ok(), (good.errors.empty() ? "" : good.errors[0].message));
}
