// Tests of read_orbit (scenarios/SCHEMA.md, the upper stage's `initial`): elements and Cartesian
// states arrive as the ECI state they describe (checked with the two-body invariants, not with
// the code under test), and every ill-posed orbit is reported with its path and rule.

#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "scenario/load_scenario.hpp"
#include "scenario/loader_checks.hpp"

namespace {

using nlohmann::json;

const char* const kBase = R"({
  "schema_version": 1,
  "name": "orbit_base",
  "simulation": { "t_end_s": 10 },
  "upper_stage": {
    "mass_kg": 1000,
    "moi_kgm2": [1000, 1100, 900],
    "initial": { "orbit": { "altitude_m": 700000, "inclination_deg": 98 } }
  }
})";

json base() { return json::parse(kBase); }
json& orbit(json& j) { return j["upper_stage"]["initial"]["orbit"]; }
const std::string kOrbit = "/upper_stage/initial/orbit";
constexpr double kMu = 3.986004418e14;
constexpr double kRe = 6378137.0;

}  // namespace

TEST_CASE("read_orbit: elements give the ECI state they describe") {
  // circular: |r| = a, |v| = sqrt(mu / a), r . v = 0, h_z / |h| = cos i; RAAN 0 and
  // argument of latitude 0: the stage sits on the +x axis (the ascending node)
  const mast::Scenario c = mast::test::load_ok(base, [](json&) {});
  const Eigen::Vector3d r = c.upper_stage.initial_eci.pos_m, v = c.upper_stage.initial_eci.vel_mps;
  const double a = kRe + 700000.0;
  CHECK(r.norm() == doctest::Approx(a).epsilon(1e-13));
  CHECK(v.norm() == doctest::Approx(std::sqrt(kMu / a)).epsilon(1e-13));
  CHECK(std::abs(r.dot(v)) < 1e-6 * r.norm() * v.norm());
  const Eigen::Vector3d h = r.cross(v);
  CHECK(h.z() / h.norm() == doctest::Approx(std::cos(98.0 * M_PI / 180.0)).epsilon(1e-12));
  CHECK(r.x() == doctest::Approx(a).epsilon(1e-13));

  // elliptic, at perigee (true anomaly 0): |r| = a (1 - e), |v| from vis-viva
  const mast::Scenario e = mast::test::load_ok(base, [](json& j) {
    orbit(j) = {{"semi_major_axis_m", 8000000}, {"eccentricity", 0.1}, {"inclination_deg", 30},
                {"raan_deg", 40},                {"arg_perigee_deg", 50}};
  });
  const Eigen::Vector3d re = e.upper_stage.initial_eci.pos_m, ve = e.upper_stage.initial_eci.vel_mps;
  CHECK(re.norm() == doctest::Approx(8.0e6 * 0.9).epsilon(1e-12));
  CHECK(ve.norm() == doctest::Approx(std::sqrt(kMu * (2.0 / (8.0e6 * 0.9) - 1.0 / 8.0e6))).epsilon(1e-12));
  CHECK(std::abs(re.dot(ve)) < 1e-6 * re.norm() * ve.norm());  // perigee: no radial velocity
  // the node line at RAAN 40 deg: h x z points along it
  const Eigen::Vector3d node = Eigen::Vector3d::UnitZ().cross(re.cross(ve)).normalized();
  CHECK(std::atan2(node.y(), node.x()) * 180.0 / M_PI == doctest::Approx(40.0).epsilon(1e-10));

  // argument of latitude stands in for the true anomaly on a circular orbit: 90 deg past the
  // ascending node at RAAN 0 and inclination 90 is over the pole
  const mast::Scenario p = mast::test::load_ok(base, [](json& j) {
    orbit(j) = {{"altitude_m", 500000}, {"inclination_deg", 90}, {"arg_latitude_deg", 90}};
  });
  const Eigen::Vector3d rp = p.upper_stage.initial_eci.pos_m;
  CHECK(rp.z() == doctest::Approx(kRe + 500000.0).epsilon(1e-12));
}

TEST_CASE("read_orbit: a Cartesian state is taken as written") {
  const mast::Scenario s = mast::test::load_ok(base, [](json& j) {
    j["upper_stage"]["initial"] = {
        {"state_eci", {{"pos_m", {7000000, 1000, -2000}}, {"vel_mps", {10, 7500, 300}}}}};
  });
  CHECK(s.upper_stage.initial_eci.pos_m == Eigen::Vector3d(7000000, 1000, -2000));
  CHECK(s.upper_stage.initial_eci.vel_mps == Eigen::Vector3d(10, 7500, 300));
}

TEST_CASE("read_orbit: ill-posed orbits are reported with their path and rule") {
  const std::string init = "/upper_stage/initial";
  mast::test::run_loader_cases(
      base,
      {
          {"both altitude and semi-major axis",
           [](json& j) { orbit(j)["semi_major_axis_m"] = 7000000; }, kOrbit,
           "give exactly one of altitude_m and semi_major_axis_m"},
          {"neither", [](json& j) { orbit(j).erase("altitude_m"); }, kOrbit,
           "give exactly one of altitude_m and semi_major_axis_m"},
          {"hyperbolic eccentricity", [](json& j) { orbit(j)["eccentricity"] = 1.0; },
           kOrbit + "/eccentricity", "must be in [0, 1) (got 1)"},
          {"inclination beyond 180", [](json& j) { orbit(j)["inclination_deg"] = 200; },
           kOrbit + "/inclination_deg", "must be in [0, 180] (got 200)"},
          {"no inclination", [](json& j) { orbit(j).erase("inclination_deg"); },
           kOrbit + "/inclination_deg", "required"},
          {"true anomaly and argument of latitude",
           [](json& j) {
             orbit(j)["true_anomaly_deg"] = 10;
             orbit(j)["arg_latitude_deg"] = 10;
           },
           kOrbit, "give at most one of true_anomaly_deg and arg_latitude_deg"},
          {"perigee inside the Earth",
           [](json& j) {
             orbit(j) = {{"semi_major_axis_m", 7000000}, {"eccentricity", 0.2},
                         {"inclination_deg", 10}};
           },
           kOrbit, "perigee is below the Earth's surface"},
          {"altitude deeper than the Earth's radius",
           [](json& j) { orbit(j)["altitude_m"] = -7000000; }, kOrbit + "/altitude_m",
           "must be > -6378137 m, the Earth's radius (got -7000000)"},
          {"unknown element", [](json& j) { orbit(j)["mean_anomaly_deg"] = 3; },
           kOrbit + "/mean_anomaly_deg", "unknown key"},
          {"orbit and state_eci",
           [](json& j) {
             j["upper_stage"]["initial"]["state_eci"] = {{"pos_m", {7e6, 0, 0}},
                                                         {"vel_mps", {0, 7500, 0}}};
           },
           init, "give either orbit or state_eci, not both"},
          {"no initial orbit", [](json& j) { j["upper_stage"]["initial"] = json::object(); },
           init, "needs an initial orbit: orbit (elements) or state_eci"},
          {"state inside the Earth",
           [](json& j) {
             j["upper_stage"]["initial"] = {
                 {"state_eci", {{"pos_m", {6000000, 0, 0}}, {"vel_mps", {0, 7500, 0}}}}};
           },
           init + "/state_eci/pos_m", "is inside the Earth"},
          {"state on an escape orbit",
           [](json& j) {
             j["upper_stage"]["initial"] = {
                 {"state_eci", {{"pos_m", {7000000, 0, 0}}, {"vel_mps", {0, 12000, 0}}}}};
           },
           init + "/state_eci", "must be an elliptic orbit"},
          {"state grazing the Earth",
           [](json& j) {
             j["upper_stage"]["initial"] = {
                 {"state_eci", {{"pos_m", {7000000, 0, 0}}, {"vel_mps", {0, 6000, 0}}}}};
           },
           init + "/state_eci", "perigee is below the Earth's surface"},
      });
}
