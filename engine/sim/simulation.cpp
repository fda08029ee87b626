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

}  // namespace

Simulation::Simulation(std::shared_ptr<const Scenario> scenario, SimulationOptions options)
    : scenario_(checked(scenario)), options_(options) {
  if (options_.host_driven && options_.brute_force)
    throw std::logic_error("host-driven mode is not available with the brute-force baseline");
  assemble();
}

Simulation::~Simulation() = default;

void Simulation::assemble() {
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
  mast::prescribe_upper_stage(model(), data_, *world_, t_s, s);
}

void Simulation::step() {
  world_busy_ = true;
  const bool sample = mast::step(model(), data_, *world_, scenario_->sim.t_end_s);
  world_busy_ = false;
  if (sample && sampler_) sampler_(*this);
}

void Simulation::advance_to(double t_s) {
  double target = std::min(t_s, scenario_->sim.t_end_s);
  if (options_.host_driven) target = std::min(target, data_.host.t1_s);
  while (data_.t_s < target && !data_.stopped) {
    world_busy_ = true;
    const bool sample = mast::step(model(), data_, *world_, target);
    world_busy_ = false;
    if (sample && sampler_) sampler_(*this);
  }
}

bool Simulation::command_separation(int body) {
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
}

void Simulation::add_host_load(int b, const Vec3& force_eci_n, const Vec3& torque_body_nm) {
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
  return mast::body_state_eci(data_, i);
}

RigidState Simulation::body_state_relative(int i) const {
  return mast::body_state_relative(data_, i);
}

Vec3 Simulation::body_point_eci(int i, const Vec3& point_body_m) const {
  return mast::body_point_eci(data_, i, point_body_m);
}

Momentum Simulation::total_momentum() const {
  return mast::total_momentum(data_);
}

}  // namespace mast
