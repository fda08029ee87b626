#include "sim/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/distance.hpp"
#include "sim/swept_contact.hpp"

namespace mast {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// raises a flag once, with its first time; the pair's samples are kept around it
bool raise_flag(PairState& p, CollisionFlag f, double t_s) {
  if (p.flags & f) return false;
  p.flags |= f;
  p.t_flag_s[static_cast<int>(std::log2(static_cast<double>(f)))] = t_s;
  p.samples.mark(t_s);
  return true;
}

// a minimum found between the checks (located, refined, swept): one of the pair's samples
// when the pair is within the report distance
void add_minimum_sample(PairState& p, PairSample s, PairSampleKind kind, double limit_m) {
  if (!(s.cog_m < limit_m) && !(std::isnan(s.cog_m) && p.cog_distance_m < limit_m)) return;
  s.kind = kind;
  // the flags raised by then
  s.flags = 0;
  for (int bit = 0; bit < 4; ++bit)
    if ((p.flags & (1u << bit)) && p.t_flag_s[bit] <= s.t_s) s.flags |= 1u << bit;
  p.samples.add(s);
}

// a local minimum of the surface distance below the report distance: kept, and the pair's
// minimum refined by it (then the located minimum is one of the pair's samples)
void track_reapproach(PairState& p, double t, double rel_speed_mps, double limit_m,
                      double sample_limit_m) {
  Reapproach r;
  if (!p.reapproach_tracker.add(t, p.surface_distance_m, p.surface_exact, rel_speed_mps, limit_m,
                                &r))
    return;
  if (p.reapproaches.size() < kMaxReapproaches) p.reapproaches.push_back(r);
  p.samples.mark(r.t_s);
  if (r.distance_m < p.min_surface_m) {
    p.min_surface_m = r.distance_m, p.t_min_surface_s = r.t_s;
    PairSample s;
    s.t_s = r.t_s;
    s.surface_m = r.distance_m;
    s.exact = r.exact;
    s.cog_m = kNaN;
    s.rel_speed_mps = r.rel_speed_mps;
    s.range_rate_mps = kNaN;
    add_minimum_sample(p, s, PairSampleKind::kLocated, sample_limit_m);
  }
}

// a surface distance of the pair's fly-by encounter (sampled or refined) at t_s
void note_encounter(PairState& p, double d_m, double t_s) {
  if (d_m < p.encounter_min_m) p.encounter_min_m = d_m, p.t_encounter_min_s = t_s;
  if (p.in_flyby && d_m < p.flyby_min_m) p.flyby_min_m = d_m, p.t_flyby_s = t_s;
  if (d_m < p.min_surface_m) p.min_surface_m = d_m, p.t_min_surface_s = t_s;
}

}  // namespace

const char* collision_flag_name(CollisionFlag f) {
  switch (f) {
    case kFlagGeometry:
      return "geometry";
    case kFlagConstantSpheres:
      return "constant_spheres";
    case kFlagGrowingSpheres:
      return "growing_spheres";
    case kFlagFlyby:
      return "flyby";
  }
  return "unknown";
}

std::string collision_flags_string(unsigned flags) {
  std::string s;
  for (CollisionFlag f : {kFlagGeometry, kFlagConstantSpheres, kFlagGrowingSpheres, kFlagFlyby})
    if (flags & f) s += (s.empty() ? "" : "+") + std::string(collision_flag_name(f));
  return s.empty() ? "none" : s;
}

void ClearanceMonitor::reset(std::vector<BodyGeometry> geometry, const CollisionSpec& spec) {
  geometry_ = std::move(geometry);
  spec_ = spec;
  pairs_.clear();
  const int n = static_cast<int>(geometry_.size());
  pairs_.reserve(static_cast<size_t>(n) * static_cast<size_t>(std::max(n - 1, 0)) / 2);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      pairs_.emplace_back();
      pairs_.back().a = a;
      pairs_.back().b = b;
    }
  safe_step_s_ = std::numeric_limits<double>::infinity();
  all_drift_free_ = false;
  narrow_checks_ = 0;
  swept_tests_ = 0;
  pair_checks_ = 0;
  schedule_.reset(n);
  frame_ = 0;
  k_prev_.clear();
  have_prev_ = false;
}

double ClearanceMonitor::surface_distance(int a, int b, const BodyKinematics& ka,
                                          const BodyKinematics& kb, Vec3* pa, Vec3* pb) const {
  const BodyGeometry& ga = geometry_[static_cast<size_t>(a)];
  const BodyGeometry& gb = geometry_[static_cast<size_t>(b)];
  if (ga.shapes.empty() || gb.shapes.empty()) return std::numeric_limits<double>::infinity();
  scratch_a_.clear();
  scratch_b_.clear();
  for (const Shape& s : ga.shapes) scratch_a_.push_back(place_shape(s, ka.origin_m, ka.quat));
  for (const Shape& s : gb.shapes) scratch_b_.push_back(place_shape(s, kb.origin_m, kb.quat));
  ++narrow_checks_;
  const CompoundDistance d = compound_distance(scratch_a_, scratch_b_);
  if (pa) *pa = d.point_a_m;
  if (pb) *pb = d.point_b_m;
  return d.distance_m;
}

std::vector<int> ClearanceMonitor::update(double t, const std::vector<BodyKinematics>& k,
                                          const FlybyRefiner& refine, const Vec3& ref_pos,
                                          bool all_pairs, bool output_time) {
  std::vector<BodyKinematics> given = k;
  return update(t, given, AttitudeFill{}, refine, ref_pos, all_pairs, output_time);
}

void ClearanceMonitor::need_attitude(std::vector<BodyKinematics>& k, int b, double t) const {
  BodyKinematics& kb = k[static_cast<size_t>(b)];
  if (kb.attitude) return;
  if (fill_ == nullptr || !*fill_)
    throw std::logic_error("clearance: a body's attitude is left out and no fill is given");
  (*fill_)(b, t, kb);
}

std::vector<int> ClearanceMonitor::update(double t, std::vector<BodyKinematics>& k,
                                          const AttitudeFill& fill, const FlybyRefiner& refine,
                                          const Vec3& ref_pos, bool all_pairs, bool output_time) {
  fill_ = &fill;
  std::vector<int> touched;
  safe_step_s_ = std::numeric_limits<double>::infinity();
  const bool swept_ok = have_prev_ && k_prev_.size() == k.size() && t > t_prev_s_;
  all_drift_free_ = false;
  if (scheduled()) {
    // the pairs due (sim/pair_schedule.hpp)
    pos_buf_.resize(k.size());
    vel_buf_.resize(k.size());
    free_buf_.resize(k.size());
    all_drift_free_ = true;
    for (size_t b = 0; b < k.size(); ++b) {
      pos_buf_[b] = k[b].cog_m, vel_buf_[b] = k[b].vel_mps;
      free_buf_[b] = k[b].drift_free ? PairSchedule::kDriftFree : k[b].free ? 1 : 0;
      all_drift_free_ = all_drift_free_ && k[b].drift_free;
    }

    schedule_.set_tidal_rate(tidal_per_s2_);
    schedule_.collect_due(t, pos_buf_, vel_buf_, free_buf_, output_time, due_);
    if (!all_pairs)
      for (int i : due_) check_pair(i, t, k, refine, ref_pos, swept_ok, touched);
  }
  // every pair (in a second call at the same time, those checked in the first are not
  // checked again)
  const bool again = have_prev_ && t == t_prev_s_;
  if (!scheduled() || all_pairs)
    for (int i = 0; i < static_cast<int>(pairs_.size()); ++i) {
      const PairState& p = pairs_[static_cast<size_t>(i)];
      if (!(again && p.active && p.t_checked_s == t))
        check_pair(i, t, k, refine, ref_pos, swept_ok, touched);
    }
  // (k is the caller's to refill: it takes the previous call's bodies in exchange)
  k_prev_.swap(k);
  t_prev_s_ = t;
  have_prev_ = true;
  fill_ = nullptr;
  return touched;
}

void ClearanceMonitor::check_pair(int i, double t, std::vector<BodyKinematics>& k,
                                  const FlybyRefiner& refine, const Vec3& ref_pos, bool swept_ok,
                                  std::vector<int>& touched) {
  PairState& p = pairs_[static_cast<size_t>(i)];
  const BodyKinematics& ka = k[static_cast<size_t>(p.a)];
  const BodyKinematics& kb = k[static_cast<size_t>(p.b)];
  const bool active = p.a == 0 ? kb.free : (ka.free || kb.free);
  if (!active) return;
  need_attitude(k, p.a, t);
  need_attitude(k, p.b, t);
  ++pair_checks_;
  p.t_checked_s = t;
  const bool was_active = p.active;
  if (!p.active) {
    p.active = true;
    p.t_active_s = t;
    p.range_rate_mps = 0.0;
  }
  const BodyGeometry& ga = geometry_[static_cast<size_t>(p.a)];
  const BodyGeometry& gb = geometry_[static_cast<size_t>(p.b)];
  const Vec3 dr = kb.cog_m - ka.cog_m, dv = kb.vel_mps - ka.vel_mps;
  const double dc = dr.norm();
  const double rdot = dc > 0.0 ? dr.dot(dv) / dc : 0.0;
  const double rdot_prev = p.range_rate_mps;
  p.cog_distance_m = dc;
  p.range_rate_mps = rdot;
  if (dc < p.min_cog_m) p.min_cog_m = dc, p.t_min_cog_s = t;

  // broad phase: the bounding spheres' gap bounds the surface distance from below
  const double gap = dc - ga.radius_m - gb.radius_m;
  double d = gap;
  Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();
  p.surface_exact = false;
  if (!broad_phase_ || gap < spec_.near_distance_m) {
    const double exact = surface_distance(p.a, p.b, ka, kb, &pa, &pb);
    if (std::isfinite(exact)) d = exact, p.surface_exact = true;
  }
  p.surface_distance_m = d;
  if (d < p.min_surface_m) p.min_surface_m = d, p.t_min_surface_s = t;
  track_reapproach(p, t, dv.norm(), spec_.report_distance_m, sample_limit_m());

  auto raise = [&](CollisionFlag f, double t_flag) { return raise_flag(p, f, t_flag); };
  if (p.surface_exact && d <= spec_.threshold_m && raise(kFlagGeometry, t)) {
    p.contact_point_m = 0.5 * (pa + pb);
    p.contact_point_eci_m = ref_pos + p.contact_point_m;
    p.contact_rel_vel_mps = dv;
    p.contact_distance_m = d;
    touched.push_back(i);
  }
  // a step longer than the pair's bound allowed: search it for a contact (swept test)
  if (!(p.flags & kFlagGeometry) && was_active && swept_ok && p.safe_until_s < t)
    if (swept_check(p, k, t, ref_pos)) touched.push_back(i);
  // the sphere checks start a grace period after the pair's first separation
  if (t - p.t_active_s >= spec_.sphere_grace_period_s) {
    if (dc < ga.radius_m + gb.radius_m) raise(kFlagConstantSpheres, t);
    const double age_a = t - (p.a == 0 || !ka.free ? p.t_active_s : ka.t_free_s);
    const double age_b = t - (!kb.free ? p.t_active_s : kb.t_free_s);
    // the growing spheres bound the short term (the paper's first orbit): each grows until
    // its body is sphere_growth_cap_s old, and the pair is checked while one of the two is
    // younger than that; past it the re-approaches' exact distances judge the pair
    const double cap = spec_.sphere_growth_cap_s;
    if (std::min(age_a, age_b) < cap) {
      const double grown = ga.radius_m + gb.radius_m +
                           spec_.sphere_growth_mps * (std::min(age_a, cap) + std::min(age_b, cap));
      if (dc < grown) raise(kFlagGrowingSpheres, t);
    }
  }
  track_flyby(p, t, d, dc, rdot_prev, rdot, refine);
  // the check itself, one of the pair's samples within the report distance
  if (dc < sample_limit_m()) {
    PairSample s;
    s.t_s = t;
    s.surface_m = d;
    s.exact = p.surface_exact;
    s.cog_m = dc;
    s.rel_speed_mps = dv.norm();
    s.range_rate_mps = rdot;
    s.flags = p.flags;
    p.samples.add(s);
  }
  // conservative advancement: no contact sooner than (distance - threshold) / closing bound
  const double closing = dv.norm() + ka.rate_eci_radps.norm() * ga.radius_m +
                         kb.rate_eci_radps.norm() * gb.radius_m;
  p.safe_until_s = std::numeric_limits<double>::infinity();
  if (d > spec_.threshold_m && closing > 0.0) {
    const double safe = (d - spec_.threshold_m) / closing;
    safe_step_s_ = std::min(safe_step_s_, safe);
    p.safe_until_s = t + safe;
  }
  if (scheduled()) schedule_pair(i, t, k);
}

void ClearanceMonitor::schedule_pair(int i, double t, const std::vector<BodyKinematics>& k) {
  // sim/pair_schedule.hpp: far, receding in the zone, or at the next update
  PairState& p = pairs_[static_cast<size_t>(i)];
  const BodyKinematics& ka = k[static_cast<size_t>(p.a)];
  const BodyKinematics& kb = k[static_cast<size_t>(p.b)];
  const double rsum = geometry_[static_cast<size_t>(p.a)].radius_m +
                      geometry_[static_cast<size_t>(p.b)].radius_m;
  const double age_a = t - (p.a == 0 || !ka.free ? p.t_active_s : ka.t_free_s);
  const double age_b = t - (!kb.free ? p.t_active_s : kb.t_free_s);
  const double zone = std::max({spec_.report_distance_m + rsum, spec_.flyby_distance_m,
                                rsum + spec_.near_distance_m, rsum + spec_.threshold_m,
                                rsum + spec_.sphere_growth_mps * (age_a + age_b)});
  const double dc = p.cog_distance_m, v = (kb.vel_mps - ka.vel_mps).norm();
  const double g2 = 2.0 * spec_.sphere_growth_mps;
  const double h = max_step_s_;
  // the bounds on how far the relative velocity drifts from the checked one: E over a horizon
  // (the slacks until a kick; for two bodies moved by gravity alone, the gravity gradient
  // between them over a few horizons, sim/pair_schedule.hpp); the latest next check wins
  struct Drift {
    double e_mps, horizon_s;
  };
  Drift drifts[5];
  int n_drifts = 0;
  // the gravity gradient's bound for two points falling freely, d0 apart and parting at most at
  // c0, on top of e0: over each horizon T (G T^2 <= 1/4) they stay within D = (d0 + c0 T) /
  // (1 - G T^2), so their velocities part by at most G D T (within the bound's span); farther
  // apart, by each one's own gravity, 2 mu / R^2 T
  const auto gravity_drifts = [&](double e0, double d0, double c0) {
    const double grad = gradient_per_s2_;
    for (double horizon : {10.0, 30.0, 100.0, 190.0, 600.0}) {
      if (grad * horizon * horizon > 0.25) break;
      const double span = (d0 + c0 * horizon) / (1.0 - grad * horizon * horizon);
      if (span > drift_free_span_m_) break;
      drifts[n_drifts++] = {e0 + grad * span * horizon, horizon};
    }
    if (n_drifts == 0)
      for (double horizon : {10.0, 100.0})
        drifts[n_drifts++] = {e0 + 2.0 * gravity_mps2_ * horizon, horizon};
  };
  if (ka.drift_free && kb.drift_free) {
    // two bodies moved by gravity alone: the gradient between them
    gravity_drifts(0.0, dc, v + g2);
  } else if (ka.drift_free || kb.drift_free) {
    // one body moved by gravity alone (f), the other not (o): o's velocity within 2 slack_o
    // of the checked one until o is kicked; f's drifts from the reference point's (which falls
    // freely too, |x_f| away); a kick of f does not bring the pair
    const BodyKinematics& kf = ka.drift_free ? ka : kb;
    gravity_drifts(2.0 * schedule_.slack_mps(ka.drift_free ? p.b : p.a), kf.cog_m.norm(),
                   kf.vel_mps.norm());
  } else {
    drifts[n_drifts++] = {2.0 * (schedule_.slack_mps(p.a) + schedule_.slack_mps(p.b)),
                          std::numeric_limits<double>::infinity()};
  }
  // far: due when it could have come to the zone plus its margin; a pair receding faster than
  // its drift and the zone's growth (r' > E + 2 g) never comes nearer than now within the
  // bound's horizon (|r0 + v0 s| >= d + r' s, so the CoG distance stays above d + (r' - E) s):
  // due at the horizon's end (a kick of either body brings it sooner)
  const double rdot_now = p.range_rate_mps;
  double far_next = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < n_drifts; ++k) {
    const double c = v + drifts[k].e_mps + g2, margin = 2.0 * c * h;
    if (!(dc > zone + margin)) continue;
    const double ahead =
        rdot_now > drifts[k].e_mps + g2 ? drifts[k].horizon_s
                                        : std::min(drifts[k].horizon_s, (dc - zone - margin) / c);
    far_next = std::max(far_next, t + ahead);
  }
  if (far_next > -std::numeric_limits<double>::infinity()) {
    schedule_.schedule(i, t, far_next, false);
    // no contact before the pair has come near and then crossed its margin
    p.safe_until_s = std::max(p.safe_until_s, far_next + 2.0 * h);
    return;
  }
  const double rdot = p.range_rate_mps;
  const bool rising = p.n_samples == 2 && p.sample_m[0] < p.sample_m[1];
  if (dc - rsum >= spec_.near_distance_m && rising) {
    double best = t, best_c = 0.0;
    for (int k = 0; k < n_drifts; ++k) {
      const double e = drifts[k].e_mps;
      if (!(rdot > e + g2)) continue;
      const double tau =
          std::min(drifts[k].horizon_s, dc * (rdot - e - g2) / ((e + g2) * (v + e)));
      double t_next = t + tau - 2.0 * h;
      // the sphere checks' first time is not skipped
      const double t_grace = p.t_active_s + spec_.sphere_grace_period_s;
      if (t < t_grace) t_next = std::min(t_next, t_grace);
      if (t_next > best) best = t_next, best_c = v + e + g2;
    }
    if (best > t) {
      schedule_.schedule(i, t, best, true);
      // the CoG distance only grows until t_next: no contact before the gap is closed after it
      const double gap = dc - rsum - spec_.threshold_m;
      p.safe_until_s = std::max(p.safe_until_s, best + gap / best_c);
      return;
    }
  }
  // approaching in the zone, beyond the GJK distance and the distances the flags fire at (its
  // sample falling, r' < -E): r.v <= d (r' + E) + s (|v_rel| + E)^2, so the CoG distance keeps
  // falling for tau = d (-r' - E) / (|v_rel| + E)^2 and no local minimum, range-rate turn or
  // flag lies in between; due 2 h_max before that (the samples before the turn are taken),
  // when it could have come to the flags' distances plus the margin, and at output times
  const bool falling = p.n_samples == 2 && p.sample_m[0] > p.sample_m[1];
  if (dc - rsum >= spec_.near_distance_m && falling && rdot < 0.0) {
    const double flags_zone = std::max({spec_.flyby_distance_m, rsum + spec_.near_distance_m,
                                        rsum + spec_.threshold_m,
                                        rsum + spec_.sphere_growth_mps * (age_a + age_b)});
    const double t_grace = p.t_active_s + spec_.sphere_grace_period_s;
    double best = t;
    for (int k = 0; k < n_drifts; ++k) {
      const double e = drifts[k].e_mps;
      const double c = v + e + g2, margin = 2.0 * c * h;
      if (!(rdot < -e) || !(dc > flags_zone + margin)) continue;
      const double tau = dc * (-rdot - e) / ((v + e) * (v + e));
      double t_next = t + std::min({drifts[k].horizon_s, tau - 2.0 * h,
                                    (dc - flags_zone - margin) / c});
      if (t < t_grace) t_next = std::min(t_next, t_grace);
      best = std::max(best, t_next);
    }
    if (best > t) {
      schedule_.schedule(i, t, best, true);
      // no contact before the pair has come to the flags' distances and crossed its margin
      p.safe_until_s = std::max(p.safe_until_s, best + 2.0 * h);
      return;
    }
  }
  schedule_.schedule(i, t, t, false);
}

void ClearanceMonitor::track_flyby(PairState& p, double t, double d, double dc, double rdot_prev,
                                   double rdot, const FlybyRefiner& refine) {
  const bool close = dc < spec_.flyby_distance_m;
  // a sampled local minimum of the surface distance inside the encounter (at the previous
  // sample): refined over the two steps around it
  if (p.n_samples == 2 && p.sample_close[1] && p.sample_exact[0] == p.surface_exact &&
      p.sample_exact[1] == p.surface_exact && p.sample_m[1] < p.sample_m[0] &&
      d > p.sample_m[1]) {
    double t_min = p.sample_t_s[1], m = p.sample_m[1];
    if (refine) {
      double t_r = t_min;
      PairSample at;
      const double r = refine(p.a, p.b, p.sample_t_s[0], t_r, &at);
      if (r < m) {
        m = r, t_min = t_r;
        p.samples.mark(t_r);
        add_minimum_sample(p, at, PairSampleKind::kRefined, sample_limit_m());
      }
    }
    note_encounter(p, m, t_min);
  }
  // the encounter starts with the approach (the range rate turning negative) inside the fly-by
  // distance
  if (rdot < 0.0 && rdot_prev >= 0.0) {
    p.encounter_min_m = std::numeric_limits<double>::infinity();
    p.in_flyby = false;
  }
  if (close) {
    note_encounter(p, d, t);
  } else {
    p.encounter_min_m = std::numeric_limits<double>::infinity();
    p.in_flyby = false;
  }
  // close fly-by: approach then recession below the fly-by distance, nothing else flagged;
  // the step of the CoG minimum is refined too, and the encounter's minimum so far counts
  if (rdot_prev < 0.0 && rdot >= 0.0 && close &&
      !(p.flags & (kFlagGeometry | kFlagConstantSpheres | kFlagGrowingSpheres))) {
    double t_min = t;
    PairSample at;
    double refined = refine ? refine(p.a, p.b, t_prev_s_, t_min, &at) : d;
    if (!(refined < d)) refined = d, t_min = t;
    raise_flag(p, kFlagFlyby, t);
    if (refined < d) {
      p.samples.mark(t_min);
      add_minimum_sample(p, at, PairSampleKind::kRefined, sample_limit_m());
    }
    p.in_flyby = true;
    note_encounter(p, refined, t_min);
    if (p.encounter_min_m < p.flyby_min_m)
      p.flyby_min_m = p.encounter_min_m, p.t_flyby_s = p.t_encounter_min_s;
  }
  p.sample_t_s[0] = p.sample_t_s[1], p.sample_m[0] = p.sample_m[1];
  p.sample_exact[0] = p.sample_exact[1], p.sample_close[0] = p.sample_close[1];
  p.sample_t_s[1] = t, p.sample_m[1] = d, p.sample_exact[1] = p.surface_exact;
  p.sample_close[1] = close;
  p.n_samples = std::min(2, p.n_samples + 1);
}

bool ClearanceMonitor::swept_check(PairState& p, std::vector<BodyKinematics>& k, double t,
                                   const Vec3& ref_pos) {
  const size_t a = static_cast<size_t>(p.a), b = static_cast<size_t>(p.b);
  // (the bodies at the last call: their attitude then, when it was left out)
  need_attitude(k_prev_, p.a, t_prev_s_);
  need_attitude(k_prev_, p.b, t_prev_s_);
  ++swept_tests_;
  SweptContact c;
  try {
    c = swept_contact(
        k_prev_[a], k[a], k_prev_[b], k[b], geometry_[a], geometry_[b], t_prev_s_, t,
        spec_.threshold_m,
        [&](const BodyKinematics& x, const BodyKinematics& y) {
          return surface_distance(p.a, p.b, x, y);
        });
  } catch (const std::runtime_error& e) {
    throw PairCheckFailure(p.a, p.b,
                           "between t = " + std::to_string(t_prev_s_) + " s and " +
                               std::to_string(t) + " s " + e.what() +
                               ": the contact can be neither found nor ruled out");
  }
  if (!c.hit) return false;
  Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();
  surface_distance(p.a, p.b, c.a, c.b, &pa, &pb);
  p.flags |= kFlagGeometry;
  p.t_flag_s[0] = c.t_s;
  p.contact_point_m = 0.5 * (pa + pb);
  p.contact_point_eci_m = ref_pos + p.contact_point_m;
  p.contact_rel_vel_mps = c.b.vel_mps - c.a.vel_mps;
  p.contact_distance_m = c.distance_m;
  if (c.distance_m < p.min_surface_m) p.min_surface_m = c.distance_m, p.t_min_surface_s = c.t_s;
  // the contact is one of the pair's samples, and they are kept around it
  p.samples.mark(c.t_s);
  PairSample s;
  s.t_s = c.t_s;
  s.surface_m = c.distance_m;
  s.exact = true;
  s.cog_m = (c.b.cog_m - c.a.cog_m).norm();
  s.rel_speed_mps = p.contact_rel_vel_mps.norm();
  s.range_rate_mps =
      s.cog_m > 0.0 ? (c.b.cog_m - c.a.cog_m).dot(p.contact_rel_vel_mps) / s.cog_m : 0.0;
  add_minimum_sample(p, s, PairSampleKind::kSwept, sample_limit_m());
  return true;
}

}  // namespace mast
