#pragma once
// NRLMSISE-00 at a simulated position and time: the model's inputs (day of year, universal
// time, geodetic latitude, longitude and altitude, local solar time) from an ECI position, the
// scenario epoch and the Earth's rotation, and the drag density there.

#include "core/types.hpp"
#include "environment/atmosphere.hpp"
#include "environment/nrlmsise00.hpp"

namespace mast {

/// Geodetic coordinates on the WGS-84 ellipsoid.
struct Geodetic {
  double lat_rad = 0, lon_rad = 0, alt_m = 0;
};

/// Geodetic latitude, longitude and height of an ECEF position (five passes of Bowring's
/// iteration, fewer when it has reached a fixed point, with the same result; converged to
/// < 1 mm from the ground to 10,000 km). At the Earth's centre: latitude 0, height -a.
Geodetic geodetic_from_ecef(const Vec3& pos_ecef_m);

/// Day of the year (1 to 366) and seconds of the day of a UTC Julian date.
struct UtcDay {
  int day_of_year = 1;
  double ut_s = 0;
};
UtcDay utc_day_of(double julian_date_utc);

/// Local apparent solar time at pos_eci_m, h in [0, 24): 12 h plus the right ascension of the
/// position minus that of the Sun (sun_dir_eci), in hours. It includes the equation of time.
double apparent_solar_time_h(const Vec3& pos_eci_m, const Vec3& sun_dir_eci);

/// The model's inputs at pos_eci_m, t_s after the epoch of spec (spec.epoch_julian_date is TT;
/// UTC = TT - 69.184 s). The longitude is that of the ECEF frame, rotated by
/// spec.earth_angle_at_epoch_rad + spec.earth_rotation_rate_radps t; altitudes below 0 are 0.
MsisInput msis_input_at(const AtmosphereSpec& spec, const Vec3& pos_eci_m, double t_s);

/// The effective drag density of NRLMSISE-00 (anomalous oxygen included) at pos_eci_m, t_s
/// after the epoch, kg/m^3.
double density_nrlmsise00_kgpm3(const AtmosphereSpec& spec, const Vec3& pos_eci_m, double t_s);

}  // namespace mast
