#pragma once
// NRLMSISE-00 empirical model of the neutral atmosphere (Picone, Hedin, Drob and Aikin, J.
// Geophys. Res. 107(A12), 1468, 2002), from the ground to the exosphere: temperature, number
// density of eight species and the total mass density at a place, a time and a level of solar
// and geomagnetic activity. Implemented from the model's formulation and published
// coefficients (nrlmsise00_tables.cpp) with every variation switched on (the distribution's
// default), and checked against the reference outputs of the distribution's test driver.

#include <array>

namespace mast {

/// Inputs of one NRLMSISE-00 evaluation. The defaults are the first reference case of the
/// model's distribution (moderate activity: F10.7 = 150 sfu, Ap = 4).
struct MsisInput {
  /// Day of the year, 1 to 366 (the year itself is not used by the model).
  int day_of_year = 172;
  /// Universal time of the day, s, in [0, 86400).
  double ut_s = 29000.0;
  /// Geodetic altitude, km, >= 0. Typical 400.
  double altitude_km = 400.0;
  /// Geodetic latitude, deg, in [-90, 90].
  double latitude_deg = 60.0;
  /// Geodetic longitude, deg (east positive; any range).
  double longitude_deg = -70.0;
  /// Local apparent solar time, h, in [0, 24). The model treats it independently of ut_s and
  /// longitude_deg; consistent values satisfy lst = ut/3600 + lon/15 up to the equation of time.
  double local_solar_time_h = 16.0;
  /// 81-day mean of the 10.7 cm solar radio flux centred on the day, sfu (1e-22 W m^-2 Hz^-1).
  double f107_avg_sfu = 150.0;
  /// Daily 10.7 cm solar radio flux of the previous day, sfu.
  double f107_sfu = 150.0;
  /// Daily geomagnetic index Ap (dimensionless, 0 to 400).
  double ap_daily = 4.0;
  /// True: use ap_history (the model's 3-hour activity mode) instead of ap_daily alone.
  bool use_ap_history = false;
  /// The 3-hour history: [0] daily Ap, [1] 3-hour ap of the current time, [2], [3], [4] 3, 6
  /// and 9 hours before, [5] mean of the eight 3-hour values 12 to 33 hours before, [6] mean of
  /// the eight 36 to 57 hours before.
  std::array<double, 7> ap_history{};
};

/// Outputs of one evaluation, SI units.
struct MsisOutput {
  /// Number densities, m^-3: He, O, N2, O2, Ar, H, N and "anomalous oxygen" (hot O and O+
  /// above 500 km). O, H and N are zero below 72.5 km.
  double he_m3 = 0, o_m3 = 0, n2_m3 = 0, o2_m3 = 0, ar_m3 = 0, h_m3 = 0, n_m3 = 0,
         anomalous_o_m3 = 0;
  /// Total mass density of He, O, N2, O2, Ar, H and N (the model's D(6) of GTD7), kg/m^3.
  double mass_density_kgpm3 = 0;
  /// Effective mass density for drag, including anomalous oxygen (D(6) of GTD7D), kg/m^3.
  /// Typical 3e-12 at 400 km for moderate activity.
  double drag_density_kgpm3 = 0;
  /// Exospheric temperature, K (its global mean below 120 km).
  double exospheric_temperature_k = 0;
  /// Temperature at the altitude, K.
  double temperature_k = 0;
};

/// Evaluates NRLMSISE-00 at in. Inputs outside their documented ranges are the caller's
/// responsibility (the scenario loader checks the space-weather keys). The terms that depend
/// only on the day of the year and the activity inputs (each parameter set's seasons, its
/// responses to the daily Ap and the 3-hour ap history) are kept between calls in a cache of the
/// calling thread (thread_local: each campaign worker has its own, nothing is shared),
/// recomputed when the day or the activity changes (compared bit for bit); and
/// the cosines of a call that are the same function of the same constant, and a profile's Bates
/// temperature at one height, are computed once. The result is bit-identical to
/// nrlmsise00_uncached's (test/environment/nrlmsise00_cache_test.cpp).
MsisOutput nrlmsise00(const MsisInput& in);

/// nrlmsise00 with every term recomputed at each call (no cache): the reference the cache is
/// tested against. 1.5 (daily Ap) to 1.8 (3-hour ap) times nrlmsise00's cost.
MsisOutput nrlmsise00_uncached(const MsisInput& in);

}  // namespace mast
