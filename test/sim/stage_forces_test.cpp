// The forces stage (sim/stage_forces.cpp): the drag law against its formula, the density's
// sampling every kDensitySample_s with linear extrapolation between samples, and the host's
// loads onto their groups (force at the CoG, torque about it).

#include <doctest/doctest.h>

#include <cmath>

#include "environment/atmosphere.hpp"
#include "sim/stages.hpp"
#include "sim_fixture.hpp"
#include "test_support.hpp"

using namespace mast;

namespace {

std::shared_ptr<Scenario> drag_scenario(bool drag = true) {
  OrbitalElements el = test::table4_elements();
  el.semi_major_axis_m = EarthConstants{}.radius_m + 400e3;
  auto sc = test::single_body_scenario(el, GravityModel::kPointMass, 100.0);
  sc->sim.drag = drag;
  sc->upper_stage.drag = {2.2, 4.0};
  return sc;
}

struct Fixture : test::AssembledRun {
  explicit Fixture(bool drag = true) : AssembledRun(drag_scenario(drag)) {}
};

}  // namespace

TEST_CASE("drag: -1/2 rho cD S |v_rel| v_rel against the co-rotating atmosphere") {
  Fixture f;
  const SimModel m = f.model();
  const Vec3 r(6778137.0, 1000.0, -2000.0), v(10.0, 7500.0, 300.0);
  DensitySamples s;
  const Vec3 force = drag_force_eci_n(m, f.sc->upper_stage.drag, s, r, v, 5.0);
  // independently: v_rel = v - w x r, w = earth rate about z
  const Vec3 w_e(0, 0, f.sc->sim.gravity.earth.rotation_rate_radps);
  const Vec3 v_rel = v - w_e.cross(r);
  const double rho = density_kgpm3(f.sc->sim.atmosphere, r, 5.0);
  REQUIRE(rho > 0.0);
  const Vec3 expected = -0.5 * rho * 2.2 * 4.0 * v_rel.norm() * v_rel;
  CHECK((force - expected).norm() <= 1e-12 * expected.norm());
  // opposite to the relative velocity
  CHECK(force.normalized().dot(v_rel.normalized()) == doctest::Approx(-1.0));
  CHECK(s.n == 1);
}

TEST_CASE("drag: the density is sampled every 10 s and extrapolated linearly in between") {
  Fixture f;
  const SimModel m = f.model();
  const DragProperties dp{1.0, 2.0};
  const Vec3 v(0, 7600.0, 0);
  DensitySamples s;
  // along a descending path: r(t) = r0 - 10 m/s t, so the density rises
  auto r_at = [](double t) { return Vec3(6778137.0 - 10.0 * t, 0, 0); };
  auto rho_of = [&](const Vec3& force, const Vec3& r) {
    const Vec3 v_rel = v - Vec3(0, 0, f.sc->sim.gravity.earth.rotation_rate_radps).cross(r);
    return -force.dot(v_rel) / (0.5 * dp.cd * dp.area_m2 * v_rel.norm() * v_rel.squaredNorm());
  };
  const double rho0 = density_kgpm3(f.sc->sim.atmosphere, r_at(0.0), 0.0);
  const double rho10 = density_kgpm3(f.sc->sim.atmosphere, r_at(10.0), 10.0);
  REQUIRE(rho10 > rho0);
  drag_force_eci_n(m, dp, s, r_at(0.0), v, 0.0);
  // within the first 10 s: the first sample is held
  CHECK(rho_of(drag_force_eci_n(m, dp, s, r_at(4.0), v, 4.0), r_at(4.0)) ==
        doctest::Approx(rho0).epsilon(1e-12));
  CHECK(s.n == 1);
  // at 10 s: a new sample, the model's value there
  CHECK(rho_of(drag_force_eci_n(m, dp, s, r_at(10.0), v, 10.0), r_at(10.0)) ==
        doctest::Approx(rho10).epsilon(1e-12));
  CHECK(s.n == 2);
  // at 13 s: the line through the two samples, not the model's value
  const double expected = rho10 + (rho10 - rho0) / 10.0 * 3.0;
  const double got = rho_of(drag_force_eci_n(m, dp, s, r_at(13.0), v, 13.0), r_at(13.0));
  CHECK(got == doctest::Approx(expected).epsilon(1e-12));
  const double model13 = density_kgpm3(f.sc->sim.atmosphere, r_at(13.0), 13.0);
  CHECK(got != model13);
  // and close to it: the exponential atmosphere's curvature over 3 s of a 10 m/s descent
  CHECK(std::abs(got - model13) < 1e-5 * model13);
  CHECK(s.t1_s == 10.0);
}

TEST_CASE("host loads go to their group: force at its CoG, torque about it (ECI)") {
  Fixture f(false);
  const SimModel m = f.model();
  const Vec3 force(0, 0, 3.0), torque_body(0.5, 0, 0);
  f.d.host_loads[0] = {force, torque_body};
  record_step_start(m, f.d, f.w, 0.0);
  const Group& g = f.d.groups[0];
  CHECK((f.d.host_group_loads[0].force_eci_n - force).norm() < 1e-15);
  // the upper stage alone: its CoG is the group's, so the torque is the body torque in ECI
  const Vec3 tq_eci = g.state.quat_body_to_eci * torque_body;
  CHECK((f.d.host_group_loads[0].torque_body_nm - tq_eci).norm() < 1e-12);
  // the step record holds it in body axes, and the host's loads are consumed
  CHECK((f.d.step_record.loads[0].torque_body_nm - torque_body).norm() < 1e-12);
  CHECK(f.d.host_loads[0].force_eci_n.isZero(0.0));
  CHECK(f.d.step_record.t0_s == 0.0);
}
