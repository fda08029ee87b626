// The hand-overs stage (sim/stage_handovers.cpp) over separation_demo's timeline: the due
// actions run in calendar order (window, command, release per payload), a CubeSat leaves its
// rail at the time interpolated within the step (its interface point then exactly the rail
// length along the rail), every payload becomes free once its actuators are done and its rail
// left, and the upper stage leaves ODE when nothing is jointed or released; a host's command
// voids the payload's scheduled actions.

#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

using namespace mast;

namespace {

std::shared_ptr<const Scenario> demo() {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/separation_demo.json");
  REQUIRE(r.ok());
  return r.scenario;
}

}  // namespace

TEST_CASE("the timeline: window, command, release, rail exit, free, the stage out of ODE") {
  auto sc = demo();
  Simulation sim(sc);
  sim.run_to_end();
  std::map<int, std::map<EventKind, double>> first;
  for (const Event& e : sim.events())
    if (!first[e.body].count(e.kind)) first[e.body][e.kind] = e.t_s;
  int attached = 0, on_rails = 0;
  for (size_t i = 0; i < sc->payloads.size(); ++i) {
    const PayloadSpec& p = sc->payloads[i];
    if (!p.attachment) continue;
    ++attached;
    const int b = static_cast<int>(i) + 1;
    CAPTURE(p.name);
    auto& ev = first[b];
    REQUIRE(ev.count(EventKind::kSeparationCommand));
    REQUIRE(ev.count(EventKind::kFreeFlight));
    CHECK(ev[EventKind::kSeparationCommand] == doctest::Approx(p.separation.t_sep_s));
    CHECK(ev[EventKind::kFreeFlight] > p.separation.t_sep_s + p.separation.t_act_s);
    CHECK(sim.payload_phase(b) == PayloadPhase::kFree);
    const SeparationResult* r = nullptr;
    for (const SeparationResult& s : sim.separations())
      if (s.body == b) r = &s;
    REQUIRE(r != nullptr);
    CHECK(r->t_release_s == doctest::Approx(p.separation.t_sep_s + p.separation.t_act_s));
    if (p.rail) {
      ++on_rails;
      REQUIRE(ev.count(EventKind::kRailExit));
      // within the step that crossed the rail's end, before it became free
      CHECK(r->t_rail_exit_s > r->t_release_s);
      CHECK(r->t_rail_exit_s <= r->t_free_s);
      CHECK(ev[EventKind::kRailExit] - r->t_rail_exit_s < 2.0 * sc->sim.step.separation_dt_s);
    } else {
      CHECK(r->t_rail_exit_s == 0.0);
    }
  }
  CHECK(attached == 4);
  CHECK(on_rails == 2);
  CHECK_FALSE(sim.body_in_ode(0));
}

TEST_CASE("a CubeSat's rail exit: the interface point is the rail length along the rail then") {
  auto sc = demo();
  Simulation sim(sc);
  const int b = sim.body_index("cubesat_1");
  REQUIRE(b > 0);
  const PayloadSpec& p = sc->payloads[static_cast<size_t>(b - 1)];
  REQUIRE(p.rail);
  // step until it leaves the rail; the travel before and after the exit step brackets L
  auto travel = [&] {
    const Vec3 axis = sim.body_state_eci(0).quat_body_to_eci * p.rail->axis_us;
    return (sim.body_point_eci(b, p.attachment->interface_payload_m) -
            sim.body_point_eci(0, p.attachment->point_us_m))
        .dot(axis);
  };
  sim.advance_to(p.separation.t_sep_s);
  double t_before = 0.0, x_before = 0.0;
  bool exited = false;
  for (int k = 0; k < 200000 && !exited; ++k) {
    t_before = sim.time_s();
    x_before = travel();
    sim.step();
    for (const Event& e : sim.events())
      exited = exited || (e.kind == EventKind::kRailExit && e.body == b);
  }
  REQUIRE(exited);
  const double x_after = travel(), t_after = sim.time_s();
  CHECK(x_before <= p.rail->length_m);
  CHECK(x_after > p.rail->length_m);
  // the interpolated exit time is where the straight line through the two crosses L
  double t_exit = 0.0;
  for (const Event& e : sim.events())
    if (e.kind == EventKind::kRailExit && e.body == b) t_exit = e.value[0];
  const double t_line = t_before + (p.rail->length_m - x_before) / (x_after - x_before) *
                                       (t_after - t_before);
  // (the engine divides by the speed at the step end, the line by the secant: ~a h^2 / (2 v))
  CHECK(std::abs(t_exit - t_line) < 1e-3 * (t_after - t_before));
  CHECK(t_exit > t_before);
  CHECK(t_exit <= t_after);
}

TEST_CASE("a host's separation command voids the payload's scheduled actions") {
  auto sc = demo();
  Simulation sim(sc);
  const int b = sim.body_index("micro_sat_1");
  sim.advance_to(100.0);
  REQUIRE(sim.payload_phase(b) == PayloadPhase::kComposite);
  CHECK(sim.command_separation(b));
  CHECK(sim.payload_phase(b) != PayloadPhase::kComposite);
  CHECK_FALSE(sim.command_separation(b));  // not attached any more
  sim.run_to_end();
  int commands = 0;
  for (const Event& e : sim.events())
    commands += e.kind == EventKind::kSeparationCommand && e.body == b;
  CHECK(commands == 1);  // the scheduled one at 3500 s never ran
  CHECK(sim.payload_phase(b) == PayloadPhase::kFree);
}
