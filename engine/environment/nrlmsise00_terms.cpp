// NRLMSISE-00: the expansions of a parameter set in spherical harmonics of the latitude and
// local time, annual and semiannual terms, solar flux and magnetic activity (the model's G(L),
// Hedin 1987 and Picone et al. 2002, appendix A). Indices p[k] are the model's P(k+1).

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include "environment/nrlmsise00_parts.hpp"
#include "environment/nrlmsise00_tables.hpp"

namespace mast::msis {

namespace {

// eq. a24d: the magnetic activity of one 3-hour ap value, saturating above ~ 50
double ap_response(double ap, const double* p) {
  const double rate = std::max(std::abs(p[24]), 1e-4);
  return ap - 4.0 + (p[25] - 1.0) * (ap - 4.0 + (std::exp(-rate * (ap - 4.0)) - 1.0) / rate);
}

// the responses r[k - 1] to the 3-hour values ap[k], k = 1 to 6
void ap_responses(const double* p, const double* ap, double* r) {
  for (int k = 1; k <= 6; ++k) r[k - 1] = ap_response(ap[k], p);
}

// eqs. a24a-c: the history of 3-hour ap values (responses r) weighted by the decay factor w
// per 3 hours, w from the rate p[51] and the divisor 1 + p[138] (45 - |latitude|)
double ap_history_response(const double* p, double divisor, const double* r) {
  const double w = std::min(std::exp(-10800.0 * std::abs(p[51]) / divisor), 0.99999);
  const double norm = 1.0 + (1.0 - std::pow(w, 19.0)) / (1.0 - w) * std::sqrt(w);
  const double older =
      (r[4] * std::pow(w, 4.0) + r[5] * std::pow(w, 12.0)) * (1.0 - std::pow(w, 8.0)) / (1.0 - w);
  return (r[0] + r[1] * w + r[2] * w * w + r[3] * std::pow(w, 3.0) + older) / norm;
}

// a phase term's constant and the function of it: cos(c (x - phase)), x the local time, the
// longitude or the universal time, or the universal time's with twice the longitude added
enum PhaseKind { kLst, kLon, kUtOnly, kUtPlusLon };
struct PhaseRule {
  int index;
  PhaseKind kind;
};
constexpr PhaseRule kPhaseRules[kPhaseTerms] = {
    {124, kLst}, {63, kLon},  {118, kLon},   {75, kUtOnly}, {131, kLst},
    {97, kLon},  {136, kLon}, {58, kUtOnly}, {71, kUtOnly}, {79, kUtPlusLon},
};

double phase_cos_direct(PhaseKind kind, double phase, const Harmonics& h) {
  switch (kind) {
    case kLst:
      return std::cos(kHourToRadModel * (h.lst_h - phase));
    case kLon:
      return std::cos(kDegToRadModel * (h.lon_deg - phase));
    case kUtOnly:
      return std::cos(kSecondToRadModel * (h.ut_s - phase));
    case kUtPlusLon:
      break;
  }
  const double lon_rad = kDegToRadModel * h.lon_deg;
  return std::cos(kSecondToRadModel * (h.ut_s - phase) + 2.0 * lon_rad);
}

// term of set p (upper set slot `slot`, -1 if none) in this evaluation: once per equal phase
double phase_cos(const double* p, int slot, PhaseTerm term, const Harmonics& h) {
  const PhaseRule& r = kPhaseRules[term];
  if (h.day_terms == nullptr || slot < 0 || slot >= kUpperSets)
    return phase_cos_direct(r.kind, p[r.index], h);
  const int first = h.day_terms->phase_first[slot][term];
  if (!h.have_phase_cos[first]) {
    h.phase_cos[first] = phase_cos_direct(r.kind, p[r.index], h);
    h.have_phase_cos[first] = true;
  }
  return h.phase_cos[first];
}

Seasons seasons_at(const double* p, int slot, const Harmonics& h) {
  if (h.day_terms != nullptr && slot >= 0) return h.day_terms->seasons[slot];
  return seasons_of(p, h.day);
}

double lon_cos(const Harmonics& h) {
  return h.day_terms != nullptr ? h.cos_lon : std::cos(kDegToRadModel * h.lon_deg);
}
double lon_sin(const Harmonics& h) {
  return h.day_terms != nullptr ? h.sin_lon : std::sin(kDegToRadModel * h.lon_deg);
}

// the daily-Ap response of set p: linear above 4 with a saturating correction of rate p[43]
double daily_activity(const double* p, double ap_daily) {
  const double apd = ap_daily - 4.0;
  const double rate = p[43] < 0.0 ? 1e-5 : p[43];
  return apd + (p[44] - 1.0) * (apd + (std::exp(-rate * apd) - 1.0) / rate);
}

// the lower sets' seasonal modulation of the longitude terms: cos of day - p[81], p[86],
// p[84], p[88]
void lower_lon_season_of(const double* p, double day, double* c) {
  c[0] = std::cos(kDayToRadModel * (day - p[81]));
  c[1] = std::cos(2.0 * kDayToRadModel * (day - p[86]));
  c[2] = std::cos(kDayToRadModel * (day - p[84]));
  c[3] = std::cos(2.0 * kDayToRadModel * (day - p[88]));
}

const double* set_of_slot(int slot) {
  if (slot == 0) return kTemperature;
  if (slot == 1) return kGradient;
  if (slot < kUpperSets) return kDensity[slot - 2];
  if (slot < kUpperSets + 4) return kLowerThermo[slot - kUpperSets];
  return kMiddleAtmo[slot - kUpperSets - 4];
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

Seasons seasons_of(const double* p, double day) {
  return {std::cos(kDayToRadModel * (day - p[31])), std::cos(2.0 * kDayToRadModel * (day - p[17])),
          std::cos(kDayToRadModel * (day - p[13])), std::cos(2.0 * kDayToRadModel * (day - p[38]))};
}

int set_slot(const double* p) {
  // (std::less: a total order of pointers into different arrays)
  const std::less<const double*> before;
  auto in = [&](const double* first, int rows, int stride) {
    return !before(p, first) && before(p, first + rows * stride) && (p - first) % stride == 0;
  };
  if (p == kTemperature) return 0;
  if (p == kGradient) return 1;
  if (in(kDensity[0], 9, 150)) return 2 + static_cast<int>((p - kDensity[0]) / 150);
  if (in(kLowerThermo[0], 4, 100))
    return kUpperSets + static_cast<int>((p - kLowerThermo[0]) / 100);
  if (in(kMiddleAtmo[0], 10, 100))
    return kUpperSets + 4 + static_cast<int>((p - kMiddleAtmo[0]) / 100);
  return -1;
}

void refresh_day_terms(DayTerms& terms, const MsisInput& in) {
  if (!terms.have_phases) {
    // the first (set, term) of the same kind whose phase constant has the same bits
    for (int s = 0; s < kUpperSets; ++s)
      for (int t = 0; t < kPhaseTerms; ++t) {
        const PhaseRule& r = kPhaseRules[t];
        const int self = s * kPhaseTerms + t;
        int first = self;
        for (int j = 0; j < self && first == self; ++j) {
          const PhaseRule& r2 = kPhaseRules[j % kPhaseTerms];
          if (r2.kind == r.kind &&
              same_bits(set_of_slot(j / kPhaseTerms)[r2.index], set_of_slot(s)[r.index]))
            first = j;
        }
        terms.phase_first[s][t] = first;
      }
    terms.have_phases = true;
  }
  if (!terms.have_day || terms.day != in.day_of_year) {
    const double day = in.day_of_year;
    for (int s = 0; s < kSetSlots; ++s) {
      terms.seasons[s] = seasons_of(set_of_slot(s), day);
      if (s >= kUpperSets) lower_lon_season_of(set_of_slot(s), day, terms.lower_lon_season[s]);
    }
    terms.turbopause_annual = std::cos(kDayToRadModel * (day - kTemperature[13]));
    terms.day = in.day_of_year;
    terms.have_day = true;
  }
  if (in.use_ap_history) {
    bool same = terms.have_history;
    for (int k = 0; k < 7 && same; ++k) same = same_bits(terms.ap_history[k], in.ap_history[k]);
    if (!same) {
      for (int s = 0; s < kUpperSets; ++s) {
        ap_responses(set_of_slot(s), in.ap_history.data(), terms.ap_response[s]);
        terms.have_history_value[s] = false;
      }
      std::copy(in.ap_history.begin(), in.ap_history.end(), terms.ap_history);
      terms.have_history = true;
    }
  }
  if (!terms.have_ap || !same_bits(terms.ap_daily, in.ap_daily)) {
    for (int s = 0; s < kUpperSets; ++s)
      terms.activity_daily[s] = daily_activity(set_of_slot(s), in.ap_daily);
    terms.ap_daily = in.ap_daily;
    terms.have_ap = true;
  }
}

Harmonics make_harmonics(const MsisInput& in, DayTerms* day_terms) {
  Harmonics h;
  h.in = &in;
  h.day_terms = day_terms;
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
  if (day_terms != nullptr) {
    h.cos_lon = std::cos(kDegToRadModel * h.lon_deg);
    h.sin_lon = std::sin(kDegToRadModel * h.lon_deg);
  }
  return h;
}

Activity activity_of(const double* p, const Harmonics& h) {
  Activity a;
  const int slot = h.day_terms != nullptr ? set_slot(p) : -1;
  a.daily = slot >= 0 && slot < kUpperSets ? h.day_terms->activity_daily[slot]
                                           : daily_activity(p, h.in->ap_daily);
  // 3-hour history: decay per 3 hours from the rate p[51] and the latitude factor p[138] (with
  // the day's terms, once per divisor: most sets have p[138] = 0)
  if (h.in->use_ap_history && p[51] != 0.0) {
    const double divisor = 1.0 + p[138] * (45.0 - std::abs(h.lat_deg));
    if (slot >= 0 && slot < kUpperSets) {
      DayTerms& t = *h.day_terms;
      if (!t.have_history_value[slot] || !same_bits(t.history_divisor[slot], divisor)) {
        t.history[slot] = ap_history_response(p, divisor, t.ap_response[slot]);
        t.history_divisor[slot] = divisor;
        t.have_history_value[slot] = true;
      }
      a.history = t.history[slot];
    } else {
      double r[6];
      ap_responses(p, h.in->ap_history.data(), r);
      a.history = ap_history_response(p, divisor, r);
    }
  }
  return a;
}

double upper_expansion(const double* p, const Harmonics& h) {
  const double(&q)[4][9] = h.plg;
  const int slot = h.day_terms != nullptr ? set_slot(p) : -1;
  const Seasons s = seasons_at(p, slot, h);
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
  if (h.in->use_ap_history) {
    if (p[51] != 0.0) {
      const double g = act.history;
      sum += g * (p[50] + p[96] * q[0][2] + p[54] * q[0][4] +
                  (p[125] * q[0][1] + p[126] * q[0][3] + p[127] * q[0][5]) * s.asym_annual +
                  (p[128] * q[1][1] + p[129] * q[1][3] + p[130] * q[1][5]) *
                      phase_cos(p, slot, kLstHistory, h));
      // ut and longitude dependence of the activity
      sum += g * (1.0 + p[132] * q[0][1]) * (p[52] * q[1][2] + p[98] * q[1][4] + p[67] * q[1][6]) *
                 phase_cos(p, slot, kLonHistory, h) +
             g * (p[133] * q[1][1] + p[134] * q[1][3] + p[135] * q[1][5]) * s.asym_annual *
                 phase_cos(p, slot, kLonHistory2, h) +
             g * (p[55] * q[0][1] + p[56] * q[0][3] + p[57] * q[0][5]) *
                 phase_cos(p, slot, kUtHistory, h);
    }
  } else {
    const double g = act.daily;
    sum += g * (p[32] + p[45] * q[0][2] + p[34] * q[0][4] +
                (p[100] * q[0][1] + p[101] * q[0][3] + p[102] * q[0][5]) * s.asym_annual +
                (p[121] * q[1][1] + p[122] * q[1][3] + p[123] * q[1][5]) *
                    phase_cos(p, slot, kLstDaily, h));
    sum +=
        g * (1.0 + p[120] * q[0][1]) * (p[60] * q[1][2] + p[61] * q[1][4] + p[62] * q[1][6]) *
            phase_cos(p, slot, kLonDaily, h) +
        g * (p[115] * q[1][1] + p[116] * q[1][3] + p[117] * q[1][5]) * s.asym_annual *
            phase_cos(p, slot, kLonDaily2, h) +
        g * (p[83] * q[0][1] + p[84] * q[0][3] + p[85] * q[0][5]) * phase_cos(p, slot, kUtDaily, h);
  }

  // longitude
  sum += (1.0 + p[80] * dfa) *
         ((p[64] * q[1][2] + p[65] * q[1][4] + p[66] * q[1][6] + p[103] * q[1][1] +
           p[104] * q[1][3] + p[105] * q[1][5] +
           (p[109] * q[1][1] + p[110] * q[1][3] + p[111] * q[1][5]) * s.asym_annual) *
              lon_cos(h) +
          (p[90] * q[1][2] + p[91] * q[1][4] + p[92] * q[1][6] + p[106] * q[1][1] +
           p[107] * q[1][3] + p[108] * q[1][5] +
           (p[112] * q[1][1] + p[113] * q[1][3] + p[114] * q[1][5]) * s.asym_annual) *
              lon_sin(h));
  // universal time, and mixed ut and longitude
  sum += (1.0 + p[95] * q[0][1]) * (1.0 + p[81] * dfa) * (1.0 + p[119] * q[0][1] * s.asym_annual) *
         (p[68] * q[0][1] + p[69] * q[0][3] + p[70] * q[0][5]) * phase_cos(p, slot, kUt, h);
  sum += (p[76] * q[2][3] + p[77] * q[2][5] + p[78] * q[2][7]) * phase_cos(p, slot, kUtLon, h) *
         (1.0 + p[137] * dfa);
  return sum;
}

double lower_expansion(const double* p, const Harmonics& h, const Activity& a) {
  const double(&q)[4][9] = h.plg;
  const int slot = h.day_terms != nullptr ? set_slot(p) : -1;
  const Seasons s = seasons_at(p, slot, h);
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
  double c[4];
  if (slot >= kUpperSets)
    std::copy(h.day_terms->lower_lon_season[slot], h.day_terms->lower_lon_season[slot] + 4, c);
  else
    lower_lon_season_of(p, h.day, c);
  const double season = 1.0 + q[0][1] * (p[80] * c[0] + p[85] * c[1]) + p[83] * c[2] + p[87] * c[3];
  sum += season * ((p[64] * q[1][2] + p[65] * q[1][4] + p[66] * q[1][6] + p[74] * q[1][1] +
                    p[75] * q[1][3] + p[76] * q[1][5]) *
                       lon_cos(h) +
                   (p[90] * q[1][2] + p[91] * q[1][4] + p[92] * q[1][6] + p[77] * q[1][1] +
                    p[78] * q[1][3] + p[79] * q[1][5]) *
                       lon_sin(h));
  return sum;
}

}  // namespace mast::msis
