// NRLMSISE-00: vertical profiles. Above the join altitude the temperature follows Bates'
// profile T(z) = T_inf - (T_inf - T_lb) exp(-s zeta), zeta the geopotential height above the
// lower boundary; below it 1/T is a cubic spline in geopotential height through node
// temperatures; densities integrate hydrostatic (diffusive) equilibrium along either profile.

#include <algorithm>
#include <cmath>
#include <cstring>

#include "environment/nrlmsise00_parts.hpp"

namespace mast::msis {

namespace {

// gas constant of the model, in units that give km with g in cm/s^2: R / (1 g/mol)
constexpr double kGasConstant = 831.4;

// largest number of spline nodes of any layer
constexpr int kMaxNodes = 5;

// geopotential height of z above zl for the effective radius re, km
double geopotential(double z, double zl, double re) {
  return (z - zl) * (re + zl) / (re + z);
}

// cubic spline through (x, y) with end slopes d1 and dn: second derivatives in y2 (the
// tridiagonal system of the clamped spline, solved by forward elimination)
void spline_second_derivatives(const double* x, const double* y, int n, double d1, double dn,
                               double* y2) {
  double u[kMaxNodes];
  y2[0] = -0.5;
  u[0] = (3.0 / (x[1] - x[0])) * ((y[1] - y[0]) / (x[1] - x[0]) - d1);
  for (int i = 1; i < n - 1; ++i) {
    const double sig = (x[i] - x[i - 1]) / (x[i + 1] - x[i - 1]);
    const double piv = sig * y2[i - 1] + 2.0;
    y2[i] = (sig - 1.0) / piv;
    const double curvature =
        (y[i + 1] - y[i]) / (x[i + 1] - x[i]) - (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
    u[i] = (6.0 * curvature / (x[i + 1] - x[i - 1]) - sig * u[i - 1]) / piv;
  }
  const double qn = 0.5;
  const double un =
      (3.0 / (x[n - 1] - x[n - 2])) * (dn - (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]));
  y2[n - 1] = (un - qn * u[n - 2]) / (qn * y2[n - 2] + 1.0);
  for (int k = n - 2; k >= 0; --k) y2[k] = y2[k] * y2[k + 1] + u[k];
}

// the spline's value at xv (bisection for the interval)
double spline_value(const double* x, const double* y, const double* y2, int n, double xv) {
  int lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const int mid = (hi + lo) / 2;
    (x[mid] > xv ? hi : lo) = mid;
  }
  const double h = x[hi] - x[lo];
  const double a = (x[hi] - xv) / h, b = (xv - x[lo]) / h;
  return a * y[lo] + b * y[hi] +
         ((a * a * a - a) * y2[lo] + (b * b * b - b) * y2[hi]) * h * h / 6.0;
}

// the spline's integral from x[0] to xv, interval by interval (the last one extends past the
// last node if xv does)
double spline_integral(const double* x, const double* y, const double* y2, int n, double xv) {
  double sum = 0.0;
  for (int lo = 0, hi = 1; xv > x[lo] && hi < n; ++lo, ++hi) {
    const double end = hi < n - 1 ? std::min(xv, x[hi]) : xv;
    const double h = x[hi] - x[lo];
    const double a = (x[hi] - end) / h, b = (end - x[lo]) / h;
    const double a2 = a * a, b2 = b * b;
    sum += ((1.0 - a2) * y[lo] / 2.0 + b2 * y[hi] / 2.0 +
            ((-(1.0 + a2 * a2) / 4.0 + a2 / 2.0) * y2[lo] + (b2 * b2 / 4.0 - b2 / 2.0) * y2[hi]) *
                h * h / 6.0) *
           h;
  }
  return sum;
}

// a layer's spline of 1/T in normalised geopotential height, from node 0 (its top) down
struct LayerSpline {
  int n = 0;
  double xs[kMaxNodes] = {}, ys[kMaxNodes] = {}, y2[kMaxNodes] = {};
  double span = 0;  // geopotential height of the last node below node 0 (negative)
  double z_top = 0, t_top = 0;
};

LayerSpline make_layer(const double* z_km, const double* t_k, const double* grad, int n,
                       double re) {
  LayerSpline s;
  s.n = n;
  s.z_top = z_km[0];
  s.t_top = t_k[0];
  s.span = geopotential(z_km[n - 1], z_km[0], re);
  for (int k = 0; k < n; ++k) {
    s.xs[k] = geopotential(z_km[k], z_km[0], re) / s.span;
    s.ys[k] = 1.0 / t_k[k];
  }
  const double t_end = t_k[n - 1];
  const double slope_top = -grad[0] / (t_k[0] * t_k[0]) * s.span;
  const double ratio = (re + z_km[n - 1]) / (re + z_km[0]);
  const double slope_end = -grad[1] / (t_end * t_end) * s.span * ratio * ratio;
  spline_second_derivatives(s.xs, s.ys, n, slope_top, slope_end, s.y2);
  return s;
}

// temperature at z (clamped to the layer's last node) and, for mass > 0, the density ratio
// n(z) / n(top) of a species of that mass with thermal diffusion alpha
double layer_profile(const LayerSpline& s, const Gravity& g, double z, double mass, double alpha,
                     double* t_k) {
  const double x = geopotential(z, s.z_top, g.radius_km) / s.span;
  *t_k = 1.0 / spline_value(s.xs, s.ys, s.y2, s.n, x);
  if (mass == 0.0) return 1.0;
  const double g_top = g.g_surface / std::pow(1.0 + s.z_top / g.radius_km, 2.0);
  const double gamma = mass * g_top * s.span / kGasConstant;
  double expo = gamma * spline_integral(s.xs, s.ys, s.y2, s.n, x);
  if (expo > 50.0 || *t_k <= 0.0) expo = 50.0;
  return std::pow(s.t_top / *t_k, 1.0 + alpha) * std::exp(-expo);
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// the bates temperature at z_km (at or above the join) and its geopotential height above the
// lower boundary; with prof.reuse, from the last few calls' when the inputs have the same bits
ThermoProfile::Bates bates_at(const ThermoProfile& prof, double z_km, double t_inf, double t_lb) {
  if (prof.reuse)
    for (int k = 0; k < prof.bates_count; ++k) {
      const ThermoProfile::Bates& b = prof.bates[k];
      if (same_bits(b.z_km, z_km) && same_bits(b.t_inf, t_inf) && same_bits(b.t_lb, t_lb)) return b;
    }
  ThermoProfile::Bates b;
  b.z_km = z_km;
  b.t_inf = t_inf;
  b.t_lb = t_lb;
  b.zeta = geopotential(z_km, prof.z_lb_km, prof.grav.radius_km);
  b.t_k = t_inf - (t_inf - t_lb) * std::exp(-prof.shape_s * b.zeta);
  if (prof.reuse) {
    // (round robin over the slots)
    constexpr int kSlots = ThermoProfile::kBatesSlots;
    prof.bates[prof.bates_next] = b;
    prof.bates_next = (prof.bates_next + 1) % kSlots;
    prof.bates_count = std::min(prof.bates_count + 1, kSlots);
  }
  return b;
}

}  // namespace

Gravity gravity_at(double lat_deg) {
  const double c2 = std::cos(2.0 * kDegToRadModel * lat_deg);
  Gravity g;
  g.g_surface = 980.616 * (1.0 - 0.0026373 * c2);
  g.radius_km = 2.0 * g.g_surface / (3.085462e-6 + 2.27e-9 * c2) * 1.0e-5;
  return g;
}

double thermo_density(const ThermoProfile& prof, double z_km, double d_lb, double t_inf,
                      double t_lb, double mass_amu, double alpha, double* t_k) {
  const double re = prof.grav.radius_km;
  const double z_join = prof.node_z_km[0];
  // bates temperature at z, or at the join altitude below it
  const ThermoProfile::Bates b = bates_at(prof, std::max(z_km, z_join), t_inf, t_lb);
  const double zeta = b.zeta, t_bates = b.t_k;
  *t_k = t_bates;

  // below the join: the spline, its top node and slope matched to the bates profile
  LayerSpline spline;
  const bool below = z_km < z_join;
  if (below) {
    double t_nodes[5], grads[2];
    std::copy(prof.node_t_k, prof.node_t_k + 5, t_nodes);
    t_nodes[0] = t_bates;
    const double ratio = (re + prof.z_lb_km) / (re + z_join);
    grads[0] = (t_inf - t_bates) * prof.shape_s * ratio * ratio;
    grads[1] = prof.node_grad[1];
    spline = make_layer(prof.node_z_km, t_nodes, grads, 5, re);
    double t_below = 0.0;
    layer_profile(spline, prof.grav, std::max(z_km, prof.node_z_km[4]), 0.0, 0.0, &t_below);
    *t_k = t_below;
  }
  if (mass_amu == 0.0) return *t_k;

  // diffusive equilibrium along the bates profile, down to the join altitude
  if (!prof.reuse || !prof.have_g_lb) {
    prof.g_lb = prof.grav.g_surface / std::pow(1.0 + prof.z_lb_km / re, 2.0);
    prof.have_g_lb = prof.reuse;
  }
  const double g_lb = prof.g_lb;
  const double gamma = mass_amu * g_lb / (prof.shape_s * kGasConstant * t_inf);
  double decay = std::exp(-prof.shape_s * gamma * zeta);
  if (decay > 50.0 || t_bates <= 0.0) decay = 50.0;
  const double d_bates = d_lb * std::pow(t_lb / t_bates, 1.0 + alpha + gamma) * decay;
  if (!below) return d_bates;

  // then along the spline
  double t_z = 0.0;
  const double ratio =
      layer_profile(spline, prof.grav, std::max(z_km, prof.node_z_km[4]), mass_amu, alpha, &t_z);
  return d_bates * ratio;
}

double middle_density(const Gravity& grav, double z_km, double d0, double mass_amu,
                      const LayerNodes& upper, const LayerNodes& lower, double* t_k) {
  // stratosphere and mesosphere: down to the last node of the upper layer
  const LayerSpline up = make_layer(upper.z_km, upper.t_k, upper.grad, upper.n, grav.radius_km);
  double d =
      d0 * layer_profile(up, grav, std::max(z_km, upper.z_km[upper.n - 1]), mass_amu, 0.0, t_k);
  if (z_km > lower.z_km[0]) return mass_amu == 0.0 ? *t_k : d;
  // troposphere and lower stratosphere
  const LayerSpline lo = make_layer(lower.z_km, lower.t_k, lower.grad, lower.n, grav.radius_km);
  d *= layer_profile(lo, grav, z_km, mass_amu, 0.0, t_k);
  return mass_amu == 0.0 ? *t_k : d;
}

double turbopause_blend(double dd, double dm, double zhm, double mixed_mass, double mass) {
  if (!(dm > 0.0 && dd > 0.0)) {
    if (dd == 0.0 && dm == 0.0) dd = 1.0;
    if (dm == 0.0) return dd;
    if (dd == 0.0) return dm;
  }
  const double a = zhm / (mixed_mass - mass);
  const double ylog = a * std::log(dm / dd);
  if (ylog < -10.0) return dd;
  if (ylog > 10.0) return dm;
  return dd * std::pow(1.0 + std::exp(ylog), 1.0 / a);
}

double chemistry_correction(double z_km, double r, double h1, double zh) {
  const double e = (z_km - zh) / h1;
  if (e > 70.0) return 1.0;
  if (e < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + std::exp(e)));
}

double chemistry_correction2(double z_km, double r, double h1, double zh, double h2) {
  const double e1 = (z_km - zh) / h1, e2 = (z_km - zh) / h2;
  if (e1 > 70.0 || e2 > 70.0) return 1.0;
  if (e1 < -70.0 && e2 < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + 0.5 * (std::exp(e1) + std::exp(e2))));
}

double scale_height_km(const Gravity& grav, double z_km, double mass_amu, double t_k) {
  const double g = grav.g_surface / std::pow(1.0 + z_km / grav.radius_km, 2.0);
  return kGasConstant * t_k / (g * mass_amu);
}

}  // namespace mast::msis
