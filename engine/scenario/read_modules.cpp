// Readers of geometry, upper-stage modules and the routing section (paper §3.3, Fig. 15).

#include <cmath>
#include <map>

#include "scenario/assembly.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/names.hpp"
#include "scenario/read_sections.hpp"

namespace mast::detail {

using nlohmann::json;

namespace {

std::string fmtn(double v) { return format_number(v); }

void read_shape(JsonObject& o, Shape& s) {
  static const std::map<std::string, ShapeKind> kinds = {
      {"box", ShapeKind::kBox},           {"cylinder", ShapeKind::kCylinder},
      {"hex_prism", ShapeKind::kHexPrism}, {"cone_frustum", ShapeKind::kConeFrustum},
      {"sphere", ShapeKind::kSphere},     {"convex_hull", ShapeKind::kConvexHull}};
  const auto type = o.string("type", true);
  bool known = false;
  if (type) {
    auto it = kinds.find(*type);
    if (it == kinds.end()) {
      o.error("type", "must be one of box, cylinder, hex_prism, cone_frustum, sphere, "
                      "convex_hull (got \"" + *type + "\")");
    } else {
      s.kind = it->second;
      known = true;
    }
  }
  s.placement.pos_m = o.vec3("pos_m", false).value_or(Vec3::Zero());
  s.placement.quat_child_to_parent = o.quat_wxyz("quat_wxyz", false).value_or(Quat::Identity());
  // each type reads its own size keys; the others are unknown there
  if (known) {
    switch (s.kind) {
      case ShapeKind::kBox:
        s.size_m = o.vec3("size_m", true).value_or(Vec3::Ones());
        break;
      case ShapeKind::kSphere:
        s.radius_m = o.number("radius_m", true).value_or(1.0);
        break;
      case ShapeKind::kCylinder:
      case ShapeKind::kHexPrism:
        s.radius_m = o.number("radius_m", true).value_or(1.0);
        s.height_m = o.number("height_m", true).value_or(1.0);
        break;
      case ShapeKind::kConeFrustum:
        s.radius_bottom_m = o.number("radius_bottom_m", true).value_or(1.0);
        s.radius_top_m = o.number("radius_top_m", true).value_or(1.0);
        s.height_m = o.number("height_m", true).value_or(1.0);
        break;
      case ShapeKind::kConvexHull:
        if (const json* pts = o.array("points_m", true)) {
          for (size_t k = 0; k < pts->size(); ++k) {
            const json& p = (*pts)[k];
            if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
                !p[2].is_number()) {
              o.error("points_m", "point " + std::to_string(k) + " must be an array of 3 numbers");
              continue;
            }
            s.points_m.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
          }
        }
        break;
    }
    const std::string bad = shape_violation(s);
    if (!bad.empty()) o.error("", bad);
  }
  o.finish();
}

void read_point(JsonObject& o, AttachmentPointSpec& p) {
  const auto name = o.string("name", true);
  check_name(o, "name", name);
  p.name = name.value_or("");
  p.pos_m = o.vec3("pos_m", true).value_or(Vec3::Zero());
  if (const auto n = o.vec3("normal", true)) {
    if (!(n->norm() > 1e-9))
      o.error("normal", "must be a non-zero vector");
    else
      p.normal = n->normalized();
  }
  const auto r = o.number("interface_radius_m", false);
  if (o.check_positive("interface_radius_m", r) && r) p.interface_radius_m = *r;
  o.finish();
}

const ModuleSpec* find_module(const UpperStageSpec& us, const std::string& name) {
  for (const ModuleSpec& m : us.modules)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace

void read_shapes(const json* arr, const std::string& path, Diagnostics& diag,
                 std::vector<Shape>& out) {
  if (arr == nullptr) return;
  if (arr->size() > kMaxShapesPerBody) {
    // the overlap check at t = 0 and the clearance monitor compare shapes pairwise
    diag.add(path, "holds " + std::to_string(arr->size()) + " shapes; at most " +
                       std::to_string(kMaxShapesPerBody) + " are allowed per body");
    return;
  }
  for (size_t i = 0; i < arr->size(); ++i) {
    JsonObject o((*arr)[i], path + "/" + std::to_string(i), diag);
    Shape s;
    if (o.valid()) read_shape(o, s);
    out.push_back(s);
  }
}

void read_modules(JsonObject& us_obj, UpperStageSpec& us) {
  const json* arr = us_obj.array("modules", false);
  if (arr == nullptr) return;
  Diagnostics& diag = us_obj.diagnostics();
  std::map<std::string, size_t> names;
  static const std::set<std::string> kinds = {"adapter", "hex", "plate", "column", "tower",
                                              "generic"};
  for (size_t i = 0; i < arr->size(); ++i) {
    const std::string path = us_obj.path_of("modules") + "/" + std::to_string(i);
    JsonObject o((*arr)[i], path, diag);
    ModuleSpec m;
    if (o.valid()) {
      const auto name = o.string("name", true);
      check_name(o, "name", name);
      m.name = name.value_or("");
      if (!m.name.empty() && !names.emplace(m.name, i).second)
        o.error("name", "duplicate module name \"" + m.name + "\"");
      const auto kind = o.string("kind", false);
      m.kind = kind.value_or("generic");
      if (!kinds.count(m.kind))
        o.error("kind", "must be one of adapter, hex, plate, column, tower, generic (got \"" +
                            m.kind + "\")");
      read_mass_properties(o, m.mass);
      JsonObject pl = o.object("placement", false);
      m.placement.pos_m = pl.vec3("pos_us_m", false).value_or(Vec3::Zero());
      m.placement.quat_child_to_parent =
          pl.quat_wxyz("quat_module_to_us_wxyz", false).value_or(Quat::Identity());
      pl.finish();
      read_shapes(o.array("shapes", false), o.path_of("shapes"), diag, m.shapes);
      if (const json* pts = o.array("attachment_points", false)) {
        std::map<std::string, size_t> pnames;
        for (size_t k = 0; k < pts->size(); ++k) {
          JsonObject po((*pts)[k], o.path_of("attachment_points") + "/" + std::to_string(k), diag);
          AttachmentPointSpec p;
          if (po.valid()) read_point(po, p);
          if (!p.name.empty() && !pnames.emplace(p.name, k).second)
            po.error("name", "duplicate attachment point \"" + p.name + "\" in module \"" +
                                 m.name + "\"");
          m.points.push_back(p);
        }
      }
      o.finish();
    }
    us.modules.push_back(m);
  }
}

RoutingTable read_routing(const json* obj, Diagnostics& diag, const UpperStageSpec& us) {
  RoutingTable t;
  if (obj == nullptr) return t;
  JsonObject o(*obj, "/routing", diag);
  if (!o.valid()) return t;
  auto read_entries = [&](const char* section, const char* who, std::map<std::string, Route>& out) {
    const json* arr = o.array(section, false);
    if (arr == nullptr) return;
    for (size_t i = 0; i < arr->size(); ++i) {
      const std::string path = o.path_of(section) + "/" + std::to_string(i);
      JsonObject e((*arr)[i], path, diag);
      if (!e.valid()) continue;
      const auto name = e.string(who, true);
      const auto module = e.string("module", true);
      const auto point = e.string("point", true);
      e.finish();
      if (!name || !module || !point) continue;
      Route r;
      r.path = path;
      r.module = *module;
      r.point = *point;
      // an invalid route stays in the table (invalid), so the payload is not also reported as
      // having no attachment
      if (!out.emplace(*name, r).second) {
        e.error(who, std::string("\"") + *name + "\" is routed twice");
        continue;
      }
      Route& stored = out[*name];
      const ModuleSpec* m = find_module(us, *module);
      if (m == nullptr) {
        std::string known;
        for (const ModuleSpec& x : us.modules) known += (known.empty() ? "" : ", ") + x.name;
        e.error("module", "unknown module \"" + *module + "\" (modules: " +
                              (known.empty() ? "none" : known) + ")");
        continue;
      }
      const AttachmentPointSpec* pt = nullptr;
      std::string known;
      for (const AttachmentPointSpec& x : m->points) {
        if (x.name == *point) pt = &x;
        known += (known.empty() ? "" : ", ") + x.name;
      }
      if (pt == nullptr) {
        e.error("point", "unknown attachment point \"" + *point + "\" of module \"" + *module +
                             "\" (points: " + (known.empty() ? "none" : known) + ")");
        continue;
      }
      stored.resolved = resolve_point(*m, *pt);
      stored.valid = true;
    }
  };
  read_entries("payloads", "payload", t.payloads);
  read_entries("dispensers", "dispenser", t.dispensers);
  o.finish();
  // one body per point
  std::map<std::pair<std::string, std::string>, std::string> used;
  for (auto* table : {&t.dispensers, &t.payloads}) {
    for (const auto& [name, r] : *table) {
      if (!r.valid) continue;
      auto [it, inserted] = used.emplace(std::pair(r.module, r.point), name);
      if (!inserted)
        diag.add(r.path, "attachment point \"" + r.point + "\" of module \"" + r.module +
                             "\" is already taken by \"" + it->second + "\"");
    }
  }
  return t;
}

void check_routes_used(const RoutingTable& t, const Scenario& sc, Diagnostics& diag) {
  for (const auto& [name, r] : t.payloads) {
    bool found = false;
    for (const PayloadSpec& p : sc.payloads) found |= p.name == name;
    if (!found) diag.add(r.path + "/payload", "unknown payload \"" + name + "\"");
  }
  for (const auto& [name, r] : t.dispensers) {
    bool found = false;
    for (const DispenserSpec& d : sc.dispensers) found |= d.name == name;
    if (!found) diag.add(r.path + "/dispenser", "unknown dispenser \"" + name + "\"");
  }
}

void check_overlaps(const Scenario& sc, Diagnostics& diag) {
  // at t = 0 no payload may overlap the structure or another payload by more than this
  constexpr double kTolerance_m = 1e-3;
  const std::vector<Shape> structure = upper_stage_shapes(sc);
  struct Placed {
    size_t payload;
    Shape shape;
  };
  std::vector<Placed> parts;
  for (size_t i = 0; i < sc.payloads.size(); ++i) {
    const PayloadSpec& p = sc.payloads[i];
    if (!p.attachment) continue;
    const Placement pl = attached_placement(*p.attachment);
    for (const Shape& s : p.shapes) parts.push_back({i, placed(s, pl)});
  }
  auto overlap = [&](const Shape& a, const Shape& b) {
    const PlacedShape pa{&a, a.placement.pos_m, a.placement.quat_child_to_parent};
    const PlacedShape pb{&b, b.placement.pos_m, b.placement.quat_child_to_parent};
    const double ra = shape_bounding_radius(a), rb = shape_bounding_radius(b);
    if ((pa.pos_m - pb.pos_m).norm() > ra + rb) return 0.0;
    if (!shapes_intersect(pa, pb)) return 0.0;
    const Penetration pen = shapes_penetration(pa, pb);
    return pen.intersecting ? pen.depth_m : 0.0;
  };
  std::set<std::pair<size_t, size_t>> reported;
  for (size_t a = 0; a < parts.size(); ++a) {
    const size_t ia = parts[a].payload;
    const std::string path = "/payloads/" + std::to_string(ia);
    if (!reported.count({ia, ia})) {
      for (const Shape& s : structure) {
        const double d = overlap(parts[a].shape, s);
        if (d > kTolerance_m) {
          diag.add(path, "payload \"" + sc.payloads[ia].name +
                             "\" overlaps the upper stage's structure at t = 0 (by " + fmtn(d) +
                             " m)");
          reported.insert({ia, ia});
          break;
        }
      }
    }
    for (size_t b = a + 1; b < parts.size(); ++b) {
      const size_t ib = parts[b].payload;
      if (ia == ib || reported.count({ia, ib})) continue;
      const double d = overlap(parts[a].shape, parts[b].shape);
      if (d > kTolerance_m) {
        diag.add(path, "payload \"" + sc.payloads[ia].name + "\" overlaps payload \"" +
                           sc.payloads[ib].name + "\" at t = 0 (by " + fmtn(d) + " m)");
        reported.insert({ia, ib});
      }
    }
  }
}

}  // namespace mast::detail
