#pragma once
#include <limits>
// The free-flight propagator: a free 6-DoF rigid body (translation in the relative frame,
// rotation with Euler's equations and the full inertia tensor), integrated with RK4.

#include "dynamics/mass_properties.hpp"
#include "dynamics/reference_orbit.hpp"
#include "dynamics/rigid_state.hpp"

namespace mast {

/// A quaternion as (w, x, y, z), for integrating it.
using Vec4 = Eigen::Vector4d;

/// q_dot = 1/2 q (x) (0, w): the rate of a body -> ECI quaternion (w, x, y, z) for body rates w
/// (body axes), 1/s.
inline Vec4 quat_rate(const Vec4& q, const Vec3& w) {
  return 0.5 * Vec4(-q[1] * w.x() - q[2] * w.y() - q[3] * w.z(),
                    q[0] * w.x() + q[2] * w.z() - q[3] * w.y(),
                    q[0] * w.y() - q[1] * w.z() + q[3] * w.x(),
                    q[0] * w.z() + q[1] * w.y() - q[2] * w.x());
}

/// Mass properties in the form the integrator wants: inertia about the CoG and its inverse.
struct InertialParams {
  double mass_kg = 1.0;
  Mat3 inertia_kgm2 = Mat3::Identity();
  Mat3 inv_inertia_per_kgm2 = Mat3::Identity();
};

/// Euler's equations: the body rates' derivative I^-1 (T - w x I w), body axes, rad/s^2.
inline Vec3 euler_rate(const InertialParams& ip, const Vec3& w, const Vec3& torque_body_nm) {
  return ip.inv_inertia_per_kgm2 * (torque_body_nm - w.cross(ip.inertia_kgm2 * w));
}
InertialParams make_inertial_params(const MassProperties& mp);

/// External loads held constant over one step.
struct ExternalLoads {
  /// Force at the CoG, ECI axes, N.
  Vec3 force_eci_n = Vec3::Zero();
  /// Torque about the CoG, body axes, N m.
  Vec3 torque_body_nm = Vec3::Zero();
};

/// Propagates a free rigid body from ref's interval start to t1_s (the reference orbit must
/// already be advanced over [t0_s, t1_s]). The interval is split into RK4 substeps so that the
/// body turns at most max_rotation_rad per substep, each at most max_substep_s long. Returns
/// the substeps taken.
int propagate_free_body(RigidState& s, const InertialParams& ip, const ReferenceOrbit& ref,
                        double t0_s, double t1_s, const ExternalLoads& loads,
                        double max_rotation_rad,
                        double max_substep_s = std::numeric_limits<double>::infinity());

/// Relative gravitational acceleration g(r_ref + x) - g(r_ref), m/s^2.
Vec3 relative_gravity(const Vec3& ref_pos_eci_m, const Vec3& rel_pos_m, const GravityField& g);

/// Angular momentum of a body about its CoG, ECI axes, kg m^2/s.
Vec3 spin_angular_momentum_eci(const RigidState& s, const Mat3& inertia_kgm2);

}  // namespace mast
