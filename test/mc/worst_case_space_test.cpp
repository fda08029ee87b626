// The space of the worst-case search (mc/worst_case_space.cpp): a point written as a scenario
// file loads to exactly the intended values, the draws' rules bound the box and an unphysical
// inertia is scaled back, a campaign run's draws map back to its point, a time set by a
// sequence becomes the payload's own, and the axes of named bodies and the axes' values.

#include "mc/worst_case_space.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "core/constants.hpp"
#include "dynamics/mass_properties.hpp"
#include "mc/dispersion.hpp"
#include "mc/worst_case_scenario.hpp"
#include "scenario/dispersion_names.hpp"
#include "scenario/load_scenario.hpp"

using namespace mast;

namespace {
std::string scenario_json(double t_end_s = 30.0) { return test::worst_case_scenario_json(t_end_s); }
std::shared_ptr<const Scenario> load(const std::string& text) { return test::load_or_fail(text); }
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

TEST_CASE("worst-case space: the axes of named bodies, and the values at a point") {
  const std::string text = scenario_json();
  const auto sc = load(text);
  const SearchSpace space(sc, text, "");
  const auto& axes = space.axes();
  const std::vector<size_t> a = space.axes_of({"sat_a"});
  REQUIRE(!a.empty());
  for (size_t k = 0; k < a.size(); ++k) {
    CHECK(axes[a[k]].body == 1);
    if (k > 0) CHECK(a[k] > a[k - 1]);
  }
  size_t sat_axes = 0, both = 0;
  for (const SearchAxis& x : axes) {
    sat_axes += x.body == 1;
    both += x.body == 1 || x.body == 2;
  }
  CHECK(a.size() == sat_axes);
  CHECK(space.axes_of({"sat_a", "nano_b"}).size() == both);
  CHECK(space.axes_of({"nobody"}).empty());
  // nominal + sigma z, axis by axis
  std::vector<double> z(axes.size());
  for (size_t i = 0; i < z.size(); ++i) z[i] = 0.1 * static_cast<double>(i % 7) - 0.3;
  const std::vector<double> v = space.axis_values(z);
  REQUIRE(v.size() == axes.size());
  for (size_t i = 0; i < v.size(); ++i)
    CHECK(v[i] == doctest::Approx(axes[i].nominal + axes[i].sigma * z[i]).epsilon(1e-15));
  // the bounds: the entries' truncation (t_act_s at 2 sigma), 3 sigma elsewhere
  for (const SearchAxis& x : axes) {
    INFO(x.name);
    CHECK(x.sigma > 0.0);
    CHECK(x.bound == (x.parameter == DispersedParameter::kTActS ? 2.0 : 3.0));
  }
}
