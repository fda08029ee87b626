// NRLMSISE-00: the expansions of a parameter set in spherical harmonics of the latitude and
// local time, annual and semiannual terms, solar flux and magnetic activity (the model's G(L),
// Hedin 1987 and Picone et al. 2002, appendix A). Indices p[k] are the model's P(k+1).

#include <cmath>

#include "environment/nrlmsise00_parts.hpp"

namespace mast::msis {

namespace {

// eq. a24d: the magnetic activity of one 3-hour ap value, saturating above ~ 50
double ap_response(double ap, const double* p) {
  const double rate = std::max(std::abs(p[24]), 1e-4);
  return ap - 4.0 + (p[25] - 1.0) * (ap - 4.0 + (std::exp(-rate * (ap - 4.0)) - 1.0) / rate);
}

// eqs. a24a-c: the history of 3-hour ap values weighted by the decay factor w per 3 hours
double ap_history_response(double w, const double* p, const std::array<double, 7>& ap) {
  const double norm = 1.0 + (1.0 - std::pow(w, 19.0)) / (1.0 - w) * std::sqrt(w);
  const double older =
      (ap_response(ap[5], p) * std::pow(w, 4.0) + ap_response(ap[6], p) * std::pow(w, 12.0)) *
      (1.0 - std::pow(w, 8.0)) / (1.0 - w);
  return (ap_response(ap[1], p) + ap_response(ap[2], p) * w + ap_response(ap[3], p) * w * w +
          ap_response(ap[4], p) * std::pow(w, 3.0) + older) /
         norm;
}

// the annual and semiannual phases of a set: cos of (annual, day - p[31]), (semiannual,
// day - p[17]), (annual, day - p[13]), (semiannual, day - p[38])
struct Seasons {
  double sym_annual, sym_semiannual, asym_annual, asym_semiannual;
};
Seasons seasons_of(const double* p, double day) {
  return {std::cos(kDayToRadModel * (day - p[31])), std::cos(2.0 * kDayToRadModel * (day - p[17])),
          std::cos(kDayToRadModel * (day - p[13])), std::cos(2.0 * kDayToRadModel * (day - p[38]))};
}

}  // namespace

Harmonics make_harmonics(const MsisInput& in) {
  Harmonics h;
  h.in = &in;
  h.day = in.day_of_year;
  h.ut_s = in.ut_s;
  h.lat_deg = in.latitude_deg;
  h.lon_deg = in.longitude_deg;
  h.lst_h = in.local_solar_time_h;
  h.df = in.f107_sfu - in.f107_avg_sfu;
  h.dfa = in.f107_avg_sfu - 150.0;
  h.f107_avg = in.f107_avg_sfu;

  // legendre functions of x = sin(latitude), y = cos(latitude), by their closed forms and the
  // recurrences in n
  const double x = std::sin(in.latitude_deg * kDegToRadModel);
  const double y = std::cos(in.latitude_deg * kDegToRadModel);
  const double x2 = x * x, x4 = x2 * x2, y2 = y * y;
  double(&q)[4][9] = h.plg;
  q[0][1] = x;
  q[0][2] = 0.5 * (3.0 * x2 - 1.0);
  q[0][3] = 0.5 * (5.0 * x * x2 - 3.0 * x);
  q[0][4] = (35.0 * x4 - 30.0 * x2 + 3.0) / 8.0;
  q[0][5] = (63.0 * x4 * x - 70.0 * x2 * x + 15.0 * x) / 8.0;
  q[0][6] = (11.0 * x * q[0][5] - 5.0 * q[0][4]) / 6.0;
  q[1][1] = y;
  q[1][2] = 3.0 * x * y;
  q[1][3] = 1.5 * (5.0 * x2 - 1.0) * y;
  q[1][4] = 2.5 * (7.0 * x2 * x - 3.0 * x) * y;
  q[1][5] = 1.875 * (21.0 * x4 - 14.0 * x2 + 1.0) * y;
  q[1][6] = (11.0 * x * q[1][5] - 6.0 * q[1][4]) / 5.0;
  q[2][2] = 3.0 * y2;
  q[2][3] = 15.0 * y2 * x;
  q[2][4] = 7.5 * (7.0 * x2 - 1.0) * y2;
  q[2][5] = 3.0 * x * q[2][4] - 2.0 * q[2][3];
  q[2][6] = (11.0 * x * q[2][5] - 7.0 * q[2][4]) / 4.0;
  q[2][7] = (13.0 * x * q[2][6] - 8.0 * q[2][5]) / 5.0;
  q[3][3] = 15.0 * y2 * y;
  q[3][4] = 105.0 * y2 * y * x;
  q[3][5] = (9.0 * x * q[3][4] - 7.0 * q[3][3]) / 2.0;
  q[3][6] = (11.0 * x * q[3][5] - 8.0 * q[3][4]) / 3.0;

  // diurnal, semidiurnal and terdiurnal harmonics of the local time
  for (int k = 0; k < 3; ++k) {
    h.cos_lt[k] = std::cos((k + 1) * kHourToRadModel * in.local_solar_time_h);
    h.sin_lt[k] = std::sin((k + 1) * kHourToRadModel * in.local_solar_time_h);
  }
  return h;
}

Activity activity_of(const double* p, const Harmonics& h) {
  Activity a;
  // daily ap: linear above 4 with a saturating correction of rate p[43]
  const double apd = h.in->ap_daily - 4.0;
  const double rate = p[43] < 0.0 ? 1e-5 : p[43];
  a.daily = apd + (p[44] - 1.0) * (apd + (std::exp(-rate * apd) - 1.0) / rate);
  // 3-hour history: decay per 3 hours from the rate p[51] and the latitude factor p[138]
  if (h.in->use_ap_history && p[51] != 0.0) {
    const double w = std::min(
        std::exp(-10800.0 * std::abs(p[51]) / (1.0 + p[138] * (45.0 - std::abs(h.lat_deg)))),
        0.99999);
    a.history = ap_history_response(w, p, h.in->ap_history);
  }
  return a;
}

double upper_expansion(const double* p, const Harmonics& h) {
  const double(&q)[4][9] = h.plg;
  const Seasons s = seasons_of(p, h.day);
  const double df = h.df, dfa = h.dfa;
  const double flux = p[19] * df + p[20] * df * df;
  const double f1 = 1.0 + p[47] * dfa + flux;
  const double f2 = 1.0 + p[49] * dfa + flux;
  double sum = p[30];

  // solar flux
  sum += p[19] * df * (1.0 + p[59] * dfa) + p[20] * df * df + p[21] * dfa + p[29] * dfa * dfa;
  // time independent
  sum +=
      p[1] * q[0][2] + p[2] * q[0][4] + p[22] * q[0][6] + p[14] * q[0][2] * dfa + p[26] * q[0][1];
  // symmetrical annual and semiannual, asymmetrical annual and semiannual
  sum += p[18] * s.sym_annual;
  sum += (p[15] + p[16] * q[0][2]) * s.sym_semiannual;
  sum += f1 * (p[9] * q[0][1] + p[10] * q[0][3]) * s.asym_annual;
  sum += p[37] * q[0][1] * s.asym_semiannual;
  // diurnal
  sum +=
      f2 * ((p[3] * q[1][1] + p[4] * q[1][3] + p[27] * q[1][5] + p[11] * q[1][2] * s.asym_annual) *
                h.cos_lt[0] +
            (p[6] * q[1][1] + p[7] * q[1][3] + p[28] * q[1][5] + p[12] * q[1][2] * s.asym_annual) *
                h.sin_lt[0]);
  // semidiurnal
  sum += f2 *
         ((p[5] * q[2][2] + p[41] * q[2][4] + (p[23] * q[2][3] + p[35] * q[2][5]) * s.asym_annual) *
              h.cos_lt[1] +
          (p[8] * q[2][2] + p[42] * q[2][4] + (p[33] * q[2][3] + p[36] * q[2][5]) * s.asym_annual) *
              h.sin_lt[1]);
  // terdiurnal
  sum +=
      f2 * ((p[39] * q[3][3] + (p[93] * q[3][4] + p[46] * q[3][6]) * s.asym_annual) * h.sin_lt[2] +
            (p[40] * q[3][3] + (p[94] * q[3][4] + p[48] * q[3][6]) * s.asym_annual) * h.cos_lt[2]);

  // magnetic activity: daily ap, or the 3-hour history
  const Activity act = activity_of(p, h);
  const double lon_rad = kDegToRadModel * h.lon_deg;
  if (h.in->use_ap_history) {
    if (p[51] != 0.0) {
      const double g = act.history;
      sum += g * (p[50] + p[96] * q[0][2] + p[54] * q[0][4] +
                  (p[125] * q[0][1] + p[126] * q[0][3] + p[127] * q[0][5]) * s.asym_annual +
                  (p[128] * q[1][1] + p[129] * q[1][3] + p[130] * q[1][5]) *
                      std::cos(kHourToRadModel * (h.lst_h - p[131])));
      // ut and longitude dependence of the activity
      sum += g * (1.0 + p[132] * q[0][1]) * (p[52] * q[1][2] + p[98] * q[1][4] + p[67] * q[1][6]) *
                 std::cos(kDegToRadModel * (h.lon_deg - p[97])) +
             g * (p[133] * q[1][1] + p[134] * q[1][3] + p[135] * q[1][5]) * s.asym_annual *
                 std::cos(kDegToRadModel * (h.lon_deg - p[136])) +
             g * (p[55] * q[0][1] + p[56] * q[0][3] + p[57] * q[0][5]) *
                 std::cos(kSecondToRadModel * (h.ut_s - p[58]));
    }
  } else {
    const double g = act.daily;
    sum += g * (p[32] + p[45] * q[0][2] + p[34] * q[0][4] +
                (p[100] * q[0][1] + p[101] * q[0][3] + p[102] * q[0][5]) * s.asym_annual +
                (p[121] * q[1][1] + p[122] * q[1][3] + p[123] * q[1][5]) *
                    std::cos(kHourToRadModel * (h.lst_h - p[124])));
    sum += g * (1.0 + p[120] * q[0][1]) * (p[60] * q[1][2] + p[61] * q[1][4] + p[62] * q[1][6]) *
               std::cos(kDegToRadModel * (h.lon_deg - p[63])) +
           g * (p[115] * q[1][1] + p[116] * q[1][3] + p[117] * q[1][5]) * s.asym_annual *
               std::cos(kDegToRadModel * (h.lon_deg - p[118])) +
           g * (p[83] * q[0][1] + p[84] * q[0][3] + p[85] * q[0][5]) *
               std::cos(kSecondToRadModel * (h.ut_s - p[75]));
  }

  // longitude
  sum += (1.0 + p[80] * dfa) *
         ((p[64] * q[1][2] + p[65] * q[1][4] + p[66] * q[1][6] + p[103] * q[1][1] +
           p[104] * q[1][3] + p[105] * q[1][5] +
           (p[109] * q[1][1] + p[110] * q[1][3] + p[111] * q[1][5]) * s.asym_annual) *
              std::cos(lon_rad) +
          (p[90] * q[1][2] + p[91] * q[1][4] + p[92] * q[1][6] + p[106] * q[1][1] +
           p[107] * q[1][3] + p[108] * q[1][5] +
           (p[112] * q[1][1] + p[113] * q[1][3] + p[114] * q[1][5]) * s.asym_annual) *
              std::sin(lon_rad));
  // universal time, and mixed ut and longitude
  sum += (1.0 + p[95] * q[0][1]) * (1.0 + p[81] * dfa) * (1.0 + p[119] * q[0][1] * s.asym_annual) *
         (p[68] * q[0][1] + p[69] * q[0][3] + p[70] * q[0][5]) *
         std::cos(kSecondToRadModel * (h.ut_s - p[71]));
  sum += (p[76] * q[2][3] + p[77] * q[2][5] + p[78] * q[2][7]) *
         std::cos(kSecondToRadModel * (h.ut_s - p[79]) + 2.0 * lon_rad) * (1.0 + p[137] * dfa);
  return sum;
}

double lower_expansion(const double* p, const Harmonics& h, const Activity& a) {
  const double(&q)[4][9] = h.plg;
  const Seasons s = seasons_of(p, h.day);
  const double dfa = h.dfa;
  double sum = p[21] * dfa;
  // time independent
  sum += p[1] * q[0][2] + p[2] * q[0][4] + p[22] * q[0][6] + p[26] * q[0][1] + p[14] * q[0][3] +
         p[59] * q[0][5];
  // seasons
  sum += (p[18] + p[47] * q[0][2] + p[29] * q[0][4]) * s.sym_annual;
  sum += (p[15] + p[16] * q[0][2] + p[30] * q[0][4]) * s.sym_semiannual;
  sum += (p[9] * q[0][1] + p[10] * q[0][3] + p[20] * q[0][5]) * s.asym_annual;
  sum += p[37] * q[0][1] * s.asym_semiannual;
  // diurnal, semidiurnal, terdiurnal
  sum += (p[3] * q[1][1] + p[4] * q[1][3] + p[11] * q[1][2] * s.asym_annual) * h.cos_lt[0] +
         (p[6] * q[1][1] + p[7] * q[1][3] + p[12] * q[1][2] * s.asym_annual) * h.sin_lt[0];
  sum += (p[5] * q[2][2] + p[41] * q[2][4] + (p[23] * q[2][3] + p[35] * q[2][5]) * s.asym_annual) *
             h.cos_lt[1] +
         (p[8] * q[2][2] + p[42] * q[2][4] + (p[33] * q[2][3] + p[36] * q[2][5]) * s.asym_annual) *
             h.sin_lt[1];
  sum += p[39] * q[3][3] * h.sin_lt[2] + p[40] * q[3][3] * h.cos_lt[2];
  // magnetic activity
  if (h.in->use_ap_history)
    sum += p[50] * a.history + p[96] * q[0][2] * a.history;
  else
    sum += a.daily * (p[32] + p[45] * q[0][2]);
  // longitude, modulated by the seasons
  const double lon_rad = kDegToRadModel * h.lon_deg;
  const double season = 1.0 +
                        q[0][1] * (p[80] * std::cos(kDayToRadModel * (h.day - p[81])) +
                                   p[85] * std::cos(2.0 * kDayToRadModel * (h.day - p[86]))) +
                        p[83] * std::cos(kDayToRadModel * (h.day - p[84])) +
                        p[87] * std::cos(2.0 * kDayToRadModel * (h.day - p[88]));
  sum += season * ((p[64] * q[1][2] + p[65] * q[1][4] + p[66] * q[1][6] + p[74] * q[1][1] +
                    p[75] * q[1][3] + p[76] * q[1][5]) *
                       std::cos(lon_rad) +
                   (p[90] * q[1][2] + p[91] * q[1][4] + p[92] * q[1][6] + p[77] * q[1][1] +
                    p[78] * q[1][3] + p[79] * q[1][5]) *
                       std::sin(lon_rad));
  return sum;
}

}  // namespace mast::msis
