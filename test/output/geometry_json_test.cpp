// geometry.json (docs/report.md): every body with its shapes as the scenario gives them, and a
// collision radius that encloses them (checked here from the shapes' own extents).

#include "output/geometry_json.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/load_scenario.hpp"

using namespace mast;
using nlohmann::json;

namespace {

Vec3 vec(const json& a) { return Vec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>()); }

// the farthest point of a box, cylinder, prism, frustum, sphere or hull from p (body frame),
// from the shape's description in geometry.json alone: corners of its bounding shape
double farthest_from(const json& s, const Vec3& p) {
  const Vec3 c = vec(s["pos_m"]);
  const auto& q = s["quat_wxyz"];
  const Quat rot(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
  const std::string kind = s["kind"];
  std::vector<Vec3> pts;
  if (kind == "box") {
    const Vec3 h = 0.5 * vec(s["size_m"]);
    for (int i = 0; i < 8; ++i)
      pts.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  } else if (kind == "sphere") {
    return (c - p).norm() + s["radius_m"].get<double>();
  } else if (kind == "convex_hull") {
    for (const auto& v : s["points_m"]) pts.push_back(vec(v));
  } else {
    // cylinder, hex prism, cone frustum: axis along z, half height each way; rim points
    const double h = 0.5 * s["height_m"].get<double>();
    const double rb = s.contains("radius_bottom_m") ? s["radius_bottom_m"].get<double>()
                                                    : s["radius_m"].get<double>();
    const double rt = s.contains("radius_top_m") ? s["radius_top_m"].get<double>() : rb;
    // (a hexagonal prism's radius is its vertices', the first on +x: the multiples of 60 deg)
    const int n = kind == "hex_prism" ? 6 : 72;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * M_PI * k / n;
      pts.emplace_back(rb * std::cos(a), rb * std::sin(a), -h);
      pts.emplace_back(rt * std::cos(a), rt * std::sin(a), h);
    }
  }
  double far = 0.0;
  for (const Vec3& v : pts) far = std::max(far, (c + rot * v - p).norm());
  return far;
}

}  // namespace

TEST_CASE("geometry.json: every body and shape of vega_ssms, radii enclosing the shapes") {
  const LoadResult r = load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/vega_ssms.json");
  REQUIRE(r.ok());
  const Scenario& sc = *r.scenario;
  Simulation sim(r.scenario);
  const json j = json::parse(geometry_json(sim));

  CHECK(j["scenario"] == sc.name);
  CHECK(j["collision"]["threshold_m"].get<double>() == sc.collision.threshold_m);
  CHECK(j["collision"]["report_distance_m"].get<double>() == sc.collision.report_distance_m);
  const json& bodies = j["bodies"];
  REQUIRE(bodies.size() == static_cast<size_t>(sim.body_count()));
  REQUIRE(bodies.size() == sc.payloads.size() + 1);

  // the upper stage: its core, every module's and every dispenser's shapes, tagged by part
  const json& us = bodies[0];
  CHECK(us["role"] == "upper_stage");
  size_t expected = sc.upper_stage.shapes.size();
  for (const ModuleSpec& m : sc.upper_stage.modules) expected += m.shapes.size();
  for (const DispenserSpec& d : sc.dispensers) expected += d.shapes.size();
  CHECK(us["shapes"].size() == expected);
  size_t dispenser_shapes = 0;
  for (const json& s : us["shapes"]) dispenser_shapes += s["part_kind"] == "dispenser";
  size_t given = 0;
  for (const DispenserSpec& d : sc.dispensers) given += d.shapes.size();
  CHECK(dispenser_shapes == given);

  for (size_t i = 0; i < bodies.size(); ++i) {
    const json& b = bodies[i];
    INFO("body " << b["name"].get<std::string>());
    CHECK(b["name"] == sim.body_name(static_cast<int>(i)));
    if (i > 0) {
      const PayloadSpec& p = sc.payloads[i - 1];
      CHECK(b["role"] == "payload");
      CHECK(b["mass_kg"].get<double>() == p.mass.mass_kg);
      CHECK(b["attached"].get<bool>() == p.attachment.has_value());
      CHECK(b["shapes"].size() == p.shapes.size());
    }
    // the collision sphere about the CoG encloses every shape (to rounding; a round rim is
    // sampled every 5 deg, inside the true rim)
    const Vec3 cog = vec(b["cog_body_m"]);
    const double radius = b["collision_radius_m"].get<double>();
    double far = 0.0;
    for (const json& s : b["shapes"]) {
      const auto& q = s["quat_wxyz"];
      CHECK(std::abs(std::hypot(std::hypot(q[0].get<double>(), q[1].get<double>()),
                                std::hypot(q[2].get<double>(), q[3].get<double>())) -
                     1.0) < 1e-12);
      far = std::max(far, farthest_from(s, cog));
    }
    CHECK(far <= radius + 1e-9);
    // and it is tight: the bound (offset + each shape's own radius, SCHEMA.md) is within 2 % of
    // the farthest point (1.3 % for the upper stage, whose parts are offset)
    CHECK(far > 0.98 * radius);
  }
}
