#include "environment/msis_density.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mast {

namespace {

constexpr double kA_m = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kSecondsPerDay = 86400.0;

// angle reduced to [0, 2 pi)
double wrap_2pi(double a) {
  const double r = std::fmod(a, 2.0 * kPi);
  return r < 0.0 ? r + 2.0 * kPi : r;
}

}  // namespace

Geodetic geodetic_from_ecef(const Vec3& pos_ecef_m) {
  const double e2 = kF * (2.0 - kF);
  const double b = kA_m * (1.0 - kF);
  const double p = std::hypot(pos_ecef_m.x(), pos_ecef_m.y());
  const double z = pos_ecef_m.z();
  Geodetic g;
  g.lon_rad = std::atan2(pos_ecef_m.y(), pos_ecef_m.x());
  if (p == 0.0 && z == 0.0) {
    g.alt_m = -kA_m;
    return g;
  }
  // bowring: iterate the parametric latitude beta and the geodetic latitude phi, five times;
  // once phi comes out with the same bits as before, beta and phi are at a fixed point of the
  // iteration and the remaining passes would repeat them exactly (mostly after three)
  const double ep2 = e2 / (1.0 - e2);
  double beta = std::atan2(z, (1.0 - kF) * p);
  double phi = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double sb = std::sin(beta), cb = std::cos(beta);
    const double next = std::atan2(z + ep2 * b * sb * sb * sb, p - e2 * kA_m * cb * cb * cb);
    if (i > 0 && std::memcmp(&next, &phi, sizeof phi) == 0) break;
    phi = next;
    beta = std::atan2((1.0 - kF) * std::sin(phi), std::cos(phi));
  }
  const double sp = std::sin(phi), cp = std::cos(phi);
  const double n = kA_m / std::sqrt(1.0 - e2 * sp * sp);
  g.lat_rad = phi;
  // height along the normal; the form that stays accurate at the poles
  g.alt_m = p * cp + z * sp - kA_m * kA_m / n;
  return g;
}

UtcDay utc_day_of(double julian_date_utc) {
  // calendar date of the julian day number (meeus, astronomical algorithms, ch. 7)
  const double shifted = julian_date_utc + 0.5;
  const double z = std::floor(shifted);
  const double frac = shifted - z;
  const double alpha = std::floor((z - 1867216.25) / 36524.25);
  const double a = z < 2299161.0 ? z : z + 1.0 + alpha - std::floor(alpha / 4.0);
  const double b = a + 1524.0;
  const double c = std::floor((b - 122.1) / 365.25);
  const double d = std::floor(365.25 * c);
  const double e = std::floor((b - d) / 30.6001);
  const int month = static_cast<int>(e < 14.0 ? e - 1.0 : e - 13.0);
  const int year = static_cast<int>(month > 2 ? c - 4716.0 : c - 4715.0);
  // day number of january 1st at 0h is x.5: the day of year counts from floor(x.5 + 0.5)
  const double jan1 = std::floor(julian_date_from_utc(year, 1, 1, 0, 0, 0.0) + 0.5);
  UtcDay out;
  out.day_of_year = static_cast<int>(z - jan1) + 1;
  out.ut_s = frac * kSecondsPerDay;
  return out;
}

double apparent_solar_time_h(const Vec3& pos_eci_m, const Vec3& sun_dir_eci) {
  const double ra_pos = std::atan2(pos_eci_m.y(), pos_eci_m.x());
  const double ra_sun = std::atan2(sun_dir_eci.y(), sun_dir_eci.x());
  const double hour_angle = wrap_2pi(ra_pos - ra_sun + kPi);
  const double h = hour_angle * 12.0 / kPi;
  return h < 24.0 ? h : 0.0;
}

MsisInput msis_input_at(const AtmosphereSpec& spec, const Vec3& pos_eci_m, double t_s) {
  const double jd_tt = spec.epoch_julian_date + t_s / kSecondsPerDay;
  const UtcDay day = utc_day_of(jd_tt - kTtMinusUtc_s / kSecondsPerDay);
  // eci -> ecef: rotate about z by the earth rotation angle
  const double theta = spec.earth_angle_at_epoch_rad + spec.earth_rotation_rate_radps * t_s;
  const double c = std::cos(theta), s = std::sin(theta);
  const Vec3 ecef(c * pos_eci_m.x() + s * pos_eci_m.y(), -s * pos_eci_m.x() + c * pos_eci_m.y(),
                  pos_eci_m.z());
  const Geodetic g = geodetic_from_ecef(ecef);
  const SpaceWeather& w = spec.space_weather;
  MsisInput in;
  in.day_of_year = day.day_of_year;
  in.ut_s = day.ut_s;
  in.altitude_km = std::max(g.alt_m, 0.0) * 1e-3;
  in.latitude_deg = g.lat_rad * kRadToDeg;
  in.longitude_deg = g.lon_rad * kRadToDeg;
  in.local_solar_time_h = apparent_solar_time_h(pos_eci_m, sun_direction_eci(jd_tt));
  in.f107_sfu = w.f107_sfu;
  in.f107_avg_sfu = w.f107_avg_sfu;
  in.ap_daily = w.ap_daily;
  in.use_ap_history = w.use_ap_3hour;
  in.ap_history[0] = w.ap_daily;
  for (int k = 0; k < 6; ++k) in.ap_history[k + 1] = w.ap_3hour[k];
  return in;
}

double density_nrlmsise00_kgpm3(const AtmosphereSpec& spec, const Vec3& pos_eci_m, double t_s) {
  return nrlmsise00(msis_input_at(spec, pos_eci_m, t_s)).drag_density_kgpm3;
}

}  // namespace mast
