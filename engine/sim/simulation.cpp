#include "sim/simulation.hpp"

#include <algorithm>
#include <stdexcept>

#include "scenario/validate.hpp"
#include "sim/assemble.hpp"
#include "sim/body_state.hpp"
#include "sim/host_driven.hpp"
#include "sim/stages.hpp"
#include "sim/step.hpp"

namespace mast {

namespace {

// runs f when the scope is left, by any way out
template <typename F>
struct OnExit {
  F f;
  ~OnExit() { f(); }
};

// the scenario obeys every rule of validate() (the loader, the draws and --t-end apply them;
// a scenario built in code is checked here)
const std::shared_ptr<const Scenario>& checked(const std::shared_ptr<const Scenario>& sc) {
  if (!sc) throw std::invalid_argument("Simulation: no scenario");
  const std::vector<Diagnostic> bad = validate(*sc);
  if (!bad.empty())
    throw std::invalid_argument("Simulation: the scenario breaks its rules: " +
                                diagnostics_text(bad));
  return sc;
}

// a body's state at t within a step [t0, t1] from its states at both ends: cubic Hermite in
// position through both velocities (its derivative for the velocity), the attitude turned at
// a constant rate from one end to the other (slerp), the rate linear
BodyStateEci interpolate_state(const BodyStateEci& a, const BodyStateEci& b, double t0, double t1,
                               double t) {
  const double h = t1 - t0;
  if (!(h > 0.0)) return b;
  const double u = (t - t0) / h, u2 = u * u, u3 = u2 * u;
  // (h00 + h01 = 1 and d00 + d01 = 0: the start's weights are folded into dp)
  const double h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  const double d10 = 3 * u2 - 4 * u + 1, d01 = -6 * u2 + 6 * u, d11 = 3 * u2 - 2 * u;
  BodyStateEci s;
  // about the start (ECI positions are large: the offset keeps the digits)
  const Vec3 dp = b.pos_eci_m - a.pos_eci_m;
  s.pos_eci_m = a.pos_eci_m + ((h10 * h) * a.vel_eci_mps + h01 * dp + (h11 * h) * b.vel_eci_mps);
  s.vel_eci_mps = d10 * a.vel_eci_mps + (d01 / h) * dp + d11 * b.vel_eci_mps;
  s.quat_body_to_eci = a.quat_body_to_eci.slerp(u, b.quat_body_to_eci).normalized();
  s.rate_body_radps = (1.0 - u) * a.rate_body_radps + u * b.rate_body_radps;
  return s;
}

}  // namespace

Simulation::Simulation(std::shared_ptr<const Scenario> scenario, SimulationOptions options)
    : scenario_(checked(scenario)), options_(options) {
  if (options_.host_driven && options_.brute_force)
    throw std::logic_error("host-driven mode is not available with the brute-force baseline");
  assemble();
}

Simulation::~Simulation() = default;

void Simulation::assemble() {
  ahead_ = false;
  // one ODE world for the Simulation's life (a campaign worker's runs reuse it), emptied here
  if (world_ && !world_busy_)
    world_->clear();
  else
    world_ = std::make_unique<OdeWorld>();
  world_busy_ = true;
  mast::assemble(model(), data_, *world_);
  world_busy_ = false;
}

void Simulation::reset() {
  assemble();
  if (sampler_) sampler_(*this);
}

void Simulation::reset(std::shared_ptr<const Scenario> scenario) {
  scenario_ = checked(scenario);
  reset();
}

void Simulation::set_sampler(std::function<void(const Simulation&)> f) {
  sampler_ = std::move(f);
  if (sampler_ && data_.t_s == 0.0) sampler_(*this);
}

void Simulation::set_host_driven(bool on) {
  if (data_.steps > 0 || data_.t_s != 0.0)
    throw std::logic_error("host-driven mode is set at t = 0, before the first step");
  if (on && options_.brute_force)
    throw std::logic_error("host-driven mode is not available with the brute-force baseline");
  options_.host_driven = on;
  assemble();
}

void Simulation::prescribe_upper_stage(double t_s, const BodyStateEci& s) {
  if (!options_.host_driven) throw std::logic_error("the simulation is not in host-driven mode");
  ahead_ = false;
  mast::prescribe_upper_stage(model(), data_, *world_, t_s, s);
  settle();
}

void Simulation::settle() {
  complete_group_states(data_);
  complete_group_states(scratch_);
}

void Simulation::step() {
  ahead_ = false;
  world_busy_ = true;
  const bool sample = mast::step(model(), data_, *world_, scenario_->sim.t_end_s);
  world_busy_ = false;
  if (sample && sampler_) sampler_(*this);
  settle();
}

void Simulation::advance_to(double t_s) {
  // (on every way out, a numerical failure's too)
  const OnExit settle_on_exit{[this] { settle(); }};
  const double t_end = scenario_->sim.t_end_s;
  double target = std::min(t_s, t_end);
  if (options_.host_driven) target = std::min(target, data_.host.t1_s);
  if (ahead_ && target <= ahead_t_s_) return;
  // within the run's step already taken (an ODE step ahead): interpolated again
  if (ahead_ && !ahead_direct_ && target < data_.t_s) {
    present_within_step(target);
    return;
  }
  ahead_ = false;
  // host-driven: the host's prescribed motion cuts the steps anyway
  const double limit = options_.host_driven ? target : t_end;
  while (data_.t_s < target && !data_.stopped) {
    // the run's own step, unless it would end beyond the target: then a look ahead
    if (!options_.host_driven && next_stop_time(model(), data_, *world_, limit) > target) {
      if (world_->body_count() == 0) {
        look_ahead_to(target);
        return;
      }
      // in ODE: the run's own step is taken (an ODE step over a sliver would turn its joints'
      // position correction into a spurious impulse, and ODE's state cannot be put back bit
      // for bit), and the state at the target interpolated within it
      ahead_from_.resize(static_cast<size_t>(body_count()));
      for (int i = 0; i < body_count(); ++i)
        ahead_from_[static_cast<size_t>(i)] = mast::body_state_eci(data_, i);
      ahead_from_t_s_ = data_.t_s;
      world_busy_ = true;
      const bool sample = mast::step(model(), data_, *world_, limit);
      world_busy_ = false;
      if (sample && sampler_) sampler_(*this);
      if (data_.t_s > target) {
        present_within_step(target);
        return;
      }
    } else {
      world_busy_ = true;
      const bool sample = mast::step(model(), data_, *world_, limit);
      world_busy_ = false;
      if (sample && sampler_) sampler_(*this);
    }
  }
}

void Simulation::present_within_step(double t_s) {
  const int n = body_count();
  ahead_states_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    ahead_states_[static_cast<size_t>(i)] =
        interpolate_state(ahead_from_[static_cast<size_t>(i)], mast::body_state_eci(data_, i),
                          ahead_from_t_s_, data_.t_s, t_s);
  ahead_direct_ = false;
  ahead_ = true;
  ahead_t_s_ = t_s;
}

void Simulation::look_ahead_to(double t_s) {
  // the logs and the clearance monitor are not needed to move the bodies: they are not copied
  // (held aside while data_ is copied into scratch_, whose buffers are reused)
  struct Aside {
    SimData& d;
    std::vector<Event> events;
    std::vector<SeparationResult> separations;
    std::vector<JointLoadSample> joint_loads;
    std::vector<ActuatorForceSample> actuator_forces;
    ClearanceMonitor clearance;
    explicit Aside(SimData& data) : d(data) {
      events.swap(d.events);
      separations.swap(d.separation_results);
      joint_loads.swap(d.joint_loads);
      actuator_forces.swap(d.actuator_forces);
      std::swap(clearance, d.clearance);
    }
    ~Aside() {
      events.swap(d.events);
      separations.swap(d.separation_results);
      joint_loads.swap(d.joint_loads);
      actuator_forces.swap(d.actuator_forces);
      std::swap(clearance, d.clearance);
    }
  };
  {
    Aside aside(data_);
    scratch_ = data_;
  }
  // no body in ODE (the caller's condition): the scratch integrates to t_s itself (RK4)
  look_ahead(model(), scratch_, *world_, t_s);
  check_state(model(), scratch_, t_s);
  const int n = body_count();
  ahead_states_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) ahead_states_[static_cast<size_t>(i)] = mast::body_state_eci(scratch_, i);
  ahead_direct_ = true;
  ahead_ = true;
  ahead_t_s_ = t_s;
}

void Simulation::commit_look_ahead() {
  const OnExit settle_on_exit{[this] { settle(); }};
  if (!ahead_) return;
  const double t = ahead_t_s_;
  ahead_ = false;
  // an ODE step ahead: the command acts where the run is, at that step's end
  if (!ahead_direct_) return;
  while (data_.t_s < t && !data_.stopped) {
    world_busy_ = true;
    const bool sample = mast::step(model(), data_, *world_, t);
    world_busy_ = false;
    if (sample && sampler_) sampler_(*this);
  }
}

bool Simulation::command_separation(int body) {
  commit_look_ahead();
  world_busy_ = true;
  const bool done = mast::command_separation(model(), data_, *world_, body);
  world_busy_ = false;
  return done;
}

void Simulation::restore(const SimData& saved) {
  const auto in_ode = [](const SimData& d) {
    for (const Group& g : d.groups)
      if (g.ode_body != kNoOde) return true;
    return false;
  };
  if (in_ode(saved) || in_ode(data_) || world_->body_count() > 0)
    throw std::logic_error("a state is restored only with no body in ODE (coast or free flight)");
  if (saved.bodies.size() != data_.bodies.size())
    throw std::logic_error("the saved state is of another scenario");
  data_ = saved;
  ahead_ = false;
  settle();
}

void Simulation::add_host_load(int b, const Vec3& force_eci_n, const Vec3& torque_body_nm) {
  commit_look_ahead();
  data_.host_loads[b].force_eci_n += force_eci_n;
  data_.host_loads[b].torque_body_nm += torque_body_nm;
}

const std::string& Simulation::body_name(int i) const {
  return mast::body_name(*scenario_, i);
}

int Simulation::body_index(const std::string& name) const {
  return mast::body_index(*scenario_, name);
}

bool Simulation::body_attached(int i) const {
  const PayloadPhase p = payload_phase(i);
  return p == PayloadPhase::kComposite || p == PayloadPhase::kJointed;
}

PayloadPhase Simulation::payload_phase(int i) const {
  return mast::payload_phase(data_, i);
}

bool Simulation::body_in_ode(int i) const {
  return data_.groups[data_.bodies[i].group].ode_body != kNoOde;
}

BodyStateEci Simulation::body_state_eci(int i) const {
  if (ahead_) return ahead_states_[static_cast<size_t>(i)];
  return mast::body_state_eci(data_, i);
}

RigidState Simulation::body_state_relative(int i) const {
  return mast::body_state_relative(bodies_data(), i);
}

Vec3 Simulation::body_point_eci(int i, const Vec3& point_body_m) const {
  return mast::body_point_eci(bodies_data(), i, point_body_m);
}

Vec3 Simulation::thrust_from_now_eci_n() const {
  const AocsState& a = data_.aocs;
  const AocsSpec& spec = scenario_->aocs;
  if (!spec.enabled || a.burn < 0) return Vec3::Zero();
  const OrbitCommand& cmd = spec.orbit[static_cast<size_t>(a.burn)];
  if (cmd.mode == OrbitMode::kBoost)
    return spec.thrust_n * (data_.groups[0].state.quat_body_to_eci * spec.engine_axis_body);
  return spec.thrust_n * a.burn_dir_eci;
}

Momentum Simulation::total_momentum() const {
  return mast::total_momentum(data_);
}

}  // namespace mast
