#include "report/decimate.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mast::report {

std::vector<std::size_t> decimate_indices(std::size_t n, const std::vector<std::size_t>& must_keep,
                                          const InterpolationError& err) {
  if (n == 0) return {};
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  for (std::size_t k : must_keep)
    if (k < n) keep[k] = 1;
  std::vector<std::size_t> anchors;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) anchors.push_back(k);
  // Ramer-Douglas-Peucker within each span between consecutive anchors
  std::vector<std::pair<std::size_t, std::size_t>> stack;
  for (std::size_t a = 0; a + 1 < anchors.size(); ++a) {
    stack.emplace_back(anchors[a], anchors[a + 1]);
    while (!stack.empty()) {
      const auto [i, j] = stack.back();
      stack.pop_back();
      if (j <= i + 1) continue;
      double worst = 0.0;
      std::size_t worst_k = i;
      for (std::size_t k = i + 1; k < j; ++k) {
        const double e = err(i, k, j);
        // a NaN error (a broken sample) keeps the sample
        if (std::isnan(e)) {
          worst = 2.0, worst_k = k;
          break;
        }
        if (e > worst) worst = e, worst_k = k;
      }
      if (worst > 1.0) {
        keep[worst_k] = 1;
        stack.emplace_back(i, worst_k);
        stack.emplace_back(worst_k, j);
      }
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) out.push_back(k);
  return out;
}

namespace {

double fraction(const PoseTrack& tr, std::size_t i, std::size_t j, double t) {
  const double dt = tr.t_s[j] - tr.t_s[i];
  return dt > 0.0 ? (t - tr.t_s[i]) / dt : 0.0;
}

}  // namespace

Vec3 interpolate_position(const PoseTrack& tr, std::size_t i, std::size_t j, double t_s) {
  const double u = fraction(tr, i, j, t_s);
  return tr.pos_m[i] + u * (tr.pos_m[j] - tr.pos_m[i]);
}

Quat interpolate_quat(const PoseTrack& tr, std::size_t i, std::size_t j, double t_s) {
  // Eigen's slerp takes the shorter arc
  return tr.quat[i].slerp(fraction(tr, i, j, t_s), tr.quat[j]).normalized();
}

double angle_between(const Quat& a, const Quat& b) {
  const double d = std::min(1.0, std::abs(a.normalized().dot(b.normalized())));
  return 2.0 * std::acos(d);
}

std::vector<std::size_t> decimate_pose_track(const PoseTrack& tr, const PoseTolerance& tol,
                                             const std::vector<std::size_t>& must_keep) {
  const double inv_pos = 1.0 / tol.pos_m, inv_ang = 1.0 / tol.angle_rad;
  return decimate_indices(tr.t_s.size(), must_keep, [&](std::size_t i, std::size_t k, std::size_t j) {
    const double t = tr.t_s[k];
    const double ep = (interpolate_position(tr, i, j, t) - tr.pos_m[k]).norm() * inv_pos;
    const double ea = angle_between(interpolate_quat(tr, i, j, t), tr.quat[k]) * inv_ang;
    return std::max(ep, ea);
  });
}

void add_samples_around(const std::vector<double>& t_s, double t, int neighbours,
                        std::vector<std::size_t>& out) {
  if (t_s.empty() || !std::isfinite(t)) return;
  // first sample at or after t, and the last at or before it
  const auto hi = std::lower_bound(t_s.begin(), t_s.end(), t);
  const auto n = static_cast<std::ptrdiff_t>(t_s.size());
  std::ptrdiff_t after = hi - t_s.begin();
  std::ptrdiff_t before = (after < n && t_s[static_cast<std::size_t>(after)] == t) ? after : after - 1;
  const std::ptrdiff_t from = std::max<std::ptrdiff_t>(0, std::min(before, after) - neighbours);
  const std::ptrdiff_t to = std::min<std::ptrdiff_t>(n - 1, std::max(before, after) + neighbours);
  for (std::ptrdiff_t k = from; k <= to; ++k) out.push_back(static_cast<std::size_t>(k));
}

}  // namespace mast::report
