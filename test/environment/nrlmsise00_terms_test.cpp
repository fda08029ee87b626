// The expansions of NRLMSISE-00 (environment/nrlmsise00_terms.cpp), one term at a time: the
// Legendre functions of the latitude against std::assoc_legendre (C++17 special functions,
// no Condon-Shortley phase, as the model), the local-time harmonics, and parameter sets with a
// single non-zero coefficient whose term is worked out here (the constant, P2 of the latitude,
// the diurnal term, the annual season, solar flux and daily Ap), the 3-hour Ap history in its
// limit of no memory, and the lower-atmosphere expansion likewise. The whole model is checked
// against the distribution's reference outputs in nrlmsise00_test.cpp.

#include <doctest/doctest.h>

#include <cmath>

#include "environment/nrlmsise00_parts.hpp"

using namespace mast;
using namespace mast::msis;

namespace {

// a parameter set that contributes nothing but what a test sets; the daily-Ap response is
// linear (p[44] = 1) with a finite rate (p[43]), the ap response too (p[25] = 1)
struct Set {
  double p[150] = {};
  Set() {
    p[43] = 1e-3;
    p[44] = 1.0;
    p[24] = 1e-3;
    p[25] = 1.0;
  }
};

MsisInput input() {
  MsisInput in;
  in.day_of_year = 100;
  in.ut_s = 30000.0;
  in.latitude_deg = 35.0;
  in.longitude_deg = 20.0;
  in.local_solar_time_h = 9.5;
  in.f107_avg_sfu = 170.0;
  in.f107_sfu = 160.0;
  in.ap_daily = 15.0;
  return in;
}

}  // namespace

TEST_CASE("nrlmsise00 terms: Legendre functions and local-time harmonics") {
  for (double lat : {-80.0, -35.0, 0.0, 12.5, 60.0, 89.0}) {
    MsisInput in = input();
    in.latitude_deg = lat;
    const Harmonics h = make_harmonics(in);
    const double x = std::sin(lat * kDegToRadModel);
    INFO("latitude " << lat);
    // the entries the expansions use: m = 0 to 3, n up to 7
    const int n_max[4] = {6, 6, 7, 6};
    for (unsigned m = 0; m < 4; ++m)
      for (unsigned n = std::max(m, 1u); n <= static_cast<unsigned>(n_max[m]); ++n) {
        INFO("P_" << n << "^" << m);
        CHECK(h.plg[m][n] == doctest::Approx(std::assoc_legendre(n, m, x)).epsilon(1e-12).scale(1.0));
      }
  }
  const MsisInput in = input();
  const Harmonics h = make_harmonics(in);
  for (int k = 0; k < 3; ++k) {
    CHECK(h.cos_lt[k] == doctest::Approx(std::cos((k + 1) * 0.2618 * 9.5)));
    CHECK(h.sin_lt[k] == doctest::Approx(std::sin((k + 1) * 0.2618 * 9.5)));
  }
  CHECK(h.df == -10.0);   // daily - mean
  CHECK(h.dfa == 20.0);   // mean - 150
  CHECK(h.day == 100.0);
}

TEST_CASE("nrlmsise00 terms: the upper expansion term by term") {
  const MsisInput in = input();
  const Harmonics h = make_harmonics(in);
  const double x = std::sin(35.0 * kDegToRadModel), y = std::cos(35.0 * kDegToRadModel);
  // nothing set: nothing
  CHECK(upper_expansion(Set().p, h) == 0.0);
  // the constant
  Set c;
  c.p[30] = 2.5;
  CHECK(upper_expansion(c.p, h) == 2.5);
  // P2 of the latitude
  Set p2;
  p2.p[1] = 0.3;
  CHECK(upper_expansion(p2.p, h) == doctest::Approx(0.3 * 0.5 * (3.0 * x * x - 1.0)));
  // the diurnal term: P_1^1 cos(local time)
  Set d;
  d.p[3] = 0.2;
  CHECK(upper_expansion(d.p, h) == doctest::Approx(0.2 * y * std::cos(0.2618 * 9.5)));
  // the symmetric annual season, in phase on day p[31] and a quarter year away
  Set s;
  s.p[18] = 0.1;
  s.p[31] = 100.0;
  CHECK(upper_expansion(s.p, h) == doctest::Approx(0.1));
  MsisInput later = in;
  later.day_of_year = 100 + 91;  // 91 days: phase 1.5665 rad
  CHECK(upper_expansion(s.p, make_harmonics(later)) == doctest::Approx(0.1 * std::cos(91 * 0.0172142)));
  CHECK(std::abs(upper_expansion(s.p, make_harmonics(later))) < 0.001);
  // solar flux: the mean above 150 (linear and square)
  Set f;
  f.p[21] = 0.01;
  f.p[29] = 1e-4;
  CHECK(upper_expansion(f.p, h) == doctest::Approx(0.01 * 20.0 + 1e-4 * 400.0));
  // daily Ap: linear above 4 when the response is linear
  Set a;
  a.p[32] = 0.05;
  CHECK(upper_expansion(a.p, h) == doctest::Approx(0.05 * (15.0 - 4.0)));
  // the response saturates: with p[44] = 0 and rate r, ap - 4 - (ap - 4 + (e^{-r (ap-4)} - 1) / r)
  Set sat;
  sat.p[32] = 1.0;
  sat.p[43] = 0.1;
  sat.p[44] = 0.0;
  const double apd = 11.0, r = 0.1;
  CHECK(upper_expansion(sat.p, h) == doctest::Approx((1.0 - std::exp(-r * apd)) / r));
}

TEST_CASE("nrlmsise00 terms: the 3-hour Ap history, and the lower expansion") {
  MsisInput in = input();
  in.use_ap_history = true;
  in.ap_history = {15.0, 27.0, 12.0, 9.0, 7.0, 5.0, 4.0};
  const Harmonics h = make_harmonics(in);
  // no memory (a decay rate so large that the weight of 3 hours ago is ~0): the current ap
  Set m;
  m.p[51] = 1.0;
  const Activity act = activity_of(m.p, h);
  CHECK(act.history == doctest::Approx(27.0 - 4.0));
  // with memory, the older (lower) values pull it down
  Set mem;
  mem.p[51] = 1e-5;  // w = exp(-0.108) per 3 hours
  const Activity slow = activity_of(mem.p, h);
  CHECK(slow.history < 27.0 - 4.0);
  CHECK(slow.history > 0.0);
  // and the term of the upper expansion is p[50] times it
  m.p[50] = 0.02;
  CHECK(upper_expansion(m.p, h) == doctest::Approx(0.02 * 23.0));
  // no history rate: no history
  CHECK(activity_of(Set().p, h).history == 0.0);

  // the lower expansion: P2, the diurnal term, and the daily-Ap term
  const MsisInput li = input();
  const Harmonics lh = make_harmonics(li);
  const Activity la = activity_of(Set().p, lh);
  const double x = std::sin(35.0 * kDegToRadModel), y = std::cos(35.0 * kDegToRadModel);
  CHECK(lower_expansion(Set().p, lh, la) == 0.0);
  Set l;
  l.p[1] = 0.4;
  l.p[3] = -0.1;
  l.p[32] = 0.01;
  CHECK(lower_expansion(l.p, lh, la) ==
        doctest::Approx(0.4 * 0.5 * (3.0 * x * x - 1.0) - 0.1 * y * std::cos(0.2618 * 9.5) +
                        0.01 * 11.0));
}
