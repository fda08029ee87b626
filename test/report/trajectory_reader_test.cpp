// trajectory.csv read back (engine/report/trajectory_reader.cpp): bodies discovered from the
// first sample or named, a repeated time overwriting, a last incomplete sample dropped, the
// upper stage's rates and torque, errors naming the line.

#include "report/trajectory_reader.hpp"

#include <doctest/doctest.h>

#include <fstream>

#include "test_support.hpp"

using namespace mast;

namespace {

const char* kHeader =
    "t_s,body,pos_eci_x_m,pos_eci_y_m,pos_eci_z_m,vel_eci_x_mps,vel_eci_y_mps,vel_eci_z_mps,"
    "quat_body_to_eci_w,quat_body_to_eci_x,quat_body_to_eci_y,quat_body_to_eci_z,"
    "rate_body_x_dps,rate_body_y_dps,rate_body_z_dps,aocs_torque_body_x_nm,"
    "aocs_torque_body_y_nm,aocs_torque_body_z_nm,thrust_eci_x_n,thrust_eci_y_n,thrust_eci_z_n\n";

std::string row(double t, const char* body, double x, double rate_x = 0.0, double tq_z = 0.0) {
  return std::to_string(t) + "," + body + "," + std::to_string(x) + ",0,0,1,2,3,1,0,0,0," +
         std::to_string(rate_x) + ",0,0,0,0," + std::to_string(tq_z) + ",0,0,0\n";
}

std::string write(const std::string& name, const std::string& text) {
  const auto d = test::fresh_dir("report/trajectory_reader/" + name);
  const std::string p = (d / "trajectory.csv").string();
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_CASE("bodies from the first sample; a repeated time overwrites; stage rate and torque") {
  const std::string p = write("discover", std::string(kHeader) + row(0, "us", 1.0, 0.5, 0.1) +
                                              row(0, "sat", 2.0) + row(10, "us", 3.0, 0.25, 0.2) +
                                              row(10, "sat", 4.0) + row(10, "us", 5.0, 0.125, 0.3) +
                                              row(10, "sat", 6.0) + row(20, "us", 7.0));
  const report::Trajectory tr = report::read_trajectory(p, {});
  REQUIRE(tr.names == std::vector<std::string>{"us", "sat"});
  REQUIRE(tr.t_s == std::vector<double>{0.0, 10.0});  // t = 20 lacks sat: dropped
  CHECK(tr.pos[0][1].x() == 5.0);
  CHECK(tr.pos[1][1].x() == 6.0);
  CHECK(tr.vel[1][0].z() == 3.0);
  REQUIRE(tr.stage_rate_dps.size() == 2);
  CHECK(tr.stage_rate_dps[1].x() == 0.125);
  CHECK(tr.stage_torque_nm[1].z() == doctest::Approx(0.3));
}

TEST_CASE("errors: a body not in the first sample, a missing body, time going back") {
  CHECK_THROWS_WITH(report::read_trajectory(write("late", std::string(kHeader) + row(0, "us", 1) +
                                                              row(10, "us", 1) + row(10, "x", 1)),
                                            {}),
                    doctest::Contains("body 'x' is not in the first sample"));
  CHECK_THROWS_WITH(
      report::read_trajectory(
          write("missing", std::string(kHeader) + row(0, "us", 1) + row(0, "sat", 1) +
                               row(10, "us", 1) + row(20, "us", 1) + row(20, "sat", 1)),
          {}),
      doctest::Contains("body sat has no row at t = 10"));
  CHECK_THROWS_WITH(
      report::read_trajectory(
          write("back", std::string(kHeader) + row(10, "us", 1) + row(0, "us", 1)), {"us"}),
      doctest::Contains(":3: time goes back"));
  CHECK_THROWS_WITH(
      report::read_trajectory(write("named", std::string(kHeader) + row(0, "zz", 1)), {"us"}),
      doctest::Contains("body 'zz' is not in geometry.json"));
}
