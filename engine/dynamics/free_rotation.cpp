#include "dynamics/free_rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mast {

void rot_series(double t0, const Vec4& q0, const Vec3& w0, const InertialParams& ip,
                const Vec3& torque, double h_max, RotInterval& out) {
  std::array<Vec3, kRotOrder + 1> iw;
  out.t0_s = t0;
  out.q[0] = q0;
  out.w[0] = w0;
  iw[0] = ip.inertia_kgm2 * w0;
  for (int k = 0; k < kRotOrder; ++k) {
    Vec3 gyro = Vec3::Zero();
    Vec4 qd = Vec4::Zero();
    for (int j = 0; j <= k; ++j) {
      gyro += out.w[j].cross(iw[k - j]);
      qd += quat_rate(out.q[j], out.w[k - j]);
    }
    const double inv = 1.0 / (k + 1);
    out.w[k + 1] = ip.inv_inertia_per_kgm2 * ((k == 0 ? torque : Vec3::Zero()) - gyro) * inv;
    out.q[k + 1] = qd * inv;
    iw[k + 1] = ip.inertia_kgm2 * out.w[k + 1];
  }
  // the size of term k: quaternion components and body rates x 1 s
  const auto size = [&](int k) { return std::max(out.q[k].norm(), out.w[k].norm()); };
  double h = h_max;
  for (int k : {kRotOrder - 1, kRotOrder}) {
    const double c = size(k);
    if (c > 0.0) h = std::min(h, std::pow(kRotTol / c, 1.0 / k));
  }
  out.t1_s = t0 + h;
  // the terms that matter over the step
  out.order = 0;
  double hk = 1.0;
  for (int k = 1; k <= kRotOrder; ++k) {
    hk *= h;
    if (size(k) * hk > 1e-3 * kRotTol) out.order = k;
  }
}

void rot_state(const RotInterval& iv, double t, Vec4& q, Vec3& w) {
  const double s = std::clamp(t, iv.t0_s, iv.t1_s) - iv.t0_s;
  q = iv.q[iv.order];
  w = iv.w[iv.order];
  for (int k = iv.order - 1; k >= 0; --k) {
    q = q * s + iv.q[k];
    w = w * s + iv.w[k];
  }
  q.normalize();
}

}  // namespace mast
