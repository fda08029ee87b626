// Nothing non-finite or absurd enters ODE (engine/sim/ode_step_guard.cpp and
// OdeWorld::step_input_fault): the check names the body and the quantity and leaves the world
// untouched, so it can still be stepped and destroyed (a NaN inside dWorldStep used to abort
// the process).

#include <doctest/doctest.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "core/errors.hpp"
#include "dynamics/ode_world.hpp"
#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "sim/ode_step_guard.hpp"
#include "sim/simulation.hpp"

namespace {

std::string caught(const std::function<void()>& f) {
  try {
    f();
  } catch (const mast::NumericalFailure& e) {
    return e.body() + ": " + e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("ode_step_guard: a non-finite or absurd input is refused before ODE sees it") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::string name = "probe";
  // a fresh world with one 10 kg body for each case (ODE clears loads only by a step)
  struct Probe {
    std::unique_ptr<mast::OdeWorld> world = std::make_unique<mast::OdeWorld>();
    mast::OdeBody b = mast::kNoOde;
  };
  auto probe = [] {
    Probe p;
    mast::InertialParams ip;
    ip.mass_kg = 10.0;
    p.b = p.world->add_body(mast::RigidState{}, ip);
    return p;
  };
  auto check = [&](const Probe& p, double t0, double dt) {
    return caught([&] { mast::check_ode_step_inputs(*p.world, {{p.b, &name}}, t0, dt); });
  };

  Probe p = probe();
  CHECK(check(p, 5.0, 1e-3).empty());
  p.world->add_force(p.b, mast::Vec3(nan, 0, 0));
  CHECK(check(p, 5.0, 1e-3) ==
        "probe: force nan N of probe cannot enter ODE at t = 5 s, before the ODE step (nothing "
        "entered ODE)");
  p = probe();
  p.world->add_torque(p.b, mast::Vec3(0, 1e300, 0));
  CHECK_MESSAGE(check(p, 5.0, 1e-3).find("probe: torque 1e+300 N m of probe cannot enter ODE") == 0,
                check(p, 5.0, 1e-3));
  // just above the bound of 1e20 N is refused, just below is accepted
  p = probe();
  p.world->add_force(p.b, mast::Vec3(0, 0, 1.01e20));
  CHECK(check(p, 5.0, 1e-3).find("probe: force 1.01e+20 N of probe") == 0);
  p = probe();
  p.world->add_force(p.b, mast::Vec3(0, 0, 0.99e20));
  CHECK(check(p, 5.0, 1e-3).empty());
  p = probe();
  p.world->set_velocity(p.b, mast::Vec3(0, inf, 0), mast::Vec3::Zero());
  CHECK(check(p, 5.0, 1e-3).find("probe: non-finite velocity of probe") == 0);
  p.world->set_velocity(p.b, mast::Vec3::Zero(), mast::Vec3(nan, 0, 0));
  CHECK(check(p, 5.0, 1e-3).find("probe: non-finite body rate of probe") == 0);
  p.world->set_velocity(p.b, mast::Vec3::Zero(), mast::Vec3::Zero());
  // a step shorter than ODE can take (--t-end 1e-200 used to reach dWorldStep), or not finite
  CHECK(check(p, 0.0, 1e-200).find("probe: an ODE step of 1e-200 s, shorter than 1e-100 s") == 0);
  CHECK(!check(p, 0.0, nan).empty());
  CHECK(check(p, 0.0, 1e-100).empty());
  CHECK(check(p, 0.0, 1e-15).empty());
  // a mass ODE cannot step, named among others
  mast::InertialParams heavy;
  heavy.mass_kg = 1e13;
  const mast::OdeBody h = p.world->add_body(mast::RigidState{}, heavy);
  const std::string hname = "heavy";
  CHECK(caught([&] {
          mast::check_ode_step_inputs(*p.world, {{p.b, &name}, {h, &hname}}, 1.0, 1e-3);
        }).find("heavy: mass 1e+13 kg of heavy cannot enter ODE") == 0);
  p.world->remove_body(h);
  // the world is intact: it steps, and a force of 1e3 N for 1 ms gives 0.1 m/s to 10 kg
  CHECK(check(p, 5.0, 1e-3).empty());
  p.world->add_force(p.b, mast::Vec3(1e3, 0, 0));
  p.world->step(1e-3, 1e-3);
  CHECK(p.world->read_body(p.b).vel_mps.x() == doctest::Approx(0.1).epsilon(1e-12));
}

TEST_CASE("ode_step_guard: a NaN load on a body in ODE stops the run with its name, not SIGABRT") {
  // sat_a joins the upper composite's ODE body 0.2 s before its separation at 10 s (a window on
  // ODE's fixed joint)
  const mast::LoadResult r = mast::load_scenario_text(mast::test::small_campaign_scenario_json(""));
  REQUIRE(r.ok());
  mast::SimulationOptions o;
  o.ode_windows = true;
  mast::Simulation sim(r.scenario, o);
  sim.advance_to(9.9);
  sim.add_host_load(0, mast::Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0),
                    mast::Vec3::Zero());
  const std::string what = caught([&] { sim.run_to_end(); });
  CHECK_MESSAGE(what.find("upper_stage: force nan N of upper_stage cannot enter ODE at t = 9.9 s") == 0,
                what);
}
