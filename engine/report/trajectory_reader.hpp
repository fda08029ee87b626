#pragma once
// trajectory.csv read back per body (the report's tracks, the CCSDS exports).

#include <string>
#include <vector>

#include "core/types.hpp"

namespace mast::report {

/// The samples of trajectory.csv: every body at every sample time (one time base).
struct Trajectory {
  /// Body names in the order of `pos` etc.
  std::vector<std::string> names;
  std::vector<double> t_s;
  /// [body][sample]: ECI position of the CoG (m), velocity (m/s), attitude body -> ECI.
  std::vector<std::vector<Vec3>> pos, vel;
  std::vector<std::vector<Quat>> quat;
  /// [sample]: the first body's (the upper stage's) body rate (deg/s) and AOCS torque (body
  /// axes, N m); empty when trajectory.csv has no such columns.
  std::vector<Vec3> stage_rate_dps, stage_torque_nm;
};

/// Reads trajectory.csv. With names given, every row's body must be one of them; with names
/// empty, the bodies are those of the first sample time, in their order. A repeated sample
/// time (the end coinciding with an output time) overwrites; a last sample missing some body
/// (a run that failed mid-sample) is dropped; a body missing at an earlier time, a time that
/// goes back or a bad number throws std::runtime_error naming the file and the line.
Trajectory read_trajectory(const std::string& path, const std::vector<std::string>& names);

}  // namespace mast::report
