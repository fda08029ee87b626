// Force laws of the separation actuators (sim/actuators.cpp): paper eq. 9's cosine spring and
// the stroke spring, against their closed forms.

#include "sim/actuators.hpp"

#include <doctest/doctest.h>

#include <cmath>

#include "core/types.hpp"

using namespace mast;

namespace {

constexpr double kPlMass = 100.0;

ActuatorSpec cosine(double f_max, double k) {
  ActuatorSpec a;
  a.model = ActuatorModel::kCosine;
  a.direction_us = Vec3::UnitZ();
  a.f_max_n = f_max;
  a.k_npm = k;
  a.release_mass_kg = kPlMass;
  a.t_impulse_s = 0.5 * kPi * std::sqrt(kPlMass / k);
  return a;
}

ActuatorSpec stroke(double f_k, double k, double l_f) {
  ActuatorSpec a;
  a.model = ActuatorModel::kStroke;
  a.direction_us = Vec3::UnitZ();
  a.f_k_n = f_k;
  a.k_npm = k;
  a.stroke_m = l_f;
  return a;
}

}  // namespace

TEST_CASE("cosine actuator: exact impulse law") {
  const ActuatorSpec a = cosine(800.0, 2.0e4);
  const double w = std::sqrt(2.0e4 / kPlMass);
  CHECK(cosine_omega_radps(a) == doctest::Approx(w).epsilon(1e-15));
  CHECK(cosine_force_n(a, 0.0) == 800.0);
  CHECK(cosine_force_n(a, -1e-9) == 0.0);
  CHECK(cosine_force_n(a, a.t_impulse_s) == 0.0);
  CHECK(cosine_force_n(a, 0.01) == doctest::Approx(800.0 * std::cos(w * 0.01)).epsilon(1e-14));
  CHECK(cosine_total_impulse_ns(a) == doctest::Approx(800.0 / w).epsilon(1e-14));
  // impulse over sub-intervals adds up, and equals F_max (sin w t1 - sin w t0) / w
  CHECK(cosine_impulse_ns(a, 0.0, 0.03) + cosine_impulse_ns(a, 0.03, 1.0) ==
        doctest::Approx(cosine_total_impulse_ns(a)).epsilon(1e-14));
  CHECK(cosine_impulse_ns(a, 0.01, 0.02) ==
        doctest::Approx(800.0 * (std::sin(w * 0.02) - std::sin(w * 0.01)) / w).epsilon(1e-13));
}

TEST_CASE("stroke actuator: force, energy and the mean force of a step") {
  const ActuatorSpec s = stroke(500.0, 4000.0, 0.05);
  CHECK(stroke_force_n(s, 0.0) == 500.0);
  CHECK(stroke_force_n(s, 0.02) == doctest::Approx(500.0 - 4000.0 * 0.02));
  CHECK(stroke_force_n(s, 0.05) == 0.0);
  CHECK(stroke_energy_j(s) == doctest::Approx(500 * 0.05 - 0.5 * 4000 * 0.05 * 0.05));
  // a step inside the stroke: the force at the step's midpoint (exact for a linear law)
  CHECK(stroke_step_force_n(s, 0.01, 0.5, 0.02) == doctest::Approx(500.0 - 4000.0 * 0.015));
  // a step across the end of the stroke: the work up to the end, spread over the step
  // (0.04 -> 0.05 in 0.02 s of a 0.04 s step: F(0.045) / 2)
  CHECK(stroke_step_force_n(s, 0.04, 0.5, 0.04) ==
        doctest::Approx(0.5 * (500.0 - 4000.0 * 0.045)));
  // the work of the cut step equals the spring's energy between the two extensions
  const double work = stroke_step_force_n(s, 0.04, 0.5, 0.04) * 0.5 * 0.04;
  CHECK(work == doctest::Approx((500.0 * 0.05 - 2000.0 * 0.05 * 0.05) -
                                (500.0 * 0.04 - 2000.0 * 0.04 * 0.04)));
  CHECK(stroke_step_force_n(s, 0.05, 0.5, 0.01) == 0.0);
}
