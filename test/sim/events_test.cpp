// Events carry indices and numbers; their text is formatted when written (sim/events.cpp).

#include "sim/events.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "core/types.hpp"
#include "output/run_outputs.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

using namespace mast;

namespace {

Event make(EventKind kind, EventVariant variant, int body, int other, int index,
           std::initializer_list<double> values) {
  Event e;
  e.t_s = 1.5;
  e.kind = kind;
  e.variant = variant;
  e.body = body;
  e.other = other;
  e.index = index;
  int k = 0;
  for (double v : values) e.value[k++] = v;
  return e;
}

}  // namespace

TEST_CASE("events: the detail text is formatted from the event's numbers") {
  CHECK(event_detail(make(EventKind::kFreeFlight, EventVariant::kNone, 1, 0, -1,
                          {0.853125, 1.25})) ==
        "separation velocity 0.853125 m/s, tip-off 1.25 deg/s");
  // 6 significant digits unless the kind says otherwise
  CHECK(event_detail(make(EventKind::kJointDestroyed, EventVariant::kNone, 2, 0, -1,
                          {1.0 / 3.0})) == "attachment drift 0.333333 m");
  CHECK(event_detail(make(EventKind::kActuatorStart, EventVariant::kCosine, 1, 0, 2,
                          {450, 0.02})) == "actuator 2 (cosine) F_max 450 N for 0.02 s");
  CHECK(event_detail(make(EventKind::kActuatorStart, EventVariant::kStroke, 1, 0, 0,
                          {30, 0.04})) == "actuator 0 (stroke) F_k 30 N over 0.04 m");
  CHECK(event_detail(make(EventKind::kActuatorEnd, EventVariant::kStroke, 1, 0, 1,
                          {0.04, 1.0123456789012345})) ==
        "actuator 1 (stroke) end of stroke 0.04 m at t = 1.0123456789 s");
  CHECK(event_detail(make(EventKind::kActuatorEnd, EventVariant::kCosine, 1, 0, 3, {5.5})) ==
        "actuator 3 (cosine) impulse 5.5 N s");
  CHECK(event_detail(make(EventKind::kSeparationCommand, EventVariant::kTimeline, 1, 0, -1,
                          {0.25})) == "release after t_act = 0.25 s");
  CHECK(event_detail(make(EventKind::kSeparationCommand, EventVariant::kHost, 1, 0, -1, {})) ==
        "commanded by the host");
  CHECK(event_detail(make(EventKind::kAttitudeMode, EventVariant::kNone, 0, 0,
                          static_cast<int>(AttitudeMode::kDetumble), {})) ==
        std::string("attitude mode ") + attitude_mode_name(AttitudeMode::kDetumble));
  CHECK(event_detail(make(EventKind::kManoeuvreStart, EventVariant::kBoost, 0, 0, 0,
                          {400, 12})) == "boost 400 N for 12 s");
  CHECK(event_detail(make(EventKind::kManoeuvreStart, EventVariant::kDeltaV, 0, 0, 1,
                          {2.5, 60})) == "delta-v 2.5 m/s, burn 60 s");
  CHECK(event_detail(make(EventKind::kManoeuvreEnd, EventVariant::kNone, 0, 0, 1,
                          {0.999999999})) == "achieved delta-v 0.999999999 m/s");
  CHECK(event_detail(make(EventKind::kCollision, EventVariant::kNone, 2, 1, -1,
                          {1, -2, 3.5, 0.001, 0.25})) ==
        "contact at ECI [1, -2, 3.5] m, surface distance 0.001 m, relative velocity 0.25 m/s");
}

TEST_CASE("events: bodies are indices; names come from the scenario when written") {
  Scenario sc;
  sc.upper_stage.name = "stage";
  sc.payloads.resize(2);
  sc.payloads[0].name = "a";
  sc.payloads[1].name = "b, with a comma";
  CHECK(event_body_name(sc, 0) == "stage");
  CHECK(event_body_name(sc, 2) == "b, with a comma");
  CHECK(event_body_name(sc, -1).empty());
  CHECK(event_body_name(sc, 3).empty());
  const std::string csv =
      events_csv(sc, {make(EventKind::kCollision, EventVariant::kNone, 2, 1, -1, {0, 0, 0, 0, 1}),
                      make(EventKind::kSeparationCommand, EventVariant::kHost, 1, 0, -1, {})});
  CHECK(csv ==
        "t_s,event,body,other,detail\n"
        "1.5,collision,\"b, with a comma\",a,\"contact at ECI [0, 0, 0] m, surface distance 0 m, "
        "relative velocity 1 m/s\"\n"
        "1.5,separation_command,a,stage,commanded by the host\n");
}

TEST_CASE("events: a run's free-flight event carries its payload's index and separation") {
  const LoadResult r =
      load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/single_separation.json");
  REQUIRE(r.ok());
  Simulation sim(r.scenario);
  sim.run_to_end();
  REQUIRE(sim.separations().size() == 1);
  const auto& sep = sim.separations()[0];
  int free_flights = 0;
  for (const Event& e : sim.events()) {
    CHECK(e.body >= 0);
    CHECK(e.body < sim.body_count());
    if (e.kind != EventKind::kFreeFlight) continue;
    ++free_flights;
    CHECK(e.body == sep.body);
    CHECK(e.other == 0);
    CHECK(e.t_s == sep.t_free_s);
    // the numbers are the separation's, unrounded (the text rounds them)
    CHECK(e.value[0] == sep.rel_vel_eci_mps.norm());
    CHECK(e.value[1] == sep.rate_body_radps.norm() * kRadToDeg);
  }
  CHECK(free_flights == 1);
}
