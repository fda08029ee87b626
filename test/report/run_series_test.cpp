// The stage and joint-load series of the run page (engine/report/run_series.cpp): every
// dropped sample is within the tolerance of the linear interpolation of the kept ones, the
// samples around the must-keep times stay, and the joint loads are grouped per payload.

#include "report/run_series.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace mast;
using json = nlohmann::json;

namespace {

// a linear interpolation of (t, v) at time x
double lerp_at(const json& t, const json& v, int stride, int comp, double x) {
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k].get<double>() >= x) {
      const double t0 = t[k - 1], t1 = t[k], u = t1 > t0 ? (x - t0) / (t1 - t0) : 0.0;
      const double a = v[(k - 1) * stride + comp], b = v[k * stride + comp];
      return a + u * (b - a);
    }
  return v[(t.size() - 1) * stride + comp];
}

}  // namespace

TEST_CASE("stage series: within 0.002 deg/s and 0.5 % of the torque, events kept") {
  report::Trajectory tr;
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.5 * k;
    tr.t_s.push_back(t);
    tr.stage_rate_dps.emplace_back(0.3 * std::sin(t / 40.0), 0.01 * t / 1000.0,
                                   t > 600 ? 0.2 : 0.0);
    tr.stage_torque_nm.emplace_back(t > 300 && t < 320 ? 5.0 : 0.0, std::cos(t / 15.0), 0.0);
  }
  const json page = json::parse("{" + report::stage_series_json(tr, {777.25}) + "}")["stage"];
  const json& t = page["t"];
  CHECK(t.size() < tr.t_s.size() / 2);
  CHECK(std::find(t.begin(), t.end(), 777.0) != t.end());
  CHECK(std::find(t.begin(), t.end(), 777.5) != t.end());
  double worst_rate = 0.0, worst_tq = 0.0;
  for (std::size_t k = 0; k < tr.t_s.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      worst_rate = std::max(worst_rate, std::abs(lerp_at(t, page["rate_dps"], 3, c, tr.t_s[k]) -
                                                 tr.stage_rate_dps[k][c]));
      worst_tq = std::max(worst_tq, std::abs(lerp_at(t, page["torque_nm"], 3, c, tr.t_s[k]) -
                                             tr.stage_torque_nm[k][c]));
    }
  CHECK(worst_rate <= 0.002 + 1e-5);      // the page keeps 5 decimals
  CHECK(worst_tq <= 0.005 * 5.0 + 1e-4);  // 0.5 % of the largest component, 4 decimals
  CHECK(report::stage_series_json(report::Trajectory{}, {}) == "\"stage\":null");
}

TEST_CASE("joint loads: per payload, in file order, within 1 % of the largest component") {
  const auto d = test::fresh_dir("report/run_series/joint_loads");
  std::ofstream f(d / "joint_loads.csv");
  f << "t_s,payload,joint_active,force_body_x_n,force_body_y_n,force_body_z_n,"
       "torque_interface_x_nm,torque_interface_y_nm,torque_interface_z_nm\n";
  for (int k = 0; k < 1000; ++k) {
    const double t = 100.0 + 0.001 * k;
    f << t << ",b_sat,1," << 40.0 * std::sin(t * 20) << ",0,-3,0,0," << 0.5 * k / 1000.0 << "\n";
    f << t << ",a_sat," << (k < 500 ? 1 : 0) << ",1,2," << (k < 500 ? 8.0 : 0.0) << ",0,0,0\n";
  }
  f.close();
  const json j = json::parse("{" + report::joint_loads_json((d / "joint_loads.csv").string()) +
                             "}")["joint_loads"];
  REQUIRE(j.size() == 2);
  CHECK(j[0]["payload"] == "b_sat");
  CHECK(j[1]["payload"] == "a_sat");
  CHECK(j[0]["t"].size() < 1000);
  CHECK(j[1]["t"].size() <= 6);  // two steps of a constant: the corners only
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double t = 100.0 + 0.001 * k;
    worst = std::max(
        worst, std::abs(lerp_at(j[0]["t"], j[0]["force_n"], 3, 0, t) - 40.0 * std::sin(t * 20)));
  }
  CHECK(worst <= 0.4 + 1e-3);
  CHECK(report::joint_loads_json((d / "none.csv").string()) == "\"joint_loads\":[]");
}
