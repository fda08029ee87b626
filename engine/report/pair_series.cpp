#include "report/pair_series.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "report/csv_reader.hpp"
#include "report/decimate.hpp"

namespace mast::report {

namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Row {
  double t, cog, surf, rdot, dv;
  int exact, kind;
  unsigned flags;
  bool from_samples;
};

int kind_index(const std::string& k, const std::string& path, std::size_t line) {
  if (k == "check") return 0;
  if (k == "located") return 1;
  if (k == "refined") return 2;
  if (k == "swept") return 3;
  throw std::runtime_error(path + ":" + std::to_string(line) + ": kind '" + k +
                           "' is none of check, located, refined, swept");
}

// the rows of one file per pair
void read_rows(const fs::path& path, bool samples, const std::map<std::string, std::size_t>& index,
               const Trajectory& tr,
               std::map<std::pair<std::size_t, std::size_t>, std::vector<Row>>& out) {
  if (!fs::exists(path)) return;
  const CsvTable csv = read_csv(path.string());
  std::vector<std::string> cols = {
      "t_s",           "body_a",         "body_b", "cog_distance_m", "surface_distance_m",
      "surface_exact", "range_rate_mps", "flags"};
  if (samples) cols.push_back("relative_speed_mps"), cols.push_back("kind");
  std::vector<int> c(cols.size());
  for (std::size_t i = 0; i < cols.size(); ++i)
    if ((c[i] = csv.column(cols[i])) < 0)
      throw std::runtime_error(path.string() + ": no column " + cols[i]);
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& row = csv.rows[r];
    auto field = [&](std::size_t k) -> const std::string& {
      return row[static_cast<std::size_t>(c[k])];
    };
    // an empty field: a located minimum has no CoG distance or range rate
    auto f = [&](std::size_t k) {
      return field(k).empty() && samples ? kNaN
                                         : csv_number(field(k), path.string(), r + 2, cols[k]);
    };
    const auto a = index.find(field(1)), b = index.find(field(2));
    if (a == index.end() || b == index.end()) continue;
    Row x{f(0),   f(3), f(4), f(6), kNaN, f(5) != 0.0 ? 1 : 0, 0, static_cast<unsigned>(f(7)),
          samples};
    if (samples) {
      x.dv = f(8);
      x.kind = kind_index(field(9), path.string(), r + 2);
    } else {
      const auto pos = std::lower_bound(tr.t_s.begin(), tr.t_s.end(), x.t);
      if (pos != tr.t_s.end() && *pos == x.t) {
        const auto k = static_cast<std::size_t>(pos - tr.t_s.begin());
        x.dv = (tr.vel[a->second][k] - tr.vel[b->second][k]).norm();
      }
    }
    out[{a->second, b->second}].push_back(x);
  }
}

}  // namespace

std::map<std::pair<std::size_t, std::size_t>, PairSeries> read_pair_series(
    const std::string& dir, const std::map<std::string, std::size_t>& index, const Trajectory& tr) {
  std::map<std::pair<std::size_t, std::size_t>, std::vector<Row>> rows;
  read_rows(fs::path(dir) / "pairs.csv", false, index, tr, rows);
  read_rows(fs::path(dir) / "pair_samples.csv", true, index, tr, rows);
  std::map<std::pair<std::size_t, std::size_t>, PairSeries> out;
  for (auto& [key, v] : rows) {
    // time order; at one time the monitor's own sample first, and only it
    std::stable_sort(v.begin(), v.end(), [](const Row& x, const Row& y) {
      return x.t != y.t ? x.t < y.t : x.from_samples > y.from_samples;
    });
    PairSeries& s = out[key];
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k > 0 && v[k].t == v[k - 1].t) continue;
      const Row& x = v[k];
      s.t.push_back(x.t);
      s.cog.push_back(x.cog);
      s.surf.push_back(x.surf);
      s.rdot.push_back(x.rdot);
      s.dv.push_back(x.dv);
      s.exact.push_back(x.exact);
      s.flags.push_back(x.flags);
      s.kind.push_back(x.kind);
    }
  }
  return out;
}

std::vector<std::size_t> pair_series_kept(const PairSeries& s) {
  const std::size_t n = s.t.size();
  if (n == 0) return {};
  std::vector<std::size_t> keep;
  auto smallest = [&](const std::vector<double>& v) {
    std::size_t best = n;
    for (std::size_t k = 0; k < n; ++k)
      if (std::isfinite(v[k]) && (best == n || v[k] < v[best])) best = k;
    return best;
  };
  for (std::size_t k : {smallest(s.surf), smallest(s.cog)})
    if (k < n) keep.push_back(k);
  for (std::size_t k = 0; k < n; ++k)
    if (s.kind[k] != 0) {
      if (k > 0) keep.push_back(k - 1);
      keep.push_back(k);
      if (k + 1 < n) keep.push_back(k + 1);
    }
  for (std::size_t k = 1; k < n; ++k)
    if (s.flags[k] != s.flags[k - 1] || s.exact[k] != s.exact[k - 1])
      keep.push_back(k - 1), keep.push_back(k);
  return decimate_indices(n, keep, [&](std::size_t i, std::size_t k, std::size_t j) {
    const double u = (s.t[k] - s.t[i]) / (s.t[j] - s.t[i]);
    // a located minimum has only its distance: its missing channels are no shape to keep
    const bool partial = s.kind[i] == 1 || s.kind[j] == 1 || s.kind[k] == 1;
    auto e = [&](const std::vector<double>& v, double tol) {
      if (v.empty()) return 0.0;
      if (!std::isfinite(v[i]) || !std::isfinite(v[j]) || !std::isfinite(v[k])) {
        if (partial) return 0.0;
        return std::isfinite(v[i]) == std::isfinite(v[k]) &&
                       std::isfinite(v[j]) == std::isfinite(v[k])
                   ? 0.0
                   : 2.0;
      }
      return std::abs(v[i] + u * (v[j] - v[i]) - v[k]) / tol;
    };
    return std::max(
        {e(s.surf, 0.002), e(s.cog, 0.002), e(s.rdot, 0.0005), e(s.dv, 0.0005), e(s.grow, 0.002)});
  });
}

}  // namespace mast::report
