// Aerodynamic drag on the bodies (paper §3.1): the decay of a low orbit.

#include <doctest/doctest.h>

#include <cmath>

#include "sim/simulation.hpp"
#include "test_support.hpp"

using namespace mast;

TEST_CASE("drag: semi-major axis decay over one orbit at 300 km = -2 pi rho (cD S / m) a^2") {
  // equatorial, so the altitude above the ellipsoid is constant, and a non-rotating
  // atmosphere, as the textbook formula assumes
  OrbitalElements el;
  el.semi_major_axis_m = EarthConstants{}.radius_m + 300e3;
  auto sc = test::single_body_scenario(el, GravityModel::kPointMass, 1.0);
  sc->sim.gravity.earth.rotation_rate_radps = 0.0;
  sc->sim.drag = true;
  sc->sim.atmosphere.model = AtmosphereModel::kExponential;
  sc->upper_stage.mass.mass_kg = 1000.0;
  sc->upper_stage.drag = {2.2, 4.0};
  const double mu = sc->sim.gravity.earth.mu_m3ps2;
  const double period = orbital_period_s(el.semi_major_axis_m, mu);
  sc->sim.t_end_s = period;
  sc->sim.output_dt_s = period;
  Simulation sim(sc);
  const BodyStateEci s0 = sim.body_state_eci(0);
  const double a0 = state_to_elements({s0.pos_eci_m, s0.vel_eci_mps}, mu).semi_major_axis_m;
  sim.run_to_end();
  const BodyStateEci s1 = sim.body_state_eci(0);
  const double a1 = state_to_elements({s1.pos_eci_m, s1.vel_eci_mps}, mu).semi_major_axis_m;
  const double rho = density_exponential_kgpm3(300e3);
  const double expected = -2.0 * kPi * rho * (2.2 * 4.0 / 1000.0) * a0 * a0;
  MESSAGE("decay over one orbit " << a1 - a0 << " m, analytic " << expected << " m (rho "
                                  << rho << " kg/m^3)");
  CHECK((a1 - a0) == doctest::Approx(expected).epsilon(0.05));
}

TEST_CASE("drag: relative to the co-rotating atmosphere, and off when switched off") {
  OrbitalElements el;
  el.semi_major_axis_m = EarthConstants{}.radius_m + 300e3;
  auto sc = test::single_body_scenario(el, GravityModel::kPointMass, 600.0);
  sc->upper_stage.drag = {2.2, 4.0};
  auto with_drag = std::make_shared<Scenario>(*sc);
  with_drag->sim.drag = true;
  auto still_air = std::make_shared<Scenario>(*with_drag);
  still_air->sim.gravity.earth.rotation_rate_radps = 0.0;
  Simulation a(sc), b(with_drag), c(still_air);
  a.run_to_end();
  b.run_to_end();
  c.run_to_end();
  const double mu = sc->sim.gravity.earth.mu_m3ps2;
  auto sma = [&](const Simulation& s) {
    const BodyStateEci x = s.body_state_eci(0);
    return state_to_elements({x.pos_eci_m, x.vel_eci_mps}, mu).semi_major_axis_m;
  };
  CHECK(sma(a) == doctest::Approx(el.semi_major_axis_m).epsilon(1e-12));
  // a prograde equatorial orbit meets a slower wind in a rotating atmosphere: less decay,
  // by about (1 - w r / v)^2 = 0.88
  const double decay_rot = el.semi_major_axis_m - sma(b), decay_still = el.semi_major_axis_m - sma(c);
  CHECK(decay_rot > 0.0);
  CHECK(decay_rot / decay_still == doctest::Approx(0.88).epsilon(0.02));
}

TEST_CASE("drag: differential drag drifts two bodies apart along track as Clohessy-Wiltshire says") {
  // Two bodies on the same circular equatorial orbit at 400 km, 10 m apart across the track,
  // with ballistic coefficients B = cD S / m of 0.0088 and 0.44 m^2/kg. The difference of
  // their drag decelerations, da = 1/2 rho v^2 (B2 - B1), acts as a constant along-track force
  // on their relative motion; the Clohessy-Wiltshire equations from rest give the lead of the
  // body with more drag (it sinks and speeds up)
  //   dy(t) = 3/2 da t^2 - 4 da / n^2 (1 - cos n t),
  // radial drop dx(t) = 2 da / n^2 (n t - sin n t). Assumptions: point-mass gravity, a
  // non-rotating atmosphere (v_rel = v), an equatorial orbit (constant height above the
  // ellipsoid), constant density. Error budget: over one orbit the draggier body sinks 460 m,
  // so its density rises by up to 0.8% (scale height 58.5 km), 0.26% on the drift averaged over
  // its t^2 weight; the CW linearisation errs by dy / r ~ 3e-4. Tolerance: 1% of the drift.
  OrbitalElements el;
  el.semi_major_axis_m = EarthConstants{}.radius_m + 400e3;
  const double mu = EarthConstants{}.mu_m3ps2;
  const double period = orbital_period_s(el.semi_major_axis_m, mu);
  auto sc = test::single_body_scenario(el, GravityModel::kPointMass, period);
  sc->sim.gravity.earth.rotation_rate_radps = 0.0;
  sc->sim.drag = true;
  sc->sim.atmosphere.model = AtmosphereModel::kExponential;
  sc->sim.output_dt_s = period / 2.0;
  sc->upper_stage.drag = {2.2, 4.0};  // B1 = 8.8 / 1000 kg
  PayloadSpec p;
  p.name = "light";
  p.mass.mass_kg = 1.0;
  p.mass.inertia_cog_kgm2 = Mat3(Vec3(0.01, 0.01, 0.01).asDiagonal());
  p.drag = {2.2, 0.2};  // B2 = 0.44 m^2/kg
  FreeInitialSpec free;
  free.pos_lvlh_m = Vec3(0.0, 10.0, 0.0);
  p.free_initial = free;
  sc->payloads.push_back(p);

  const double a = el.semi_major_axis_m;
  const double n = std::sqrt(mu / (a * a * a));
  const double v = n * a;
  const double rho = density_exponential_kgpm3(400e3);
  const double da = 0.5 * rho * v * v * (2.2 * 0.2 / 1.0 - 2.2 * 4.0 / 1000.0);
  auto predicted = [&](double t) {
    return 1.5 * da * t * t - 4.0 * da / (n * n) * (1.0 - std::cos(n * t));
  };
  // along-track lead of the payload: its offset from the upper stage along the stage's velocity
  auto lead = [](const Simulation& s) {
    const BodyStateEci us = s.body_state_eci(0), pl = s.body_state_eci(1);
    return (pl.pos_eci_m - us.pos_eci_m).dot(us.vel_eci_mps.normalized());
  };
  Simulation sim(sc);
  sim.advance_to(period / 2.0);
  const double half = lead(sim);
  sim.run_to_end();
  const double full = lead(sim);
  MESSAGE("along-track lead after half an orbit " << half << " m (CW " << predicted(period / 2.0)
                                                  << " m), after one orbit " << full << " m (CW "
                                                  << predicted(period) << " m)");
  CHECK(full == doctest::Approx(predicted(period)).epsilon(0.01));
  // half an orbit: the periodic term is 54% of the secular one, so the same absolute error is
  // a larger fraction of their difference: 2%
  CHECK(half == doctest::Approx(predicted(period / 2.0)).epsilon(0.02));
}
