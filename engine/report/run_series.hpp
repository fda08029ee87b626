#pragma once
// Time series of a run page besides the poses and the pairs (docs/report.md): the upper
// stage's rates and AOCS torque, the joint loads of each payload. Each is decimated for the
// page: a dropped sample is within a tolerance of the linear interpolation of its neighbours.

#include <string>
#include <vector>

#include "report/trajectory_reader.hpp"

namespace mast::report {

/// "stage":{"t":[..],"rate_dps":[x,y,z,..],"torque_nm":[x,y,z,..]} (null when trajectory.csv
/// has no rate columns); the samples at must_keep_t_s (events) and their neighbours are kept;
/// tolerance 0.002 deg/s and 0.5 % of the largest torque component.
std::string stage_series_json(const Trajectory& tr, const std::vector<double>& must_keep_t_s);

/// "joint_loads":[{"payload":NAME,"t":[..],"force_n":[x,y,z,..],"torque_nm":[x,y,z,..]},..]
/// from a run's joint_loads.csv (payload body axes; torque about the interface point), an
/// empty array when the file is missing; tolerance 1 % of the payload's largest component.
std::string joint_loads_json(const std::string& path);

/// "actuator_forces":[{"payload":NAME,"actuators":[{"index":K,"t":[..],"force_n":[..],
/// "impulse_ns":I},..],"peak_n":F,"peak_t_s":T,"peak_actuator":K},..] from a run's
/// actuator_forces.csv (each actuator's force on the payload along its push direction, N;
/// I the impulse it delivered, N s), an empty array when the file is missing; each series within
/// 0.5 % of the payload's peak force, the peak kept.
std::string actuator_forces_json(const std::string& path);

}  // namespace mast::report
