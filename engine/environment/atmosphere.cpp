#include "environment/atmosphere.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "environment/msis_density.hpp"

namespace mast {

namespace {

// wgs-84 ellipsoid; the equatorial radius is EarthConstants' default
constexpr double kEquatorialRadius_m = 6378137.0;
constexpr double kFlattening = 1.0 / 298.257223563;

constexpr double kSecondsPerDay = 86400.0;
constexpr double kJ2000JulianDate = 2451545.0;

// one row of the exponential table: base altitude, nominal density there, scale height
struct ExponentialRow {
  double base_altitude_km;
  double base_density_kgpm3;
  double scale_height_km;
};

// vallado, fundamentals of astrodynamics and applications, 4th ed. (2013), table 8-4:
// 0 km us standard atmosphere 1976, 25-500 km cira-72, 500-1000 km cira-72 with
// t_inf = 1000 k
constexpr ExponentialRow kExponentialTable[] = {
    {0.0, 1.225, 7.249},         {25.0, 3.899e-2, 6.349},    {30.0, 1.774e-2, 6.682},
    {40.0, 3.972e-3, 7.554},     {50.0, 1.057e-3, 8.382},    {60.0, 3.206e-4, 7.714},
    {70.0, 8.770e-5, 6.549},     {80.0, 1.905e-5, 5.799},    {90.0, 3.396e-6, 5.382},
    {100.0, 5.297e-7, 5.877},    {110.0, 9.661e-8, 7.263},   {120.0, 2.438e-8, 9.473},
    {130.0, 8.484e-9, 12.636},   {140.0, 3.845e-9, 16.149},  {150.0, 2.070e-9, 22.523},
    {180.0, 5.464e-10, 29.740},  {200.0, 2.789e-10, 37.105}, {250.0, 7.248e-11, 45.546},
    {300.0, 2.418e-11, 53.628},  {350.0, 9.518e-12, 53.298}, {400.0, 3.725e-12, 58.515},
    {450.0, 1.585e-12, 60.828},  {500.0, 6.967e-13, 63.822}, {600.0, 1.454e-13, 71.835},
    {700.0, 3.614e-14, 88.667},  {800.0, 1.170e-14, 124.64}, {900.0, 5.245e-15, 181.05},
    {1000.0, 3.019e-15, 268.00},
};

// one row of the harris-priester table: altitude, antapex (minimum) and apex (maximum)
// density in g/km^3 as printed
struct HarrisPriesterRow {
  double altitude_km;
  double min_density_gpkm3;
  double max_density_gpkm3;
};

// montenbruck & gill, satellite orbits (2000), table 3.8: harris-priester coefficients for
// mean solar activity, 100-1000 km
constexpr HarrisPriesterRow kHarrisPriesterTable[] = {
    {100.0, 497400.0, 497400.0}, {120.0, 24900.0, 24900.0},   {130.0, 8377.0, 8710.0},
    {140.0, 3899.0, 4059.0},     {150.0, 2122.0, 2215.0},     {160.0, 1263.0, 1344.0},
    {170.0, 800.8, 875.8},       {180.0, 528.3, 601.0},       {190.0, 361.7, 429.7},
    {200.0, 255.7, 316.2},       {210.0, 183.9, 239.6},       {220.0, 134.1, 185.3},
    {230.0, 99.49, 145.5},       {240.0, 74.88, 115.7},       {250.0, 57.09, 93.08},
    {260.0, 44.03, 75.55},       {270.0, 34.30, 61.82},       {280.0, 26.97, 50.95},
    {290.0, 21.39, 42.26},       {300.0, 17.08, 35.26},       {320.0, 10.99, 25.11},
    {340.0, 7.214, 18.19},       {360.0, 4.824, 13.37},       {380.0, 3.274, 9.955},
    {400.0, 2.249, 7.492},       {420.0, 1.558, 5.684},       {440.0, 1.091, 4.355},
    {460.0, 0.7701, 3.362},      {480.0, 0.5474, 2.612},      {500.0, 0.3916, 2.042},
    {520.0, 0.2819, 1.605},      {540.0, 0.2042, 1.267},      {560.0, 0.1488, 1.005},
    {580.0, 0.1092, 0.7997},     {600.0, 0.08070, 0.6390},    {620.0, 0.06012, 0.5123},
    {640.0, 0.04519, 0.4121},    {660.0, 0.03430, 0.3325},    {680.0, 0.02632, 0.2691},
    {700.0, 0.02043, 0.2185},    {720.0, 0.01607, 0.1779},    {740.0, 0.01281, 0.1452},
    {760.0, 0.01036, 0.1190},    {780.0, 0.008496, 0.09776},  {800.0, 0.007069, 0.08059},
    {840.0, 0.004680, 0.05741},  {880.0, 0.003200, 0.04210},  {920.0, 0.002210, 0.03130},
    {960.0, 0.001560, 0.02360},  {1000.0, 0.001150, 0.01810},
};

// g/km^3 to kg/m^3
constexpr double kGpkm3ToKgpm3 = 1e-12;

// lag of the bulge apex behind the sun in right ascension
constexpr double kBulgeLag_rad = 30.0 * kDegToRad;

// index of the last row whose altitude is <= h_km, clamped to [0, size - 2] so that a row
// and its successor always exist
template <class Row, std::size_t N, class Altitude>
std::size_t lower_row(const Row (&table)[N], double h_km, Altitude altitude_km) {
  const auto above = std::upper_bound(std::begin(table), std::end(table), h_km,
                                      [&](double h, const Row& r) { return h < altitude_km(r); });
  const auto i = static_cast<std::size_t>(std::distance(std::begin(table), above));
  return std::clamp<std::size_t>(i == 0 ? 0 : i - 1, 0, N - 2);
}

// density at h_km on the exponential through (h0, rho0) and (h1, rho1)
double log_interpolate(double h_km, double h0_km, double rho0, double h1_km, double rho1) {
  return rho0 * std::exp(std::log(rho1 / rho0) * (h_km - h0_km) / (h1_km - h0_km));
}

// angle reduced to [0, 360) deg
double wrap_deg(double a_deg) {
  const double r = std::fmod(a_deg, 360.0);
  return r < 0.0 ? r + 360.0 : r;
}

}  // namespace

double altitude_above_ellipsoid_m(const Vec3& pos_m) {
  const double r_m = pos_m.norm();
  if (r_m == 0.0) return -kEquatorialRadius_m * (1.0 - kFlattening);
  const double sin_lat = pos_m.z() / r_m;
  return r_m - kEquatorialRadius_m * (1.0 - kFlattening * sin_lat * sin_lat);
}

double density_exponential_kgpm3(double altitude_m) {
  // below the table: sea level
  const double h_km = std::max(altitude_m, 0.0) * 1e-3;
  // row whose base is at or below h; above the last base the last row extrapolates
  const std::size_t n = std::size(kExponentialTable);
  std::size_t i = lower_row(kExponentialTable, h_km,
                            [](const ExponentialRow& r) { return r.base_altitude_km; });
  if (h_km >= kExponentialTable[n - 1].base_altitude_km) i = n - 1;
  const ExponentialRow& row = kExponentialTable[i];
  return row.base_density_kgpm3 * std::exp(-(h_km - row.base_altitude_km) / row.scale_height_km);
}

double density_harris_priester_kgpm3(const Vec3& pos_eci_m, const Vec3& sun_dir_eci,
                                     double exponent_n) {
  const double h_km = altitude_above_ellipsoid_m(pos_eci_m) * 1e-3;
  constexpr std::size_t n = std::size(kHarrisPriesterTable);
  if (h_km > kHarrisPriesterTable[n - 1].altitude_km) return 0.0;

  // minimum and maximum densities, exponential between the bracketing rows (below 100 km the
  // first pair extrapolates)
  const std::size_t i = lower_row(kHarrisPriesterTable, h_km,
                                  [](const HarrisPriesterRow& r) { return r.altitude_km; });
  const HarrisPriesterRow& lo = kHarrisPriesterTable[i];
  const HarrisPriesterRow& hi = kHarrisPriesterTable[i + 1];
  const double rho_min = log_interpolate(h_km, lo.altitude_km, lo.min_density_gpkm3, hi.altitude_km,
                                         hi.min_density_gpkm3);
  const double rho_max = log_interpolate(h_km, lo.altitude_km, lo.max_density_gpkm3, hi.altitude_km,
                                         hi.max_density_gpkm3);

  // bulge apex: the sun's declination, right ascension + 30 deg
  const Vec3 sun = sun_dir_eci.normalized();
  const double ra_apex_rad = std::atan2(sun.y(), sun.x()) + kBulgeLag_rad;
  const double cos_dec = std::hypot(sun.x(), sun.y());
  const Vec3 apex(cos_dec * std::cos(ra_apex_rad), cos_dec * std::sin(ra_apex_rad), sun.z());

  // cos^n(psi / 2) = ((1 + cos psi) / 2)^(n / 2)
  const double cos_psi = pos_eci_m.normalized().dot(apex);
  const double half_angle_term = std::pow(std::max(0.5 * (1.0 + cos_psi), 0.0), 0.5 * exponent_n);
  return (rho_min + (rho_max - rho_min) * half_angle_term) * kGpkm3ToKgpm3;
}

double julian_date_from_utc(int year, int month, int day, int hour, int minute, double second) {
  // julian day number of the gregorian date (fliegel & van flandern 1968, integer arithmetic;
  // the divisions truncate, which is what the formula expects for years after -4800)
  const int a = (month - 14) / 12;
  const long jdn = (1461L * (year + 4800 + a)) / 4 + (367L * (month - 2 - 12 * a)) / 12 -
                   (3L * ((year + 4900 + a) / 100)) / 4 + day - 32075L;
  // the day number begins at noon
  const double day_fraction = (hour * 3600.0 + minute * 60.0 + second) / kSecondsPerDay;
  return static_cast<double>(jdn) - 0.5 + day_fraction;
}

Vec3 sun_direction_eci(double julian_date_tt) {
  // astronomical almanac, section c, low-precision formulas for the sun (n days from j2000)
  const double n = julian_date_tt - kJ2000JulianDate;
  const double mean_longitude_deg = wrap_deg(280.460 + 0.9856474 * n);
  const double mean_anomaly_rad = wrap_deg(357.528 + 0.9856003 * n) * kDegToRad;
  const double ecliptic_longitude_rad = (mean_longitude_deg + 1.915 * std::sin(mean_anomaly_rad) +
                                         0.020 * std::sin(2.0 * mean_anomaly_rad)) *
                                        kDegToRad;
  const double obliquity_rad = (23.439 - 0.0000004 * n) * kDegToRad;

  // ecliptic latitude is zero: rotate (cos l, sin l, 0) about x by the obliquity
  const double cl = std::cos(ecliptic_longitude_rad), sl = std::sin(ecliptic_longitude_rad);
  return Vec3(cl, std::cos(obliquity_rad) * sl, std::sin(obliquity_rad) * sl);
}

double density_kgpm3(const AtmosphereSpec& spec, const Vec3& pos_eci_m, double t_s_since_epoch) {
  switch (spec.model) {
    case AtmosphereModel::kExponential:
      return density_exponential_kgpm3(altitude_above_ellipsoid_m(pos_eci_m));
    case AtmosphereModel::kHarrisPriester: {
      const double jd_tt = spec.epoch_julian_date + t_s_since_epoch / kSecondsPerDay;
      return density_harris_priester_kgpm3(pos_eci_m, sun_direction_eci(jd_tt), spec.hp_exponent);
    }
    case AtmosphereModel::kNrlmsise00:
      return density_nrlmsise00_kgpm3(spec, pos_eci_m, t_s_since_epoch);
  }
  return 0.0;
}

}  // namespace mast
