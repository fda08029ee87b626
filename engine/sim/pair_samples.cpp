#include "sim/pair_samples.hpp"

#include <algorithm>
#include <cmath>

namespace mast {

namespace {

// samples this near an event are never thinned, s
constexpr double kProtectS = 0.1;

bool by_time(const PairSample& x, const PairSample& y) {
  return x.t_s < y.t_s;
}

}  // namespace

void PairSampleLog::Recent::pop_front() {
  ++head;
  if (head == v.size()) {
    v.clear();
    head = 0;
  } else if (head >= 64 && 2 * head >= v.size()) {
    v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(head));
    head = 0;
  }
}

void PairSampleLog::Recent::insert_sorted(const PairSample& s) {
  // in time order (it is the newest, or close to it)
  auto it = v.end();
  const auto first = v.begin() + static_cast<std::ptrdiff_t>(head);
  while (it != first && std::prev(it)->t_s > s.t_s) --it;
  v.insert(it, s);
}

const char* pair_sample_kind_name(PairSampleKind k) {
  switch (k) {
    case PairSampleKind::kCheck:
      return "check";
    case PairSampleKind::kLocated:
      return "located";
    case PairSampleKind::kRefined:
      return "refined";
    case PairSampleKind::kSwept:
      return "swept";
  }
  return "unknown";
}

void PairSampleLog::add(const PairSample& s) {
  // the smallest so far, with the checks either side of it
  if (!have_min_ || s.surface_m < min_.surface_m) {
    min_ = s;
    have_min_ = true;
    have_prev_ = have_next_ = false;
    for (auto it = recent_.end(); it != recent_.begin();) {
      --it;
      if (it->kind != PairSampleKind::kCheck) continue;
      if (it->t_s > s.t_s) min_next_ = *it, have_next_ = true;
      if (it->t_s < s.t_s) {
        min_prev_ = *it, have_prev_ = true;
        break;
      }
    }
  } else if (!have_next_ && s.kind == PairSampleKind::kCheck && s.t_s > min_.t_s) {
    min_next_ = s, have_next_ = true;
  } else if (s.kind == PairSampleKind::kCheck && s.t_s < min_.t_s &&
             (!have_prev_ || s.t_s > min_prev_.t_s)) {
    min_prev_ = s, have_prev_ = true;
  }
  if (!recent_.empty() && s.t_s < recent_.front().t_s) {
    commit(s);
    return;
  }
  recent_.insert_sorted(s);
  // the history a window opening now can reach (a mark comes at most two steps after its
  // event): twice the half-width, at most kMaxPairSamplesRecent samples
  const double horizon = recent_.back().t_s - 2.0 * kPairSampleWindowS;
  while (!recent_.empty() &&
         (recent_.front().t_s < horizon || recent_.size() > kMaxPairSamplesRecent)) {
    if (recent_.front().t_s >= horizon) cut_until_s_ = recent_.front().t_s;
    commit(recent_.front());
    recent_.pop_front();
  }
}

void PairSampleLog::mark(double t_s) {
  if (!std::isfinite(t_s)) return;
  const double from = t_s - kPairSampleWindowS, to = t_s + kPairSampleWindowS;
  // history this window wanted is gone
  if (from <= cut_until_s_) thinned_ = true;
  if (!windows_.empty() && from <= windows_.back().to_s) {
    Window& w = windows_.back();
    w.from_s = std::min(w.from_s, from);
    w.to_s = std::max(w.to_s, to);
    w.events_s.push_back(t_s);
    return;
  }
  Window w;
  w.from_s = from;
  w.to_s = to;
  w.events_s.push_back(t_s);
  windows_.push_back(w);
  if (windows_.size() <= kMaxPairSampleWindows) return;
  // too many: the one with the largest minimum goes (its samples may still be recent)
  thinned_ = true;
  std::size_t worst = 0;
  double worst_m = -1.0;
  for (std::size_t i = 0; i + 1 < windows_.size(); ++i) {
    double m = windows_[i].min_m;
    for (const PairSample& s : recent_)
      if (s.t_s >= windows_[i].from_s && s.t_s <= windows_[i].to_s) m = std::min(m, s.surface_m);
    if (m > worst_m) worst_m = m, worst = i;
  }
  windows_.erase(windows_.begin() + static_cast<std::ptrdiff_t>(worst));
}

void PairSampleLog::commit(const PairSample& s) {
  // the window that holds it (windows are in time order and disjoint)
  auto it = std::find_if(windows_.rbegin(), windows_.rend(),
                         [&](const Window& w) { return s.t_s >= w.from_s && s.t_s <= w.to_s; });
  if (it == windows_.rend()) return;
  Window& w = *it;
  bool keep = s.kind != PairSampleKind::kCheck || s.surface_m < w.min_m ||
              (!w.samples.empty() && w.samples.back().flags != s.flags);
  for (double e : w.events_s) keep = keep || std::abs(s.t_s - e) <= kProtectS;
  if (!keep && w.stride > 1 && ++w.skipped % w.stride != 0) return;
  w.min_m = std::min(w.min_m, s.surface_m);
  if (w.samples.empty() || w.samples.back().t_s <= s.t_s)
    w.samples.push_back(s);
  else
    w.samples.insert(std::upper_bound(w.samples.begin(), w.samples.end(), s, by_time), s);
  if (w.samples.size() >= kMaxPairSamplesPerWindow) thin(w);
}

void PairSampleLog::thin(Window& w) {
  thinned_ = true;
  const std::size_t n = w.samples.size();
  const auto imin =
      static_cast<std::size_t>(std::min_element(w.samples.begin(), w.samples.end(),
                                                [](const PairSample& x, const PairSample& y) {
                                                  return x.surface_m < y.surface_m;
                                                }) -
                               w.samples.begin());
  std::vector<PairSample> out;
  out.reserve(n / 2 + 16);
  for (std::size_t i = 0; i < n; ++i) {
    const PairSample& s = w.samples[i];
    bool keep = i % 2 == 0 || i == imin || i + 1 == n || s.kind != PairSampleKind::kCheck ||
                (i > 0 && w.samples[i - 1].flags != s.flags);
    for (double e : w.events_s) keep = keep || std::abs(s.t_s - e) <= kProtectS;
    if (keep) out.push_back(s);
  }
  // a window of protected samples only: every second one of those too, but the minimum
  if (out.size() >= kMaxPairSamplesPerWindow) {
    std::vector<PairSample> fewer;
    for (std::size_t i = 0; i < out.size(); ++i)
      if (i % 2 == 0 || out[i].surface_m == w.samples[imin].surface_m) fewer.push_back(out[i]);
    out.swap(fewer);
  }
  w.samples.swap(out);
  w.stride *= 2;
  w.skipped = 0;
}

std::vector<PairSample> PairSampleLog::kept() const {
  std::vector<PairSample> out;
  for (const Window& w : windows_) out.insert(out.end(), w.samples.begin(), w.samples.end());
  // the recent samples not yet committed
  for (const PairSample& s : recent_)
    for (const Window& w : windows_)
      if (s.t_s >= w.from_s && s.t_s <= w.to_s) {
        out.push_back(s);
        break;
      }
  // the smallest and its neighbours, unless a window holds them already
  const auto held = [&](const PairSample& x) {
    for (const PairSample& y : out)
      if (y.t_s == x.t_s && y.kind == x.kind) return true;
    return false;
  };
  for (const auto& [have, x] : {std::pair<bool, const PairSample*>{have_prev_, &min_prev_},
                                {have_min_, &min_},
                                {have_next_, &min_next_}})
    if (have && !held(*x)) out.push_back(*x);
  std::stable_sort(out.begin(), out.end(), by_time);
  return out;
}

}  // namespace mast
