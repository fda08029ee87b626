// The per-thread cache of nrlmsise00() (the terms of the day and of the daily and 3-hour Ap,
// the cosines of one evaluation that share a phase constant, the Bates temperatures of one
// profile): every output bit-equal to nrlmsise00_uncached(), which recomputes every term, over
// random inputs that keep the day and activity (the cache's hits), change them at every call
// (its refreshes) and alternate between the two Ap modes; through density_kgpm3 along a run's
// path; and on several threads at once, each with its own days.

#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "environment/atmosphere.hpp"
#include "environment/msis_density.hpp"
#include "environment/nrlmsise00.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

using test::Rng;

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// every output of the two evaluations has the same bits
bool bit_equal(const MsisOutput& a, const MsisOutput& b) {
  const double x[] = {a.he_m3,
                      a.o_m3,
                      a.n2_m3,
                      a.o2_m3,
                      a.ar_m3,
                      a.h_m3,
                      a.n_m3,
                      a.anomalous_o_m3,
                      a.mass_density_kgpm3,
                      a.drag_density_kgpm3,
                      a.exospheric_temperature_k,
                      a.temperature_k};
  const double y[] = {b.he_m3,
                      b.o_m3,
                      b.n2_m3,
                      b.o2_m3,
                      b.ar_m3,
                      b.h_m3,
                      b.n_m3,
                      b.anomalous_o_m3,
                      b.mass_density_kgpm3,
                      b.drag_density_kgpm3,
                      b.exospheric_temperature_k,
                      b.temperature_k};
  for (int k = 0; k < 12; ++k)
    if (!same_bits(x[k], y[k])) return false;
  return true;
}

// a random place and time; the day and activity of `like` unless `fresh`
MsisInput random_input(Rng& r, const MsisInput& like, bool fresh) {
  MsisInput in = like;
  if (fresh) {
    in.day_of_year = 1 + static_cast<int>(r.uniform(0, 366));
    in.f107_sfu = r.uniform(60, 260);
    in.f107_avg_sfu = r.uniform(60, 260);
    in.ap_daily = r.uniform(0, 300);
    in.use_ap_history = r.uniform(0, 1) < 0.5;
    for (double& a : in.ap_history) a = r.uniform(0, 300);
  }
  in.ut_s = r.uniform(0, 86400);
  // a fifth below 120 km: the lower thermosphere's and the middle atmosphere's expansions
  in.altitude_km = r.uniform(0, 1) < 0.2 ? r.uniform(0, 120) : r.uniform(120, 1200);
  in.latitude_deg = r.uniform(-90, 90);
  in.longitude_deg = r.uniform(-360, 360);
  in.local_solar_time_h = r.uniform(0, 24);
  return in;
}

// mismatches of nrlmsise00 against nrlmsise00_uncached over n inputs: runs of `run` calls
// sharing a day and activity
int mismatches(std::uint64_t seed, int n, int run) {
  Rng r(seed);
  MsisInput in;
  int bad = 0;
  for (int k = 0; k < n; ++k) {
    in = random_input(r, in, k % run == 0);
    if (!bit_equal(nrlmsise00(in), nrlmsise00_uncached(in))) ++bad;
  }
  return bad;
}

}  // namespace

TEST_CASE("nrlmsise00 cache: bit-equal to the uncached model, for hits and refreshes") {
  // runs of 500 calls on one day (hits), then a new day and activity at every call (refreshes)
  CHECK(mismatches(1, 20000, 500) == 0);
  CHECK(mismatches(2, 5000, 1) == 0);
  // the two evaluations agree because they compute the same thing, not by accident: a day
  // later, or another Ap, the density moves
  MsisInput in;
  const double rho = nrlmsise00(in).drag_density_kgpm3;
  MsisInput later = in;
  later.day_of_year += 1;
  CHECK(nrlmsise00(later).drag_density_kgpm3 != rho);
  CHECK(nrlmsise00(later).drag_density_kgpm3 == nrlmsise00_uncached(later).drag_density_kgpm3);
  MsisInput stormy = in;
  stormy.ap_daily = 50.0;
  CHECK(nrlmsise00(stormy).drag_density_kgpm3 > rho);
  CHECK(nrlmsise00(in).drag_density_kgpm3 == rho);
  // the 3-hour mode after the daily one on the same day, then a changed history
  MsisInput hist = in;
  hist.use_ap_history = true;
  hist.ap_history = {20.0, 30.0, 25.0, 15.0, 10.0, 8.0, 6.0};
  CHECK(bit_equal(nrlmsise00(hist), nrlmsise00_uncached(hist)));
  hist.ap_history[3] = 90.0;
  CHECK(bit_equal(nrlmsise00(hist), nrlmsise00_uncached(hist)));
  // a day outside 1 to 366 (the model takes it as it is) is a day like another, also as the
  // first call of a thread (its cache empty)
  for (int day : {0, -3, 400}) {
    MsisInput odd = in;
    odd.day_of_year = day;
    bool first = false;
    std::thread([&] { first = bit_equal(nrlmsise00(odd), nrlmsise00_uncached(odd)); }).join();
    CHECK(first);
    CHECK(bit_equal(nrlmsise00(odd), nrlmsise00_uncached(odd)));
  }
}

TEST_CASE("nrlmsise00 cache: density_kgpm3 along a day's path equals the uncached model") {
  AtmosphereSpec spec;
  spec.model = AtmosphereModel::kNrlmsise00;
  spec.epoch_julian_date = 2461121.5 + 0.75;  // the day of year changes after 6 h
  Rng r(3);
  int bad = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t_s = 4.32 * k;  // a day
    Vec3 u(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
    if (u.norm() < 1e-3) continue;
    const Vec3 pos = (6378137.0 + r.uniform(100e3, 1000e3)) * u.normalized();
    const double cached = density_kgpm3(spec, pos, t_s);
    const double direct = nrlmsise00_uncached(msis_input_at(spec, pos, t_s)).drag_density_kgpm3;
    if (!same_bits(cached, direct)) ++bad;
  }
  CHECK(bad == 0);
}

TEST_CASE("nrlmsise00 cache: one per thread, threads on different days agree with the uncached") {
  // four threads at once, each its own days and activity; each counts its own mismatches
  std::vector<int> bad(4, -1);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&bad, t] { bad[t] = mismatches(100 + t, 4000, 7 + 13 * t); });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < 4; ++t) CHECK(bad[t] == 0);
}
