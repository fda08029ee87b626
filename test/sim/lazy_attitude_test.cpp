// A free body on its own clock has its attitude computed only when asked for (Group::state's
// attitude_due_s, group_state): the run must not depend on who asks when. And the clock keeps
// its steps back to the start of the step before the run's last (keep_from_s), so that the
// fly-by refinement and the swept test find a fast spinner's attitude there even when its
// rotation steps are much shorter than the run's.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "sim/body_state.hpp"
#include "sim/simulation.hpp"
#include "sim/step.hpp"
#include "sim_fixture.hpp"

using namespace mast;

namespace {

// separation_demo to t_end_s with the along-track free flier (free from t = 0, 1 m/s out of
// the stage) tumbling at rate_radps about a skew axis of its triaxial inertia
std::shared_ptr<const Scenario> spinner_scenario(double t_end_s, double rate_radps) {
  auto sc = std::make_shared<Scenario>(*test::load_shipped("separation_demo.json"));
  sc->sim.t_end_s = t_end_s;
  for (PayloadSpec& p : sc->payloads)
    if (p.name == "free_flier_along_track") {
      REQUIRE(p.free_initial);
      p.free_initial->rate_body_radps = rate_radps * Vec3(0.3, -0.5, 0.81).normalized();
    }
  return sc;
}

struct Outcome {
  std::vector<BodyStateEci> states;
  std::vector<PairState> pairs;
  int steps = 0;
  int pending = 0;  // steps after which some free body's attitude was not yet computed
};

Outcome run(std::shared_ptr<const Scenario> sc, bool ask_every_step) {
  test::AssembledRun f(sc);
  const SimModel m = f.model();
  Outcome o;
  while (!finished(m, f.d)) {
    step(m, f.d, f.w, sc->sim.t_end_s);
    ++o.steps;
    bool pending = false;
    for (const Group& g : f.d.groups) pending = pending || !std::isnan(g.attitude_due_s);
    o.pending += pending ? 1 : 0;
    if (ask_every_step) complete_group_states(f.d);
  }
  for (int b = 0; b < static_cast<int>(f.d.bodies.size()); ++b)
    o.states.push_back(body_state_eci(f.d, b));
  o.pairs = f.d.clearance.pairs();
  return o;
}

}  // namespace

TEST_CASE("a free body's attitude asked for at every step or never: the same run, bit for bit") {
  // 1400 s of separation_demo (two free fliers from t = 0, the mini-satellite released at
  // 1300 s with 1 ms steps), the flier tumbling at 0.035 rad/s (its own steps of ~40 s) and at
  // 30 rad/s (steps of ~0.05 s: many per coast step of 1 s)
  for (double rate : {0.035, 30.0}) {
    CAPTURE(rate);
    auto sc = spinner_scenario(1400.0, rate);
    const Outcome lazy = run(sc, false), eager = run(sc, true);
    // the attitude was left out in the lazy run (else the comparison would be empty)
    CHECK(lazy.pending > lazy.steps / 2);
    REQUIRE(lazy.states.size() == eager.states.size());
    for (size_t b = 0; b < lazy.states.size(); ++b) {
      CAPTURE(b);
      CHECK(lazy.states[b].pos_eci_m == eager.states[b].pos_eci_m);
      CHECK(lazy.states[b].vel_eci_mps == eager.states[b].vel_eci_mps);
      CHECK(lazy.states[b].quat_body_to_eci.coeffs() == eager.states[b].quat_body_to_eci.coeffs());
      CHECK(lazy.states[b].rate_body_radps == eager.states[b].rate_body_radps);
    }
    REQUIRE(lazy.pairs.size() == eager.pairs.size());
    int checked = 0;
    for (size_t i = 0; i < lazy.pairs.size(); ++i) {
      const PairState &a = lazy.pairs[i], &b = eager.pairs[i];
      CAPTURE(i);
      CHECK(a.min_surface_m == b.min_surface_m);
      CHECK(a.t_min_surface_s == b.t_min_surface_s);
      CHECK(a.min_cog_m == b.min_cog_m);
      CHECK(a.flags == b.flags);
      checked += std::isfinite(a.min_surface_m) ? 1 : 0;
    }
    CHECK(checked >= 6);
  }
}

TEST_CASE("a fast spinner's clock covers the run's last two steps") {
  // at 30 rad/s the flier's rotation steps are ~0.05 s: after each run step of 1 s its clock
  // still holds the attitude back to the start of the step before (the fly-by refinement's
  // reach), and it matches a state computed when that time was the run's
  auto sc = spinner_scenario(60.0, 30.0);
  test::AssembledRun f(sc);
  const SimModel m = f.model();
  int gi = -1;
  for (int b = 1; b < static_cast<int>(f.d.bodies.size()); ++b)
    if (body_name(*sc, b) == "free_flier_along_track") gi = f.d.bodies[b].group;
  REQUIRE(gi > 0);
  std::vector<double> times;
  std::vector<Quat> quats;
  int rot_steps_kept = 0;
  while (!finished(m, f.d)) {
    step(m, f.d, f.w, sc->sim.t_end_s);
    times.push_back(f.d.t_s);
    quats.push_back(group_state(f.d, gi).quat_body_to_eci);
    const FreeClock& c = f.d.groups[static_cast<size_t>(gi)].clock;
    REQUIRE(c.on);
    rot_steps_kept = std::max(rot_steps_kept, static_cast<int>(c.rot_past.size()));
    if (times.size() < 3) continue;
    const double t_before = times[times.size() - 3];  // the start of the step before
    CHECK(free_clock_covers(c, t_before));
    Quat q;
    Vec3 w;
    free_clock_attitude(c, t_before, q, w);
    CHECK(q.coeffs() == quats[quats.size() - 3].coeffs());
    // and nothing older than the step before is kept
    CHECK_FALSE(free_clock_covers(c, t_before - 0.2));
  }
  CHECK(rot_steps_kept > 20);
}

TEST_CASE("a Simulation's calls that step leave no attitude to compute: a query writes nothing") {
  // (mast.h's honest const: any number of threads may query one handle at once)
  auto sc = spinner_scenario(200.0, 0.5);
  Simulation sim(sc);
  auto settled = [&sim]() {
    for (const Group& g : sim.data().groups)
      if (!std::isnan(g.attitude_due_s)) return false;
    return true;
  };
  int free_groups = 0;
  for (const Group& g : sim.data().groups) free_groups += g.members.empty() ? 0 : 1;
  REQUIRE(free_groups >= 3);
  for (double t : {0.5, 3.7, 50.0, 120.25}) {
    sim.advance_to(t);
    CHECK(settled());
  }
  sim.step();
  CHECK(settled());
  sim.run_to_end();
  CHECK(settled());
  CHECK(sim.finished());
}

TEST_CASE("a payload commanded off the composite between steps, next to one just freed") {
  // vega_ssms: just after each of the first three payloads becomes free, every payload still
  // riding on the composite is commanded off it between two steps (its kinematics at the update
  // before were taken without the attitude, as a riding body's; a swept test would ask for it
  // from the step record, which then holds the body in another group: the composite's frame
  // serves): every such run goes on for 30 s more
  auto base = test::load_shipped("vega_ssms.json");
  auto sc = std::make_shared<Scenario>(*base);
  sc->sim.t_end_s = 2900.0;
  Simulation probe(sc);
  probe.run_to_end();
  std::vector<double> t_free;
  for (const SeparationResult& r : probe.data().separation_results) t_free.push_back(r.t_free_s);
  REQUIRE(t_free.size() >= 3);
  std::sort(t_free.begin(), t_free.end());
  int commanded = 0, swept = 0;
  for (size_t k = 0; k < 3; ++k)
    for (double dt : {0.002, 0.3}) {
      Simulation sim(sc);
      sim.advance_to(t_free[k] + dt);
      for (int b = 1; b < sim.body_count(); ++b) commanded += sim.command_separation(b) ? 1 : 0;
      const long long before = sim.clearance().swept_tests();
      CHECK_NOTHROW(sim.advance_to(t_free[k] + dt + 30.0));
      swept += static_cast<int>(sim.clearance().swept_tests() - before);
      CHECK(sim.time_s() == doctest::Approx(t_free[k] + dt + 30.0));
    }
  MESSAGE(commanded << " payloads commanded off, " << swept << " swept tests after");
  CHECK(commanded > 0);
}
