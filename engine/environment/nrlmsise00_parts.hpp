#pragma once
// The building blocks of NRLMSISE-00 shared by nrlmsise00*.cpp: the spherical-harmonic
// expansions of the model's parameters (nrlmsise00_terms.cpp) and its vertical profiles of
// temperature and density (nrlmsise00_profiles.cpp). Internal to engine/environment.

#include "environment/nrlmsise00.hpp"

namespace mast::msis {

// the model's own angle and rate constants (truncated as in its formulation; the reference
// outputs depend on them)
constexpr double kDegToRadModel = 1.74533e-2;    // deg -> rad
constexpr double kDayToRadModel = 1.72142e-2;    // day of year -> annual phase, rad
constexpr double kHourToRadModel = 0.2618;       // local time hour -> rad
constexpr double kSecondToRadModel = 7.2722e-5;  // ut second -> rad

/// What the expansions of one evaluation share: the Legendre functions of the latitude, the
/// harmonics of the local time and the solar and magnetic inputs.
struct Harmonics {
  /// Associated Legendre functions P_n^m(sin latitude), [m][n].
  double plg[4][9] = {};
  /// cos and sin of k times the local-time hour angle, k = 1, 2, 3 at [k - 1].
  double cos_lt[3] = {}, sin_lt[3] = {};
  double day = 0, ut_s = 0, lat_deg = 0, lon_deg = 0, lst_h = 0;
  /// F10.7 daily minus mean, and mean minus 150, sfu.
  double df = 0, dfa = 0;
  double f107_avg = 0;
  const MsisInput* in = nullptr;
};

Harmonics make_harmonics(const MsisInput& in);

/// The magnetic-activity functions of a parameter set p: the daily one (from Ap) and, in the
/// 3-hour mode, the weighted history (zero where the set has no history decay, p[51] = 0).
struct Activity {
  double daily = 0;
  double history = 0;
};
Activity activity_of(const double* p, const Harmonics& h);

/// Upper-atmosphere expansion G(L) of parameter set p (time, place and activity variations).
double upper_expansion(const double* p, const Harmonics& h);

/// Lower-atmosphere expansion of parameter set p (node temperatures below 120 km); a is the
/// activity of the set the model evaluated last (see nrlmsise00.cpp).
double lower_expansion(const double* p, const Harmonics& h, const Activity& a);

/// Latitude-dependent surface gravity, cm/s^2, and effective Earth radius, km.
struct Gravity {
  double g_surface = 0;
  double radius_km = 0;
};
Gravity gravity_at(double lat_deg);

/// Thermosphere profile: Bates temperature above the join altitude z_join (node 0), a cubic
/// spline in 1/T through five nodes (z_join, 110, 100, 90, 72.5 km) below it. node_t[0] and
/// node_grad[0] are filled from the Bates profile by thermo_density.
struct ThermoProfile {
  Gravity grav;
  double shape_s = 0;  // Bates shape parameter, 1/km
  double z_lb_km = 120.0;
  double node_z_km[5] = {};
  double node_t_k[5] = {};
  double node_grad[2] = {};
};

/// Diffusive density at z_km of a species of mass_amu with lower-boundary density d_lb and
/// thermal diffusion coefficient alpha, for exospheric and lower-boundary temperatures t_inf
/// and t_lb; mass_amu = 0 gives only the temperature. The temperature at z_km goes to *t_k.
double thermo_density(const ThermoProfile& prof, double z_km, double d_lb, double t_inf,
                      double t_lb, double mass_amu, double alpha, double* t_k);

/// Node temperatures (and end gradients) of one layer of the lower atmosphere.
struct LayerNodes {
  int n = 0;
  const double* z_km = nullptr;
  double t_k[5] = {};
  double grad[2] = {};
};

/// Density and temperature below 72.5 km (stratosphere-mesosphere layer, then troposphere),
/// starting from d0 at 72.5 km; mass_amu = 0 gives only the temperature.
double middle_density(const Gravity& grav, double z_km, double d0, double mass_amu,
                      const LayerNodes& upper, const LayerNodes& lower, double* t_k);

/// Turbopause blend of the diffusive density dd and the fully mixed density dm.
double turbopause_blend(double dd, double dm, double zhm, double mixed_mass, double mass);

/// Chemistry and dissociation corrections (one and two transition scale lengths).
double chemistry_correction(double z_km, double r, double h1, double zh);
double chemistry_correction2(double z_km, double r, double h1, double zh, double h2);

/// Pressure scale height of mass_amu at temperature t_k, km.
double scale_height_km(const Gravity& grav, double z_km, double mass_amu, double t_k);

}  // namespace mast::msis
