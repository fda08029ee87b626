#include "environment/nrlmsise00.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace mast;

namespace {

// the reference output of the model distribution's test driver (the 17 cases of the C
// release's nrlmsise-00_test.c, printed with %E: 7 significant digits): He, O, N2, O2, Ar
// number densities (cm^-3), total mass density (g/cm^3, without anomalous O), H, N, anomalous
// O (cm^-3), exospheric temperature and temperature at the altitude (K)
const double kReference[17][11] = {
    {6.665177E+05, 1.138806E+08, 1.998211E+07, 4.022764E+05, 3.557465E+03, 4.074714E-15, 3.475312E+04, 4.095913E+06, 2.667273E+04, 1.250540E+03, 1.241416E+03},
    {3.407293E+06, 1.586333E+08, 1.391117E+07, 3.262560E+05, 1.559618E+03, 5.001846E-15, 4.854208E+04, 4.380967E+06, 6.956682E+03, 1.166754E+03, 1.161710E+03},
    {1.123767E+05, 6.934130E+04, 4.247105E+01, 1.322750E-01, 2.618848E-05, 2.756772E-18, 2.016750E+04, 5.741256E+03, 2.374394E+04, 1.239892E+03, 1.239891E+03},
    {5.411554E+07, 1.918893E+11, 6.115826E+12, 1.225201E+12, 6.023212E+10, 3.584426E-10, 1.059880E+07, 2.615737E+05, 2.819879E-42, 1.027318E+03, 2.068878E+02},
    {1.851122E+06, 1.476555E+08, 1.579356E+07, 2.633795E+05, 1.588781E+03, 4.809630E-15, 5.816167E+04, 5.478984E+06, 1.264446E+03, 1.212396E+03, 1.208135E+03},
    {8.673095E+05, 1.278862E+08, 1.822577E+07, 2.922214E+05, 2.402962E+03, 4.355866E-15, 3.686389E+04, 3.897276E+06, 2.667273E+04, 1.220146E+03, 1.212712E+03},
    {5.776251E+05, 6.979139E+07, 1.236814E+07, 2.492868E+05, 1.405739E+03, 2.470651E-15, 5.291986E+04, 1.069814E+06, 2.667273E+04, 1.116385E+03, 1.112999E+03},
    {3.740304E+05, 4.782720E+07, 5.240380E+06, 1.759875E+05, 5.501649E+02, 1.571889E-15, 8.896776E+04, 1.979741E+06, 9.121815E+03, 1.031247E+03, 1.024848E+03},
    {6.748339E+05, 1.245315E+08, 2.369010E+07, 4.911583E+05, 4.578781E+03, 4.564420E-15, 3.244595E+04, 5.370833E+06, 2.667273E+04, 1.306052E+03, 1.293374E+03},
    {5.528601E+05, 1.198041E+08, 3.495798E+07, 9.339618E+05, 1.096255E+04, 4.974543E-15, 2.686428E+04, 4.889974E+06, 2.805445E+04, 1.361868E+03, 1.347389E+03},
    {1.375488E+14, 0.000000E+00, 2.049687E+19, 5.498695E+18, 2.451733E+17, 1.261066E-03, 0.000000E+00, 0.000000E+00, 0.000000E+00, 1.027318E+03, 2.814648E+02},
    {4.427443E+13, 0.000000E+00, 6.597567E+18, 1.769929E+18, 7.891680E+16, 4.059139E-04, 0.000000E+00, 0.000000E+00, 0.000000E+00, 1.027318E+03, 2.274180E+02},
    {2.127829E+12, 0.000000E+00, 3.170791E+17, 8.506280E+16, 3.792741E+15, 1.950822E-05, 0.000000E+00, 0.000000E+00, 0.000000E+00, 1.027318E+03, 2.374389E+02},
    {1.412184E+11, 0.000000E+00, 2.104370E+16, 5.645392E+15, 2.517142E+14, 1.294709E-06, 0.000000E+00, 0.000000E+00, 0.000000E+00, 1.027318E+03, 2.795551E+02},
    {1.254884E+10, 0.000000E+00, 1.874533E+15, 4.923051E+14, 2.239685E+13, 1.147668E-07, 0.000000E+00, 0.000000E+00, 0.000000E+00, 1.027318E+03, 2.190732E+02},
    {5.196477E+05, 1.274494E+08, 4.850450E+07, 1.720838E+06, 2.354487E+04, 5.881940E-15, 2.500078E+04, 6.279210E+06, 2.667273E+04, 1.426412E+03, 1.408608E+03},
    {4.260860E+07, 1.241342E+11, 4.929562E+12, 1.048407E+12, 4.993465E+10, 2.914304E-10, 8.831229E+06, 2.252516E+05, 2.415246E-42, 1.027318E+03, 1.934071E+02},
};

// the inputs of the driver: case 1 everywhere, one input changed per case; cases 16 and 17 use
// the 3-hour ap mode with every ap value 100
MsisInput reference_input(int i) {
  MsisInput in;  // day 172, 29000 s, 400 km, 60 N, 70 W, 16 h, F10.7 150/150, Ap 4
  switch (i) {
    case 1: in.day_of_year = 81; break;
    case 2: in.ut_s = 75000.0; in.altitude_km = 1000.0; break;
    case 3: in.altitude_km = 100.0; break;
    case 4: in.latitude_deg = 0.0; break;
    case 5: in.longitude_deg = 0.0; break;
    case 6: in.local_solar_time_h = 4.0; break;
    case 7: in.f107_avg_sfu = 70.0; break;
    case 8: in.f107_sfu = 180.0; break;
    case 9: in.ap_daily = 40.0; break;
    case 10: in.altitude_km = 0.0; break;
    case 11: in.altitude_km = 10.0; break;
    case 12: in.altitude_km = 30.0; break;
    case 13: in.altitude_km = 50.0; break;
    case 14: in.altitude_km = 70.0; break;
    case 16: in.altitude_km = 100.0; break;
    default: break;
  }
  if (i >= 15) {
    in.use_ap_history = true;
    in.ap_history.fill(100.0);
  }
  return in;
}

// a value as the driver prints it
std::string printed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%E", v);
  return buf;
}

// the model's outputs of case i in the driver's units and order
std::array<double, 11> driver_output(const MsisOutput& o) {
  return {o.he_m3 * 1e-6, o.o_m3 * 1e-6, o.n2_m3 * 1e-6, o.o2_m3 * 1e-6, o.ar_m3 * 1e-6,
          o.mass_density_kgpm3 * 1e-3, o.h_m3 * 1e-6, o.n_m3 * 1e-6, o.anomalous_o_m3 * 1e-6,
          o.exospheric_temperature_k, o.temperature_k};
}

}  // namespace

TEST_CASE("nrlmsise00: the 17 reference cases of the distribution, to their printed digits") {
  // every output of every case, printed with %E as the driver does, equals the published
  // line: agreement to 7 significant digits (half a unit of the last printed digit)
  int mismatches = 0;
  double worst_rel = 0.0;
  for (int i = 0; i < 17; ++i) {
    const std::array<double, 11> got = driver_output(nrlmsise00(reference_input(i)));
    for (int j = 0; j < 11; ++j) {
      const double ref = kReference[i][j];
      if (ref != 0.0) worst_rel = std::max(worst_rel, std::abs(got[j] - ref) / std::abs(ref));
      if (printed(got[j]) != printed(ref)) {
        ++mismatches;
        MESSAGE("case " << i + 1 << " output " << j + 1 << ": " << printed(got[j]) << " vs "
                        << printed(ref));
      }
    }
  }
  MESSAGE("worst relative difference to the printed reference: " << worst_rel);
  CHECK(mismatches == 0);
  CHECK(worst_rel < 5e-7);
}

TEST_CASE("nrlmsise00: the drag density adds anomalous oxygen to the mass density") {
  // gtd7d: rho_drag = rho + 16 amu n(anomalous O); at 1000 km (case 3) the hot oxygen is a
  // visible part of the total
  const MsisOutput o = nrlmsise00(reference_input(2));
  const double amu_kg = 1.66e-27;
  CHECK(o.drag_density_kgpm3 - o.mass_density_kgpm3 ==
        doctest::Approx(16.0 * amu_kg * o.anomalous_o_m3).epsilon(1e-12));
  CHECK(o.drag_density_kgpm3 > 1.1 * o.mass_density_kgpm3);
  // the mass density is the sum of the species' masses
  const double sum = amu_kg * (4 * o.he_m3 + 16 * o.o_m3 + 28 * o.n2_m3 + 32 * o.o2_m3 +
                               40 * o.ar_m3 + o.h_m3 + 14 * o.n_m3);
  CHECK(o.mass_density_kgpm3 == doctest::Approx(sum).epsilon(1e-12));
}

TEST_CASE("nrlmsise00: solar activity, the time of day and altitude move density the known way") {
  MsisInput base = reference_input(0);
  const double rho = nrlmsise00(base).drag_density_kgpm3;
  // higher mean flux heats and expands the thermosphere
  MsisInput hot = base;
  hot.f107_avg_sfu = hot.f107_sfu = 250.0;
  CHECK(nrlmsise00(hot).drag_density_kgpm3 > 2.0 * rho);
  // a geomagnetic storm raises it too
  MsisInput storm = base;
  storm.ap_daily = 200.0;
  CHECK(nrlmsise00(storm).drag_density_kgpm3 > 1.3 * rho);
  // the diurnal bulge: afternoon denser than pre-dawn at 400 km
  MsisInput night = base;
  night.local_solar_time_h = 4.0;
  CHECK(nrlmsise00(night).drag_density_kgpm3 < rho);
  // density falls monotonically with altitude from 0 to 1000 km
  double last = 1e9;
  for (double h = 0.0; h <= 1000.0; h += 12.5) {
    MsisInput in = base;
    in.altitude_km = h;
    const double d = nrlmsise00(in).drag_density_kgpm3;
    CHECK(d < last);
    last = d;
  }
}
