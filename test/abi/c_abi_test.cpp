// The C ABI against the engine it wraps: the same scenario run through mast.h and through
// mast::Simulation gives the same states, events, separations, pairs and joint loads, bit for
// bit; host loads in the engine.

#include <doctest/doctest.h>

#include <cstring>
#include <string>

#include "../../bindings_c/include/mast/mast.h"
#include "scenario/load_scenario.hpp"
#include "sim/simulation.hpp"

namespace {

mast_sim* create_c(const std::string& path) {
  char err[2048] = {0};
  mast_sim* sim = nullptr;
  const mast_status st = mast_create_from_file(path.c_str(), &sim, err, sizeof err);
  INFO(err);
  REQUIRE(st == MAST_OK);
  REQUIRE(sim != nullptr);
  return sim;
}

void check_same_state(const mast::Simulation& ref, const mast_sim* sim) {
  int32_t n = 0;
  REQUIRE(mast_body_count(sim, &n) == MAST_OK);
  REQUIRE(n == ref.body_count());
  double t = 0.0;
  REQUIRE(mast_time(sim, &t) == MAST_OK);
  CHECK(t == ref.time_s());
  for (int i = 0; i < n; ++i) {
    struct mast_body_state s{};
    REQUIRE(mast_body_state(sim, i, &s) == MAST_OK);
    const mast::BodyStateEci e = ref.body_state_eci(i);
    for (int k = 0; k < 3; ++k) {
      CHECK(s.pos_eci_m[k] == e.pos_eci_m[k]);
      CHECK(s.vel_eci_mps[k] == e.vel_eci_mps[k]);
      CHECK(s.rate_body_radps[k] == e.rate_body_radps[k]);
    }
    CHECK(s.quat_body_to_eci_wxyz[0] == e.quat_body_to_eci.w());
    CHECK(s.quat_body_to_eci_wxyz[1] == e.quat_body_to_eci.x());
    CHECK(s.quat_body_to_eci_wxyz[2] == e.quat_body_to_eci.y());
    CHECK(s.quat_body_to_eci_wxyz[3] == e.quat_body_to_eci.z());
  }
}

void check_same_records(const mast::Simulation& ref, const mast_sim* sim) {
  int32_t n = 0;
  REQUIRE(mast_event_count(sim, &n) == MAST_OK);
  REQUIRE(static_cast<size_t>(n) == ref.events().size());
  for (int k = 0; k < n; ++k) {
    struct mast_event ev{};
    REQUIRE(mast_event(sim, k, &ev) == MAST_OK);
    const mast::Event& e = ref.events()[k];
    CHECK(ev.t_s == e.t_s);
    CHECK(std::string(ev.kind_name) == mast::event_kind_name(e.kind));
    CHECK(ev.kind == static_cast<int32_t>(e.kind));
    CHECK(ev.body == e.body);
    CHECK(ev.other == e.other);
    CHECK(std::string(ev.detail) == mast::event_detail(e));
  }
  REQUIRE(mast_separation_count(sim, &n) == MAST_OK);
  REQUIRE(static_cast<size_t>(n) == ref.separations().size());
  for (int k = 0; k < n; ++k) {
    struct mast_separation s{};
    REQUIRE(mast_separation(sim, k, &s) == MAST_OK);
    const mast::SeparationResult& r = ref.separations()[k];
    CHECK(s.body == r.body);
    CHECK(s.t_free_s == r.t_free_s);
    for (int i = 0; i < 3; ++i) {
      CHECK(s.rel_vel_eci_mps[i] == r.rel_vel_eci_mps[i]);
      CHECK(s.rate_body_radps[i] == r.rate_body_radps[i]);
    }
  }
  REQUIRE(mast_pair_count(sim, &n) == MAST_OK);
  REQUIRE(static_cast<size_t>(n) == ref.clearance().pairs().size());
  for (int k = 0; k < n; ++k) {
    struct mast_pair p{};
    REQUIRE(mast_pair(sim, k, &p) == MAST_OK);
    const mast::PairState& r = ref.clearance().pairs()[k];
    CHECK(p.body_a == r.a);
    CHECK(p.body_b == r.b);
    CHECK(p.flags == r.flags);
    CHECK(p.min_surface_m == r.min_surface_m);
    CHECK(p.cog_distance_m == r.cog_distance_m);
  }
  REQUIRE(mast_joint_load_count(sim, &n) == MAST_OK);
  REQUIRE(static_cast<size_t>(n) == ref.joint_loads().size());
  if (n > 0) {
    struct mast_joint_load j{};
    REQUIRE(mast_joint_load(sim, n - 1, &j) == MAST_OK);
    CHECK(j.t_s == ref.joint_loads().back().t_s);
    CHECK(j.force_body_n[2] == ref.joint_loads().back().force_body_n.z());
  }
}

}  // namespace

TEST_CASE("the C ABI's event kinds, flags and version are the engine's") {
  CHECK(MAST_EVENT_SEPARATION_COMMAND == static_cast<int>(mast::EventKind::kSeparationCommand));
  CHECK(MAST_EVENT_COLLISION == static_cast<int>(mast::EventKind::kCollision));
  CHECK(MAST_FLAG_GEOMETRY == mast::kFlagGeometry);
  CHECK(MAST_FLAG_CONSTANT_SPHERES == mast::kFlagConstantSpheres);
  CHECK(MAST_FLAG_GROWING_SPHERES == mast::kFlagGrowingSpheres);
  CHECK(MAST_FLAG_FLYBY == mast::kFlagFlyby);
  CHECK(mast_version_number() == MAST_VERSION_NUMBER);
}

TEST_CASE("a run through the C ABI is the engine's run, bit for bit") {
  for (const char* name : {"separation_demo.json", "collision_case.json", "vega_ssms.json"}) {
    const std::string scenario_name = name;
    CAPTURE(scenario_name);
    const std::string path = std::string(MAST_SOURCE_DIR) + "/scenarios/" + name;
    const mast::LoadResult r = mast::load_scenario_file(path);
    REQUIRE(r.ok());
    mast::Simulation ref(r.scenario);
    mast_sim* sim = create_c(path);
    check_same_state(ref, sim);
    // single steps for a while, then to the end
    for (int i = 0; i < 200; ++i) {
      ref.step();
      REQUIRE(mast_step(sim, 1) == MAST_OK);
    }
    check_same_state(ref, sim);
    ref.run_to_end();
    REQUIRE(mast_advance_to(sim, ref.scenario().sim.t_end_s) == MAST_OK);
    check_same_state(ref, sim);
    check_same_records(ref, sim);
    int32_t finished = 0, stopped = 0;
    REQUIRE(mast_finished(sim, &finished) == MAST_OK);
    REQUIRE(mast_stopped_by_collision(sim, &stopped) == MAST_OK);
    CHECK(finished == 1);
    CHECK(stopped == (ref.stopped_by_collision() ? 1 : 0));
    mast_destroy(sim);
  }
}

TEST_CASE("a host-commanded separation through the C ABI is the engine's") {
  const std::string path = std::string(MAST_SOURCE_DIR) + "/scenarios/separation_demo.json";
  const mast::LoadResult r = mast::load_scenario_file(path);
  REQUIRE(r.ok());
  mast::Simulation ref(r.scenario);
  mast_sim* sim = create_c(path);
  const int micro = ref.body_index("micro_sat_1");
  REQUIRE(micro > 0);
  ref.advance_to(200.0);
  REQUIRE(mast_advance_to(sim, 200.0) == MAST_OK);
  REQUIRE(ref.command_separation(micro));
  REQUIRE(mast_separate_now(sim, micro) == MAST_OK);
  ref.advance_to(260.0);
  REQUIRE(mast_advance_to(sim, 260.0) == MAST_OK);
  check_same_state(ref, sim);
  check_same_records(ref, sim);
  mast_destroy(sim);
}

TEST_CASE("host loads: on a free body dv = F dt / m, on an attached payload the composite moves") {
  const std::string path = std::string(MAST_SOURCE_DIR) + "/scenarios/separation_demo.json";
  const mast::LoadResult r = mast::load_scenario_file(path);
  REQUIRE(r.ok());
  mast::Simulation a(r.scenario), b(r.scenario);
  a.advance_to(20.0);
  b.advance_to(20.0);
  const int ff = a.body_index("free_flier_along_track");
  const double m = a.body_mass(ff).mass_kg;
  const mast::Vec3 f(0.0, 3.0, -4.0);
  a.add_host_load(ff, f, mast::Vec3::Zero());
  a.step();
  b.step();
  const double dt = a.time_s() - 20.0;
  const mast::Vec3 dv = a.body_state_eci(ff).vel_eci_mps - b.body_state_eci(ff).vel_eci_mps;
  CHECK((dv - f * (dt / m)).norm() < 1e-5);
  // the upper stage did not feel it
  CHECK(a.body_state_eci(0).vel_eci_mps == b.body_state_eci(0).vel_eci_mps);

  // an attached payload (the mini-satellite before 1300 s): the whole composite takes it, and a
  // torque about the payload's own axes spins the composite
  const int mini = a.body_index("mini_sat");
  REQUIRE(a.body_attached(mini));
  const double t0 = a.time_s();
  const mast::Vec3 w0 = a.body_state_eci(0).rate_body_radps;
  mast::Vec3 v0 = mast::Vec3::Zero();
  {
    mast::Vec3 pa = mast::Vec3::Zero(), pb = mast::Vec3::Zero();
    for (int i = 0; i < a.body_count(); ++i) {
      if (i != 0 && !a.body_attached(i)) continue;
      pa += a.body_mass(i).mass_kg * a.body_state_eci(i).vel_eci_mps;
      pb += b.body_mass(i).mass_kg * b.body_state_eci(i).vel_eci_mps;
    }
    double m_composite = 0.0;
    for (int i = 0; i < a.body_count(); ++i)
      if (i == 0 || a.body_attached(i)) m_composite += a.body_mass(i).mass_kg;
    v0 = (pa - pb) / m_composite;
  }
  a.add_host_load(mini, mast::Vec3(100.0, 0.0, 0.0), mast::Vec3(0.0, 0.0, 50.0));
  a.step();
  b.step();
  const double h = a.time_s() - t0;
  // the composite's CoG velocity (mass-weighted over the upper stage and what is attached):
  // the torque spins the composite, so a single body's CoG also moves by w x r
  auto composite_velocity = [](const mast::Simulation& s, double& mass) {
    mast::Vec3 p = mast::Vec3::Zero();
    mass = 0.0;
    for (int i = 0; i < s.body_count(); ++i) {
      if (i != 0 && !s.body_attached(i)) continue;
      p += s.body_mass(i).mass_kg * s.body_state_eci(i).vel_eci_mps;
      mass += s.body_mass(i).mass_kg;
    }
    return mast::Vec3(p / mass);
  };
  double m_comp = 0.0;
  const mast::Vec3 d1 = composite_velocity(a, m_comp) - composite_velocity(b, m_comp);
  CHECK((d1 - v0).x() == doctest::Approx(100.0 * h / m_comp).epsilon(1e-6));
  CHECK((a.body_state_eci(0).rate_body_radps - w0).norm() > 1e-6);
  // the load is gone after one step: the same step in both changes the difference no more
  a.step();
  b.step();
  const mast::Vec3 d2 = composite_velocity(a, m_comp) - composite_velocity(b, m_comp);
  CHECK((d2 - d1).norm() < 1e-5);
}
