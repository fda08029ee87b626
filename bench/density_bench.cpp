// Random positions (altitudes 150 to 1000 km, so that both the lower thermosphere's variations
// below 300 km and the upper atmosphere are evaluated; directions uniform on the sphere) at
// increasing times over one day from the scenario epoch, as a run's density samples are: the
// day of year changes at most once.
#include "density_bench.hpp"

#include "bench_clock.hpp"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "environment/atmosphere.hpp"
#include "environment/msis_density.hpp"

namespace mast::bench {

namespace {

struct Sample {
  Vec3 pos_eci_m;
  double t_s;
};

std::vector<Sample> day_of_samples(int n) {
  std::mt19937_64 gen(1717);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(gen() >> 11) * 0x1.0p-53);
  };
  std::vector<Sample> out;
  for (int k = 0; k < n; ++k) {
    Vec3 u;
    do u = Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    while (u.squaredNorm() < 1e-4 || u.squaredNorm() > 1.0);
    const double r_m = 6378137.0 + uniform(150e3, 1000e3);
    out.push_back({r_m * u.normalized(), 86400.0 * k / n});
  }
  return out;
}

}  // namespace

nlohmann::ordered_json density_cases(int reps) {
  const std::vector<Sample> samples = day_of_samples(20000);
  AtmosphereSpec daily;
  daily.model = AtmosphereModel::kNrlmsise00;
  daily.epoch_julian_date = 2461121.5;
  AtmosphereSpec three_hour = daily;
  three_hour.space_weather.use_ap_3hour = true;
  three_hour.space_weather.ap_3hour = {4.0, 5.0, 7.0, 12.0, 9.0, 6.0};
  struct Case {
    const char* name;
    const AtmosphereSpec* spec;
    bool cached;
  };
  const Case cases[] = {{"daily Ap", &daily, true},
                        {"3-hour ap", &three_hour, true},
                        {"daily Ap, uncached", &daily, false},
                        {"3-hour ap, uncached", &three_hour, false}};
  // the uncached model (every term recomputed at each call, as before the cache)
  auto density = [](const Case& c, const Sample& s) {
    if (c.cached) return density_kgpm3(*c.spec, s.pos_eci_m, s.t_s);
    return nrlmsise00_uncached(msis_input_at(*c.spec, s.pos_eci_m, s.t_s)).drag_density_kgpm3;
  };
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Case& c : cases) {
    // passes per timing: about 0.2 s each
    const int passes = 5;
    std::vector<double> ns;
    double sink = 0.0;
    for (int r = 0; r < reps; ++r) {
      const double t0 = cpu_s();
      for (int p = 0; p < passes; ++p)
        for (const Sample& s : samples) sink += density(c, s);
      ns.push_back((cpu_s() - t0) * 1e9 / (passes * static_cast<double>(samples.size())));
    }
    std::sort(ns.begin(), ns.end());
    const double median = ns[ns.size() / 2];
    std::printf("  NRLMSISE-00, %-20s %8.0f ns per call (median of %d; %.0f-%.0f)%s\n", c.name,
                median, reps, ns.front(), ns.back(), sink == 12345.0 ? " " : "");
    out.push_back({{"set", c.name},
                   {"calls", samples.size()},
                   {"ns_per_call_median", median},
                   {"ns_per_call_runs", ns}});
  }
  return out;
}

}  // namespace mast::bench
