#pragma once
// The ground ends a run: a body whose CoG is below the Earth's surface (the ellipsoid of the
// scenario's equatorial radius and the WGS-84 flattening) has re-entered, which MAST does not
// model, so the run stops there instead of flying the body through the Earth. (Header-only:
// the step calls it for every body group after every step.)

#include <sstream>
#include <string>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/types.hpp"
#include "environment/ground.hpp"

namespace mast {

/// Throws NumericalFailure naming the body, the time and the depth when pos_eci_m (its CoG,
/// ECI, m) is below the surface; returns otherwise.
inline void check_above_ground(const std::string& body, double t_s, const Vec3& pos_eci_m,
                               const EarthConstants& earth) {
  // the ellipsoid lies inside the sphere of the equatorial radius: most steps stop here
  if (!(pos_eci_m.squaredNorm() < earth.radius_m * earth.radius_m)) return;
  const double h = height_above_ellipsoid_m(pos_eci_m, earth.radius_m);
  if (h >= 0.0) return;
  std::ostringstream what;
  what.precision(9);
  what << body << " is below the Earth's surface at t = " << t_s << " s: " << -h
       << " m below the WGS-84 ellipsoid (the run ends: MAST does not model re-entry)";
  throw NumericalFailure(body, t_s, what.str());
}

}  // namespace mast
