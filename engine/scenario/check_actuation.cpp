// The separation step must resolve every spring: a cosine impulse and a stroke each take at
// least kMinStepsPerActuation steps of /simulation/step/separation_dt_s. A spring that ends
// within one step would give the payload the force of a whole step instead of its energy (a
// 1e8 J stroke gave 196 m/s instead of 1342 m/s), so such a scenario is refused.

#include <algorithm>
#include <cmath>
#include <string>

#include "scenario/assembly.hpp"
#include "scenario/validate.hpp"

namespace mast::detail {

namespace {

// the separation step resolves a cosine impulse or a stroke in at least this many steps
constexpr double kMinStepsPerActuation = 10.0;
// the smallest separation_dt_s the loader accepts, s
constexpr double kMinSeparationStep_s = 1e-5;

std::string actuator_path(size_t payload, size_t k) {
  return "/payloads/" + std::to_string(payload) + "/separation/actuators/" + std::to_string(k);
}

// x rounded down to three significant digits (a step to propose that is surely short enough)
double round_down(double x) {
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 2.0);
  return std::floor(x / unit) * unit;
}

}  // namespace

double stroke_duration_s(double f_k_n, double k_npm, double stroke_m, double mass_kg) {
  // m x'' = F_k - k x from rest: x(t) = (F_k / k)(1 - cos(w t)), w = sqrt(k / m); it reaches
  // L_f at acos(1 - k L_f / F_k) / w (F_k >= k L_f, so the argument is in [-1, 1]); for k -> 0
  // this tends to sqrt(2 m L_f / F_k), used below 1e-6 of the argument for accuracy
  if (!(f_k_n > 0.0) || !(mass_kg > 0.0)) return 0.0;
  const double eps = k_npm * stroke_m / f_k_n;
  if (eps < 1e-6) return std::sqrt(2.0 * mass_kg * stroke_m / f_k_n);
  return std::acos(std::max(-1.0, 1.0 - eps)) / std::sqrt(k_npm / mass_kg);
}

void check_step_resolves_actuators(const Scenario& sc, Diagnostics& diag) {
  const double sep_dt = sc.sim.step.separation_dt_s;
  const double n = kMinStepsPerActuation;
  const double stage_kg = upper_stage_mass(sc).mass_kg;
  for (size_t i = 0; i < sc.payloads.size(); ++i) {
    const auto& acts = sc.payloads[i].separation.actuators;
    // the stroke springs of a payload push together: their forces and rates add, and the
    // shortest stroke ends first; the payload pushes against the upper stage alone (the
    // smallest reduced mass, so the shortest duration, of the whole sequence)
    double f_k = 0.0, k_sum = 0.0, stroke = 0.0;
    size_t first_stroke = acts.size();
    for (size_t k = 0; k < acts.size(); ++k) {
      const ActuatorSpec& a = acts[k];
      if (a.model == ActuatorModel::kCosine && a.t_impulse_s < n * sep_dt) {
        diag.add("/simulation/step/separation_dt_s",
                 "must resolve every spring impulse in at least " + format_number(n) +
                     " steps: " + format_number(sep_dt) + " s is too long for the " +
                     format_number(a.t_impulse_s) + " s impulse of " + actuator_path(i, k) +
                     " (use <= " + format_number(a.t_impulse_s / n) + " s)");
        return;
      }
      if (a.model != ActuatorModel::kStroke) continue;
      if (first_stroke == acts.size()) {
        first_stroke = k;
        stroke = a.stroke_m;
      }
      f_k += a.f_k_n;
      k_sum += a.k_npm;
      stroke = std::min(stroke, a.stroke_m);
    }
    if (first_stroke == acts.size()) continue;
    const double m_p = sc.payloads[i].mass.mass_kg;
    const double m_red = m_p * stage_kg / (m_p + stage_kg);
    const double t = stroke_duration_s(f_k, k_sum, stroke, m_red);
    if (t >= n * sep_dt) continue;
    const std::string what = "the stroke of " + actuator_path(i, first_stroke) + " ends after " +
                             format_number(t) + " s (F_k " + format_number(f_k) + " N, k " +
                             format_number(k_sum) + " N/m, L_f " + format_number(stroke) +
                             " m, pushing " + format_number(m_p) + " kg)";
    if (t < n * kMinSeparationStep_s)
      diag.add(actuator_path(i, first_stroke) + "/f_k_n",
               "is too stiff to resolve: " + what + ", less than " + format_number(n) +
                   " steps of the smallest separation_dt_s " +
                   format_number(kMinSeparationStep_s) + " s; use a softer or longer spring");
    else
      diag.add("/simulation/step/separation_dt_s",
               "must resolve every stroke in at least " + format_number(n) + " steps: " +
                   format_number(sep_dt) + " s is too long: " + what + " (use <= " +
                   format_number(round_down(t / n)) + " s)");
    return;
  }
}

}  // namespace mast::detail
