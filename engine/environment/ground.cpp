#include "environment/ground.hpp"

#include <cmath>

namespace mast {

double height_above_ellipsoid_m(const Vec3& pos_eci_m, double a_m, double flattening) {
  const double e2 = flattening * (2.0 - flattening);
  const double p = std::hypot(pos_eci_m.x(), pos_eci_m.y());
  const double z = pos_eci_m.z();
  if (p == 0.0 && z == 0.0) return -a_m * (1.0 - flattening);
  // geodetic latitude by fixed-point iteration from the geocentric guess; the height then
  // from h = p cos(phi) + z sin(phi) - a sqrt(1 - e^2 sin^2(phi)), stable at the poles too
  double phi = std::atan2(z, p * (1.0 - e2));
  double h = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double s = std::sin(phi), c = std::cos(phi);
    const double n = a_m / std::sqrt(1.0 - e2 * s * s);
    h = p * c + z * s - a_m * std::sqrt(1.0 - e2 * s * s);
    const double next = std::atan2(z, p * (1.0 - e2 * n / (n + h)));
    if (std::abs(next - phi) < 1e-14) break;
    phi = next;
  }
  return h;
}

}  // namespace mast
