#include "dynamics/ode_world.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "core/errors.hpp"

namespace mast {

namespace {

constexpr double kErp = 0.2;  // ODE's default error reduction

[[noreturn]] void throw_ode(int errnum, const char* msg, va_list ap) {
  char buf[512];
  std::vsnprintf(buf, sizeof buf, msg, ap);
  throw OdeError("ODE error " + std::to_string(errnum) + ": " + buf);
}
void ode_error_handler(int errnum, const char* msg, va_list ap) { throw_ode(errnum, msg, ap); }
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

OdeWorld::OdeWorld() {
  ensure_ode_ready_for_this_thread();
  world_ = dWorldCreate();
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetGravity(world_, 0, 0, 0);
  // no damping or auto-disable: everything physical is explicit
  dWorldSetAutoDisableFlag(world_, 0);
  dWorldSetLinearDamping(world_, 0);
  dWorldSetAngularDamping(world_, 0);
}

OdeWorld::~OdeWorld() {
  if (world_) {
    // dWorldDestroy destroys the bodies and joints still in it
    dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
    dWorldDestroy(world_);
  }
  if (threading_) dThreadingFreeImplementation(threading_);
}

dBodyID OdeWorld::add_body(const RigidState& s, const InertialParams& ip) {
  dBodyID b = dBodyCreate(world_);
  dMass m;
  const Mat3& i = ip.inertia_kgm2;
  dMassSetParameters(&m, ip.mass_kg, 0, 0, 0, i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2),
                     i(1, 2));
  dBodySetMass(b, &m);
  set_body_state(b, s);
  dBodySetGyroscopicMode(b, 1);
  bodies_.push_back(b);
  return b;
}

void OdeWorld::set_body_state(dBodyID b, const RigidState& s) {
  dBodySetPosition(b, s.pos_m.x(), s.pos_m.y(), s.pos_m.z());
  dBodySetLinearVel(b, s.vel_mps.x(), s.vel_mps.y(), s.vel_mps.z());
  const Quat& q = s.quat_body_to_eci;
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, dq);
  // ODE keeps angular velocity in world axes
  const Vec3 w = q * s.rate_body_radps;
  dBodySetAngularVel(b, w.x(), w.y(), w.z());
}

RigidState OdeWorld::read_body(dBodyID b) {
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

void OdeWorld::remove_body(dBodyID b) {
  dBodyDestroy(b);
  bodies_.erase(std::find(bodies_.begin(), bodies_.end(), b));
}

dJointID OdeWorld::add_fixed_joint(dBodyID a, dBodyID b, dJointFeedback* feedback) {
  dJointID j = dJointCreateFixed(world_, nullptr);
  joints_.push_back(j);
  dJointAttach(j, a, b);
  dJointSetFixed(j);
  // a fixed joint keeps its own ERP for its position rows, copied from the world's at
  // creation, i.e. from whatever the last (scaled) step set: give it the nominal value, so
  // that a joint does not depend on the step before it (nor a run on the run before it)
  dJointSetFixedParam(j, dParamERP, kErp);
  dJointSetFeedback(j, feedback);
  return j;
}

dJointID OdeWorld::add_slider_joint(dBodyID a, dBodyID b, const Vec3& axis,
                                    dJointFeedback* feedback) {
  dJointID j = dJointCreateSlider(world_, nullptr);
  joints_.push_back(j);
  dJointAttach(j, a, b);
  dJointSetSliderAxis(j, axis.x(), axis.y(), axis.z());
  dJointSetFeedback(j, feedback);
  return j;
}

void OdeWorld::remove_joint(dJointID j) {
  dJointDestroy(j);
  joints_.erase(std::find(joints_.begin(), joints_.end(), j));
}

void OdeWorld::clear() {
  for (dJointID j : joints_) dJointDestroy(j);
  joints_.clear();
  for (dBodyID b : bodies_) dBodyDestroy(b);
  bodies_.clear();
}

void OdeWorld::step(double dt_s, double nominal_dt_s) {
  dWorldSetERP(world_, kErp * std::min(1.0, dt_s / nominal_dt_s));
  dWorldStep(world_, dt_s);
}

}  // namespace mast
