#include "dynamics/ode_world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <vector>

#include "core/errors.hpp"

namespace mast {

namespace {

constexpr double kErp = 0.2;  // ODE's default error reduction

// bounds of what a step may read: far beyond any launcher (the loader allows 1e9 kg and
// 1e12 kg m^2 per body) yet far below the overflow of ODE's products (a drag of 1e600 N, a
// dispersed mass of 4e299 kg reached dWorldStep and aborted the process)
constexpr double kStepMaxMass_kg = 1e12;
constexpr double kStepMaxInertia_kgm2 = 1e18;
constexpr double kStepMaxForce_n = 1e20;
constexpr double kStepMaxTorque_nm = 1e20;

bool finite3(const dReal* v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// the norm without overflow of the squares (a torque of 1e300 N m reads as 1e300, not inf)
double norm3(const dReal* v) {
  const double m = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  if (!(m > 0.0) || !std::isfinite(m)) return m + std::abs(v[0] + v[1] + v[2]);
  const double x = v[0] / m, y = v[1] / m, z = v[2] / m;
  return m * std::sqrt(x * x + y * y + z * z);
}

std::string format_g(const char* what, double v, const char* unit) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %g %s", what, v, unit);
  return buf;
}

[[noreturn]] void throw_ode(int errnum, const char* msg, va_list ap) {
  char buf[512];
  std::vsnprintf(buf, sizeof buf, msg, ap);
  throw OdeError("ODE error " + std::to_string(errnum) + ": " + buf);
}
void ode_error_handler(int errnum, const char* msg, va_list ap) {
  throw_ode(errnum, msg, ap);
}
void ode_message_handler(int, const char*, va_list) {}

}  // namespace

void ensure_ode_ready_for_this_thread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(ode_error_handler);
    dSetDebugHandler(ode_error_handler);
    dSetMessageHandler(ode_message_handler);
  });
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_ready = true;
  }
}

struct OdeWorld::Impl {
  dWorldID world = nullptr;
  // each world steps with its own (self-threaded) threading implementation: ODE's default one
  // is shared by all worlds and is not safe when two worlds step on two threads at once
  dThreadingImplementationID threading = nullptr;
  // what the world holds, in creation order (so that clear() leaves nothing behind)
  std::vector<dBodyID> bodies;
  std::vector<dJointID> joints;
  // handle -> ODE object (nullptr once removed); a joint's feedback lives with it
  struct Joint {
    dJointID id = nullptr;
    dJointFeedback feedback{};
  };
  std::vector<dBodyID> body_slots;
  std::vector<std::unique_ptr<Joint>> joint_slots;

  dBodyID body(OdeBody b) const { return body_slots.at(static_cast<size_t>(b)); }
  OdeJoint add_joint(dJointID j) {
    joints.push_back(j);
    auto slot = std::make_unique<Joint>();
    slot->id = j;
    dJointSetFeedback(j, &slot->feedback);
    joint_slots.push_back(std::move(slot));
    return static_cast<OdeJoint>(joint_slots.size() - 1);
  }
};

OdeWorld::OdeWorld() : impl_(std::make_unique<Impl>()) {
  ensure_ode_ready_for_this_thread();
  impl_->world = dWorldCreate();
  impl_->threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(
      impl_->world, dThreadingImplementationGetFunctions(impl_->threading), impl_->threading);
  dWorldSetGravity(impl_->world, 0, 0, 0);
  // no damping or auto-disable: everything physical is explicit
  dWorldSetAutoDisableFlag(impl_->world, 0);
  dWorldSetLinearDamping(impl_->world, 0);
  dWorldSetAngularDamping(impl_->world, 0);
}

OdeWorld::~OdeWorld() {
  if (impl_->world) {
    // dWorldDestroy destroys the bodies and joints still in it
    dWorldSetStepThreadingImplementation(impl_->world, nullptr, nullptr);
    dWorldDestroy(impl_->world);
  }
  if (impl_->threading) dThreadingFreeImplementation(impl_->threading);
}

OdeBody OdeWorld::add_body(const RigidState& s, const InertialParams& ip) {
  dBodyID b = dBodyCreate(impl_->world);
  dMass m;
  const Mat3& i = ip.inertia_kgm2;
  dMassSetParameters(&m, ip.mass_kg, 0, 0, 0, i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2));
  dBodySetMass(b, &m);
  impl_->bodies.push_back(b);
  impl_->body_slots.push_back(b);
  const OdeBody handle = static_cast<OdeBody>(impl_->body_slots.size() - 1);
  set_body_state(handle, s);
  dBodySetGyroscopicMode(b, 1);
  return handle;
}

void OdeWorld::set_body_state(OdeBody handle, const RigidState& s) {
  dBodyID b = impl_->body(handle);
  dBodySetPosition(b, s.pos_m.x(), s.pos_m.y(), s.pos_m.z());
  dBodySetLinearVel(b, s.vel_mps.x(), s.vel_mps.y(), s.vel_mps.z());
  const Quat& q = s.quat_body_to_eci;
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, dq);
  // ODE keeps angular velocity in world axes
  const Vec3 w = q * s.rate_body_radps;
  dBodySetAngularVel(b, w.x(), w.y(), w.z());
}

RigidState OdeWorld::read_body(OdeBody handle) const {
  dBodyID b = impl_->body(handle);
  RigidState s;
  const dReal* p = dBodyGetPosition(b);
  const dReal* v = dBodyGetLinearVel(b);
  const dReal* q = dBodyGetQuaternion(b);
  const dReal* w = dBodyGetAngularVel(b);
  s.pos_m = Vec3(p[0], p[1], p[2]);
  s.vel_mps = Vec3(v[0], v[1], v[2]);
  s.quat_body_to_eci = Quat(q[0], q[1], q[2], q[3]);
  s.rate_body_radps = s.quat_body_to_eci.conjugate() * Vec3(w[0], w[1], w[2]);
  return s;
}

void OdeWorld::set_velocity(OdeBody handle, const Vec3& v, const Vec3& w) {
  dBodyID b = impl_->body(handle);
  dBodySetLinearVel(b, v.x(), v.y(), v.z());
  dBodySetAngularVel(b, w.x(), w.y(), w.z());
}

void OdeWorld::set_angular_velocity(OdeBody handle, const Vec3& w) {
  dBodySetAngularVel(impl_->body(handle), w.x(), w.y(), w.z());
}

void OdeWorld::set_kinematic(OdeBody handle) {
  dBodySetKinematic(impl_->body(handle));
}

void OdeWorld::add_force(OdeBody handle, const Vec3& f) {
  dBodyAddForce(impl_->body(handle), f.x(), f.y(), f.z());
}

void OdeWorld::add_torque(OdeBody handle, const Vec3& t) {
  dBodyAddTorque(impl_->body(handle), t.x(), t.y(), t.z());
}

void OdeWorld::add_force_at(OdeBody handle, const Vec3& f, const Vec3& p) {
  dBodyAddForceAtPos(impl_->body(handle), f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
}

void OdeWorld::remove_body(OdeBody handle) {
  dBodyID b = impl_->body(handle);
  dBodyDestroy(b);
  impl_->bodies.erase(std::find(impl_->bodies.begin(), impl_->bodies.end(), b));
  impl_->body_slots[static_cast<size_t>(handle)] = nullptr;
}

OdeJoint OdeWorld::add_fixed_joint(OdeBody a, OdeBody b) {
  dJointID j = dJointCreateFixed(impl_->world, nullptr);
  const OdeJoint handle = impl_->add_joint(j);
  dJointAttach(j, impl_->body(a), impl_->body(b));
  dJointSetFixed(j);
  // a fixed joint keeps its own ERP for its position rows, copied from the world's at
  // creation, i.e. from whatever the last (scaled) step set: give it the nominal value, so
  // that a joint does not depend on the step before it (nor a run on the run before it)
  dJointSetFixedParam(j, dParamERP, kErp);
  return handle;
}

OdeJoint OdeWorld::add_slider_joint(OdeBody a, OdeBody b, const Vec3& axis) {
  dJointID j = dJointCreateSlider(impl_->world, nullptr);
  const OdeJoint handle = impl_->add_joint(j);
  dJointAttach(j, impl_->body(a), impl_->body(b));
  dJointSetSliderAxis(j, axis.x(), axis.y(), axis.z());
  return handle;
}

JointFeedback OdeWorld::feedback(OdeJoint handle) const {
  const dJointFeedback& fb = impl_->joint_slots.at(static_cast<size_t>(handle))->feedback;
  JointFeedback out;
  out.force1_n = Vec3(fb.f1[0], fb.f1[1], fb.f1[2]);
  out.torque1_nm = Vec3(fb.t1[0], fb.t1[1], fb.t1[2]);
  out.force2_n = Vec3(fb.f2[0], fb.f2[1], fb.f2[2]);
  out.torque2_nm = Vec3(fb.t2[0], fb.t2[1], fb.t2[2]);
  return out;
}

void OdeWorld::remove_joint(OdeJoint handle) {
  auto& slot = impl_->joint_slots.at(static_cast<size_t>(handle));
  dJointDestroy(slot->id);
  impl_->joints.erase(std::find(impl_->joints.begin(), impl_->joints.end(), slot->id));
  slot.reset();
}

void OdeWorld::clear() {
  for (dJointID j : impl_->joints) dJointDestroy(j);
  impl_->joints.clear();
  for (dBodyID b : impl_->bodies) dBodyDestroy(b);
  impl_->bodies.clear();
  impl_->body_slots.clear();
  impl_->joint_slots.clear();
}

int OdeWorld::body_count() const {
  return static_cast<int>(impl_->bodies.size());
}

std::string OdeWorld::step_input_fault(OdeBody handle) const {
  dBodyID b = impl_->body(handle);
  dMass m;
  dBodyGetMass(b, &m);
  if (!std::isfinite(m.mass) || !(m.mass > 0.0) || m.mass > kStepMaxMass_kg)
    return format_g("mass", m.mass, "kg");
  for (int i = 0; i < 12; ++i)
    if (!std::isfinite(m.I[i]) || std::abs(m.I[i]) > kStepMaxInertia_kgm2)
      return format_g("inertia entry", m.I[i], "kg m^2");
  if (!finite3(dBodyGetPosition(b))) return "non-finite position";
  if (!finite3(dBodyGetLinearVel(b))) return "non-finite velocity";
  const dReal* q = dBodyGetQuaternion(b);
  if (!finite3(q) || !std::isfinite(q[3])) return "non-finite orientation";
  if (!finite3(dBodyGetAngularVel(b))) return "non-finite body rate";
  const double f = norm3(dBodyGetForce(b)), t = norm3(dBodyGetTorque(b));
  if (!(f <= kStepMaxForce_n)) return format_g("force", f, "N");
  if (!(t <= kStepMaxTorque_nm)) return format_g("torque", t, "N m");
  return "";
}

void OdeWorld::step(double dt_s, double nominal_dt_s) {
  dWorldSetERP(impl_->world, kErp * std::min(1.0, dt_s / nominal_dt_s));
  dWorldStep(impl_->world, dt_s);
}

}  // namespace mast
