#include "report/reapproach_table.hpp"

#include <algorithm>
#include <vector>

namespace mast::report {

nlohmann::json reapproach_rows(const nlohmann::json& summary) {
  std::vector<nlohmann::json> rows;
  for (const nlohmann::json& p : summary.value("pairs", nlohmann::json::array())) {
    if (!p.is_object() || !p.contains("reapproaches") || !p["reapproaches"].is_array()) continue;
    const std::string pair = p.value("body_a", "") + " / " + p.value("body_b", "");
    for (const nlohmann::json& r : p["reapproaches"]) {
      if (!r.is_object()) continue;
      nlohmann::json row = r;
      row["pair"] = pair;
      rows.push_back(row);
    }
  }
  auto num = [](const nlohmann::json& j, const char* k) {
    return j.contains(k) && j[k].is_number() ? j[k].get<double>() : 0.0;
  };
  if (rows.size() > kMaxReapproachRows) {
    std::stable_sort(rows.begin(), rows.end(), [&](const auto& a, const auto& b) {
      return num(a, "surface_distance_m") < num(b, "surface_distance_m");
    });
    rows.resize(kMaxReapproachRows);
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const auto& a, const auto& b) { return num(a, "t_s") < num(b, "t_s"); });
  return nlohmann::json(rows);
}

}  // namespace mast::report
