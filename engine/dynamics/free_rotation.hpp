#pragma once
// The rotation of a free rigid body by Taylor series (issue 16). A free body feels no torque
// but a host's (held constant over the host's step), so its attitude obeys
//   I w' = T - w x (I w),   q' = 1/2 q (x) (0, w)   (q body -> ECI, w body axes),
// a polynomial system whose Taylor coefficients follow exactly from recurrences (Cauchy
// products), to any order:
//   w_{k+1} = I^-1 (T [k = 0] - sum_{j<=k} w_j x (I w_{k-j})) / (k + 1),
//   q_{k+1} = 1/2 sum_{j<=k} q_j (x) (0, w_{k-j}) / (k + 1).
// The step is chosen from accuracy (A. Jorba, M. Zou, Exp. Math. 14, 2005): the last two
// terms of the series, at the step, at most kRotTol (a unit quaternion's components; body
// rates times 1 s), so the truncation error per step is ~kRotTol. The series itself is the
// dense output: at any time of the step the polynomial is as accurate as at its end. A body
// spinning about a principal axis at w turns ~1.5 rad per step (kRotOrder 16, kRotTol 1e-15);
// a body at rest takes steps of kRotMaxStep_s and costs nothing.

#include <array>

#include "dynamics/free_flight.hpp"

namespace mast {

constexpr int kRotOrder = 16;
constexpr double kRotTol = 1e-15;
constexpr double kRotMaxStep_s = 600.0;

/// One step of the rotation: its span and the Taylor coefficients in (t - t0_s).
struct RotInterval {
  double t0_s = 0.0, t1_s = 0.0;
  /// The highest coefficient that matters over the step (terms above are < 1e-3 kRotTol).
  int order = 0;
  std::array<Vec4, kRotOrder + 1> q;
  std::array<Vec3, kRotOrder + 1> w;
};

/// The series at (q0, w0) at t0_s under a body-axes torque; the step that meets kRotTol, at
/// most h_max_s (t1_s = t0_s + the step). q0 need not be normalised (it is used as given).
void rot_series(double t0_s, const Vec4& q0, const Vec3& w0, const InertialParams& ip,
                const Vec3& torque_body_nm, double h_max_s, RotInterval& out);

/// The quaternion (normalised, w x y z) and body rate at t_s (clamped to the step).
void rot_state(const RotInterval& iv, double t_s, Vec4& q, Vec3& w);

}  // namespace mast
