// The upper stage's initial orbit: classical elements or a Cartesian ECI state, elliptic and
// with its perigee above the Earth's surface.

#include <optional>
#include <string>

#include "core/constants.hpp"
#include "core/frames.hpp"
#include "core/orbital_elements.hpp"
#include "scenario/read_sections.hpp"

namespace mast::detail {

namespace {

void check_orbit(JsonObject& o, const std::string& key, const CartesianState& s,
                 const EarthConstants& earth) {
  const OrbitalElements el = state_to_elements(s, earth.mu_m3ps2);
  if (!(el.eccentricity < 1.0) || !(el.semi_major_axis_m > 0.0)) {
    o.error(key, "must be an elliptic orbit (eccentricity " + format_number(el.eccentricity) +
                     " >= 1)");
    return;
  }
  const double perigee = el.semi_major_axis_m * (1.0 - el.eccentricity);
  if (perigee <= earth.radius_m) {
    o.error(key, "perigee is below the Earth's surface (perigee radius " +
                     format_number(perigee) + " m <= " + format_number(earth.radius_m) + " m)");
  }
}

}  // namespace

std::optional<CartesianState> read_orbit(JsonObject& init, const EarthConstants& earth) {
  const bool has_el = init.has("orbit"), has_xyz = init.has("state_eci");
  if (has_el == has_xyz) {
    init.error("", has_el ? "give either orbit or state_eci, not both"
                          : "needs an initial orbit: orbit (elements) or state_eci");
    // mark both as known keys; their contents are not checked
    init.object("orbit", false);
    init.object("state_eci", false);
    return std::nullopt;
  }
  // the alternative is a known key of this object too (for the unknown-key message)
  init.object(has_xyz ? "orbit" : "state_eci", false);
  if (has_xyz) {
    JsonObject s = init.object("state_eci", true);
    const auto pos = s.vec3("pos_m", true);
    const auto vel = s.vec3("vel_mps", true);
    s.finish();
    if (!pos || !vel) return std::nullopt;
    if (pos->norm() <= earth.radius_m) {
      s.error("pos_m", "is inside the Earth (|pos_m| = " + format_number(pos->norm()) +
                           " m <= radius " + format_number(earth.radius_m) + " m)");
      return std::nullopt;
    }
    const CartesianState cs{*pos, *vel};
    check_orbit(init, "state_eci", cs, earth);
    return cs;
  }
  JsonObject o = init.object("orbit", true);
  if (!o.valid()) return std::nullopt;
  OrbitalElements el;
  bool ok = true;
  const auto alt = o.number("altitude_m", false);
  const auto sma = o.number("semi_major_axis_m", false);
  if (alt.has_value() == sma.has_value()) {
    o.error("", "give exactly one of altitude_m and semi_major_axis_m");
    ok = false;
  } else {
    el.semi_major_axis_m = sma ? *sma : earth.radius_m + *alt;
    if (sma) {
      if (!o.check_positive("semi_major_axis_m", sma)) ok = false;
    } else if (!(el.semi_major_axis_m > 0.0)) {
      o.error("altitude_m", "must be > -" + format_number(earth.radius_m) +
                                " m, the Earth's radius (got " + format_number(*alt) + ")");
      ok = false;
    }
  }
  const auto ecc = o.number("eccentricity", false);
  if (ecc && !(*ecc >= 0.0 && *ecc < 1.0)) {
    o.error("eccentricity", "must be in [0, 1) (got " + format_number(*ecc) + ")");
    ok = false;
  }
  el.eccentricity = ecc.value_or(0.0);
  const auto inc = o.number("inclination_deg", true);
  if (!o.check_range("inclination_deg", inc, 0.0, 180.0) || !inc) ok = false;
  el.inclination_rad = inc.value_or(0.0) * kDegToRad;
  el.raan_rad = o.number_or("raan_deg", 0.0) * kDegToRad;
  el.arg_perigee_rad = o.number_or("arg_perigee_deg", 0.0) * kDegToRad;
  const auto nu = o.number("true_anomaly_deg", false);
  const auto u = o.number("arg_latitude_deg", false);
  if (nu && u) {
    o.error("", "give at most one of true_anomaly_deg and arg_latitude_deg");
    ok = false;
  }
  el.true_anomaly_rad = nu ? *nu * kDegToRad
                           : (u ? *u * kDegToRad - el.arg_perigee_rad : 0.0);
  o.finish();
  if (!ok) return std::nullopt;
  const double perigee = el.semi_major_axis_m * (1.0 - el.eccentricity);
  if (perigee <= earth.radius_m) {
    o.error("", "perigee is below the Earth's surface (perigee radius " + format_number(perigee) +
                    " m <= " + format_number(earth.radius_m) + " m)");
    return std::nullopt;
  }
  return elements_to_state(el, earth.mu_m3ps2);
}

}  // namespace mast::detail
