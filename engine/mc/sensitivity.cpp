#include "mc/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mc/requirement_stats.hpp"
#include "mc/scratch_file.hpp"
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

// the ranks of the drawn values over the rows a metric measured, in a scratch file: computed
// for every drawn value at a set of rows' first use (most metrics are measured in every run, so
// there is usually one), then read back one drawn value at a time
class DrawRanks {
 public:
  DrawRanks(const RunsNumbers& t, const std::vector<size_t>& draws)
      : t_(t), draws_(draws), file_(t.scratch_dir()) {}
  // the ranks of drawn value d over the rows of mask (mask[r]: row r is in)
  void get(const std::vector<bool>& mask, size_t d, std::vector<double>& out) {
    const Set* set = nullptr;
    for (const Set& s : sets_)
      if (s.mask == mask) set = &s;
    if (set == nullptr) set = &add(mask);
    out.resize(set->n);
    file_.read(set->offset + static_cast<std::uint64_t>(d) * set->n, out.data(), set->n);
  }

 private:
  struct Set {
    std::vector<bool> mask;
    size_t n = 0;
    std::uint64_t offset = 0;  // in values: drawn value d's ranks at offset + d n
  };
  const Set& add(const std::vector<bool>& mask) {
    Set s;
    s.mask = mask;
    s.n = static_cast<size_t>(std::count(mask.begin(), mask.end(), true));
    s.offset = used_;
    for (size_t d = 0; d < draws_.size(); ++d) {
      std::vector<double> v = t_.values(draws_[d]);
      size_t n = 0;  // the rows of mask, in place
      for (size_t r = 0; r < mask.size(); ++r)
        if (mask[r]) v[n++] = v[r];
      v.resize(n);
      const std::vector<double> ranks = average_ranks(v);
      file_.write(s.offset + static_cast<std::uint64_t>(d) * s.n, ranks.data(), ranks.size());
    }
    used_ += static_cast<std::uint64_t>(draws_.size()) * s.n;
    sets_.push_back(std::move(s));
    return sets_.back();
  }

  const RunsNumbers& t_;
  const std::vector<size_t>& draws_;
  ScratchFile file_;
  std::uint64_t used_ = 0;
  std::vector<Set> sets_;
};

// the parameters' correlations with one metric (a value per row, NaN: not measured), sorted by
// |rho|, at most top; in[r]: row r did not fail and every drawn value of it is a number
ojson correlate(const RunsNumbers& t, const std::vector<size_t>& draws, DrawRanks& ranks,
                const std::vector<bool>& in, const std::vector<double>& metric, size_t top) {
  struct Entry {
    size_t draw;
    RankCorrelation c;
  };
  // a drawn value is missing only in a run whose draws failed (which failed numerically)
  std::vector<bool> mask(metric.size());
  size_t n = 0;
  for (size_t r = 0; r < metric.size(); ++r) {
    mask[r] = in[r] && std::isfinite(metric[r]);
    n += mask[r];
  }
  std::vector<double> ry;
  {
    std::vector<double> y;
    y.reserve(n);
    for (size_t r = 0; r < metric.size(); ++r)
      if (mask[r]) y.push_back(metric[r]);
    ry = average_ranks(y);
  }
  std::vector<Entry> entries;
  std::vector<double> rx;
  for (size_t d = 0; d < draws.size(); ++d) {
    ranks.get(mask, d, rx);
    const RankCorrelation c = from_ranks(rx, ry);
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

// One column at a time: a metric's values and ranks, and one drawn value's ranks (from
// DrawRanks' scratch file), so the summary holds a few numbers per run, not every drawn value.
ojson sensitivity_summary(const RunsNumbers& t, size_t top_per_target) {
  const std::vector<size_t> draws = draw_columns(t);
  // the rows correlated: those that did not fail, with every drawn value a number
  std::vector<bool> in(t.rows());
  for (size_t r = 0; r < t.rows(); ++r) in[r] = !t.failed(r);
  for (size_t d : draws) {
    const std::vector<double> v = t.values(d);
    for (size_t r = 0; r < t.rows(); ++r) in[r] = in[r] && std::isfinite(v[r]);
  }

  DrawRanks ranks(t, draws);
  ojson metrics = ojson::array();
  for (const RequirementMetric& m : requirement_metrics(t)) {
    // the run's worst value over the targets (what the requirement judges)
    metrics.push_back({{"metric", m.requirement},
                       {"target", "worst"},
                       {"parameters", correlate(t, draws, ranks, in, worst_values(m, t), draws.size())}});
    for (size_t k = 0; k < m.targets.size(); ++k) {
      const std::vector<double> v = t.values(m.columns[k]);
      size_t measured = 0;
      for (size_t r = 0; r < t.rows(); ++r) measured += !t.failed(r) && std::isfinite(v[r]);
      if (measured < 3) continue;
      metrics.push_back({{"metric", m.requirement},
                         {"target", m.targets[k]},
                         {"parameters", correlate(t, draws, ranks, in, v, top_per_target)}});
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
