#include "output/geometry_json.hpp"

#include <nlohmann/json.hpp>

#include "scenario/assembly.hpp"

namespace mast {

namespace {

using json = nlohmann::ordered_json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json shape_json(const Shape& s, const std::string& part, const std::string& part_kind) {
  json j;
  j["kind"] = shape_kind_name(s.kind);
  switch (s.kind) {
    case ShapeKind::kBox:
      j["size_m"] = vec(s.size_m);
      break;
    case ShapeKind::kCylinder:
    case ShapeKind::kHexPrism:
      j["radius_m"] = s.radius_m;
      j["height_m"] = s.height_m;
      break;
    case ShapeKind::kConeFrustum:
      j["radius_bottom_m"] = s.radius_bottom_m;
      j["radius_top_m"] = s.radius_top_m;
      j["height_m"] = s.height_m;
      break;
    case ShapeKind::kSphere:
      j["radius_m"] = s.radius_m;
      break;
    case ShapeKind::kConvexHull: {
      json pts = json::array();
      for (const Vec3& p : s.points_m) pts.push_back(vec(p));
      j["points_m"] = pts;
      break;
    }
  }
  const Quat& q = s.placement.quat_child_to_parent;
  j["pos_m"] = vec(s.placement.pos_m);
  j["quat_wxyz"] = json::array({q.w(), q.x(), q.y(), q.z()});
  j["part"] = part;
  j["part_kind"] = part_kind;
  return j;
}

}  // namespace

std::string geometry_json(const Simulation& sim) {
  const Scenario& sc = sim.scenario();
  json j;
  j["scenario"] = sc.name;
  j["collision"] = {{"threshold_m", sc.collision.threshold_m},
                    {"sphere_grace_period_s", sc.collision.sphere_grace_period_s},
                    {"sphere_growth_mps", sc.collision.sphere_growth_mps},
                    {"flyby_distance_m", sc.collision.flyby_distance_m},
                    {"report_distance_m", sc.collision.report_distance_m}};
  json bodies = json::array();
  for (int i = 0; i < sim.body_count(); ++i) {
    const BodyGeometry& g = sim.clearance().geometry(i);
    json b;
    b["name"] = sim.body_name(i);
    b["role"] = i == 0 ? "upper_stage" : "payload";
    b["cog_body_m"] = vec(g.cog_body_m);
    b["collision_radius_m"] = g.radius_m;
    b["mass_kg"] = sim.body_mass(i).mass_kg;
    json shapes = json::array();
    if (i == 0) {
      // the parts in upper_stage_shapes' order: core, modules, dispensers
      for (const Shape& s : sc.upper_stage.shapes)
        shapes.push_back(shape_json(s, sc.upper_stage.name, "core"));
      for (const ModuleSpec& m : sc.upper_stage.modules)
        for (const Shape& s : m.shapes) shapes.push_back(shape_json(placed(s, m.placement), m.name, m.kind));
      for (const DispenserSpec& d : sc.dispensers)
        for (const Shape& s : d.shapes) shapes.push_back(shape_json(placed(s, d.mount), d.name, "dispenser"));
    } else {
      const PayloadSpec& p = sc.payloads[static_cast<size_t>(i - 1)];
      b["dispenser"] = p.dispenser;
      b["attached"] = p.attachment.has_value();
      for (const Shape& s : g.shapes) shapes.push_back(shape_json(s, p.name, "payload"));
    }
    b["shapes"] = shapes;
    bodies.push_back(b);
  }
  j["bodies"] = bodies;
  return j.dump(1) + "\n";
}

}  // namespace mast
