// Readers of the separation sections: actuators, dispensers, separation sequences.

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenario/names.hpp"
#include "scenario/read_sections.hpp"
#include "scenario/validate.hpp"

namespace mast::detail {

using nlohmann::json;

namespace {

// an actuator must sit on the interface: within its radius of the attachment point, and on
// its plane within this tolerance
constexpr double kInterfacePlaneTolerance_m = 0.01;
using limits::kMaxImpulseDuration_s;

std::string fmtn(double v) { return format_number(v); }

void read_actuator(JsonObject& o, ActuatorSpec& a, const PayloadSpec& p) {
  const AttachmentSpec& att = *p.attachment;
  const auto model = o.string("model", true);
  bool model_known = false;
  if (model) {
    if (*model == "cosine")
      a.model = ActuatorModel::kCosine;
    else if (*model == "stroke")
      a.model = ActuatorModel::kStroke;
    else
      o.error("model", "must be \"cosine\" or \"stroke\" (got \"" + *model + "\")");
    model_known = *model == "cosine" || *model == "stroke";
  }
  a.pos_us_m = o.vec3("pos_us_m", false).value_or(att.point_us_m);
  const double radius = att.interface_radius_m;
  const Vec3 off = a.pos_us_m - att.point_us_m;
  const double along = off.dot(att.normal_us);
  const double across = (off - along * att.normal_us).norm();
  if (across > radius + 1e-12)
    o.error("pos_us_m", "is outside the interface: " + fmtn(across) +
                            " m from the attachment point, interface radius " + fmtn(radius) +
                            " m");
  else if (std::abs(along) > kInterfacePlaneTolerance_m)
    o.error("pos_us_m", "is off the interface plane by " + fmtn(along) + " m (tolerance " +
                            fmtn(kInterfacePlaneTolerance_m) + " m)");
  if (const auto d = o.vec3("direction_us", false)) {
    if (!(d->norm() > 1e-9))
      o.error("direction_us", "must be a non-zero vector");
    else if (d->normalized().dot(att.normal_us) <= 0.0)
      o.error("direction_us", "must push the payload outward (its dot product with the "
                              "attachment normal is <= 0)");
    else
      a.direction_us = d->normalized();
  } else {
    a.direction_us = att.normal_us;
  }
  // without a model the force keys cannot be checked (that error is reported already)
  if (!model_known) {
    for (const char* key : {"k_npm", "f_max_n", "release_mass_kg", "t_impulse_s", "f_k_n",
                            "stroke_m"})
      o.number(key, false);
    o.finish();
    return;
  }
  // the keys of both models are known; those of the other model are errors
  const bool cosine = a.model == ActuatorModel::kCosine;
  const auto k = o.number("k_npm", true);
  if (k) {
    if (cosine ? !(*k > 0.0) : !(*k >= 0.0))
      o.error("k_npm", std::string("must be ") + (cosine ? "> 0" : ">= 0") + " (got " + fmtn(*k) +
                           ")");
    else
      a.k_npm = *k;
  }
  auto only_for = [&](const char* key, bool allowed, const char* which) {
    if (!allowed && o.has(key)) o.error(key, std::string("applies to ") + which + " actuators only");
    return allowed;
  };
  if (only_for("f_max_n", cosine, "cosine") && cosine) {
    const auto f = o.number("f_max_n", true);
    if (o.check_positive("f_max_n", f) && f) a.f_max_n = *f;
  } else {
    o.number("f_max_n", false);
  }
  if (only_for("release_mass_kg", cosine, "cosine")) {
    const auto m = o.number("release_mass_kg", false);
    a.release_mass_kg = p.mass.mass_kg;
    if (o.check_positive("release_mass_kg", m) && m) a.release_mass_kg = *m;
  } else {
    o.number("release_mass_kg", false);
  }
  if (only_for("t_impulse_s", cosine, "cosine")) {
    const auto t = o.number("t_impulse_s", false);
    const double quarter =
        a.k_npm > 0.0 ? 0.5 * kPi * std::sqrt(a.release_mass_kg / a.k_npm) : 0.0;
    a.t_impulse_s = quarter;
    if (o.check_positive("t_impulse_s", t) && t) a.t_impulse_s = *t;
    if (t && quarter > 0.0 && *t > quarter * (1.0 + 1e-9))
      o.error("t_impulse_s", "is longer than a quarter period pi/2 sqrt(m/k) = " + fmtn(quarter) +
                                 " s: beyond it F_max cos(sqrt(k/m) t) is negative (the spring "
                                 "would pull)");
    else if (a.t_impulse_s > kMaxImpulseDuration_s)
      o.error("t_impulse_s", "impulse lasts " + fmtn(a.t_impulse_s) + " s, more than " +
                                 fmtn(kMaxImpulseDuration_s) + " s (check k_npm)");
  } else {
    o.number("t_impulse_s", false);
  }
  if (only_for("f_k_n", !cosine, "stroke") && !cosine) {
    const auto f = o.number("f_k_n", true);
    if (o.check_positive("f_k_n", f) && f) a.f_k_n = *f;
  } else {
    o.number("f_k_n", false);
  }
  if (only_for("stroke_m", !cosine, "stroke") && !cosine) {
    const auto l = o.number("stroke_m", true);
    if (o.check_positive("stroke_m", l) && l) a.stroke_m = *l;
    if (a.f_k_n > 0.0 && a.stroke_m > 0.0 && a.f_k_n - a.k_npm * a.stroke_m < 0.0)
      o.error("stroke_m", "the spring force F_k - k L_f would be negative at the end of the "
                          "stroke (" + fmtn(a.f_k_n - a.k_npm * a.stroke_m) + " N)");
  } else {
    o.number("stroke_m", false);
  }
  o.finish();
}

}  // namespace

bool read_separation(JsonObject& sep, PayloadSpec& p, const UpperStageSpec& us) {
  SeparationSpec& s = p.separation;
  const auto t_sep = sep.number("t_sep_s", false);
  if (t_sep) {
    if (!(*t_sep >= 0.0))
      sep.error("t_sep_s", "must be >= 0 (got " + fmtn(*t_sep) + ")");
    else
      s.t_sep_s = *t_sep;
  }
  const auto t_act = sep.number("t_act_s", false);
  if (sep.check_non_negative("t_act_s", t_act) && t_act) s.t_act_s = *t_act;
  // longitudinal or lateral: from the attachment normal and the upper stage's long axis
  const double along = std::abs(p.attachment->normal_us.dot(us.longitudinal_axis_body));
  const SeparationType derived =
      along >= std::cos(kPi / 4) ? SeparationType::kLongitudinal : SeparationType::kLateral;
  s.type = derived;
  if (const auto type = sep.string("type", false)) {
    if (*type != "longitudinal" && *type != "lateral") {
      sep.error("type", "must be \"longitudinal\" or \"lateral\" (got \"" + *type + "\")");
    } else {
      const SeparationType given =
          *type == "longitudinal" ? SeparationType::kLongitudinal : SeparationType::kLateral;
      if (given != derived)
        sep.error("type", "is \"" + *type + "\" but the attachment normal is " +
                              fmtn(std::acos(std::min(1.0, along)) * kRadToDeg) +
                              " deg from the upper stage's long axis (longitudinal: within 45 "
                              "deg)");
    }
  }
  if (const json* acts = sep.array("actuators", false)) {
    for (size_t k = 0; k < acts->size(); ++k) {
      JsonObject a((*acts)[k], sep.path_of("actuators") + "/" + std::to_string(k),
                   sep.diagnostics());
      ActuatorSpec spec;
      if (a.valid()) read_actuator(a, spec, p);
      s.actuators.push_back(spec);
    }
  }
  if (p.rail && s.actuators.empty())
    sep.error("actuators", "a CubeSat needs at least one actuator (the dispenser spring) to "
                           "leave its rail");
  sep.finish();
  // a t_sep_s that is present but broken counts as given: its error is reported already
  return sep.has("t_sep_s");
}

void read_dispensers(const json* arr, Diagnostics& diag, const RoutingTable& routes,
                     const UpperStageSpec& us, std::vector<DispenserSpec>& out) {
  if (arr == nullptr) return;
  std::map<std::string, size_t> names;
  for (size_t i = 0; i < arr->size(); ++i) {
    const std::string path = "/dispensers/" + std::to_string(i);
    JsonObject o((*arr)[i], path, diag);
    DispenserSpec d;
    if (o.valid()) {
      const auto name = o.string("name", true);
      check_name(o, "name", name);
      d.name = name.value_or("");
      if (!d.name.empty() && !names.emplace(d.name, i).second)
        o.error("name", "duplicate dispenser name \"" + d.name + "\"");
      read_mass_properties(o, d.mass);
      // mounted by routing (on a module's attachment point) or by an explicit pose
      auto route = routes.dispensers.find(d.name);
      if (route != routes.dispensers.end()) {
        if (o.has("mount"))
          o.error("mount", "dispenser \"" + d.name + "\" is routed (" + route->second.path +
                               "); give its mount there or here, not both");
        o.object("mount", false);
        const ResolvedPoint& rp = route->second.resolved;
        d.mount.pos_m = rp.pos_us_m;
        d.mount.quat_child_to_parent = frame_on_point(rp.normal_us, us.longitudinal_axis_body);
        d.route_module = route->second.module;
        d.route_point = route->second.point;
      } else {
        JsonObject mount = o.object("mount", true);
        d.mount.pos_m = mount.vec3("pos_us_m", true).value_or(Vec3::Zero());
        d.mount.quat_child_to_parent =
            mount.quat_wxyz("quat_dispenser_to_us_wxyz", false).value_or(Quat::Identity());
        mount.finish();
      }
      read_shapes(o.array("shapes", false), o.path_of("shapes"), diag, d.shapes);
      if (const auto axis = o.vec3("rail_axis", false)) {
        if (!(axis->norm() > 1e-9))
          o.error("rail_axis", "must be a non-zero vector");
        else
          d.rail_axis = axis->normalized();
      }
      const auto len = o.number("rail_length_m", true);
      if (o.check_positive("rail_length_m", len) && len) d.rail_length_m = *len;
      if (const json* slots = o.array("slots_m", true)) {
        if (slots->empty()) o.error("slots_m", "needs at least one slot");
        for (size_t k = 0; k < slots->size(); ++k) {
          const json& s = (*slots)[k];
          const std::string sp = o.path_of("slots_m") + "/" + std::to_string(k);
          if (!s.is_array() || s.size() != 3 || !s[0].is_number() || !s[1].is_number() ||
              !s[2].is_number()) {
            diag.add(sp, "must be an array of 3 numbers");
            d.slots_m.emplace_back(Vec3::Zero());
            continue;
          }
          d.slots_m.emplace_back(s[0].get<double>(), s[1].get<double>(), s[2].get<double>());
        }
      }
      o.finish();
    }
    out.push_back(d);
  }
}

void read_routed_attachment(JsonObject* a, const Route& r, const UpperStageSpec& us,
                            PayloadSpec& p) {
  AttachmentSpec spec;
  spec.point_us_m = r.resolved.pos_us_m;
  spec.normal_us = r.resolved.normal_us;
  spec.interface_radius_m = r.resolved.interface_radius_m;
  spec.quat_payload_to_us = frame_on_point(spec.normal_us, us.longitudinal_axis_body);
  if (a != nullptr && a->valid()) {
    for (const char* k : {"point_us_m", "normal_us"})
      if (a->has(k))
        a->error(k, "payload \"" + p.name + "\" is routed (" + r.path +
                        "); its attachment point comes from the module");
    a->vec3("point_us_m", false);
    a->vec3("normal_us", false);
    spec.interface_payload_m = a->vec3("interface_payload_m", false).value_or(Vec3::Zero());
    spec.quat_payload_to_us =
        a->quat_wxyz("quat_payload_to_us_wxyz", false).value_or(spec.quat_payload_to_us);
    const auto radius = a->number("interface_radius_m", false);
    if (a->check_positive("interface_radius_m", radius) && radius)
      spec.interface_radius_m = *radius;
    a->finish();
  }
  p.attachment = spec;
  p.route_module = r.module;
  p.route_point = r.point;
}

void read_dispenser_ref(JsonObject& o, const std::vector<DispenserSpec>& dispensers,
                        PayloadSpec& p) {
  const auto name = o.string("name", true);
  const auto slot = o.integer("slot", true);
  const Vec3 iface = o.vec3("interface_payload_m", false).value_or(Vec3::Zero());
  const Quat q_pd =
      o.quat_wxyz("quat_payload_to_dispenser_wxyz", false).value_or(Quat::Identity());
  o.finish();
  if (!name || !slot) return;
  const DispenserSpec* d = nullptr;
  std::string known;
  for (const DispenserSpec& x : dispensers) {
    if (x.name == *name) d = &x;
    known += (known.empty() ? "" : ", ") + x.name;
  }
  if (d == nullptr) {
    o.error("name", "unknown dispenser \"" + *name + "\" (dispensers: " +
                        (known.empty() ? "none" : known) + ")");
    return;
  }
  // a dispenser without slots is reported at its slots_m
  if (d->slots_m.empty()) return;
  if (*slot < 0 || *slot >= static_cast<std::int64_t>(d->slots_m.size())) {
    o.error("slot", "must be in [0, " + std::to_string(d->slots_m.size() - 1) + "] (dispenser \"" +
                        d->name + "\" has " + std::to_string(d->slots_m.size()) + " slots)");
    return;
  }
  const Quat& q_du = d->mount.quat_child_to_parent;
  AttachmentSpec a;
  a.point_us_m = d->mount.pos_m + q_du * d->slots_m[static_cast<size_t>(*slot)];
  a.normal_us = q_du * d->rail_axis;
  a.interface_payload_m = iface;
  a.quat_payload_to_us = q_du * q_pd;
  p.attachment = a;
  p.rail = RailSpec{a.normal_us, d->rail_length_m};
  p.dispenser = d->name;
  p.slot = static_cast<int>(*slot);
}

void read_sequences(const json* arr, Diagnostics& diag, Scenario& sc,
                    const std::vector<bool>& t_sep_given) {
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < sc.payloads.size(); ++i) index[sc.payloads[i].name] = i;
  std::vector<std::string> in_sequence(sc.payloads.size());
  // where a sequence set a payload's time (a JSON Pointer), for the end-time check
  std::vector<std::string> time_path(sc.payloads.size());
  if (arr != nullptr) {
    for (size_t i = 0; i < arr->size(); ++i) {
      const std::string path = "/separation_sequences/" + std::to_string(i);
      JsonObject o((*arr)[i], path, diag);
      if (!o.valid()) continue;
      const auto name_read = o.string("name", true);
      if (name_read && !name_read->empty()) check_name(o, "name", name_read);  // "" is "#i"
      const std::string name = name_read.value_or("");
      const auto kind = o.string("kind", true);
      const bool sequential = kind && *kind == "sequential";
      const bool simultaneous = kind && *kind == "simultaneous";
      if (kind && !sequential && !simultaneous)
        o.error("kind", "must be \"sequential\" or \"simultaneous\" (got \"" + *kind + "\")");
      // members and their position in the sequence's payloads array
      std::vector<std::pair<size_t, size_t>> members;
      const json* pls = o.array("payloads", true);
      if (pls != nullptr) {
        if (pls->empty()) o.error("payloads", "must name at least one payload");
        for (size_t k = 0; k < pls->size(); ++k) {
          const std::string pp = o.path_of("payloads") + "/" + std::to_string(k);
          if (!(*pls)[k].is_string()) {
            diag.add(pp, "must be a payload name (a string)");
            continue;
          }
          const std::string n = (*pls)[k].get<std::string>();
          auto it = index.find(n);
          if (it == index.end()) {
            diag.add(pp, "unknown payload \"" + n + "\"");
          } else if (!sc.payloads[it->second].attachment) {
            // a payload whose dispenser or slot is wrong is reported at its dispenser already
            if (sc.payloads[it->second].free_initial)
              diag.add(pp, "payload \"" + n + "\" is not attached (it has initial_lvlh)");
          } else if (!in_sequence[it->second].empty()) {
            diag.add(pp, "payload \"" + n + "\" is already in sequence \"" +
                             in_sequence[it->second] + "\"");
          } else if (t_sep_given[it->second]) {
            diag.add(pp, "payload \"" + n + "\" gives its own separation/t_sep_s; a payload's "
                         "time comes from one place");
          } else {
            in_sequence[it->second] = name.empty() ? "#" + std::to_string(i) : name;
            members.emplace_back(it->second, k);
          }
        }
      }
      // the time of each position in the payloads array (unset where it is broken)
      std::vector<std::optional<double>> times;
      if (sequential) {
        if (const json* ts = o.array("t_sep_s", true)) {
          std::optional<double> last;
          for (size_t k = 0; k < ts->size(); ++k) {
            const std::string tp = o.path_of("t_sep_s") + "/" + std::to_string(k);
            times.emplace_back();
            if (!(*ts)[k].is_number()) {
              diag.add(tp, "must be a number");
              continue;
            }
            const double v = (*ts)[k].get<double>();
            if (!(v >= 0.0))
              diag.add(tp, "must be >= 0 (got " + fmtn(v) + ")");
            else if (last && !(v > *last))
              diag.add(tp, "sequential times must increase (" + fmtn(v) + " after " +
                               fmtn(*last) + ")");
            else
              times.back() = v;
            last = v;
          }
          if (pls != nullptr && ts->size() != pls->size()) {
            o.error("t_sep_s", "needs one time per payload (" + std::to_string(ts->size()) +
                                   " times for " + std::to_string(pls->size()) + " payloads)");
            times.clear();
          }
        }
      } else if (simultaneous) {
        const auto ts = o.number("t_sep_s", true);
        if (o.check_non_negative("t_sep_s", ts) && ts && pls != nullptr)
          times.assign(pls->size(), *ts);
      } else {
        // no valid kind (reported): t_sep_s is a known key, not checked
        const json& raw = (*arr)[i];
        if (raw.contains("t_sep_s") && raw["t_sep_s"].is_array())
          o.array("t_sep_s", false);
        else
          o.number("t_sep_s", false);
      }
      o.finish();
      for (const auto& [p, k] : members) {
        PayloadSpec& spec = sc.payloads[p];
        spec.separation.sequence = in_sequence[p];
        if (k >= times.size() || !times[k]) continue;
        spec.separation.t_sep_s = *times[k];
        time_path[p] = o.path_of("t_sep_s") + (sequential ? "/" + std::to_string(k) : "");
      }
    }
  }
  // every attached payload separates once, before the end
  for (size_t i = 0; i < sc.payloads.size(); ++i) {
    const PayloadSpec& p = sc.payloads[i];
    if (!p.attachment) continue;
    const std::string path = "/payloads/" + std::to_string(i) + "/separation";
    if (!t_sep_given[i] && in_sequence[i].empty()) {
      diag.add(path + "/t_sep_s", "is required (or name the payload in a separation sequence)");
      continue;
    }
    // a time from a sequence is checked at the sequence (none set: its error is reported)
    const bool from_sequence = !in_sequence[i].empty();
    if (from_sequence && time_path[i].empty()) continue;
    if (!(sc.sim.t_end_s > 0.0)) continue;
    // the rule is validate_release_before_end's; a time from a sequence is named there
    Diagnostics one;
    validate_release_before_end(sc, i, one);
    for (const Diagnostic& d : one.items())
      diag.add(from_sequence ? time_path[i] : d.path,
               (from_sequence ? "payload \"" + p.name + "\": " : std::string()) + d.message);
  }
}

}  // namespace mast::detail
