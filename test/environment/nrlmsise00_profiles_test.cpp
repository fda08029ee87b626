// The vertical profiles of NRLMSISE-00 (environment/nrlmsise00_profiles.cpp), against physics
// computed here: the surface gravity of the model's latitude formula and its free-air gradient,
// the pressure scale height R T / (M g) with the SI gas constant, Bates' temperature profile
// above the join altitude, the spline through the node temperatures below it, and the
// densities obeying diffusive (hydrostatic) equilibrium, d ln n / dz = -M g / (R T) -
// (1 + alpha) d ln T / dz, checked by finite differences; the turbopause blend and the
// chemistry corrections in their limits.

#include <doctest/doctest.h>

#include <cmath>

#include "environment/nrlmsise00_parts.hpp"

using namespace mast::msis;

namespace {

constexpr double kR = 8.314462618;  // J / (mol K), CODATA 2018

// g at z (cm/s^2) as the model's inverse square from its effective radius
double g_at(const Gravity& g, double z_km) { return g.g_surface / std::pow(1.0 + z_km / g.radius_km, 2.0); }

// d ln n / dz that diffusive equilibrium requires, 1/km
double equilibrium_slope(const Gravity& g, double z, double mass, double alpha, double t,
                         double dlnt_dz) {
  const double h_km = kR * t / (mass * 1e-3 * g_at(g, z) * 1e-2) * 1e-3;  // R T / (M g), km
  return -1.0 / h_km - (1.0 + alpha) * dlnt_dz;
}

ThermoProfile profile() {
  ThermoProfile p;
  p.grav = gravity_at(45.0);
  p.shape_s = 0.02;
  p.z_lb_km = 120.0;
  const double z[5] = {120.0, 110.0, 100.0, 90.0, 72.5};
  const double t[5] = {0.0, 240.0, 190.0, 185.0, 215.0};  // node 0 comes from Bates
  for (int k = 0; k < 5; ++k) p.node_z_km[k] = z[k], p.node_t_k[k] = t[k];
  p.node_grad[1] = -1.5;  // K/km at 72.5 km
  return p;
}

}  // namespace

TEST_CASE("nrlmsise00 profiles: gravity and the scale height") {
  // 978.03 cm/s^2 at the equator, 983.2 at the poles (Somigliana's values to 1e-4)
  CHECK(gravity_at(0.0).g_surface == doctest::Approx(978.03).epsilon(1e-4));
  CHECK(gravity_at(90.0).g_surface == doctest::Approx(983.22).epsilon(1e-4));
  // the effective radius gives the free-air gradient 2 g / r = 3.0855e-6 s^-2 (+ 2.27e-9 cos 2 lat)
  for (double lat : {0.0, 30.0, 60.0, 90.0}) {
    const Gravity g = gravity_at(lat);
    const double grad = 2.0 * g.g_surface * 1e-2 / (g.radius_km * 1e3);  // s^-2
    CHECK(grad == doctest::Approx(3.085462e-6 + 2.27e-9 * std::cos(2.0 * lat * kDegToRadModel)).epsilon(1e-9));
  }
  // R T / (M g): N2 at 1000 K, 400 km, 45 deg
  const Gravity g = gravity_at(45.0);
  const double h_si = kR * 1000.0 / (28e-3 * g_at(g, 400.0) * 1e-2) * 1e-3;
  CHECK(scale_height_km(g, 400.0, 28.0, 1000.0) == doctest::Approx(h_si).epsilon(1e-4));  // 831.4
  CHECK(scale_height_km(g, 400.0, 28.0, 1000.0) == doctest::Approx(34.2).epsilon(0.01));
}

TEST_CASE("nrlmsise00 profiles: Bates above the join, the node spline below") {
  const ThermoProfile p = profile();
  const double t_inf = 1000.0, t_lb = 380.0, re = p.grav.radius_km;
  auto bates = [&](double z) {
    const double zeta = (z - 120.0) * (re + 120.0) / (re + z);
    return t_inf - (t_inf - t_lb) * std::exp(-p.shape_s * zeta);
  };
  double t = 0.0;
  for (double z : {120.0, 150.0, 300.0, 600.0, 1000.0}) {
    thermo_density(p, z, 1.0, t_inf, t_lb, 0.0, 0.0, &t);
    CHECK(t == doctest::Approx(bates(z)).epsilon(1e-14));
  }
  const double t_returned = thermo_density(p, 120.0, 1.0, t_inf, t_lb, 0.0, 0.0, &t);  // mass 0: T
  CHECK(t_returned == t);
  CHECK(t == doctest::Approx(t_lb));
  // below: through the nodes (the top one at Bates' value), continuous at the join
  for (int k = 1; k < 5; ++k) {
    thermo_density(p, p.node_z_km[k], 1.0, t_inf, t_lb, 0.0, 0.0, &t);
    CHECK(t == doctest::Approx(p.node_t_k[k]).epsilon(1e-12));
  }
  double above = 0.0, below = 0.0;
  thermo_density(p, 120.0 + 1e-6, 1.0, t_inf, t_lb, 0.0, 0.0, &above);
  thermo_density(p, 120.0 - 1e-6, 1.0, t_inf, t_lb, 0.0, 0.0, &below);
  // dT/dz = s (T_inf - T_lb) = 12.4 K/km at the join: 2.5e-5 K over the 2e-6 km, no jump
  CHECK(std::abs(below - above) <= 1.5 * 12.4 * 2e-6);
}

TEST_CASE("nrlmsise00 profiles: densities in diffusive equilibrium") {
  const ThermoProfile p = profile();
  const double t_inf = 1000.0, t_lb = 380.0;
  struct Species {
    double mass, alpha;
  };
  for (const Species sp : {Species{28.0, 0.0}, Species{16.0, 0.0}, Species{4.0, -0.38}}) {
    INFO("mass " << sp.mass);
    // the lower boundary density
    double t = 0.0;
    CHECK(thermo_density(p, 120.0, 3e11, t_inf, t_lb, sp.mass, sp.alpha, &t) == doctest::Approx(3e11));
    // above and below the join: the slope of ln n matches hydrostatics
    for (double z : {95.0, 105.0, 115.0, 130.0, 250.0, 500.0}) {
      INFO("z " << z);
      const double dz = 1e-3;
      double t0 = 0.0, t1 = 0.0, tm = 0.0;
      const double n1 = thermo_density(p, z + dz, 1.0, t_inf, t_lb, sp.mass, sp.alpha, &t1);
      const double n0 = thermo_density(p, z - dz, 1.0, t_inf, t_lb, sp.mass, sp.alpha, &t0);
      thermo_density(p, z, 1.0, t_inf, t_lb, sp.mass, sp.alpha, &tm);
      const double slope = (std::log(n1) - std::log(n0)) / (2.0 * dz);
      const double want = equilibrium_slope(p.grav, z, sp.mass, sp.alpha, tm, (std::log(t1) - std::log(t0)) / (2.0 * dz));
      CHECK(slope == doctest::Approx(want).epsilon(2e-4));
    }
  }
  // heavier species fall off faster
  double t = 0.0;
  CHECK(thermo_density(p, 400.0, 1.0, t_inf, t_lb, 28.0, 0.0, &t) <
        thermo_density(p, 400.0, 1.0, t_inf, t_lb, 16.0, 0.0, &t));
}

TEST_CASE("nrlmsise00 profiles: the middle atmosphere through its nodes, in equilibrium") {
  const Gravity g = gravity_at(30.0);
  const double zu[5] = {72.5, 55.0, 45.0, 32.5, 0.0}, zl[4] = {32.5, 20.0, 15.0, 10.0};
  LayerNodes upper, lower;
  upper.n = 4;  // 72.5 .. 32.5
  upper.z_km = zu;
  const double tu[4] = {215.0, 260.0, 270.0, 230.0};
  for (int k = 0; k < 4; ++k) upper.t_k[k] = tu[k];
  upper.grad[0] = -2.0;
  upper.grad[1] = 2.5;
  lower.n = 4;
  lower.z_km = zl;
  const double tl[4] = {230.0, 217.0, 216.0, 225.0};
  for (int k = 0; k < 4; ++k) lower.t_k[k] = tl[k];
  lower.grad[0] = 2.5;
  lower.grad[1] = -6.5;
  double t = 0.0;
  for (int k = 0; k < 4; ++k) {
    middle_density(g, zu[k], 1.0, 0.0, upper, lower, &t);
    CHECK(t == doctest::Approx(tu[k]).epsilon(1e-12));
    middle_density(g, zl[k], 1.0, 0.0, upper, lower, &t);
    CHECK(t == doctest::Approx(tl[k]).epsilon(1e-12));
  }
  CHECK(middle_density(g, 72.5, 5e20, 28.96, upper, lower, &t) == doctest::Approx(5e20));
  for (double z : {60.0, 40.0, 25.0, 12.0}) {
    INFO("z " << z);
    const double dz = 1e-3;
    double t0 = 0.0, t1 = 0.0, tm = 0.0;
    const double n1 = middle_density(g, z + dz, 1.0, 28.96, upper, lower, &t1);
    const double n0 = middle_density(g, z - dz, 1.0, 28.96, upper, lower, &t0);
    middle_density(g, z, 1.0, 28.96, upper, lower, &tm);
    const double slope = (std::log(n1) - std::log(n0)) / (2.0 * dz);
    CHECK(slope == doctest::Approx(equilibrium_slope(g, z, 28.96, 0.0, tm, (std::log(t1) - std::log(t0)) / (2.0 * dz))).epsilon(2e-4));
  }
}

TEST_CASE("nrlmsise00 profiles: turbopause blend and chemistry corrections in their limits") {
  // far below the turbopause the mixed density dominates, far above the diffusive one
  CHECK(turbopause_blend(1.0, 1e12, 28.0, 28.95, 16.0) == 1e12);
  CHECK(turbopause_blend(1e12, 1.0, 28.0, 28.95, 16.0) == 1e12);
  // equal densities: dd (1 + 1)^(1/a), a = zhm / (mixed - mass)
  const double a = 28.0 / (28.95 - 16.0);
  CHECK(turbopause_blend(5.0, 5.0, 28.0, 28.95, 16.0) == doctest::Approx(5.0 * std::pow(2.0, 1.0 / a)));
  CHECK(turbopause_blend(0.0, 3.0, 28.0, 28.95, 16.0) == 3.0);
  CHECK(turbopause_blend(3.0, 0.0, 28.0, 28.95, 16.0) == 3.0);
  // chemistry: exp(r) far below zh, 1 far above, exp(r / 2) at zh
  CHECK(chemistry_correction(0.0, 0.7, 1.0, 100.0) == doctest::Approx(std::exp(0.7)));
  CHECK(chemistry_correction(300.0, 0.7, 1.0, 100.0) == 1.0);
  CHECK(chemistry_correction(100.0, 0.7, 5.0, 100.0) == doctest::Approx(std::exp(0.35)));
  CHECK(chemistry_correction2(0.0, 0.7, 1.0, 100.0, 2.0) == doctest::Approx(std::exp(0.7)));
  CHECK(chemistry_correction2(300.0, 0.7, 1.0, 100.0, 2.0) == 1.0);
  CHECK(chemistry_correction2(100.0, 0.7, 5.0, 100.0, 9.0) == doctest::Approx(std::exp(0.35)));
  // monotone between
  CHECK(chemistry_correction(95.0, 0.7, 5.0, 100.0) > chemistry_correction(105.0, 0.7, 5.0, 100.0));
}
