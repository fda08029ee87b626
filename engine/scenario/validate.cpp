#include "scenario/validate.hpp"

#include <cmath>
#include <map>
#include <utility>
#include <sstream>

#include "core/types.hpp"

namespace mast {

namespace {

std::string num(double v) { return format_number(v); }

void positive(Diagnostics& diag, const std::string& path, double v) {
  if (!(v > 0.0)) diag.add(path, "must be > 0 (got " + num(v) + ")");
}

void non_negative(Diagnostics& diag, const std::string& path, double v) {
  if (!(v >= 0.0)) diag.add(path, "must be >= 0 (got " + num(v) + ")");
}

void in_range(Diagnostics& diag, const std::string& path, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))
    diag.add(path, "must be in [" + num(lo) + ", " + num(hi) + "] (got " + num(v) + ")");
}

}  // namespace

void validate_simulation(const SimulationSpec& sim, Diagnostics& diag) {
  using namespace limits;
  const double t_end = sim.t_end_s;
  if (!(t_end > 0.0))
    diag.add("/simulation/t_end_s", "must be > 0 (got " + num(t_end) + ")");
  else if (t_end < kMinEndTime_s)
    diag.add("/simulation/t_end_s",
             "must be >= " + num(kMinEndTime_s) + " s (got " + num(t_end) + ")");
  else if (t_end > kMaxEndTime_s)
    diag.add("/simulation/t_end_s",
             "must be <= " + num(kMaxEndTime_s) + " s (got " + num(t_end) + ")");
  positive(diag, "/simulation/output_dt_s", sim.output_dt_s);
  if (t_end > 0.0 && sim.output_dt_s > 0.0 && t_end / sim.output_dt_s > kMaxSamples)
    diag.add("/simulation/output_dt_s", "gives more than " + num(kMaxSamples) +
                                            " samples over t_end_s; use a larger interval");
  const StepPolicy& st = sim.step;
  in_range(diag, "/simulation/step/coast_dt_s", st.coast_dt_s, 1e-6, 60.0);
  in_range(diag, "/simulation/step/reference_dt_s", st.reference_dt_s, 1e-6, 10.0);
  // (kept in rad, given in deg: the bounds allow the conversion's rounding)
  const double rot = st.max_rotation_per_substep_rad;
  if (!(rot >= 1e-6 * kDegToRad * (1.0 - 1e-12) && rot <= 10.0 * kDegToRad * (1.0 + 1e-12)))
    diag.add("/simulation/step/max_rotation_per_substep_deg",
             "must be in [1e-06, 10] (got " + num(rot * kRadToDeg) + ")");
  positive(diag, "/simulation/step/rectify_distance_m", st.rectify_distance_m);
  in_range(diag, "/simulation/step/separation_dt_s", st.separation_dt_s, 1e-5, 0.1);
  in_range(diag, "/simulation/step/pre_separation_window_s", st.pre_separation_window_s, 0.0,
           60.0);
  if (t_end > 0.0) {
    if (st.coast_dt_s > 0.0 && t_end / st.coast_dt_s > kMaxSteps)
      diag.add("/simulation/step/coast_dt_s", "gives more than " + num(kMaxSteps) +
                                                  " steps over t_end_s; use a larger step");
    if (st.reference_dt_s > 0.0 && t_end / st.reference_dt_s > kMaxSteps)
      diag.add("/simulation/step/reference_dt_s", "gives more than " + num(kMaxSteps) +
                                                      " steps over t_end_s; use a larger step");
  }
}

void validate_mass(const MassProperties& mp, const std::string& path, Diagnostics& diag) {
  using namespace limits;
  if (!(mp.mass_kg > 0.0))
    diag.add(path + "/mass_kg", "must be > 0 (got " + num(mp.mass_kg) + ")");
  else if (mp.mass_kg > kMaxMass_kg)
    diag.add(path + "/mass_kg",
             "must be <= " + num(kMaxMass_kg) + " kg (got " + num(mp.mass_kg) + ")");
  if (!(mp.cog_body_m.norm() <= kMaxBodyLength_m))
    diag.add(path + "/cog_body_m", "must be within " + num(kMaxBodyLength_m) +
                                       " m of the body origin (got |cog_body_m| = " +
                                       num(mp.cog_body_m.norm()) + " m)");
  const Mat3& i = mp.inertia_cog_kgm2;
  if (!(i.cwiseAbs().maxCoeff() <= kMaxInertia_kgm2)) {
    diag.add(path + "/moi_kgm2", "must be <= " + num(kMaxInertia_kgm2) +
                                     " kg m^2 in magnitude (got " +
                                     num(i.cwiseAbs().maxCoeff()) + ")");
    return;
  }
  for (int k = 0; k < 3; ++k)
    if (!(i(k, k) > 0.0)) {
      diag.add(path + "/moi_kgm2", "every moment of inertia must be > 0 (got " + num(i(k, k)) +
                                       " at index " + std::to_string(k) + ")");
      return;
    }
  const std::string bad = inertia_violation(i);
  if (!bad.empty()) diag.add(path + "/moi_kgm2", bad);
}

void validate_actuator(const ActuatorSpec& a, const std::string& path, Diagnostics& diag) {
  if (a.model == ActuatorModel::kCosine) {
    positive(diag, path + "/k_npm", a.k_npm);
    positive(diag, path + "/f_max_n", a.f_max_n);
    positive(diag, path + "/release_mass_kg", a.release_mass_kg);
    if (!(a.t_impulse_s > 0.0)) {
      diag.add(path + "/t_impulse_s", "must be > 0 (got " + num(a.t_impulse_s) + ")");
    } else {
      const double quarter =
          a.k_npm > 0.0 ? 0.5 * kPi * std::sqrt(a.release_mass_kg / a.k_npm) : 0.0;
      if (quarter > 0.0 && a.t_impulse_s > quarter * (1.0 + 1e-9))
        diag.add(path + "/t_impulse_s",
                 "is longer than a quarter period pi/2 sqrt(m/k) = " + num(quarter) +
                     " s: beyond it F_max cos(sqrt(k/m) t) is negative (the spring would pull)");
      else if (a.t_impulse_s > limits::kMaxImpulseDuration_s)
        diag.add(path + "/t_impulse_s", "impulse lasts " + num(a.t_impulse_s) +
                                            " s, more than " +
                                            num(limits::kMaxImpulseDuration_s) +
                                            " s (check k_npm)");
    }
    return;
  }
  non_negative(diag, path + "/k_npm", a.k_npm);
  positive(diag, path + "/f_k_n", a.f_k_n);
  positive(diag, path + "/stroke_m", a.stroke_m);
  if (a.f_k_n > 0.0 && a.stroke_m > 0.0 && a.f_k_n - a.k_npm * a.stroke_m < 0.0)
    diag.add(path + "/stroke_m", "the spring force F_k - k L_f would be negative at the end of "
                                 "the stroke (" + num(a.f_k_n - a.k_npm * a.stroke_m) + " N)");
}

void validate_separation(const Scenario& sc, std::size_t i, Diagnostics& diag) {
  const PayloadSpec& p = sc.payloads[i];
  if (!p.attachment) return;
  const std::string path = "/payloads/" + std::to_string(i) + "/separation";
  const SeparationSpec& s = p.separation;
  non_negative(diag, path + "/t_sep_s", s.t_sep_s);
  non_negative(diag, path + "/t_act_s", s.t_act_s);
  for (std::size_t k = 0; k < s.actuators.size(); ++k)
    validate_actuator(s.actuators[k], path + "/actuators/" + std::to_string(k), diag);
}

void validate_slots(const Scenario& sc, Diagnostics& diag) {
  std::map<std::pair<std::string, int>, std::size_t> slots;
  for (std::size_t i = 0; i < sc.payloads.size(); ++i) {
    const PayloadSpec& p = sc.payloads[i];
    if (p.dispenser.empty()) continue;
    auto [it, inserted] = slots.emplace(std::make_pair(p.dispenser, p.slot), i);
    if (!inserted)
      diag.add("/payloads/" + std::to_string(i) + "/dispenser/slot",
               "slot " + std::to_string(p.slot) + " of dispenser \"" + p.dispenser +
                   "\" holds payload \"" + sc.payloads[it->second].name + "\" already (/payloads/" +
                   std::to_string(it->second) + "); a slot holds one CubeSat");
  }
}

void validate_release_before_end(const Scenario& sc, std::size_t i, Diagnostics& diag) {
  const PayloadSpec& p = sc.payloads[i];
  if (!p.attachment) return;
  const double t_sep = p.separation.t_sep_s, t_rel = t_sep + p.separation.t_act_s;
  if (!(t_rel < sc.sim.t_end_s))
    diag.add("/payloads/" + std::to_string(i) + "/separation/t_sep_s",
             "separation at " + num(t_sep) + " s (release at " + num(t_rel) +
                 " s) must be before the end time /simulation/t_end_s = " + num(sc.sim.t_end_s) +
                 " s");
}

void validate_aocs(const AocsSpec& a, Diagnostics& diag) {
  if (!a.enabled) return;
  positive(diag, "/aocs/controller/natural_frequency_radps", a.natural_frequency_radps);
  positive(diag, "/aocs/controller/damping_ratio", a.damping_ratio);
  positive(diag, "/aocs/controller/rate_time_constant_s", a.rate_time_constant_s);
  if (!(a.rate_hz > 0.0 && a.rate_hz <= 1000.0))
    diag.add("/aocs/controller/rate_hz",
             "must be in (0, 1000] Hz (got " + num(a.rate_hz) + ")");
  if (!(a.torque_limit_nm.minCoeff() > 0.0))
    diag.add("/aocs/controller/torque_limit_nm", "every torque limit must be > 0");
  positive(diag, "/aocs/engine/thrust_n", a.thrust_n);
  if (!(a.engine_axis_body.norm() > 1e-9))
    diag.add("/aocs/engine/axis_body", "must be a non-zero vector");
  non_negative(diag, "/aocs/sensing/attitude_noise_deg", a.attitude_noise_rad * kRadToDeg);
  non_negative(diag, "/aocs/sensing/rate_noise_dps", a.rate_noise_radps * kRadToDeg);
}

std::vector<Diagnostic> validate(const Scenario& sc) {
  Diagnostics diag;
  validate_simulation(sc.sim, diag);
  validate_mass(sc.upper_stage.mass, "/upper_stage", diag);
  for (std::size_t i = 0; i < sc.payloads.size(); ++i) {
    validate_mass(sc.payloads[i].mass, "/payloads/" + std::to_string(i), diag);
    validate_separation(sc, i, diag);
  }
  validate_slots(sc, diag);
  validate_aocs(sc.aocs, diag);
  // the separation step resolves every spring, and the work stays bounded (both need
  // valid values)
  if (diag.empty()) detail::check_step_resolves_actuators(sc, diag);
  if (diag.empty()) detail::check_work_bounds(sc, diag);
  return diag.items();
}

std::string diagnostics_text(const std::vector<Diagnostic>& diagnostics) {
  std::string s;
  for (const Diagnostic& d : diagnostics) s += (s.empty() ? "" : "; ") + format_diagnostic(d);
  return s;
}

}  // namespace mast
