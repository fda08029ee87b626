#include "sim/clearance.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/distance.hpp"

namespace mast {

namespace {

// a local minimum of the surface distance below the report distance: kept, and the pair's
// minimum refined by it
void track_reapproach(PairState& p, double t, double rel_speed_mps, double limit_m) {
  Reapproach r;
  if (!p.reapproach_tracker.add(t, p.surface_distance_m, p.surface_exact, rel_speed_mps, limit_m,
                                &r))
    return;
  if (p.reapproaches.size() < kMaxReapproaches) p.reapproaches.push_back(r);
  if (r.distance_m < p.min_surface_m) p.min_surface_m = r.distance_m, p.t_min_surface_s = r.t_s;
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
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      PairState p;
      p.a = a;
      p.b = b;
      pairs_.push_back(p);
    }
  safe_step_s_ = std::numeric_limits<double>::infinity();
  narrow_checks_ = 0;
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
                                          const FlybyRefiner& refine, const Vec3& ref_pos) {
  std::vector<int> touched;
  safe_step_s_ = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < pairs_.size(); ++i) {
    PairState& p = pairs_[i];
    const BodyKinematics& ka = k[static_cast<size_t>(p.a)];
    const BodyKinematics& kb = k[static_cast<size_t>(p.b)];
    const bool active = p.a == 0 ? kb.free : (ka.free || kb.free);
    if (!active) continue;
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
    track_reapproach(p, t, dv.norm(), spec_.report_distance_m);

    auto raise = [&](CollisionFlag f) {
      if (p.flags & f) return false;
      p.flags |= f;
      p.t_flag_s[static_cast<int>(std::log2(static_cast<double>(f)))] = t;
      return true;
    };
    if (p.surface_exact && d <= spec_.threshold_m && raise(kFlagGeometry)) {
      p.contact_point_m = 0.5 * (pa + pb);
      p.contact_point_eci_m = ref_pos + p.contact_point_m;
      p.contact_rel_vel_mps = dv;
      touched.push_back(static_cast<int>(i));
    }
    // the sphere checks start a grace period after the pair's first separation
    if (t - p.t_active_s >= spec_.sphere_grace_period_s) {
      if (dc < ga.radius_m + gb.radius_m) raise(kFlagConstantSpheres);
      const double age_a = t - (p.a == 0 || !ka.free ? p.t_active_s : ka.t_free_s);
      const double age_b = t - (!kb.free ? p.t_active_s : kb.t_free_s);
      // the growing spheres bound the short term (the paper's first orbit): each grows until
      // its body is sphere_growth_cap_s old, and the pair is checked while one of the two is
      // younger than that; past it the re-approaches' exact distances judge the pair
      const double cap = spec_.sphere_growth_cap_s;
      if (std::min(age_a, age_b) < cap) {
        const double grown = ga.radius_m + gb.radius_m +
                             spec_.sphere_growth_mps * (std::min(age_a, cap) + std::min(age_b, cap));
        if (dc < grown) raise(kFlagGrowingSpheres);
      }
    }
    // close fly-by: approach then recession below the fly-by distance, nothing else flagged
    if (rdot_prev < 0.0 && rdot >= 0.0 && dc < spec_.flyby_distance_m &&
        !(p.flags & (kFlagGeometry | kFlagConstantSpheres | kFlagGrowingSpheres))) {
      double t_min = t;
      const double refined = refine ? refine(p.a, p.b, t_min) : d;
      if (refined < p.flyby_min_m) p.flyby_min_m = refined, p.t_flyby_s = t_min;
      raise(kFlagFlyby);
      if (refined < p.min_surface_m) p.min_surface_m = refined, p.t_min_surface_s = t_min;
    }
    // conservative advancement: no contact sooner than (distance - threshold) / closing bound
    const double closing =
        dv.norm() + ka.rate_eci_radps.norm() * ga.radius_m + kb.rate_eci_radps.norm() * gb.radius_m;
    if (d > spec_.threshold_m && closing > 0.0)
      safe_step_s_ = std::min(safe_step_s_, (d - spec_.threshold_m) / closing);
  }
  return touched;
}

}  // namespace mast
