#pragma once
// Neutral atmosphere density: piecewise exponential (Vallado Table 8-4), Harris-Priester
// with the diurnal bulge (Montenbruck & Gill Table 3.8) and NRLMSISE-00 (nrlmsise00.hpp, placed
// by msis_density.hpp), plus the low-precision Sun direction and the calendar-to-Julian-date
// conversion they need.

#include <array>

#include "core/types.hpp"

namespace mast {

/// Which density model is evaluated.
enum class AtmosphereModel { kExponential, kHarrisPriester, kNrlmsise00 };

/// Solar and geomagnetic activity of an NRLMSISE-00 run, held constant over the run. The
/// defaults are moderate activity (the model's own reference values).
struct SpaceWeather {
  /// Daily 10.7 cm solar radio flux of the previous day, sfu (1e-22 W m^-2 Hz^-1). Typical 70
  /// (solar minimum) to 250 (maximum).
  double f107_sfu = 150.0;
  /// Its 81-day mean centred on the day, sfu.
  double f107_avg_sfu = 150.0;
  /// Daily geomagnetic index Ap, 0 to 400. Typical 4 (quiet) to 100 (storm).
  double ap_daily = 4.0;
  /// True: the 3-hour mode of the model, with ap_3hour.
  bool use_ap_3hour = false;
  /// 3-hour ap: the current time, 3, 6 and 9 hours before, the mean of the eight values 12 to
  /// 33 hours before, and of the eight 36 to 57 hours before.
  std::array<double, 6> ap_3hour{};
};

/// Atmosphere definition of a run. Complete the defaults you need; a new field never breaks
/// callers.
struct AtmosphereSpec {
  /// Density model.
  AtmosphereModel model = AtmosphereModel::kExponential;
  /// Julian date (TT) of the scenario epoch, days. Typical 2461121.5 (2026-03-21 0h).
  double epoch_julian_date = 2451545.0;
  /// Harris-Priester cosine exponent n (dimensionless): 2 for low-inclination orbits up to 6
  /// for polar orbits.
  double hp_exponent = 2.0;
  /// NRLMSISE-00 activity.
  SpaceWeather space_weather;
  /// Angle of ECEF x from ECI x at the epoch, rad, and the Earth's rotation rate, rad/s: the
  /// longitude of a position for NRLMSISE-00 (the loader copies them from the environment).
  double earth_angle_at_epoch_rad = 0.0;
  double earth_rotation_rate_radps = 7.2921158553e-5;
};

/// TT - UTC since 2017-01-01 (37 leap seconds + 32.184 s), s. Add kTtMinusUtc_s / 86400 to a
/// UTC Julian date to get TT; no leap-second table is kept, so dates before 2017 are off by
/// up to a few seconds, which moves the Sun by < 0.0001 deg.
constexpr double kTtMinusUtc_s = 69.184;

/// Height above the WGS-84 ellipsoid approximated as |r| - a (1 - f sin^2(phi)), with phi the
/// geocentric latitude of pos_m (ECI or ECEF: only |r| and z are used), m. Within 30 m of the
/// geodetic height from 0 to 1000 km (a spherical Earth of radius a would be 21 km low at the
/// poles).
double altitude_above_ellipsoid_m(const Vec3& pos_m);

/// Density of the piecewise exponential atmosphere of Vallado (Fundamentals of Astrodynamics
/// and Applications, 4th ed., Table 8-4: CIRA-72 based, 0 to 1000 km), kg/m^3, at altitude_m
/// above the ellipsoid. Above 1000 km the last scale height (268 km) is extrapolated; below
/// 0 m the sea-level value 1.225 kg/m^3 is returned. Typical 2.8e-10 at 200 km.
double density_exponential_kgpm3(double altitude_m);

/// Harris-Priester density (Montenbruck & Gill, Satellite Orbits, 2000, the model and
/// Table 3.8 for mean solar activity), kg/m^3, at pos_eci_m given the unit Sun direction
/// sun_dir_eci. The apex of the diurnal bulge has the Sun's declination and lags it by 30 deg in
/// right ascension; rho = rho_min + (rho_max - rho_min) cos^n(psi / 2), psi the angle from the
/// apex, with the minimum and maximum tables interpolated exponentially between table altitudes.
/// Altitude from altitude_above_ellipsoid_m. Zero above 1000 km; below 100 km the 100-120 km scale
/// heights are extrapolated. exponent_n: 2 (low inclination) to 6 (polar).
double density_harris_priester_kgpm3(const Vec3& pos_eci_m, const Vec3& sun_dir_eci,
                                     double exponent_n = 2.0);

/// Julian date of a Gregorian calendar date and time, days, in the same time scale as the
/// input (pass UTC and get a UTC Julian date; add kTtMinusUtc_s / 86400 for TT). Valid for
/// any Gregorian date after 4800 BC. 2000-01-01 12:00 gives 2451545.0.
double julian_date_from_utc(int year, int month, int day, int hour, int minute, double second);

/// Unit vector from the Earth to the Sun, ECI (equator and equinox of date), from the
/// Astronomical Almanac's low-precision formulas (section C: 0.01 deg from 1950 to 2050).
/// The axes differ from J2000 by precession (0.36 deg in 2026), negligible for density.
/// julian_date_tt in days; UTC may be passed (69 s moves the Sun by 0.0008 deg).
Vec3 sun_direction_eci(double julian_date_tt);

/// Density of the model in spec at pos_eci_m, t_s_since_epoch seconds after the epoch,
/// kg/m^3. Harris-Priester uses the Sun direction at epoch + t; NRLMSISE-00 the date, time,
/// geodetic position and local solar time at epoch + t (msis_density.hpp).
double density_kgpm3(const AtmosphereSpec& spec, const Vec3& pos_eci_m, double t_s_since_epoch);

}  // namespace mast
