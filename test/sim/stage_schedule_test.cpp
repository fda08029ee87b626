// The schedule stage (sim/stage_schedule.cpp): where a step ends, over (model, data, world).

#include <doctest/doctest.h>

#include "sim/assemble.hpp"
#include "sim/stages.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

// an upper stage alone on the coast grid of 10 s, outputs every 25 s, to t_end = 100 s
struct Run {
  std::shared_ptr<Scenario> sc;
  SimulationOptions options;
  SimData d;
  OdeWorld w;
  explicit Run(bool brute_force = false) {
    sc = test::single_body_scenario(test::table4_elements(), GravityModel::kPointMass, 100.0);
    sc->sim.output_dt_s = 25.0;
    sc->sim.step.coast_dt_s = 10.0;
    options.brute_force = brute_force;
    options.brute_force_dt_s = 0.002;
    assemble(model(), d, w);
  }
  SimModel model() const { return SimModel{*sc, options}; }
  double next(double t_s, double t_limit_s = 1e9) {
    d.t_s = t_s;
    return next_stop_time(model(), d, w, t_limit_s);
  }
};

}  // namespace

TEST_CASE("schedule: coast steps end on the coast grid, outputs, actions, t_end and the limit") {
  Run r;
  REQUIRE(r.w.body_count() == 0);
  // after the sample at t = 0 the next output is at 25 s
  r.d.next_output_index = 1;
  CHECK(r.next(0.0) == 10.0);
  CHECK(r.next(3.0) == 10.0);
  // on a grid point the step goes to the next one (not a sliver)
  CHECK(r.next(10.0) == 20.0);
  CHECK(r.next(20.0 - 1e-12) == 25.0);  // the output at 25 s comes first
  CHECK(r.next(20.0) == 25.0);
  // an action before the grid point
  r.d.actions.insert({13.5, 0, ActionKind::kCommand, 0, 0});
  CHECK(r.next(10.0) == 13.5);
  r.d.actions.clear();
  // the caller's limit
  CHECK(r.next(10.0, 12.0) == 12.0);
  // t_end
  r.d.next_output_index = 5;  // the output at 125 s lies beyond t_end
  CHECK(r.next(95.0) == 100.0);
}

TEST_CASE("schedule: fine steps never leave a sliver before a stop") {
  Run r(/*brute_force=*/true);
  r.d.next_output_index = 1;  // next stop: the output at 25 s
  const double dt = r.options.brute_force_dt_s;
  CHECK(r.next(1.0) == doctest::Approx(1.0 + dt).epsilon(1e-15));
  // within 1.5 dt of the stop: one step onto it
  CHECK(r.next(25.0 - 1.4 * dt) == 25.0);
  // between 1.5 and 2 dt: two equal steps
  const double t0 = 25.0 - 1.8 * dt;
  CHECK(r.next(t0) == doctest::Approx(t0 + 0.9 * dt).epsilon(1e-15));
}

TEST_CASE("schedule: an output is due once its time is reached, and the next one moves on") {
  Run r;
  r.d.next_output_index = 1;
  r.d.t_s = 24.0;
  CHECK(!output_due(r.model(), r.d));
  CHECK(r.d.next_output_index == 1);
  r.d.t_s = 25.0;
  CHECK(output_due(r.model(), r.d));
  CHECK(r.d.next_output_index == 2);
  // a step over two output times (e.g. a long step in a test) moves past both
  r.d.t_s = 80.0;
  CHECK(output_due(r.model(), r.d));
  CHECK(r.d.next_output_index == 4);
}
