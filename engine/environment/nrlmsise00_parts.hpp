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

/// The annual and semiannual phases of a parameter set p on a day: cos of (annual, day -
/// p[31]), (semiannual, day - p[17]), (annual, day - p[13]), (semiannual, day - p[38]).
struct Seasons {
  double sym_annual = 0, sym_semiannual = 0, asym_annual = 0, asym_semiannual = 0;
};
Seasons seasons_of(const double* p, double day);

/// The parameter sets of the tables: 0 the exospheric temperature, 1 the gradient, 2 to 10 the
/// species' densities (kDensity), then the lower thermosphere's four (kLowerThermo) and the
/// middle atmosphere's ten (kMiddleAtmo) node sets. set_slot(p) is p's slot, -1 for a set that
/// is not one of the tables' (the tests' own).
constexpr int kUpperSets = 11;
constexpr int kSetSlots = 25;
int set_slot(const double* p);

/// The terms of an upper set that depend on one phase constant p[k]: cos(c (x - p[k])) of the
/// local time, longitude or universal time x (the daily-Ap terms, the 3-hour terms, and the
/// universal-time ones of both modes).
enum PhaseTerm {
  kLstDaily,
  kLonDaily,
  kLonDaily2,
  kUtDaily,
  kLstHistory,
  kLonHistory,
  kLonHistory2,
  kUtHistory,
  kUt,
  kUtLon,
  kPhaseTerms
};

/// What the evaluations of one day share (the cache of nrlmsise00(), one per thread): each
/// set's seasons, the lower sets' seasonal longitude modulation, the turbopause's annual cosine,
/// the upper sets' daily-Ap response and, in the 3-hour mode, their responses to the ap history
/// (and the weighted history of the last latitude divisor: most sets' does not depend on it),
/// every value computed by the very expression the evaluation would otherwise use, so that a
/// cached value is bit-equal to a recomputed one.
/// Also, from the tables alone: for each upper set and phase term, the first (set, term) whose
/// cosine is the same function of the same phase constant, so that an evaluation computes that
/// cosine once.
struct DayTerms {
  int day = 0;
  bool have_day = false;
  double ap_daily = 0;
  bool have_ap = false;
  Seasons seasons[kSetSlots];
  // lower sets: cos of day - p[81], p[86], p[84], p[88]
  double lower_lon_season[kSetSlots][4] = {};
  // cos of day - kTemperature[13]
  double turbopause_annual = 0;
  double activity_daily[kUpperSets] = {};
  // the 3-hour mode: the ap history they are for, each upper set's response to each of its
  // values [1] to [6], and its weighted history for the last divisor 1 + p[138] (45 - |lat|)
  double ap_history[7] = {};
  bool have_history = false;
  double ap_response[kUpperSets][6] = {};
  double history_divisor[kUpperSets] = {};
  double history[kUpperSets] = {};
  bool have_history_value[kUpperSets] = {};
  int phase_first[kUpperSets][kPhaseTerms] = {};
  bool have_phases = false;
};

/// Brings terms up to date for in's day, daily Ap and ap history (recomputing only what
/// changed; a key is compared bit for bit).
void refresh_day_terms(DayTerms& terms, const MsisInput& in);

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
  /// The day's terms, or null: every term recomputed (nrlmsise00_uncached). (Not const: the
  /// 3-hour activity responses are memoised in it as the expansions need them.)
  DayTerms* day_terms = nullptr;
  /// With day_terms: the phase cosines of this evaluation, [set * kPhaseTerms + term], filled
  /// as the expansions first need them; and cos and sin of the longitude.
  mutable double phase_cos[kUpperSets * kPhaseTerms] = {};
  mutable bool have_phase_cos[kUpperSets * kPhaseTerms] = {};
  double cos_lon = 0, sin_lon = 0;
};

/// The harmonics of in; with day_terms (refreshed for in) the evaluation reads the day's terms
/// from it instead of recomputing them.
Harmonics make_harmonics(const MsisInput& in, DayTerms* day_terms = nullptr);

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
  /// True (nrlmsise00's cached evaluation): thermo_density keeps the Bates temperatures of the
  /// last few (height, t_inf, t_lb) and the gravity at the lower boundary, bit-equal to
  /// recomputing them; the profile must then not change between the calls.
  bool reuse = false;
  struct Bates {
    double z_km = 0, t_inf = 0, t_lb = 0;  // the key
    double zeta = 0, t_k = 0;
  };
  static constexpr int kBatesSlots = 4;
  mutable Bates bates[kBatesSlots] = {};
  mutable int bates_count = 0, bates_next = 0;
  mutable double g_lb = 0;
  mutable bool have_g_lb = false;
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
