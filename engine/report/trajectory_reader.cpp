#include "report/trajectory_reader.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "report/csv_reader.hpp"

namespace mast::report {

Trajectory read_trajectory(const std::string& p, const std::vector<std::string>& names) {
  CsvStream csv(p);
  const char* cols[] = {"t_s",
                        "body",
                        "pos_eci_x_m",
                        "pos_eci_y_m",
                        "pos_eci_z_m",
                        "vel_eci_x_mps",
                        "vel_eci_y_mps",
                        "vel_eci_z_mps",
                        "quat_body_to_eci_w",
                        "quat_body_to_eci_x",
                        "quat_body_to_eci_y",
                        "quat_body_to_eci_z"};
  int c[12];
  for (int i = 0; i < 12; ++i) {
    c[i] = csv.column(cols[i]);
    if (c[i] < 0) throw std::runtime_error(p + ": no column " + cols[i]);
  }
  // optional: the upper stage's rates and AOCS torque
  const char* extra[] = {"rate_body_x_dps",       "rate_body_y_dps",       "rate_body_z_dps",
                         "aocs_torque_body_x_nm", "aocs_torque_body_y_nm", "aocs_torque_body_z_nm"};
  int e[6];
  bool has_extra = true;
  for (int i = 0; i < 6; ++i) has_extra = (e[i] = csv.column(extra[i])) >= 0 && has_extra;

  Trajectory tr;
  tr.names = names;
  const bool discover = names.empty();
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < names.size(); ++i) index[names[i]] = static_cast<int>(i);
  std::vector<char> seen(names.size(), 0);
  auto add_body = [&](const std::string& name) {
    index[name] = static_cast<int>(tr.names.size());
    tr.names.push_back(name);
    tr.pos.emplace_back(1, Vec3::Zero());
    tr.vel.emplace_back(1, Vec3::Zero());
    tr.quat.emplace_back(1, Quat::Identity());
    seen.push_back(0);
  };
  tr.pos.resize(tr.names.size());
  tr.vel.resize(tr.names.size());
  tr.quat.resize(tr.names.size());
  auto close_sample = [&]() {
    for (std::size_t b = 0; b < tr.names.size(); ++b)
      if (!seen[b])
        throw std::runtime_error(p + ": body " + tr.names[b] +
                                 " has no row at t = " + std::to_string(tr.t_s.back()) + " s");
  };
  std::vector<std::string> row;
  while (csv.next(row)) {
    const std::size_t line = csv.line();
    auto f = [&](int col, const char* name) {
      return csv_number(row[static_cast<std::size_t>(col)], p, line, name);
    };
    const double t = f(c[0], cols[0]);
    const std::string& body = row[static_cast<std::size_t>(c[1])];
    if (tr.t_s.empty() || t != tr.t_s.back()) {
      if (!tr.t_s.empty()) {
        if (t < tr.t_s.back())
          throw std::runtime_error(p + ":" + std::to_string(line) + ": time goes back");
        close_sample();
      }
      tr.t_s.push_back(t);
      std::fill(seen.begin(), seen.end(), 0);
      for (std::size_t k = 0; k < tr.names.size(); ++k) {
        tr.pos[k].emplace_back(Vec3::Zero());
        tr.vel[k].emplace_back(Vec3::Zero());
        tr.quat[k].emplace_back(Quat::Identity());
      }
      if (has_extra) {
        tr.stage_rate_dps.emplace_back(Vec3::Zero());
        tr.stage_torque_nm.emplace_back(Vec3::Zero());
      }
    }
    auto it = index.find(body);
    if (it == index.end()) {
      if (!discover || tr.t_s.size() > 1)
        throw std::runtime_error(p + ":" + std::to_string(line) + ": body '" + body + "' is " +
                                 (discover ? "not in the first sample" : "not in geometry.json"));
      add_body(body);
      it = index.find(body);
    }
    const auto b = static_cast<std::size_t>(it->second);
    seen[b] = 1;
    tr.pos[b].back() = Vec3(f(c[2], cols[2]), f(c[3], cols[3]), f(c[4], cols[4]));
    tr.vel[b].back() = Vec3(f(c[5], cols[5]), f(c[6], cols[6]), f(c[7], cols[7]));
    tr.quat[b].back() =
        Quat(f(c[8], cols[8]), f(c[9], cols[9]), f(c[10], cols[10]), f(c[11], cols[11]))
            .normalized();
    if (has_extra && b == 0) {
      tr.stage_rate_dps.back() = Vec3(f(e[0], extra[0]), f(e[1], extra[1]), f(e[2], extra[2]));
      tr.stage_torque_nm.back() = Vec3(f(e[3], extra[3]), f(e[4], extra[4]), f(e[5], extra[5]));
    }
  }
  if (tr.t_s.empty()) throw std::runtime_error(p + ": no samples");
  // a run that failed may have stopped in the middle of a sample: drop that sample
  if (std::find(seen.begin(), seen.end(), 0) != seen.end() && tr.t_s.size() > 1) {
    tr.t_s.pop_back();
    for (std::size_t k = 0; k < tr.names.size(); ++k)
      tr.pos[k].pop_back(), tr.vel[k].pop_back(), tr.quat[k].pop_back();
    if (has_extra) tr.stage_rate_dps.pop_back(), tr.stage_torque_nm.pop_back();
    return tr;
  }
  close_sample();
  return tr;
}

}  // namespace mast::report
