#include "report/run_series.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "report/csv_reader.hpp"
#include "report/decimate.hpp"
#include "report/page_numbers.hpp"

namespace mast::report {

namespace {

// samples of two 3-vector channels kept within tol_a (channel a) and tol_b (channel b)
std::vector<std::size_t> decimate_two(const std::vector<double>& t, const std::vector<Vec3>& a,
                                      const std::vector<Vec3>& b, double tol_a, double tol_b,
                                      const std::vector<std::size_t>& keep) {
  return decimate_indices(t.size(), keep, [&](std::size_t i, std::size_t k, std::size_t j) {
    const double u = t[j] > t[i] ? (t[k] - t[i]) / (t[j] - t[i]) : 0.0;
    const Vec3 ea = a[i] + u * (a[j] - a[i]) - a[k], eb = b[i] + u * (b[j] - b[i]) - b[k];
    return std::max(ea.cwiseAbs().maxCoeff() / tol_a, eb.cwiseAbs().maxCoeff() / tol_b);
  });
}

double largest(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& x : v) m = std::max(m, x.cwiseAbs().maxCoeff());
  return m;
}

void put_vectors(std::string& s, const char* name, const std::vector<std::size_t>& kept,
                 const std::vector<Vec3>& v, int decimals) {
  s += '"';
  s += name;
  s += "\":[";
  for (std::size_t n = 0; n < kept.size(); ++n)
    for (int i = 0; i < 3; ++i) {
      if (n || i) s += ',';
      put_fixed(s, v[kept[n]][i], decimals);
    }
  s += ']';
}

}  // namespace

std::string stage_series_json(const Trajectory& tr, const std::vector<double>& must_keep_t_s) {
  if (tr.stage_rate_dps.size() != tr.t_s.size() || tr.t_s.empty()) return "\"stage\":null";
  std::vector<std::size_t> keep;
  for (double t : must_keep_t_s) add_samples_around(tr.t_s, t, 1, keep);
  const double tq = std::max(1e-9, 0.005 * largest(tr.stage_torque_nm));
  const auto kept = decimate_two(tr.t_s, tr.stage_rate_dps, tr.stage_torque_nm, 0.002, tq, keep);
  std::string s = "\"stage\":{";
  put_channel(
      s, "t", kept, [&](std::size_t k) { return tr.t_s[k]; }, -1);
  s += ',';
  put_vectors(s, "rate_dps", kept, tr.stage_rate_dps, 5);
  s += ',';
  put_vectors(s, "torque_nm", kept, tr.stage_torque_nm, 4);
  return s + "}";
}

std::string joint_loads_json(const std::string& path) {
  if (!std::filesystem::exists(path)) return "\"joint_loads\":[]";
  const CsvTable csv = read_csv(path);
  const char* cols[] = {"t_s",
                        "payload",
                        "force_body_x_n",
                        "force_body_y_n",
                        "force_body_z_n",
                        "torque_interface_x_nm",
                        "torque_interface_y_nm",
                        "torque_interface_z_nm"};
  int c[8];
  for (int i = 0; i < 8; ++i)
    if ((c[i] = csv.column(cols[i])) < 0) throw std::runtime_error(path + ": no column " + cols[i]);
  struct Series {
    std::vector<double> t;
    std::vector<Vec3> f, tq;
  };
  std::vector<std::string> order;
  std::map<std::string, Series> by_payload;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& row = csv.rows[r];
    auto f = [&](int k) {
      return csv_number(row[static_cast<std::size_t>(c[k])], path, r + 2, cols[k]);
    };
    const std::string& name = row[static_cast<std::size_t>(c[1])];
    if (!by_payload.count(name)) order.push_back(name);
    Series& s = by_payload[name];
    s.t.push_back(f(0));
    s.f.emplace_back(f(2), f(3), f(4));
    s.tq.emplace_back(f(5), f(6), f(7));
  }
  std::string out = "\"joint_loads\":[";
  for (std::size_t n = 0; n < order.size(); ++n) {
    const Series& s = by_payload[order[n]];
    const auto kept = decimate_two(s.t, s.f, s.tq, std::max(1e-9, 0.01 * largest(s.f)),
                                   std::max(1e-9, 0.01 * largest(s.tq)), {});
    if (n) out += ',';
    out += "{\"payload\":" + nlohmann::json(order[n]).dump() + ',';
    put_channel(
        out, "t", kept, [&](std::size_t k) { return s.t[k]; }, -1);
    out += ',';
    put_vectors(out, "force_n", kept, s.f, 3);
    out += ',';
    put_vectors(out, "torque_nm", kept, s.tq, 3);
    out += '}';
  }
  return out + "]";
}

std::string actuator_forces_json(const std::string& path) {
  if (!std::filesystem::exists(path)) return "\"actuator_forces\":[]";
  const CsvTable csv = read_csv(path);
  const char* cols[] = {"t_s", "payload", "actuator", "force_n", "impulse_ns"};
  int c[5];
  for (int i = 0; i < 5; ++i)
    if ((c[i] = csv.column(cols[i])) < 0) throw std::runtime_error(path + ": no column " + cols[i]);
  struct Series {
    std::vector<double> t, f;
    double impulse = 0.0;
  };
  std::vector<std::string> order;
  std::map<std::string, std::map<int, Series>> by_payload;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& row = csv.rows[r];
    auto f = [&](int k) {
      return csv_number(row[static_cast<std::size_t>(c[k])], path, r + 2, cols[k]);
    };
    const std::string& name = row[static_cast<std::size_t>(c[1])];
    if (!by_payload.count(name)) order.push_back(name);
    Series& s = by_payload[name][static_cast<int>(f(2))];
    s.t.push_back(f(0));
    s.f.push_back(f(3));
    s.impulse = f(4);
  }
  std::string out = "\"actuator_forces\":[";
  for (std::size_t n = 0; n < order.size(); ++n) {
    const auto& acts = by_payload[order[n]];
    double peak = 0.0, peak_t = 0.0;
    int peak_k = 0;
    for (const auto& [k, s] : acts)
      for (std::size_t i = 0; i < s.t.size(); ++i)
        if (std::abs(s.f[i]) > std::abs(peak)) peak = s.f[i], peak_t = s.t[i], peak_k = k;
    if (n) out += ',';
    out += "{\"payload\":" + nlohmann::json(order[n]).dump() + ",\"actuators\":[";
    bool first = true;
    for (const auto& [k, s] : acts) {
      std::vector<std::size_t> keep;
      const auto top = std::max_element(
          s.f.begin(), s.f.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
      keep.push_back(static_cast<std::size_t>(top - s.f.begin()));
      const double tol = std::max(1e-9, 0.005 * std::abs(peak));
      const auto kept =
          decimate_indices(s.t.size(), keep, [&](std::size_t i, std::size_t m, std::size_t j) {
            const double u = s.t[j] > s.t[i] ? (s.t[m] - s.t[i]) / (s.t[j] - s.t[i]) : 0.0;
            return std::abs(s.f[i] + u * (s.f[j] - s.f[i]) - s.f[m]) / tol;
          });
      if (!first) out += ',';
      first = false;
      out += "{\"index\":" + std::to_string(k) + ',';
      put_channel(
          out, "t", kept, [&](std::size_t i) { return s.t[i]; }, -1);
      out += ',';
      put_channel(
          out, "force_n", kept, [&](std::size_t i) { return s.f[i]; }, 4);
      out += ",\"impulse_ns\":";
      put_fixed(out, s.impulse, 6);
      out += '}';
    }
    out += "],\"peak_n\":";
    put_fixed(out, peak, 4);
    out += ",\"peak_t_s\":";
    put_time(out, peak_t);
    out += ",\"peak_actuator\":" + std::to_string(peak_k) + '}';
  }
  return out + "]";
}

}  // namespace mast::report
