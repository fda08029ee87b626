#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/frames.hpp"
#include "environment/gravity.hpp"
#include "scenario/assembly.hpp"
#include "sim/actuators.hpp"

namespace mast {

namespace {

// a state is a runaway when it leaves any plausible range for a separation analysis
constexpr double kRunawayPos_m = 1e9;
constexpr double kRunawayVel_mps = 1e5;
constexpr double kRunawayRate_radps = 1e4;

Quat quat_from_dcm(const Mat3& r) { return Quat(r).normalized(); }

std::string fmt(double v, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

// orthonormal attachment frame in the upper-stage frame: z = normal
Mat3 attachment_frame(const Vec3& normal) {
  const Vec3 z = normal.normalized();
  Vec3 x = Vec3::UnitX() - Vec3::UnitX().dot(z) * z;
  if (x.norm() < 1e-6) x = Vec3::UnitY() - Vec3::UnitY().dot(z) * z;
  x.normalize();
  Mat3 f;
  f.col(0) = x;
  f.col(1) = z.cross(x);
  f.col(2) = z;
  return f;
}

}  // namespace

const char* payload_phase_name(PayloadPhase p) {
  switch (p) {
    case PayloadPhase::kComposite:
      return "composite";
    case PayloadPhase::kJointed:
      return "jointed";
    case PayloadPhase::kReleased:
      return "released";
    case PayloadPhase::kFree:
      return "free";
  }
  return "unknown";
}

Simulation::Simulation(std::shared_ptr<const Scenario> scenario, SimulationOptions options)
    : scenario_(std::move(scenario)),
      options_(options),
      ref_(scenario_->sim.gravity, scenario_->sim.step.reference_dt_s) {
  assemble();
}

Simulation::~Simulation() = default;

void Simulation::reset() {
  assemble();
  if (sampler_) sampler_(*this);
}

void Simulation::reset(std::shared_ptr<const Scenario> scenario) {
  scenario_ = std::move(scenario);
  ref_ = ReferenceOrbit(scenario_->sim.gravity, scenario_->sim.step.reference_dt_s);
  reset();
}

void Simulation::set_sampler(std::function<void(const Simulation&)> f) {
  sampler_ = std::move(f);
  if (sampler_ && t_s_ == 0.0) sampler_(*this);
}

// --- assembly ------------------------------------------------------------------------------

void Simulation::recompute_group_mass(Group& g) {
  std::vector<MassProperties> parts;
  parts.reserve(g.members.size());
  for (int b : g.members) parts.push_back(transform_mass_properties(bodies_[b].own_mass, bodies_[b].in_group));
  g.mass = combine_mass_properties(parts);
  g.inertial = make_inertial_params(g.mass);
}

void Simulation::schedule(double t_s, ActionKind kind, int body, int index) {
  actions_.insert({t_s, action_seq_++, kind, body, index});
}

void Simulation::assemble() {
  const Scenario& sc = *scenario_;
  groups_.clear();
  // one ODE world for the Simulation's life (a campaign worker's runs reuse it), emptied here
  if (world_ && !world_busy_)
    world_->clear();
  else
    world_ = std::make_unique<OdeWorld>();
  world_busy_ = true;
  bodies_.assign(1 + sc.payloads.size(), BodySlot{});
  payloads_.clear();
  payloads_.resize(1 + sc.payloads.size());
  actions_.clear();
  action_seq_ = 0;
  events_.clear();
  separation_results_.clear();
  joint_loads_.clear();
  host_loads_.assign(1 + sc.payloads.size(), ExternalLoads{});
  next_output_index_ = 1;
  t_s_ = 0.0;
  steps_ = ode_steps_ = substeps_ = 0;
  rectifications_ = 0;

  // the upper stage's own mass includes its modules and dispensers
  bodies_[0].own_mass = upper_stage_mass(sc);
  for (size_t i = 0; i < sc.payloads.size(); ++i) bodies_[i + 1].own_mass = sc.payloads[i].mass;

  // the reference point starts on the upper composite's CoG
  const CartesianState& us0 = sc.upper_stage.initial_eci;
  ref_.reset(0.0, us0);
  const Mat3 lvlh_to_eci = dcm_lvlh_to_eci(us0.pos_m, us0.vel_mps);
  const Vec3 lvlh_rate = lvlh_rate_eci_radps(us0.pos_m, us0.vel_mps);

  // the upper composite: the upper stage and everything attached to it
  Group composite;
  composite.members.push_back(0);
  const double window = sc.sim.step.pre_separation_window_s;
  for (size_t i = 0; i < sc.payloads.size(); ++i) {
    const PayloadSpec& p = sc.payloads[i];
    if (!p.attachment) continue;
    const int b = static_cast<int>(i) + 1;
    bodies_[b].in_group = attached_placement(*p.attachment);
    composite.members.push_back(b);
    payloads_[b].phase = PayloadPhase::kComposite;
    const double t_sep = p.separation.t_sep_s;
    schedule(std::max(0.0, t_sep - window), ActionKind::kWindowStart, b);
    schedule(t_sep, ActionKind::kCommand, b);
    schedule(t_sep + p.separation.t_act_s, ActionKind::kRelease, b);
  }
  recompute_group_mass(composite);
  const Quat q_us = sc.upper_stage.initial_attitude_frame == AttitudeFrame::kLvlh
                        ? quat_from_dcm(lvlh_to_eci) * sc.upper_stage.initial_quat_body_to_frame
                        : sc.upper_stage.initial_quat_body_to_frame;
  composite.state.quat_body_to_eci = q_us.normalized();
  composite.state.rate_body_radps = sc.upper_stage.initial_rate_body_radps;
  groups_.push_back(composite);

  // payloads free from the start, relative to the composite's CoG in its LVLH frame
  for (size_t i = 0; i < sc.payloads.size(); ++i) {
    const PayloadSpec& p = sc.payloads[i];
    if (!p.free_initial) continue;
    const int b = static_cast<int>(i) + 1;
    const FreeInitialSpec& f = *p.free_initial;
    Group g;
    g.members.push_back(b);
    bodies_[b].group = static_cast<int>(groups_.size());
    recompute_group_mass(g);
    const Vec3 rel_pos = lvlh_to_eci * f.pos_lvlh_m;
    g.state.pos_m = rel_pos;
    g.state.vel_mps = lvlh_to_eci * f.vel_lvlh_mps + lvlh_rate.cross(rel_pos);
    g.state.quat_body_to_eci = (quat_from_dcm(lvlh_to_eci) * f.quat_body_to_lvlh).normalized();
    g.state.rate_body_radps = f.rate_body_radps;
    groups_.push_back(g);
  }
  // collision geometry of every body, about its own CoG
  stopped_ = false;
  std::vector<BodyGeometry> geometry(bodies_.size());
  geometry[0].shapes = upper_stage_shapes(sc);
  for (size_t i = 0; i < sc.payloads.size(); ++i) geometry[i + 1].shapes = sc.payloads[i].shapes;
  for (size_t b = 0; b < geometry.size(); ++b) {
    geometry[b].cog_body_m = bodies_[b].own_mass.cog_body_m;
    geometry[b].radius_m = enclosing_radius(geometry[b].shapes, geometry[b].cog_body_m);
  }
  clearance_.reset(std::move(geometry), sc.collision);
  clearance_.set_broad_phase(!options_.brute_force);

  // the AOCS timelines
  attitude_cmd_ = AttitudeCommand{};
  burn_ = -1;
  burn_dv_achieved_.setZero();
  aocs_torque_body_nm_.setZero();
  thrust_eci_n_.setZero();
  noise_rng_.seed(sc.aocs.noise_seed);
  // (in host-driven mode the host flies the upper stage: its AOCS timeline is not run)
  if (sc.aocs.enabled && !host_driven_) {
    for (size_t i = 0; i < sc.aocs.attitude.size(); ++i)
      schedule(sc.aocs.attitude[i].t_s, ActionKind::kAttitudeCommand, 0, static_cast<int>(i));
    for (size_t i = 0; i < sc.aocs.orbit.size(); ++i)
      schedule(sc.aocs.orbit[i].t_s, ActionKind::kBurnStart, 0, static_cast<int>(i));
  }
  // brute force: every attached payload on its fixed joint from t = 0 (no composite)
  if (options_.brute_force) {
    for (int b = 1; b < body_count(); ++b)
      if (payloads_[b].phase == PayloadPhase::kComposite) {
        start_window(b);
        payloads_[b].early = true;
      }
    update_stack_mass();
  }
  check_state(0.0);
  run_due_actions();
  finish_separations();
  host_ = HostSegment{};
  host_.s0 = host_.s1 = body_state_eci(0);
  world_busy_ = false;
}

// --- host-driven mode ----------------------------------------------------------------------

void Simulation::set_host_driven(bool on) {
  if (steps_ > 0 || t_s_ != 0.0)
    throw std::logic_error("host-driven mode is set at t = 0, before the first step");
  if (on && options_.brute_force)
    throw std::logic_error("host-driven mode is not available with the brute-force baseline");
  host_driven_ = on;
  assemble();
}

void Simulation::prescribe_upper_stage(double t_s, const BodyStateEci& s) {
  if (!host_driven_) throw std::logic_error("the simulation is not in host-driven mode");
  if (!std::isfinite(t_s) || !s.pos_eci_m.allFinite() || !s.vel_eci_mps.allFinite() ||
      !s.quat_body_to_eci.coeffs().allFinite() || !s.rate_body_radps.allFinite())
    throw std::invalid_argument("the upper stage's state is not finite");
  const double qn = s.quat_body_to_eci.norm();
  if (std::abs(qn - 1.0) > 1e-6)
    throw std::invalid_argument("the quaternion is not a unit quaternion (norm " + fmt(qn, 12) +
                                ", must be 1 within 1e-6)");
  if (t_s < t_s_)
    throw std::invalid_argument("t_s = " + fmt(t_s, 12) + " s is before the current time " +
                                fmt(t_s_, 12) + " s");
  host_.t0_s = t_s_;
  host_.s0 = body_state_eci(0);
  host_.t1_s = t_s;
  host_.s1 = s;
  host_.s1.quat_body_to_eci.normalize();
  if (t_s == t_s_) {
    // a jump: the upper stage (and what rides on it) is put there now
    set_upper_stage_from_host(host_group_state(t_s_));
    host_.s0 = host_.s1;
    host_.theta_rad.setZero();
    check_state(t_s_);
    return;
  }
  const Eigen::AngleAxisd aa(host_.s0.quat_body_to_eci.conjugate() * host_.s1.quat_body_to_eci);
  host_.theta_rad = aa.angle() * aa.axis();
}

BodyStateEci Simulation::host_state_at(double t_s) const {
  const HostSegment& g = host_;
  if (t_s >= g.t1_s || !(g.t1_s > g.t0_s)) return g.s1;
  if (t_s <= g.t0_s) return g.s0;
  // cubic Hermite through both ends and their derivatives, about the start (exact offsets)
  const double h = g.t1_s - g.t0_s, u = (t_s - g.t0_s) / h;
  const double u2 = u * u, u3 = u2 * u;
  const double h10 = u3 - 2.0 * u2 + u, h01 = -2.0 * u3 + 3.0 * u2, h11 = u3 - u2;
  const double d10 = 3.0 * u2 - 4.0 * u + 1.0, d01 = -6.0 * u2 + 6.0 * u, d11 = 3.0 * u2 - 2.0 * u;
  const Vec3 dp = g.s1.pos_eci_m - g.s0.pos_eci_m;
  BodyStateEci s;
  s.pos_eci_m = g.s0.pos_eci_m + (h10 * h) * g.s0.vel_eci_mps + h01 * dp + (h11 * h) * g.s1.vel_eci_mps;
  s.vel_eci_mps = d10 * g.s0.vel_eci_mps + (d01 / h) * dp + d11 * g.s1.vel_eci_mps;
  // attitude q0 exp(theta(u)): theta a cubic Hermite of the rotation vector (axes of q0) with
  // theta' = the rates at both ends (exact for a constant spin about a fixed axis)
  const Vec3 w0 = g.s0.rate_body_radps;
  const Vec3 w1 = (g.s0.quat_body_to_eci.conjugate() * g.s1.quat_body_to_eci) * g.s1.rate_body_radps;
  const Vec3 th = (h10 * h) * w0 + h01 * g.theta_rad + (h11 * h) * w1;
  const Vec3 th_dot = d10 * w0 + (d01 / h) * g.theta_rad + d11 * w1;
  const Quat dq = th.norm() > 0.0 ? Quat(Eigen::AngleAxisd(th.norm(), th.normalized())) : Quat::Identity();
  s.quat_body_to_eci = (g.s0.quat_body_to_eci * dq).normalized();
  s.rate_body_radps = dq.conjugate() * th_dot;
  return s;
}

RigidState Simulation::host_group_state(double t_s) const {
  // the upper composite's group state from the upper stage's own CoG state (the group frame is
  // the upper stage's body frame), relative to the reference point (already at t_s)
  const BodyStateEci st = host_state_at(t_s);
  const Group& g = groups_[0];
  const CartesianState ref = ref_.state();
  const Vec3 arm = st.quat_body_to_eci * (g.mass.cog_body_m - bodies_[0].own_mass.cog_body_m);
  RigidState gs;
  gs.pos_m = (st.pos_eci_m - ref.pos_m) + arm;
  gs.vel_mps = (st.vel_eci_mps - ref.vel_mps) + (st.quat_body_to_eci * st.rate_body_radps).cross(arm);
  gs.quat_body_to_eci = st.quat_body_to_eci;
  gs.rate_body_radps = st.rate_body_radps;
  return gs;
}

void Simulation::set_upper_stage_from_host(const RigidState& gs) {
  Group& g = groups_[0];
  g.state = gs;
  if (g.ode_body) OdeWorld::set_body_state(g.ode_body, gs);
}

void Simulation::prepare_kinematic_stage(double t0_s, double t1_s, const RigidState& gs1) {
  // over the ODE step the kinematic upper stage moves on the chord from its state at t0 to
  // the prescribed one at t1 (ODE moves a kinematic body with its velocities); the joints and
  // springs see that motion and cannot change it
  Group& g = groups_[0];
  if (!g.ode_body) return;
  const double h = t1_s - t0_s;
  const Vec3 v = (gs1.pos_m - g.state.pos_m) / h;
  const Eigen::AngleAxisd aa(gs1.quat_body_to_eci * g.state.quat_body_to_eci.conjugate());
  const Vec3 w = aa.angle() * aa.axis() / h;
  dBodySetLinearVel(g.ode_body, v.x(), v.y(), v.z());
  dBodySetAngularVel(g.ode_body, w.x(), w.y(), w.z());
}

void Simulation::update_stack_mass() {
  std::vector<MassProperties> parts{bodies_[0].own_mass};
  for (int b = 1; b < body_count(); ++b) {
    if (!payloads_[b].early) continue;
    parts.push_back(transform_mass_properties(
        bodies_[b].own_mass, attached_placement(*scenario_->payloads[b - 1].attachment)));
  }
  stack_.mass = combine_mass_properties(parts);
  stack_.inertial = make_inertial_params(stack_.mass);
}

void Simulation::update_stack_state() {
  // the stack moves with the upper stage (its frame is the upper stage's)
  const Group& us = groups_[0];
  stack_.state = us.state;
  stack_.state.pos_m = world_point(us, stack_.mass.cog_body_m);
  stack_.state.vel_mps = world_point_velocity(us, stack_.mass.cog_body_m);
}

const RigidState& Simulation::control_state() const {
  return options_.brute_force ? stack_.state : groups_[0].state;
}

const InertialParams& Simulation::control_inertial() const {
  return options_.brute_force ? stack_.inertial : groups_[0].inertial;
}

// --- queries -------------------------------------------------------------------------------

const std::string& Simulation::body_name(int i) const {
  return i == 0 ? scenario_->upper_stage.name : scenario_->payloads[i - 1].name;
}

int Simulation::body_index(const std::string& name) const {
  for (int i = 0; i < body_count(); ++i)
    if (body_name(i) == name) return i;
  return -1;
}

bool Simulation::body_attached(int i) const {
  const PayloadPhase p = payload_phase(i);
  return p == PayloadPhase::kComposite || p == PayloadPhase::kJointed;
}

PayloadPhase Simulation::payload_phase(int i) const {
  return i == 0 ? PayloadPhase::kFree : payloads_[i].phase;
}

bool Simulation::body_in_ode(int i) const { return groups_[bodies_[i].group].ode_body != nullptr; }

Vec3 Simulation::world_point(const Group& g, const Vec3& p) const {
  return g.state.pos_m + g.state.quat_body_to_eci * (p - g.mass.cog_body_m);
}

Vec3 Simulation::world_point_velocity(const Group& g, const Vec3& p) const {
  const Vec3 arm = g.state.quat_body_to_eci * (p - g.mass.cog_body_m);
  return g.state.vel_mps + (g.state.quat_body_to_eci * g.state.rate_body_radps).cross(arm);
}

RigidState Simulation::body_state_from(int b, const RigidState& gs) const {
  const BodySlot& slot = bodies_[b];
  const Group& g = groups_[slot.group];
  const Vec3 cog_in_group =
      slot.in_group.pos_m + slot.in_group.quat_child_to_parent * slot.own_mass.cog_body_m;
  const Vec3 arm = gs.quat_body_to_eci * (cog_in_group - g.mass.cog_body_m);
  RigidState s;
  s.pos_m = gs.pos_m + arm;
  s.vel_mps = gs.vel_mps + (gs.quat_body_to_eci * gs.rate_body_radps).cross(arm);
  s.quat_body_to_eci = gs.quat_body_to_eci * slot.in_group.quat_child_to_parent;
  s.rate_body_radps = slot.in_group.quat_child_to_parent.conjugate() * gs.rate_body_radps;
  return s;
}

RigidState Simulation::body_state_relative(int b) const {
  return body_state_from(b, groups_[bodies_[b].group].state);
}

BodyKinematics Simulation::kinematics(int b, const RigidState& gs) const {
  const RigidState s = body_state_from(b, gs);
  BodyKinematics k;
  k.cog_m = s.pos_m;
  k.vel_mps = s.vel_mps;
  k.quat = s.quat_body_to_eci;
  k.origin_m = s.pos_m - s.quat_body_to_eci * bodies_[b].own_mass.cog_body_m;
  k.rate_eci_radps = s.quat_body_to_eci * s.rate_body_radps;
  k.free = b != 0 && payloads_[b].phase == PayloadPhase::kFree;
  k.t_free_s = b == 0 ? 0.0 : payloads_[b].result.t_free_s;
  return k;
}

BodyStateEci Simulation::body_state_eci(int b) const {
  const RigidState r = body_state_relative(b);
  const CartesianState ref = ref_.state();
  return {ref.pos_m + r.pos_m, ref.vel_mps + r.vel_mps, r.quat_body_to_eci, r.rate_body_radps};
}

Vec3 Simulation::body_point_eci(int b, const Vec3& p) const {
  const BodySlot& slot = bodies_[b];
  const Group& g = groups_[slot.group];
  const Vec3 in_group = slot.in_group.pos_m + slot.in_group.quat_child_to_parent * p;
  return ref_.state().pos_m + world_point(g, in_group);
}

Momentum Simulation::total_momentum() const {
  Momentum m;
  for (const Group& g : groups_) {
    if (g.members.empty()) continue;
    const Vec3 p = g.mass.mass_kg * g.state.vel_mps;
    m.linear_kgmps += p;
    m.angular_kgm2ps +=
        g.state.pos_m.cross(p) + spin_angular_momentum_eci(g.state, g.inertial.inertia_kgm2);
  }
  return m;
}

// --- stepping ------------------------------------------------------------------------------

double Simulation::next_stop_time(double t_limit) const {
  const SimulationSpec& sim = scenario_->sim;
  double t1 = std::min(t_limit, sim.t_end_s);
  if (!actions_.empty()) t1 = std::min(t1, actions_.begin()->t_s);
  t1 = std::min(t1, static_cast<double>(next_output_index_) * sim.output_dt_s);
  if (ode_active() || options_.brute_force) {
    // fine steps of separation_dt_s (brute force: brute_force_dt_s throughout); near a stop,
    // one step of up to 1.5 dt or two equal ones, so that no sliver of a step is left (ODE's
    // constraint correction scales as 1/h)
    const double dt = options_.brute_force ? options_.brute_force_dt_s : sim.step.separation_dt_s;
    const double rest = t1 - t_s_;
    if (rest <= 1.5 * dt) return t1;
    if (rest < 2.0 * dt) return t_s_ + 0.5 * rest;
    return t_s_ + dt;
  }
  // coast grid: multiples of the coast step
  const double dt = sim.step.coast_dt_s;
  double k = std::floor(t_s_ / dt) + 1.0;
  if (k * dt - t_s_ < 1e-9 * dt) k += 1.0;
  t1 = std::min(t1, k * dt);
  // close approaches: no monitored pair may touch within a step (conservative advancement)
  const double safe = std::max(clearance_.safe_step_s(), scenario_->collision.min_step_s);
  if (t_s_ + safe < t1) t1 = t_s_ + safe;
  return t1;
}

void Simulation::add_host_load(int b, const Vec3& force_eci_n, const Vec3& torque_body_nm) {
  host_loads_[b].force_eci_n += force_eci_n;
  host_loads_[b].torque_body_nm += torque_body_nm;
}

void Simulation::step() { step_with_limit(scenario_->sim.t_end_s); }

void Simulation::advance_to(double t_s) {
  double target = std::min(t_s, scenario_->sim.t_end_s);
  if (host_driven_) target = std::min(target, host_.t1_s);
  while (t_s_ < target && !stopped_) step_with_limit(target);
}

void Simulation::step_with_limit(double t_limit) {
  if (finished()) return;
  if (host_driven_) {
    // no step beyond the prescribed motion of the upper stage
    if (t_s_ >= host_.t1_s) return;
    t_limit = std::min(t_limit, host_.t1_s);
  }
  world_busy_ = true;
  const double t0 = t_s_;
  const double t1 = next_stop_time(t_limit);
  if (options_.brute_force) update_stack_state();
  const double max_rot = scenario_->sim.step.max_rotation_per_substep_rad;
  // the controllers see the state at the step start (before the reference moves on)
  compute_aocs_loads(t1 - t0);
  compute_drag(t0);
  // what a fly-by refinement needs to re-simulate this step
  step_t0_s_ = t0;
  step_had_ode_ = ode_active();
  step_start_states_.resize(groups_.size());
  step_loads_.resize(groups_.size());
  for (size_t i = 0; i < groups_.size(); ++i) {
    step_start_states_[i] = groups_[i].state;
    step_loads_[i] = {groups_[i].drag_eci_n, Vec3::Zero()};
  }
  step_loads_[0].force_eci_n += thrust_eci_n_;
  step_loads_[0].torque_body_nm = aocs_torque_body_nm_;
  // host loads to their groups: force at the group's CoG and torque about it (ECI)
  host_group_loads_.assign(groups_.size(), ExternalLoads{});
  for (int b = 0; b < body_count(); ++b) {
    const ExternalLoads& h = host_loads_[b];
    if (h.force_eci_n.isZero(0.0) && h.torque_body_nm.isZero(0.0)) continue;
    const int gi = bodies_[b].group;
    const RigidState s = body_state_relative(b);
    ExternalLoads& gl = host_group_loads_[gi];
    gl.force_eci_n += h.force_eci_n;
    gl.torque_body_nm += s.quat_body_to_eci * h.torque_body_nm +
                         (s.pos_m - groups_[gi].state.pos_m).cross(h.force_eci_n);
  }
  for (size_t i = 0; i < groups_.size(); ++i) {
    step_loads_[i].force_eci_n += host_group_loads_[i].force_eci_n;
    step_loads_[i].torque_body_nm +=
        groups_[i].state.quat_body_to_eci.conjugate() * host_group_loads_[i].torque_body_nm;
  }
  host_loads_.assign(host_loads_.size(), ExternalLoads{});
  ref_.advance_to(t1);
  // a prescribed upper stage: its state at t1 (the ODE step moves it there)
  const RigidState host_t1 = host_driven_ ? host_group_state(t1) : RigidState{};
  const bool ode = ode_active();
  if (ode) {
    for (Group& g : groups_) {
      if (!g.ode_body) continue;
      g.ode_spin_eci = spin_angular_momentum_eci(g.state, g.inertial.inertia_kgm2);
      g.ode_torque_eci.setZero();
    }
    apply_ode_forces(t0, t1);
    for (size_t i = 0; i < groups_.size(); ++i) {
      Group& g = groups_[i];
      const ExternalLoads& h = host_group_loads_[i];
      if (!g.ode_body) continue;
      dBodyAddForce(g.ode_body, h.force_eci_n.x(), h.force_eci_n.y(), h.force_eci_n.z());
      dBodyAddTorque(g.ode_body, h.torque_body_nm.x(), h.torque_body_nm.y(), h.torque_body_nm.z());
      g.ode_torque_eci += h.torque_body_nm;
    }
    if (host_driven_) prepare_kinematic_stage(t0, t1, host_t1);
    world_->step(t1 - t0, scenario_->sim.step.separation_dt_s);
    correct_ode_spin(t1 - t0);
    ++ode_steps_;
  }
  for (size_t i = 0; i < groups_.size(); ++i) {
    Group& g = groups_[i];
    if (g.members.empty() || g.ode_body || (host_driven_ && i == 0)) continue;
    const ExternalLoads& loads = step_loads_[i];
    substeps_ += propagate_free_body(g.state, g.inertial, ref_, t0, t1, loads, max_rot);
  }
  if (burn_ >= 0) burn_dv_achieved_ += thrust_eci_n_ * ((t1 - t0) / control_inertial().mass_kg);
  if (host_driven_) set_upper_stage_from_host(host_t1);
  t_s_ = t1;
  ++steps_;
  check_state(t_s_);
  if (ode) after_ode_step(t0, t1);
  run_due_actions();
  finish_separations();
  update_clearance();
  rectify_if_needed();
  const double dt_out = scenario_->sim.output_dt_s;
  const bool output_time = t_s_ >= static_cast<double>(next_output_index_) * dt_out;
  while (static_cast<double>(next_output_index_) * dt_out <= t_s_) ++next_output_index_;
  world_busy_ = false;
  if ((output_time || finished()) && sampler_) sampler_(*this);
}

void Simulation::apply_ode_forces(double t0, double t1) {
  const GravityField& grav = scenario_->sim.gravity;
  const Vec3 ref_pos = ref_.position_at(t0);
  // relative gravity at the start of the step (it is ~n^2 x: tiny over a short window)
  const bool brute = options_.brute_force;
  const Vec3 g_ref = gravity_accel(ref_pos, grav);
  // g(r_ref + x) - g(r_ref), with g(r_ref) evaluated once for all bodies
  auto relative_g = [&](const Vec3& x) {
    return x.isZero(0.0) ? Vec3::Zero() : Vec3(gravity_accel(ref_pos + x, grav) - g_ref);
  };
  // brute force: the stack's bodies all fall with the stack's CoG, as the composite does
  const Vec3 g_stack = brute ? relative_g(stack_.state.pos_m) : Vec3::Zero();
  for (Group& g : groups_) {
    if (!g.ode_body) continue;
    const int lead = g.members.front();
    const bool in_stack = brute && (lead == 0 || payloads_[lead].early);
    const Vec3 g_rel = in_stack ? g_stack : relative_g(g.state.pos_m);
    const Vec3 f = g.mass.mass_kg * g_rel +
                   (brute && lead == 0 ? Vec3::Zero() : g.drag_eci_n);
    dBodyAddForce(g.ode_body, f.x(), f.y(), f.z());
  }
  const double h = t1 - t0;
  Group& us = groups_[0];
  if (us.ode_body) {
    const Vec3 tq = us.state.quat_body_to_eci * aocs_torque_body_nm_;
    dBodyAddTorque(us.ode_body, tq.x(), tq.y(), tq.z());
    us.ode_torque_eci += tq;
    if (brute) {
      // the composite's loads act at its CoG
      add_ode_force_at(us, thrust_eci_n_ + us.drag_eci_n, stack_.state.pos_m);
    } else {
      dBodyAddForce(us.ode_body, thrust_eci_n_.x(), thrust_eci_n_.y(), thrust_eci_n_.z());
    }
  }
  for (int b = 1; b < body_count(); ++b) {
    PayloadRuntime& pr = payloads_[b];
    if (pr.phase != PayloadPhase::kReleased) continue;
    Group& pg = groups_[bodies_[b].group];
    const auto& specs = scenario_->payloads[b - 1].separation.actuators;
    for (size_t k = 0; k < specs.size(); ++k) {
      ActuatorRuntime& ar = pr.actuators[k];
      if (!ar.active || ar.done) continue;
      const ActuatorSpec& a = specs[k];
      // leapfrog kick window: from where the last one ended to the middle of this step
      const double tau0 = ar.kicked_to_s;
      const double tau1 = t0 + 0.5 * h - ar.t_start_s;
      ar.kicked_to_s = tau1;
      const Vec3 p_us = world_point(us, ar.anchor_us_m);
      const Vec3 p_pl = world_point(pg, ar.anchor_pl_m);
      const Vec3 dir = us.state.quat_body_to_eci * a.direction_us;
      double impulse = 0.0;
      if (a.model == ActuatorModel::kCosine) {
        impulse = cosine_impulse_ns(a, tau0, tau1);
      } else {
        // the extension along the kick window, x(tau) = x + v tau + a tau^2 / 2 about the step
        // start (ODE's velocity is half a step old: v = xdot + a h / 2); the force at the
        // window's middle, the window cut where the extension reaches the final stroke
        const double x = (p_pl - p_us).dot(dir);
        const double xdot =
            (world_point_velocity(pg, ar.anchor_pl_m) - world_point_velocity(us, ar.anchor_us_m))
                .dot(dir);
        const double acc =
            stroke_force_n(a, x) * (1.0 / pg.mass.mass_kg + 1.0 / us.mass.mass_kg);
        const double v = xdot + 0.5 * h * acc;
        const double now = t0 - ar.t_start_s;
        const double ta = tau0 - now;
        double tb = tau1 - now;
        const double rest = a.stroke_m - x;
        const double disc = v * v + 2.0 * acc * rest;
        // the crossing time (negative when the stroke ended in the window's first half)
        if (disc >= 0.0 && v + std::sqrt(disc) > 0.0)
          tb = std::clamp(2.0 * rest / (v + std::sqrt(disc)), ta, tb);
        else if (rest <= 0.0)
          tb = ta;
        const double tm = 0.5 * (ta + tb);
        impulse = stroke_force_n(a, x + v * tm + 0.5 * acc * tm * tm) * (tb - ta);
        // the stroke ends inside this kick window: this was the last kick
        if (tb < tau1 - now) {
          ar.done = true;
          add_event(EventKind::kActuatorEnd, b,
                    "actuator " + std::to_string(k) + " (stroke) end of stroke " +
                        fmt(a.stroke_m) + " m at t = " + fmt(t0 + tb, 12) + " s");
        }
      }
      // the pair acts at one point (the contact on the payload): no spurious net torque
      const Vec3 f = (impulse / h) * dir;
      add_ode_force_at(pg, f, p_pl);
      add_ode_force_at(us, -f, p_pl);
    }
  }
}

void Simulation::add_ode_force_at(Group& g, const Vec3& f, const Vec3& p) {
  dBodyAddForceAtPos(g.ode_body, f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
  g.ode_torque_eci += (p - g.state.pos_m).cross(f);
}

void Simulation::correct_ode_spin(double h) {
  // ODE's rotation update is first order and lets a spinning system's angular momentum
  // drift (~1e-6 over an actuation at 1 ms steps). Every torque on an ODE body is known here:
  // the applied ones and the joints' (from their feedback, equal and opposite pairs), so the
  // spin angular momentum is advanced exactly, L += h * torque, and the body rate follows
  // from it with the new attitude. The system's angular momentum is then conserved.
  auto add_joint_torque = [](Group& g, const dJointFeedback& fb, bool first) {
    const dReal* t = first ? fb.t1 : fb.t2;
    g.ode_torque_eci += Vec3(t[0], t[1], t[2]);
  };
  for (int b = 1; b < body_count(); ++b) {
    const PayloadRuntime& pr = payloads_[b];
    Group& pg = groups_[bodies_[b].group];
    if (pr.fixed) {
      add_joint_torque(groups_[0], pr.feedback, true);
      add_joint_torque(pg, pr.feedback, false);
    }
    if (pr.slider) {
      add_joint_torque(groups_[0], pr.slider_feedback, true);
      add_joint_torque(pg, pr.slider_feedback, false);
    }
  }
  for (Group& g : groups_) {
    if (!g.ode_body || (host_driven_ && &g == &groups_[0])) continue;
    g.state = OdeWorld::read_body(g.ode_body);
    const Vec3 spin = g.ode_spin_eci + h * g.ode_torque_eci;
    const Quat& q = g.state.quat_body_to_eci;
    g.state.rate_body_radps = g.inertial.inv_inertia_per_kgm2 * (q.conjugate() * spin);
    const Vec3 w = q * g.state.rate_body_radps;
    dBodySetAngularVel(g.ode_body, w.x(), w.y(), w.z());
  }
}

void Simulation::after_ode_step(double /*t0*/, double t1) {
  Group& us = groups_[0];
  for (int b = 1; b < body_count(); ++b) {
    PayloadRuntime& pr = payloads_[b];
    if (pr.phase != PayloadPhase::kJointed && pr.phase != PayloadPhase::kReleased) continue;
    const PayloadSpec& spec = scenario_->payloads[b - 1];
    Group& pg = groups_[bodies_[b].group];
    // joint loads: force on the payload and torque about its interface point, payload axes
    if (options_.record_joint_loads && !pr.early) {
      JointLoadSample s;
      s.t_s = t1;
      s.body = b;
      s.joint_active = pr.fixed != nullptr;
      if (pr.fixed) {
        const Vec3 f(pr.feedback.f2[0], pr.feedback.f2[1], pr.feedback.f2[2]);
        const Vec3 t(pr.feedback.t2[0], pr.feedback.t2[1], pr.feedback.t2[2]);
        const Vec3 p_if = world_point(pg, spec.attachment->interface_payload_m);
        const Quat q_inv = pg.state.quat_body_to_eci.conjugate();
        s.force_body_n = q_inv * f;
        s.torque_interface_body_nm = q_inv * (t + (pg.state.pos_m - p_if).cross(f));
      }
      joint_loads_.push_back(s);
    }
    if (pr.phase != PayloadPhase::kReleased) continue;
    // rail: free once the interface point has travelled the rail length
    if (pr.slider) {
      const Vec3 axis = us.state.quat_body_to_eci * spec.rail->axis_us;
      const double travel = (world_point(pg, spec.attachment->interface_payload_m) -
                             world_point(us, spec.attachment->point_us_m))
                                .dot(axis);
      if (travel > spec.rail->length_m) {
        world_->remove_joint(pr.slider);
        pr.slider = nullptr;
        const double speed = (world_point_velocity(pg, spec.attachment->interface_payload_m) -
                              world_point_velocity(us, spec.attachment->point_us_m))
                                 .dot(axis);
        pr.result.t_rail_exit_s =
            speed > 0.0 ? t1 - (travel - spec.rail->length_m) / speed : t1;
        add_event(EventKind::kRailExit, b,
                  "left the rail at t = " + fmt(pr.result.t_rail_exit_s, 12) + " s, " +
                      fmt(speed) + " m/s along it");
      }
    }
  }
}

void Simulation::run_due_actions() {
  while (!actions_.empty() && actions_.begin()->t_s <= t_s_) {
    const Action a = *actions_.begin();
    actions_.erase(actions_.begin());
    PayloadRuntime& pr = payloads_[a.body];
    switch (a.kind) {
      case ActionKind::kWindowStart:
        if (pr.phase == PayloadPhase::kComposite) {
          start_window(a.body);
        } else if (pr.early) {
          // brute force: already on its joint; it leaves the stack
          pr.early = false;
          update_stack_mass();
        }
        break;
      case ActionKind::kCommand:
        if (pr.phase == PayloadPhase::kJointed)
          add_event(EventKind::kSeparationCommand, a.body,
                    "release after t_act = " +
                        fmt(scenario_->payloads[a.body - 1].separation.t_act_s) + " s");
        break;
      case ActionKind::kRelease:
        if (pr.phase == PayloadPhase::kJointed) release(a.body);
        break;
      case ActionKind::kAttitudeCommand: {
        attitude_cmd_ = scenario_->aocs.attitude[static_cast<size_t>(a.index)];
        add_event(EventKind::kAttitudeMode, 0,
                  std::string("attitude mode ") + attitude_mode_name(attitude_cmd_.mode));
        break;
      }
      case ActionKind::kBurnStart:
        start_burn(a.index);
        break;
      case ActionKind::kBurnEnd:
        if (burn_ == a.index) end_burn();
        break;
      case ActionKind::kActuatorEnd: {
        ActuatorRuntime& ar = pr.actuators[static_cast<size_t>(a.index)];
        const double t_impulse =
            scenario_->payloads[a.body - 1].separation.actuators[a.index].t_impulse_s;
        if (ar.active && !ar.done && ar.kicked_to_s < t_impulse) {
          // the last half kick is still to come: one more step
          schedule(t_s_ + scenario_->sim.step.separation_dt_s, ActionKind::kActuatorEnd, a.body,
                   a.index);
        } else if (ar.active && !ar.done) {
          ar.done = true;
          add_event(EventKind::kActuatorEnd, a.body,
                    "actuator " + std::to_string(a.index) + " (cosine) impulse " +
                        fmt(cosine_total_impulse_ns(
                            scenario_->payloads[a.body - 1].separation.actuators[a.index])) +
                        " N s");
        }
        break;
      }
    }
  }
}

// --- hand-overs ----------------------------------------------------------------------------

int Simulation::split_from_group(int b) {
  // the body leaves its group with the group's rigid motion at its CoG; the group's CoG moves
  // so that linear and angular momentum are unchanged
  const RigidState body_state = body_state_relative(b);
  const int gi = bodies_[b].group;
  Group& from = groups_[gi];
  const Vec3 old_cog = from.mass.cog_body_m;
  from.members.erase(std::find(from.members.begin(), from.members.end(), b));
  recompute_group_mass(from);
  const Vec3 arm = from.state.quat_body_to_eci * (from.mass.cog_body_m - old_cog);
  from.state.pos_m += arm;
  from.state.vel_mps += (from.state.quat_body_to_eci * from.state.rate_body_radps).cross(arm);
  if (from.ode_body) update_ode_body(from);

  Group g;
  g.members.push_back(b);
  bodies_[b].group = static_cast<int>(groups_.size());
  bodies_[b].in_group = Placement{};
  recompute_group_mass(g);
  // the group frame is the body frame; the group CoG is the body CoG
  g.state = body_state;
  groups_.push_back(std::move(g));
  return bodies_[b].group;
}

void Simulation::ensure_in_ode(Group& g) {
  if (g.ode_body) return;
  g.ode_body = world_->add_body(g.state, g.inertial);
  // a prescribed upper stage is kinematic in ODE: joints and forces do not move it
  if (host_driven_ && &g == &groups_[0]) dBodySetKinematic(g.ode_body);
}

void Simulation::update_ode_body(Group& g) {
  // the composite's mass and CoG changed: move the ODE body to the new CoG and re-seat the
  // joints on it (ODE keeps joint anchors relative to the body origin, which is its CoG)
  for (int b = 1; b < body_count(); ++b) {
    PayloadRuntime& pr = payloads_[b];
    if (pr.fixed) world_->remove_joint(pr.fixed);
    if (pr.slider) world_->remove_joint(pr.slider);
  }
  world_->remove_body(g.ode_body);
  g.ode_body = nullptr;
  ensure_in_ode(g);
  rebuild_joints();
}

void Simulation::rebuild_joints() {
  dBodyID us = groups_[0].ode_body;
  for (int b = 1; b < body_count(); ++b) {
    PayloadRuntime& pr = payloads_[b];
    dBodyID pb = groups_[bodies_[b].group].ode_body;
    if (pr.fixed) {
      pr.fixed = world_->add_fixed_joint(us, pb, &pr.feedback);
    }
    if (pr.slider) {
      const Vec3 axis =
          groups_[0].state.quat_body_to_eci * scenario_->payloads[b - 1].rail->axis_us;
      pr.slider = world_->add_slider_joint(us, pb, axis, &pr.slider_feedback);
    }
  }
}

void Simulation::start_window(int b) {
  // the payload leaves the composite for its own ODE body on a fixed joint
  Group& us_before = groups_[0];
  const bool us_was_in_ode = us_before.ode_body != nullptr;
  const int gi = split_from_group(b);
  Group& us = groups_[0];
  if (!us_was_in_ode) ensure_in_ode(us);
  Group& pg = groups_[gi];
  ensure_in_ode(pg);
  PayloadRuntime& pr = payloads_[b];
  pr.phase = PayloadPhase::kJointed;
  pr.fixed = world_->add_fixed_joint(us.ode_body, pg.ode_body, &pr.feedback);
  pr.result.body = b;
}

void Simulation::release(int b) {
  const PayloadSpec& spec = scenario_->payloads[b - 1];
  PayloadRuntime& pr = payloads_[b];
  Group& us = groups_[0];
  Group& pg = groups_[bodies_[b].group];
  pr.result.t_command_s = spec.separation.t_sep_s;
  pr.result.t_release_s = t_s_;
  pr.result.attachment_drift_m = (world_point(pg, spec.attachment->interface_payload_m) -
                                  world_point(us, spec.attachment->point_us_m))
                                     .norm();
  world_->remove_joint(pr.fixed);
  pr.fixed = nullptr;
  pr.phase = PayloadPhase::kReleased;
  add_event(EventKind::kJointDestroyed, b,
            "attachment drift " + fmt(pr.result.attachment_drift_m) + " m");
  if (spec.rail) {
    const Vec3 axis = us.state.quat_body_to_eci * spec.rail->axis_us;
    pr.slider = world_->add_slider_joint(us.ode_body, pg.ode_body, axis, &pr.slider_feedback);
  }
  const auto& specs = spec.separation.actuators;
  pr.actuators.assign(specs.size(), ActuatorRuntime{});
  for (size_t k = 0; k < specs.size(); ++k) {
    ActuatorRuntime& ar = pr.actuators[k];
    ar.active = true;
    ar.t_start_s = t_s_;
    ar.anchor_us_m = specs[k].pos_us_m;
    // the same physical point, fixed in the payload
    const Vec3 p = world_point(us, specs[k].pos_us_m);
    ar.anchor_pl_m = pg.mass.cog_body_m + pg.state.quat_body_to_eci.conjugate() * (p - pg.state.pos_m);
    add_event(EventKind::kActuatorStart, b,
              "actuator " + std::to_string(k) +
                  (specs[k].model == ActuatorModel::kCosine
                       ? " (cosine) F_max " + fmt(specs[k].f_max_n) + " N for " +
                             fmt(specs[k].t_impulse_s) + " s"
                       : " (stroke) F_k " + fmt(specs[k].f_k_n) + " N over " +
                             fmt(specs[k].stroke_m) + " m"));
    if (specs[k].model == ActuatorModel::kCosine)
      schedule(t_s_ + specs[k].t_impulse_s, ActionKind::kActuatorEnd, b, static_cast<int>(k));
  }
}

bool Simulation::command_separation(int b) {
  if (b <= 0 || b >= body_count()) return false;
  world_busy_ = true;
  PayloadRuntime& pr = payloads_[b];
  if (pr.phase == PayloadPhase::kComposite) start_window(b);
  if (pr.phase != PayloadPhase::kJointed) {
    world_busy_ = false;
    return false;
  }
  if (pr.early) {
    pr.early = false;
    update_stack_mass();
  }
  // the scheduled actions of this payload are void
  for (auto it = actions_.begin(); it != actions_.end();)
    it = (it->body == b && it->kind != ActionKind::kActuatorEnd) ? actions_.erase(it) : std::next(it);
  add_event(EventKind::kSeparationCommand, b, "commanded by the host");
  release(b);
  pr.result.t_command_s = t_s_;
  finish_separations();
  world_busy_ = false;
  return true;
}

void Simulation::finish_separations() {
  for (int b = 1; b < body_count(); ++b) {
    PayloadRuntime& pr = payloads_[b];
    if (pr.phase != PayloadPhase::kReleased || pr.slider) continue;
    bool done = true;
    for (const ActuatorRuntime& ar : pr.actuators) done = done && ar.done;
    if (done) to_free_flight(b);
  }
  // the upper stage leaves ODE when nothing is jointed or released any more
  Group& us = groups_[0];
  if (!us.ode_body) return;
  for (int b = 1; b < body_count(); ++b)
    if (payloads_[b].phase == PayloadPhase::kJointed || payloads_[b].phase == PayloadPhase::kReleased)
      return;
  if (!host_driven_) us.state = OdeWorld::read_body(us.ode_body);
  world_->remove_body(us.ode_body);
  us.ode_body = nullptr;
}

void Simulation::to_free_flight(int b) {
  PayloadRuntime& pr = payloads_[b];
  Group& pg = groups_[bodies_[b].group];
  pg.state = OdeWorld::read_body(pg.ode_body);
  world_->remove_body(pg.ode_body);
  pg.ode_body = nullptr;
  pr.phase = PayloadPhase::kFree;

  // the separation's outcome
  const PayloadSpec& spec = scenario_->payloads[b - 1];
  const RigidState us = body_state_relative(0), pl = body_state_relative(b);
  SeparationResult& r = pr.result;
  r.t_free_s = t_s_;
  r.rel_vel_eci_mps = pl.vel_mps - us.vel_mps;
  const Mat3 att_eci = us.quat_body_to_eci.toRotationMatrix() * attachment_frame(spec.attachment->normal_us);
  r.rel_vel_attachment_mps = att_eci.transpose() * r.rel_vel_eci_mps;
  r.rate_body_radps = pl.rate_body_radps;
  r.rate_rel_body_radps =
      pl.rate_body_radps - pl.quat_body_to_eci.conjugate() * (us.quat_body_to_eci * us.rate_body_radps);
  separation_results_.push_back(r);
  add_event(EventKind::kFreeFlight, b,
            "separation velocity " + fmt(r.rel_vel_eci_mps.norm()) + " m/s, tip-off " +
                fmt(r.rate_body_radps.norm() * kRadToDeg) + " deg/s");
}

SensedState Simulation::sense() {
  const RigidState& us = control_state();
  const CartesianState ref = ref_.state();
  SensedState s{us.quat_body_to_eci, us.rate_body_radps, ref.pos_m + us.pos_m,
                ref.vel_mps + us.vel_mps};
  const AocsSpec& aocs = scenario_->aocs;
  if (aocs.attitude_noise_rad > 0.0 || aocs.rate_noise_radps > 0.0) {
    std::normal_distribution<double> n01(0.0, 1.0);
    const Vec3 da(n01(noise_rng_), n01(noise_rng_), n01(noise_rng_));
    const Vec3 dw(n01(noise_rng_), n01(noise_rng_), n01(noise_rng_));
    const Vec3 rot = aocs.attitude_noise_rad * da;
    if (rot.norm() > 0.0)
      s.quat_body_to_eci = s.quat_body_to_eci * Quat(Eigen::AngleAxisd(rot.norm(), rot.normalized()));
    s.rate_body_radps += aocs.rate_noise_radps * dw;
  }
  return s;
}

void Simulation::compute_drag(double t_s) {
  // F = -1/2 rho c_D S |v_rel| v_rel at the step start, held over the step; an attached
  // payload's drag is the upper composite's (its c_D S is the upper stage's)
  if (!scenario_->sim.drag) return;
  const CartesianState ref = ref_.state();
  const double w_earth = scenario_->sim.gravity.earth.rotation_rate_radps;
  for (Group& g : groups_) {
    if (g.members.empty()) continue;
    const int lead = g.members.front();
    // brute force: a payload in the stack has no drag of its own, the stack has the
    // composite's (at its CoG)
    if (options_.brute_force && lead != 0 && payloads_[lead].early) {
      g.drag_eci_n.setZero();
      continue;
    }
    const RigidState& gs = options_.brute_force && lead == 0 ? stack_.state : g.state;
    const DragProperties& d = lead == 0 ? scenario_->upper_stage.drag : scenario_->payloads[lead - 1].drag;
    const Vec3 r = ref.pos_m + gs.pos_m;
    const Vec3 v_rel = vel_wrt_atmosphere_eci_mps(r, ref.vel_mps + gs.vel_mps, w_earth);
    const double rho = density_kgpm3(scenario_->sim.atmosphere, r, t_s);
    g.drag_eci_n = -0.5 * rho * d.cd * d.area_m2 * v_rel.norm() * v_rel;
  }
}

void Simulation::compute_aocs_loads(double hold_s) {
  // torque and thrust held over the coming step (zero-order hold)
  if (!scenario_->aocs.enabled) return;
  const RigidState& us = control_state();
  aocs_torque_body_nm_ = attitude_cmd_.mode == AttitudeMode::kCoast
                             ? Vec3::Zero()
                             : attitude_torque_nm(scenario_->aocs, attitude_cmd_, sense(),
                                                  control_inertial().inertia_kgm2, hold_s);
  thrust_eci_n_.setZero();
  if (burn_ < 0) return;
  const OrbitCommand& cmd = scenario_->aocs.orbit[static_cast<size_t>(burn_)];
  const double f = scenario_->aocs.thrust_n;
  if (cmd.mode == OrbitMode::kBoost)
    thrust_eci_n_ = f * (us.quat_body_to_eci * scenario_->aocs.engine_axis_body);
  else
    thrust_eci_n_ = f * burn_dir_eci_;
}

void Simulation::start_burn(int index) {
  const OrbitCommand& cmd = scenario_->aocs.orbit[static_cast<size_t>(index)];
  if (burn_ >= 0) end_burn();
  burn_ = index;
  burn_dv_achieved_.setZero();
  const double f = scenario_->aocs.thrust_n;
  std::ostringstream d;
  if (cmd.mode == OrbitMode::kBoost) {
    burn_end_s_ = t_s_ + cmd.duration_s;
    d << "boost " << fmt(f) << " N for " << fmt(cmd.duration_s) << " s";
  } else {
    // a finite burn along the commanded change; it lasts |dv| m / F
    const BodyStateEci us = body_state_eci(0);
    const Vec3 dv = cmd.dv_frame == DeltaVFrame::kLvlh
                        ? Vec3(dcm_lvlh_to_eci(us.pos_eci_m, us.vel_eci_mps) * cmd.dv_mps)
                        : cmd.dv_mps;
    burn_dir_eci_ = dv.normalized();
    burn_end_s_ = t_s_ + dv.norm() * control_inertial().mass_kg / f;
    d << "delta-v " << fmt(dv.norm()) << " m/s, burn " << fmt(burn_end_s_ - t_s_) << " s";
  }
  schedule(burn_end_s_, ActionKind::kBurnEnd, 0, index);
  add_event(EventKind::kManoeuvreStart, 0, d.str());
}

void Simulation::end_burn() {
  add_event(EventKind::kManoeuvreEnd, 0,
            "achieved delta-v " + fmt(burn_dv_achieved_.norm(), 9) + " m/s");
  burn_ = -1;
  thrust_eci_n_.setZero();
}

void Simulation::update_clearance() {
  // no pair is monitored before a payload is free: nothing to do (the coast before the first
  // separation stays cheap however many payloads ride on the stage)
  bool any_free = false;
  for (int b = 1; b < body_count() && !any_free; ++b)
    any_free = payloads_[b].phase == PayloadPhase::kFree;
  if (!any_free) return;
  // (a member buffer: no allocation in the step loop)
  std::vector<BodyKinematics>& k = kinematics_buf_;
  k.resize(bodies_.size());
  for (int b = 0; b < body_count(); ++b) k[b] = kinematics(b, groups_[bodies_[b].group].state);
  const std::vector<int> touched = clearance_.update(
      t_s_, k, [this](int a, int b, double& t_min) { return refine_flyby(a, b, t_min); },
      ref_.state().pos_m);
  for (int i : touched) {
    const PairState& p = clearance_.pairs()[static_cast<size_t>(i)];
    const Vec3& c = p.contact_point_eci_m;
    std::ostringstream d;
    d.precision(9);
    d << "contact at ECI [" << c.x() << ", " << c.y() << ", " << c.z() << "] m, surface distance "
      << p.surface_distance_m << " m, relative velocity " << p.contact_rel_vel_mps.norm() << " m/s";
    events_.push_back({t_s_, EventKind::kCollision, body_name(p.b), body_name(p.a), d.str()});
    if (!scenario_->collision.continue_after_collision) stopped_ = true;
  }
}

double Simulation::refine_flyby(int a, int b, double& t_min) const {
  // re-simulate the last step for the two bodies' groups with a fine step (both in free
  // flight then; otherwise the step's end value stands)
  const int ga = bodies_[a].group, gb = bodies_[b].group;
  t_min = t_s_;
  const auto current = [&](int body) { return kinematics(body, groups_[bodies_[body].group].state); };
  double best = clearance_.surface_distance(a, b, current(a), current(b));
  // (a prescribed upper stage is not re-propagated: the step's end value stands)
  if (step_had_ode_ || (host_driven_ && (ga == 0 || gb == 0)) ||
      ga >= static_cast<int>(step_start_states_.size()) ||
      gb >= static_cast<int>(step_start_states_.size()))
    return best;
  const double t0 = step_t0_s_, span = t_s_ - t0;
  if (!(span > 0.0)) return best;
  const int n = std::max(1, static_cast<int>(std::ceil(span / scenario_->collision.refine_dt_s)));
  const double h = span / n;
  const double max_rot = scenario_->sim.step.max_rotation_per_substep_rad;
  RigidState sa = step_start_states_[static_cast<size_t>(ga)];
  RigidState sb = step_start_states_[static_cast<size_t>(gb)];
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + i * h;
    if (i > 0) {
      propagate_free_body(sa, groups_[ga].inertial, ref_, t - h, t, step_loads_[ga], max_rot);
      if (gb != ga)
        propagate_free_body(sb, groups_[gb].inertial, ref_, t - h, t, step_loads_[gb], max_rot);
      else
        sb = sa;
    }
    const double d = clearance_.surface_distance(a, b, kinematics(a, sa), kinematics(b, sb));
    if (d < best) best = d, t_min = t;
  }
  return best;
}

void Simulation::add_event(EventKind kind, int b, const std::string& detail) {
  events_.push_back({t_s_, kind, body_name(b), body_name(0), detail});
}

// --- checks --------------------------------------------------------------------------------

void Simulation::check_state(double t_s) const {
  // runs every step: the message is built only when a check fails
  auto fail = [t_s](const std::string& who, const auto&... parts) {
    std::ostringstream what;
    (what << ... << parts);
    throw NumericalFailure(who, t_s, what.str());
  };
  for (const Group& g : groups_) {
    if (g.members.empty()) continue;
    const RigidState& s = g.state;
    const std::string& who = body_name(g.members.front());
    if (!s.pos_m.allFinite() || !s.vel_mps.allFinite() ||
        !s.quat_body_to_eci.coeffs().allFinite() || !s.rate_body_radps.allFinite())
      fail(who, "non-finite state of ", who, " at t = ", t_s, " s");
    if (s.pos_m.norm() > kRunawayPos_m)
      fail(who, "runaway position of ", who, " at t = ", t_s, " s: ", s.pos_m.norm(),
           " m from the reference point (limit ", kRunawayPos_m, " m)");
    if (s.vel_mps.norm() > kRunawayVel_mps)
      fail(who, "runaway velocity of ", who, " at t = ", t_s, " s: ", s.vel_mps.norm(),
           " m/s relative to the reference point (limit ", kRunawayVel_mps, " m/s)");
    if (s.rate_body_radps.norm() > kRunawayRate_radps)
      fail(who, "runaway body rate of ", who, " at t = ", t_s, " s: ", s.rate_body_radps.norm(),
           " rad/s (limit ", kRunawayRate_radps, " rad/s)");
  }
  const CartesianState ref = ref_.state();
  if (!ref.pos_m.allFinite() || !ref.vel_mps.allFinite() ||
      ref.pos_m.norm() < 0.1 * scenario_->sim.gravity.earth.radius_m) {
    std::ostringstream what;
    what << "reference orbit failed at t = " << t_s << " s (radius " << ref.pos_m.norm() << " m)";
    throw NumericalFailure("reference", t_s, what.str());
  }
}

void Simulation::rectify_if_needed() {
  // re-centre the relative frame on the upper composite: absolute states are unchanged
  // (not while bodies are in ODE: their positions live in the ODE world)
  if (ode_active()) return;
  const RigidState& anchor = groups_[0].state;
  if (anchor.pos_m.norm() <= scenario_->sim.step.rectify_distance_m) return;
  const Vec3 dx = anchor.pos_m, dv = anchor.vel_mps;
  ref_.shift(dx, dv);
  for (Group& g : groups_) {
    g.state.pos_m -= dx;
    g.state.vel_mps -= dv;
  }
  ++rectifications_;
}

}  // namespace mast
