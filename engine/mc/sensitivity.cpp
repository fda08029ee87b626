#include "mc/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "mc/requirement_stats.hpp"
#include "mc/statistics.hpp"

namespace mast {

using ojson = nlohmann::ordered_json;

std::vector<double> average_ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    // ranks i+1 .. j+1 share their mean
    const double mean = 0.5 * (static_cast<double>(i + 1) + static_cast<double>(j + 1));
    for (size_t k = i; k <= j; ++k) r[order[k]] = mean;
    i = j + 1;
  }
  return r;
}

double student_t_two_sided_p(double t, double df) {
  if (!std::isfinite(t)) return 0.0;
  return regularized_incomplete_beta(df / (df + t * t), 0.5 * df, 0.5);
}

namespace {

// the correlation of two rank vectors of the same length
RankCorrelation from_ranks(const std::vector<double>& rx, const std::vector<double>& ry) {
  RankCorrelation c;
  c.n = static_cast<std::int64_t>(rx.size());
  if (c.n < 3) return c;
  const double mean = 0.5 * (static_cast<double>(c.n) + 1.0);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  if (!(sxx > 0.0) || !(syy > 0.0)) return c;
  c.defined = true;
  c.rho = std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
  const double df = static_cast<double>(c.n - 2);
  if (std::abs(c.rho) >= 1.0) {
    c.p = 0.0;
  } else {
    const double t = c.rho * std::sqrt(df / (1.0 - c.rho * c.rho));
    c.p = student_t_two_sided_p(t, df);
  }
  return c;
}

}  // namespace

RankCorrelation spearman(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = std::min(x.size(), y.size());
  return from_ranks(average_ranks(std::vector<double>(x.begin(), x.begin() + static_cast<long>(n))),
                    average_ranks(std::vector<double>(y.begin(), y.begin() + static_cast<long>(n))));
}

namespace {

// the drawn values: the columns between other_rejections and any_geometry
std::vector<size_t> draw_columns(const RunsNumbers& t) {
  std::vector<size_t> out;
  bool in = false;
  for (size_t c = 0; c < t.header.size(); ++c) {
    if (t.header[c] == "any_geometry") break;
    if (in) out.push_back(c);
    if (t.header[c] == "other_rejections") in = true;
  }
  return out;
}

// the ranks of the drawn values over the rows a metric measured (cached per set of rows: most
// metrics are measured in every run)
class DrawRanks {
 public:
  explicit DrawRanks(const std::vector<const std::vector<double>*>& drawn) : drawn_(drawn) {}
  const std::vector<std::vector<double>>& under(const std::vector<bool>& mask) {
    auto it = cache_.find(mask);
    if (it != cache_.end()) return it->second;
    std::vector<std::vector<double>> ranks;
    for (const std::vector<double>* d : drawn_) {
      std::vector<double> x;
      for (size_t i = 0; i < mask.size(); ++i)
        if (mask[i]) x.push_back((*d)[i]);
      ranks.push_back(average_ranks(x));
    }
    return cache_.emplace(mask, std::move(ranks)).first->second;
  }

 private:
  const std::vector<const std::vector<double>*>& drawn_;
  std::map<std::vector<bool>, std::vector<std::vector<double>>> cache_;
};

// the parameters' correlations with one metric (values per evaluated row, NaN: not measured),
// sorted by |rho|, at most top
ojson correlate(const RunsNumbers& t, const std::vector<size_t>& draws, DrawRanks& ranks,
                const std::vector<const std::vector<double>*>& drawn, const std::vector<double>& metric,
                size_t top) {
  struct Entry {
    size_t draw;
    RankCorrelation c;
  };
  // a drawn value is missing only in a run whose draws failed (which failed numerically)
  std::vector<bool> mask(metric.size());
  std::vector<double> y;
  for (size_t i = 0; i < metric.size(); ++i) {
    bool ok = std::isfinite(metric[i]);
    for (const std::vector<double>* d : drawn) ok = ok && std::isfinite((*d)[i]);
    mask[i] = ok;
    if (ok) y.push_back(metric[i]);
  }
  const std::vector<double> ry = average_ranks(y);
  const auto& rx = ranks.under(mask);
  std::vector<Entry> entries;
  for (size_t d = 0; d < draws.size(); ++d) {
    const RankCorrelation c = from_ranks(rx[d], ry);
    if (c.defined) entries.push_back({d, c});
  }
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::abs(a.c.rho) > std::abs(b.c.rho);
  });
  ojson list = ojson::array();
  for (size_t i = 0; i < entries.size() && i < top; ++i)
    list.push_back({{"parameter", t.header[draws[entries[i].draw]]},
                    {"rho", entries[i].c.rho},
                    {"p", entries[i].c.p},
                    {"n", entries[i].c.n},
                    {"significant", entries[i].c.p < 0.05},
                    // with many parameters some pass 5% by chance: Bonferroni over all of them
                    {"significant_bonferroni", entries[i].c.p < 0.05 / double(draws.size())}});
  return list;
}

}  // namespace

ojson sensitivity_summary(const RunsNumbers& t, size_t top_per_target) {
  std::vector<size_t> rows;
  for (size_t r = 0; r < t.rows(); ++r)
    if (!t.failed(r)) rows.push_back(r);
  const std::vector<size_t> draws = draw_columns(t);
  // the drawn values over those rows: the table's columns themselves when no run failed (a
  // large campaign's summary holds its columns once)
  std::vector<std::vector<double>> filtered;
  std::vector<const std::vector<double>*> drawn;
  for (size_t d = 0; d < draws.size(); ++d) {
    if (rows.size() == t.rows()) {
      drawn.push_back(&t.values[draws[d]]);
      continue;
    }
    filtered.emplace_back(rows.size());
    for (size_t i = 0; i < rows.size(); ++i) filtered.back()[i] = t.at(rows[i], draws[d]);
  }
  for (const auto& f : filtered) drawn.push_back(&f);

  DrawRanks ranks(drawn);
  ojson metrics = ojson::array();
  for (const RequirementMetric& m : requirement_metrics(t)) {
    // the run's worst value over the targets (what the requirement judges)
    std::vector<double> worst(rows.size());
    for (size_t i = 0; i < rows.size(); ++i) worst[i] = worst_value(m, t, rows[i], nullptr);
    metrics.push_back({{"metric", m.requirement},
                       {"target", "worst"},
                       {"parameters", correlate(t, draws, ranks, drawn, worst, draws.size())}});
    for (size_t k = 0; k < m.targets.size(); ++k) {
      std::vector<double> v(rows.size());
      size_t measured = 0;
      for (size_t i = 0; i < rows.size(); ++i) {
        v[i] = t.at(rows[i], m.columns[k]);
        measured += std::isfinite(v[i]);
      }
      if (measured < 3) continue;
      metrics.push_back({{"metric", m.requirement},
                         {"target", m.targets[k]},
                         {"parameters", correlate(t, draws, ranks, drawn, v, top_per_target)}});
    }
  }
  ojson j;
  j["method"] = "Spearman rank correlation of each drawn value with each metric over the runs "
                "that did not fail; p: two-sided, Student's t with n - 2 degrees of freedom";
  j["parameters"] = draws.size();
  j["metrics"] = metrics;
  return j;
}

}  // namespace mast
