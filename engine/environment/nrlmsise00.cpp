// NRLMSISE-00: the thermosphere above 72.5 km (each species in diffusive equilibrium above the
// turbopause, blended into full mixing below it, with chemistry corrections) and the lower
// atmosphere (the N2-dominated mixed gas along a spline temperature profile). The model works
// in its own units (cm^-3, g/cm^3, km) and the result is converted to SI at the end.

#include "environment/nrlmsise00.hpp"

#include <cmath>

#include "environment/nrlmsise00_parts.hpp"
#include "environment/nrlmsise00_tables.hpp"

namespace mast {

namespace {

using namespace msis;

// the model's atomic mass unit, g
constexpr double kAmu_g = 1.66e-24;

// altitudes of the profile's joins, km: the base of the thermosphere's spline, the mixing
// transition and the base of the stratosphere-mesosphere layer
constexpr double kThermoBase_km = 72.5;
constexpr double kMixing_km = 62.5;
constexpr double kUpperLayer_km[4] = {72.5, 55.0, 45.0, 32.5};
constexpr double kLowerLayer_km[5] = {32.5, 20.0, 15.0, 10.0, 0.0};

// species of the thermosphere in the model's output order (cgs number densities)
enum Species { kHe, kO, kN2, kO2, kAr, kH, kN, kAnomalousO, kSpeciesCount };

// what the thermosphere hands to the lower atmosphere
struct Thermosphere {
  double n_cm3[kSpeciesCount] = {};
  double mixed_n2_cm3 = 0;  // fully mixed N2 at the altitude (below 160 km)
  double t_exo_k = 0, t_k = 0;
  double node_t_base_k = 0, node_grad_base = 0;  // temperature and gradient at 72.5 km
};

// a species above the lower boundary: its rows in the tables, mass, thermal diffusion
// coefficient and the altitude below which turbopause mixing applies
struct SpeciesRule {
  Species id;
  int density_row, species_row;
  double mass_amu, alpha;
  double mixing_top_km;
};
constexpr SpeciesRule kRules[] = {
    {kHe, 0, 0, 4.0, -0.38, 200.0}, {kO, 1, 1, 16.0, 0.0, 300.0},  {kO2, 4, 3, 32.0, 0.0, 250.0},
    {kAr, 5, 4, 40.0, 0.17, 240.0}, {kH, 6, 5, 1.0, -0.38, 320.0}, {kN, 7, 6, 14.0, 0.0, 450.0},
};

Thermosphere thermosphere(const Harmonics& h, const Gravity& grav, double z) {
  const double* ptm = kLowerBoundary;
  const double(&pdl)[2][25] = kTurbo;
  const double f107_term = 1.0 + pdl[0][23] * (h.f107_avg - 150.0);
  Thermosphere out;

  ThermoProfile prof;
  prof.grav = grav;
  prof.z_lb_km = ptm[5];
  prof.reuse = h.day_terms != nullptr;
  const double z_join = pdl[1][15];
  const double nodes[5] = {z_join, 110.0, 100.0, 90.0, kThermoBase_km};
  for (int k = 0; k < 5; ++k) prof.node_z_km[k] = nodes[k];

  // exospheric and lower-boundary temperatures, gradient at the lower boundary
  const double t_inf =
      ptm[0] * kTemperature[0] * (1.0 + (z > z_join ? upper_expansion(kTemperature, h) : 0.0));
  const double grad_lb =
      ptm[3] * kGradient[0] * (1.0 + (z > kThermoBase_km ? upper_expansion(kGradient, h) : 0.0));
  const double t_lb = ptm[1] * (1.0 + upper_expansion(kDensity[3], h)) * kDensity[3][0];
  prof.shape_s = grad_lb / (t_inf - t_lb);
  out.t_exo_k = t_inf;

  // lower-thermosphere nodes; their variations matter for densities below 300 km only. The
  // reference code's expansions reuse the activity of the set evaluated last: the
  // lower-boundary temperature's
  const Activity act = activity_of(kDensity[3], h);
  const bool vary = z < 300.0;
  auto node = [&](const double* p, double scale) {
    return scale * p[0] / (1.0 - (vary ? lower_expansion(p, h, act) : 0.0));
  };
  prof.node_t_k[1] = node(kLowerThermo[0], ptm[6]);
  prof.node_t_k[2] = node(kLowerThermo[1], ptm[2]);
  prof.node_t_k[3] = node(kLowerThermo[2], ptm[7]);
  prof.node_t_k[4] = node(kLowerThermo[3], ptm[4]);
  const double base = ptm[4] * kLowerThermo[3][0];
  prof.node_grad[1] = ptm[8] * kMiddleAtmo[8][0] *
                      (1.0 + (vary ? lower_expansion(kMiddleAtmo[8], h, act) : 0.0)) *
                      prof.node_t_k[4] * prof.node_t_k[4] / (base * base);
  out.node_t_base_k = prof.node_t_k[4];
  out.node_grad_base = prof.node_grad[1];

  // n2: diffusive, and mixed below 160 km; the mixed gas's mass and turbopause height
  const double mixed_mass = kSpecies[2][4];
  const double annual = h.day_terms != nullptr
                            ? h.day_terms->turbopause_annual
                            : std::cos(kDayToRadModel * (h.day - kTemperature[13]));
  const double zhf =
      pdl[1][24] * (1.0 + pdl[0][24] * std::sin(kDegToRadModel * h.lat_deg) * annual);
  double t_z = 0.0;
  const double db28 = kSpecies[2][0] * std::exp(upper_expansion(kDensity[2], h)) * kDensity[2][0];
  double& n2 = out.n_cm3[kN2];
  n2 = thermo_density(prof, z, db28, t_inf, t_lb, 28.0, 0.0, &t_z);
  const double zh28 = kSpecies[2][2] * zhf;
  const double zhm28 = kSpecies[2][3] * pdl[1][5];
  const double b28 = thermo_density(prof, zh28, db28, t_inf, t_lb, 28.0 - mixed_mass, -1.0, &t_z);
  if (z <= 160.0) {
    out.mixed_n2_cm3 = thermo_density(prof, z, b28, t_inf, t_lb, mixed_mass, 0.0, &t_z);
    n2 = turbopause_blend(n2, out.mixed_n2_cm3, zhm28, mixed_mass, 28.0);
  }

  for (const SpeciesRule& r : kRules) {
    const double* pd = kDensity[r.density_row];
    const double* pm = kSpecies[r.species_row];
    const double db = pm[0] * std::exp(upper_expansion(pd, h)) * pd[0];
    double& n = out.n_cm3[r.id];
    n = thermo_density(prof, z, db, t_inf, t_lb, r.mass_amu, r.alpha, &t_z);
    const bool mixed = r.id == kHe ? z < r.mixing_top_km : z <= r.mixing_top_km;
    double b = 0.0;
    if (mixed) {
      // turbopause: the mixed profile from the species' density at its turbopause height
      b = thermo_density(prof, pm[2], db, t_inf, t_lb, r.mass_amu - mixed_mass, r.alpha - 1.0,
                         &t_z);
      const double dm = thermo_density(prof, z, b, t_inf, t_lb, mixed_mass, 0.0, &t_z);
      n = turbopause_blend(n, dm, zhm28, mixed_mass, r.mass_amu);
    }
    // corrections to the mixing ratio at the ground, and chemistry
    switch (r.id) {
      case kHe:
        if (mixed)
          n *= chemistry_correction(z, std::log(b28 * pm[1] / b), pm[5] * pdl[1][1],
                                    pm[4] * pdl[1][0]);
        break;
      case kO:
        if (mixed) {
          n *= chemistry_correction2(z, pm[1] * pdl[1][16] * f107_term, pm[5] * pdl[1][3],
                                     pm[4] * pdl[1][2], pm[5] * pdl[1][4]);
          n *= chemistry_correction(z, pm[3] * pdl[1][14], pm[7] * pdl[1][13], pm[6] * pdl[1][12]);
        }
        break;
      case kO2:
        if (mixed)
          n *= chemistry_correction(z, std::log(b28 * pm[1] / b), pm[5] * pdl[1][7],
                                    pm[4] * pdl[1][6]);
        // departure from diffusive equilibrium above the lower boundary, at every altitude
        n *= chemistry_correction2(z, pm[3] * pdl[1][23] * f107_term, pm[7] * pdl[1][22],
                                   pm[6] * pdl[1][21], pm[7] * pdl[0][22]);
        break;
      case kAr:
        if (mixed)
          n *= chemistry_correction(z, std::log(b28 * pm[1] / b), pm[5] * pdl[1][9],
                                    pm[4] * pdl[1][8]);
        break;
      case kH:
        if (mixed) {
          n *= chemistry_correction(z, std::log(b28 * pm[1] * std::abs(pdl[1][17]) / b),
                                    pm[5] * pdl[1][11], pm[4] * pdl[1][10]);
          n *= chemistry_correction(z, pm[3] * pdl[1][20], pm[7] * pdl[1][19], pm[6] * pdl[1][18]);
        }
        break;
      case kN:
        if (mixed) {
          n *= chemistry_correction(z, std::log(b28 * pm[1] * std::abs(pdl[0][2]) / b),
                                    pm[5] * pdl[0][1], pm[4] * pdl[0][0]);
          n *= chemistry_correction(z, pm[3] * pdl[0][5], pm[7] * pdl[0][4], pm[6] * pdl[0][3]);
        }
        break;
      default:
        break;
    }
  }

  // anomalous oxygen: an isothermal population at its own temperature, whose scale height
  // relaxes to that of O above zmho
  const double* pm = kSpecies[7];
  const double db16h = pm[0] * std::exp(upper_expansion(kDensity[8], h)) * kDensity[8][0];
  const double t_hot = pm[9] * pdl[0][6];
  const double dd = thermo_density(prof, z, db16h, t_hot, t_hot, 16.0, 0.0, &t_z);
  const double zsht = pm[5], zmho = pm[4];
  const double zsho = scale_height_km(grav, zmho, 16.0, t_hot);
  out.n_cm3[kAnomalousO] = dd * std::exp(-zsht / zsho * (std::exp(-(z - zmho) / zsht) - 1.0));

  thermo_density(prof, std::abs(z), 1.0, t_inf, t_lb, 0.0, 0.0, &out.t_k);
  return out;
}

double mass_density_gpcm3(const double* n) {
  return kAmu_g * (4.0 * n[kHe] + 16.0 * n[kO] + 28.0 * n[kN2] + 32.0 * n[kO2] + 40.0 * n[kAr] +
                   n[kH] + 14.0 * n[kN]);
}

// the model at in, with the day's terms from day_terms (refreshed for in) or, if null,
// recomputed
MsisOutput evaluate(const MsisInput& in, DayTerms* day_terms) {
  const Harmonics h = make_harmonics(in, day_terms);
  const Gravity grav = gravity_at(in.latitude_deg);
  const double alt = in.altitude_km;
  const Thermosphere th = thermosphere(h, grav, std::max(alt, kThermoBase_km));
  double n[kSpeciesCount];
  for (int k = 0; k < kSpeciesCount; ++k) n[k] = th.n_cm3[k];
  double t_k = th.t_k;

  if (alt < kThermoBase_km) {
    // stratosphere and mesosphere nodes; the reference code's expansions here reuse the
    // activity of the last sets it evaluated (anomalous O for the daily index, N for the history)
    Activity act = activity_of(kDensity[8], h);
    act.history = activity_of(kDensity[7], h).history;
    const double* avg = kMiddleAverage;
    auto node = [&](int row) {
      return kMiddleAtmo[row][0] * avg[row] / (1.0 - lower_expansion(kMiddleAtmo[row], h, act));
    };
    LayerNodes upper;
    upper.n = 4;
    upper.z_km = kUpperLayer_km;
    upper.t_k[0] = th.node_t_base_k;
    upper.grad[0] = th.node_grad_base;
    for (int k = 1; k < 4; ++k) upper.t_k[k] = node(k - 1);
    const double top = kMiddleAtmo[2][0] * avg[2];
    upper.grad[1] = avg[8] * kMiddleAtmo[9][0] * (1.0 + lower_expansion(kMiddleAtmo[9], h, act)) *
                    upper.t_k[3] * upper.t_k[3] / (top * top);
    LayerNodes lower;
    lower.n = 5;
    lower.z_km = kLowerLayer_km;
    lower.t_k[0] = upper.t_k[3];
    if (alt <= kLowerLayer_km[0]) {
      lower.grad[0] = upper.grad[1];
      for (int k = 1; k < 5; ++k) lower.t_k[k] = node(k + 2);
      const double ground = kMiddleAtmo[6][0] * avg[6];
      lower.grad[1] = kMiddleAtmo[7][0] * avg[7] * (1.0 + lower_expansion(kMiddleAtmo[7], h, act)) *
                      lower.t_k[4] * lower.t_k[4] / (ground * ground);
    }

    // linear transition to full mixing between 72.5 and 62.5 km, relative to n2
    const double mix =
        alt > kMixing_km ? 1.0 - (kThermoBase_km - alt) / (kThermoBase_km - kMixing_km) : 0.0;
    const double n2_base = th.n_cm3[kN2];
    const double mixed_mass = kSpecies[2][4];
    n[kN2] = middle_density(grav, alt, th.mixed_n2_cm3, mixed_mass, upper, lower, &t_k) *
             (1.0 + (n2_base / th.mixed_n2_cm3 - 1.0) * mix);
    auto follow_n2 = [&](Species s, int row) {
      const double ratio = kSpecies[row][1];
      return n[kN2] * ratio * (1.0 + (th.n_cm3[s] / (n2_base * ratio) - 1.0) * mix);
    };
    n[kHe] = follow_n2(kHe, 0);
    n[kO2] = follow_n2(kO2, 3);
    n[kAr] = follow_n2(kAr, 4);
    n[kO] = n[kH] = n[kN] = n[kAnomalousO] = 0.0;
    middle_density(grav, alt, 1.0, 0.0, upper, lower, &t_k);
  }

  // model units to si
  MsisOutput out;
  out.he_m3 = n[kHe] * 1e6;
  out.o_m3 = n[kO] * 1e6;
  out.n2_m3 = n[kN2] * 1e6;
  out.o2_m3 = n[kO2] * 1e6;
  out.ar_m3 = n[kAr] * 1e6;
  out.h_m3 = n[kH] * 1e6;
  out.n_m3 = n[kN] * 1e6;
  out.anomalous_o_m3 = n[kAnomalousO] * 1e6;
  const double mass = mass_density_gpcm3(n);
  out.mass_density_kgpm3 = mass * 1e3;
  out.drag_density_kgpm3 = (mass + kAmu_g * 16.0 * n[kAnomalousO]) * 1e3;
  out.exospheric_temperature_k = th.t_exo_k;
  out.temperature_k = t_k;
  return out;
}

}  // namespace

MsisOutput nrlmsise00(const MsisInput& in) {
  // one cache per thread: a campaign's workers never share it, and what it holds depends only
  // on the day and the daily ap of the call (refreshed when they change)
  thread_local DayTerms day_terms;
  refresh_day_terms(day_terms, in);
  return evaluate(in, &day_terms);
}

MsisOutput nrlmsise00_uncached(const MsisInput& in) {
  return evaluate(in, nullptr);
}

}  // namespace mast
