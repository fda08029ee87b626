#include "sim/pair_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mast {

void PairSchedule::reset(int bodies) {
  n_ = bodies;
  const size_t pairs = static_cast<size_t>(bodies) * static_cast<size_t>(std::max(bodies - 1, 0)) / 2;
  v_ref_.assign(static_cast<size_t>(bodies), Vec3::Zero());
  slack_.assign(static_cast<size_t>(bodies), kSlackMin_mps);
  t_kick_.assign(static_cast<size_t>(bodies), -std::numeric_limits<double>::infinity());
  free_prev_.assign(static_cast<size_t>(bodies), 0);
  started_ = false;
  near_.clear();
  near_next_.clear();
  in_zone_.clear();
  far_.clear();
  far_at_.assign(pairs, -1);
  t_next_.assign(pairs, std::numeric_limits<double>::infinity());
  t_marked_.assign(pairs, std::numeric_limits<double>::quiet_NaN());
  kicks_ = 0;
}

void PairSchedule::collect_due(double t, const std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
                               const std::vector<char>& free, bool output_time,
                               std::vector<int>& due) {
  due.clear();
  auto add = [&](int p) {
    if (t_marked_[static_cast<size_t>(p)] == t) return;
    t_marked_[static_cast<size_t>(p)] = t;
    due.push_back(p);
  };
  // the near pairs, every update
  std::swap(near_, near_next_);
  near_.clear();
  for (int p : near_next_) add(p);
  // at an output time, the pairs skipped inside their zones (still skipped)
  if (output_time) {
    for (int p : in_zone_)
      if (t_next_[static_cast<size_t>(p)] > t) add(p);
    in_zone_.clear();
  }
  // the far pairs whose time has come (an entry is stale when the pair was rescheduled since)
  while (!far_.empty() && far_.front().t_s <= t) {
    const int p = far_.front().pair;
    far_remove(p);
    add(p);
  }
  // kicked bodies: every pair of theirs, and their references taken again
  for (int i = 0; i < n_; ++i) {
    const size_t s = static_cast<size_t>(i);
    const bool freed = free[s] && !free_prev_[s];
    // (moved by gravity alone from now on, or no longer: its pairs with the others such are
    // taken on under the other rule)
    const bool reclassed = free[s] != free_prev_[s] &&
                           (free[s] == kDriftFree || free_prev_[s] == kDriftFree);
    free_prev_[s] = free[s];
    // (a body moved by gravity alone has no slack: its pairs are scheduled from bounds of
    // their own, sim/pair_schedule.hpp)
    const bool drift_free = free[s] == kDriftFree;
    const bool kick = !started_ || freed || reclassed ||
                      (!drift_free && (vel[s] - v_ref_[s]).squaredNorm() > slack_[s] * slack_[s]);
    if (!kick && drift_free) continue;
    // (a slack grown by a separation, kept for a horizon: given back; the own slack is at
    // least kSlackMin_mps)
    if (!kick && (slack_[s] <= 2.0 * kSlackMin_mps || t - t_kick_[s] < kSlackHorizon_s)) continue;
    const double own = kSlackMin_mps + tidal_per_s2_ * pos[s].norm() * kSlackHorizon_s;
    const bool relax = !kick && slack_[s] > 2.0 * own;
    if (!kick && !relax) continue;
    v_ref_[s] = vel[s];
    const bool again = kick && started_ && !freed && t - t_kick_[s] < kSlackGrow_s;
    slack_[s] = again ? std::min(std::max(own, 2.0 * slack_[s]), std::max(own, kSlackMax_mps)) : own;
    t_kick_[s] = t;
    ++kicks_;
    // (a pair is monitored while one of its bodies is free: the others wait for that body's
    // release, which kicks it)
    for (int j = 0; j < n_; ++j) {
      const char fj = free[static_cast<size_t>(j)];
      if (j == i || !(free[s] || fj)) continue;
      add(pair_index(std::min(i, j), std::max(i, j)));
    }
  }
  started_ = true;
  std::sort(due.begin(), due.end());
}

void PairSchedule::restart() { started_ = false; }

void PairSchedule::schedule(int pair, double t, double t_next, bool in_zone) {
  t_next_[static_cast<size_t>(pair)] = t_next;
  if (t_next <= t) {
    far_remove(pair);
    near_.push_back(pair);
    return;
  }
  const int at = far_at_[static_cast<size_t>(pair)];
  if (at < 0) {
    far_.push_back({t_next, pair});
    far_at_[static_cast<size_t>(pair)] = static_cast<int>(far_.size() - 1);
    far_up(far_.size() - 1);
  } else {
    far_[static_cast<size_t>(at)].t_s = t_next;
    far_up(static_cast<size_t>(at));
    far_down(static_cast<size_t>(far_at_[static_cast<size_t>(pair)]));
  }
  if (!in_zone) return;
  in_zone_.push_back(pair);
  // a long run without outputs: drop the entries no longer skipped, and repeats
  if (in_zone_.size() > 2 * t_next_.size() + 64) {
    std::sort(in_zone_.begin(), in_zone_.end());
    in_zone_.erase(std::unique(in_zone_.begin(), in_zone_.end()), in_zone_.end());
    in_zone_.erase(std::remove_if(in_zone_.begin(), in_zone_.end(),
                                  [&](int p) { return !(t_next_[static_cast<size_t>(p)] > t); }),
                   in_zone_.end());
  }
}

void PairSchedule::far_place(size_t i, const FarEntry& e) {
  far_[i] = e;
  far_at_[static_cast<size_t>(e.pair)] = static_cast<int>(i);
}

void PairSchedule::far_up(size_t i) {
  const FarEntry e = far_[i];
  while (i > 0) {
    const size_t up = (i - 1) / 2;
    if (!far_less(e, far_[up])) break;
    far_place(i, far_[up]);
    i = up;
  }
  far_place(i, e);
}

void PairSchedule::far_down(size_t i) {
  const FarEntry e = far_[i];
  const size_t n = far_.size();
  while (true) {
    size_t c = 2 * i + 1;
    if (c >= n) break;
    if (c + 1 < n && far_less(far_[c + 1], far_[c])) ++c;
    if (!far_less(far_[c], e)) break;
    far_place(i, far_[c]);
    i = c;
  }
  far_place(i, e);
}

void PairSchedule::far_remove(int pair) {
  const int at = far_at_[static_cast<size_t>(pair)];
  if (at < 0) return;
  far_at_[static_cast<size_t>(pair)] = -1;
  const FarEntry last = far_.back();
  far_.pop_back();
  if (last.pair == pair) return;
  const size_t i = static_cast<size_t>(at);
  far_place(i, last);
  far_up(i);
  far_down(static_cast<size_t>(far_at_[static_cast<size_t>(last.pair)]));
}

}  // namespace mast
