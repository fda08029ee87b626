// pair_samples.csv (output/pair_samples_csv.hpp): the header, one row per kept sample of every
// pair read back bit for bit by a parser of its own, the located minima's empty fields, and
// the collision case's contact among the samples.

#include "output/pair_samples_csv.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

using namespace mast;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

double number(const std::string& f) {
  if (f.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(f.c_str(), &end);
  REQUIRE(*end == '\0');
  return v;
}

bool same(double x, double y) {
  return (std::isnan(x) && std::isnan(y)) || x == y;
}

// every row of the text against the simulation's kept samples, pair by pair
int check_round_trip(const Simulation& sim) {
  const std::string text = pair_samples_csv(sim);
  std::istringstream in(text);
  std::string line;
  REQUIRE(std::getline(in, line));
  CHECK(line + "\n" == kPairSamplesCsvHeader);
  CHECK(line ==
        "t_s,body_a,body_b,kind,surface_distance_m,surface_exact,cog_distance_m,"
        "relative_speed_mps,range_rate_mps,flags");
  int rows = 0;
  for (const PairState& p : sim.clearance().pairs()) {
    if (!p.active) continue;
    for (const PairSample& s : p.samples.kept()) {
      REQUIRE(std::getline(in, line));
      const auto f = split(line);
      REQUIRE(f.size() == 10);
      CHECK(number(f[0]) == s.t_s);
      CHECK(f[1] == sim.body_name(p.a));
      CHECK(f[2] == sim.body_name(p.b));
      CHECK(f[3] == pair_sample_kind_name(s.kind));
      CHECK(number(f[4]) == s.surface_m);
      CHECK(f[5] == (s.exact ? "1" : "0"));
      CHECK(same(number(f[6]), s.cog_m));
      CHECK(same(number(f[7]), s.rel_speed_mps));
      CHECK(same(number(f[8]), s.range_rate_mps));
      CHECK(std::stoul(f[9]) == s.flags);
      ++rows;
    }
  }
  CHECK(!std::getline(in, line));
  return rows;
}

}  // namespace

TEST_CASE("pair_samples.csv of vega_ssms reads back bit for bit; located minima have no CoG") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/vega_ssms.json");
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  sim.run_to_end();
  const int rows = check_round_trip(sim);
  MESSAGE(rows << " rows");
  CHECK(rows > 1000);
  int located = 0, refined = 0;
  for (const PairState& p : sim.clearance().pairs())
    for (const PairSample& s : p.samples.kept()) {
      located += s.kind == PairSampleKind::kLocated;
      refined += s.kind == PairSampleKind::kRefined;
      if (s.kind == PairSampleKind::kLocated) CHECK(std::isnan(s.cog_m));
      if (s.kind != PairSampleKind::kLocated) CHECK(std::isfinite(s.cog_m));
    }
  CHECK(located > 0);
  CHECK(refined >= 2);  // the two fly-bys of the micro-satellites
}

TEST_CASE("pair_samples.csv of the collision case: the contact is the pair's smallest sample") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/collision_case.json");
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  sim.run_to_end();
  REQUIRE(sim.stopped_by_collision());
  check_round_trip(sim);
  int contacts = 0;
  for (const PairState& p : sim.clearance().pairs()) {
    if (!(p.flags & kFlagGeometry)) continue;
    ++contacts;
    double m = INFINITY;
    bool flagged_sample = false;
    for (const PairSample& s : p.samples.kept()) {
      m = std::min(m, s.surface_m);
      flagged_sample = flagged_sample || (s.flags & kFlagGeometry);
    }
    CHECK(m == p.min_surface_m);
    CHECK(m <= r.scenario->collision.threshold_m);
    CHECK(flagged_sample);
  }
  CHECK(contacts == 1);
}
