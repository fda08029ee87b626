#pragma once
// The ground: height above the WGS-84 ellipsoid (equatorial radius from the scenario's Earth,
// the WGS-84 flattening). The ellipsoid is symmetric about the Earth's axis (ECI z), so the
// height does not depend on the Earth's rotation angle: ECI positions serve directly.

#include "core/types.hpp"

namespace mast {

/// WGS-84 flattening f = 1 / 298.257223563.
constexpr double kWgs84Flattening = 1.0 / 298.257223563;

/// Geodetic height of pos_eci_m above the ellipsoid of equatorial radius a_m and flattening f,
/// m (negative below the surface), within a millimetre for |height| < 4e7 m;
/// finite for every finite position (the centre gives -b).
double height_above_ellipsoid_m(const Vec3& pos_eci_m, double a_m,
                                double flattening = kWgs84Flattening);

}  // namespace mast
