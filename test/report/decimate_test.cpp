// Decimation of the report's trajectories (engine/report/decimate.hpp): the kept samples
// reproduce every dropped one within the tolerance, and the must-keep samples (close
// approaches, events) survive even where interpolation alone would drop them.

#include "report/decimate.hpp"

#include <doctest/doctest.h>

#include <cmath>

namespace {

using namespace mast;
using namespace mast::report;

// the interpolation error of every sample between its kept neighbours, computed here from
// the definitions (lerp, and the rotation angle of the slerp residual) rather than with the
// library's own helpers
struct Worst {
  double pos_m = 0.0, angle_rad = 0.0;
};
Worst worst_error(const PoseTrack& tr, const std::vector<std::size_t>& keep) {
  Worst w;
  for (std::size_t n = 0; n + 1 < keep.size(); ++n) {
    const std::size_t i = keep[n], j = keep[n + 1];
    for (std::size_t k = i + 1; k < j; ++k) {
      const double u = (tr.t_s[k] - tr.t_s[i]) / (tr.t_s[j] - tr.t_s[i]);
      const Vec3 p = (1.0 - u) * tr.pos_m[i] + u * tr.pos_m[j];
      w.pos_m = std::max(w.pos_m, (p - tr.pos_m[k]).norm());
      // slerp by the rotation vector of q_i^-1 q_j (the shorter arc)
      Quat d = tr.quat[i].conjugate() * tr.quat[j];
      if (d.w() < 0) d.coeffs() = -d.coeffs();
      const Eigen::AngleAxisd aa(d);
      const Quat q = tr.quat[i] * Quat(Eigen::AngleAxisd(u * aa.angle(), aa.axis()));
      const Eigen::AngleAxisd res(q.conjugate() * tr.quat[k]);
      w.angle_rad = std::max(w.angle_rad, std::min(res.angle(), 2 * kPi - res.angle()));
    }
  }
  return w;
}

bool contains(const std::vector<std::size_t>& v, std::size_t k) {
  return std::find(v.begin(), v.end(), k) != v.end();
}

}  // namespace

TEST_CASE("decimate_indices keeps the ends, the must-keep samples and nothing a line reproduces") {
  // samples of a straight line: only the ends and the must-keep ones remain
  const std::size_t n = 101;
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k) y[k] = 3.0 * static_cast<double>(k) + 1.0;
  auto err = [&](std::size_t i, std::size_t k, std::size_t j) {
    const double u = double(k - i) / double(j - i);
    return std::abs(y[i] + u * (y[j] - y[i]) - y[k]) / 1e-9;
  };
  CHECK(decimate_indices(n, {}, err) == std::vector<std::size_t>{0, 100});
  CHECK(decimate_indices(n, {40, 7, 40, 500}, err) == std::vector<std::size_t>{0, 7, 40, 100});
  CHECK(decimate_indices(1, {}, err) == std::vector<std::size_t>{0});
  CHECK(decimate_indices(0, {}, err).empty());
  // a kink at 60 is kept
  y[60] += 5.0;
  const auto keep = decimate_indices(n, {}, err);
  CHECK(contains(keep, 60));
  // a NaN sample is kept rather than interpolated over
  y[30] = std::nan("");
  CHECK(contains(decimate_indices(n, {}, [&](std::size_t i, std::size_t k, std::size_t j) {
    const double u = double(k - i) / double(j - i);
    return std::abs(y[i] + u * (y[j] - y[i]) - y[k]);
  }), 30));
}

TEST_CASE("pose decimation: every dropped sample is within the tolerance, and most are dropped") {
  // a body on a slow circle (relative motion) while spinning at 3 deg/s about a tilted axis
  PoseTrack tr;
  const Vec3 axis = Vec3(0.3, -0.2, 1.0).normalized();
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.5 * k;
    tr.t_s.push_back(t);
    const double a = 2e-3 * t;
    tr.pos_m.push_back(Vec3(40.0 * std::cos(a), 40.0 * std::sin(a), 0.01 * t));
    tr.quat.push_back(Quat(Eigen::AngleAxisd(3.0 * kDegToRad * t, axis)));
  }
  for (double tol_m : {0.001, 0.01, 0.1}) {
    const PoseTolerance tol{tol_m, 0.2 * kDegToRad};
    const auto keep = decimate_pose_track(tr, tol, {});
    const Worst w = worst_error(tr, keep);
    CAPTURE(tol_m);
    CHECK(w.pos_m <= tol.pos_m * (1 + 1e-9));
    CHECK(w.angle_rad <= tol.angle_rad * (1 + 1e-6));
    CHECK(keep.size() < tr.t_s.size() / 4);
    // a chord of the circle deviates by R (1 - cos(da/2)) ~ R da^2 / 8: at least as many
    // spans as that bound allows
    const double span_rad = 2.0 * std::sqrt(2.0 * tol_m / 40.0);
    CHECK(static_cast<double>(keep.size() - 1) >= 2e-3 * 1000.0 / span_rad * 0.9);
  }
  // a spin alone: slerp reproduces a constant rate exactly as long as each span turns less
  // than half a revolution: 3000 deg need at least 17 spans; the splits at the worst sample
  // are not optimal, but stay within twice that
  PoseTrack spin = tr;
  for (auto& p : spin.pos_m) p = Vec3::Zero();
  const auto keep = decimate_pose_track(spin, PoseTolerance{}, {});
  CHECK(worst_error(spin, keep).angle_rad <= PoseTolerance{}.angle_rad * (1 + 1e-6));
  CHECK(keep.size() - 1 >= 17);
  CHECK(keep.size() - 1 <= 34);
}

TEST_CASE("a close approach on a straight pass is kept only through the must-keep samples") {
  // payload passing the stage in a straight line at 0.3 m/s with a 0.2 m miss distance at
  // t = 100.25 s (between samples): linear interpolation reproduces the line, so without
  // the must-keep samples the closest samples go
  PoseTrack tr;
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.5 * k;
    tr.t_s.push_back(t);
    tr.pos_m.push_back(Vec3(0.3 * (t - 100.25), 0.2, 0.0));
    tr.quat.push_back(Quat::Identity());
  }
  const auto plain = decimate_pose_track(tr, PoseTolerance{}, {});
  CHECK(plain == std::vector<std::size_t>{0, 400});
  std::vector<std::size_t> must;
  add_samples_around(tr.t_s, 100.25, 1, must);
  CHECK(must == std::vector<std::size_t>{199, 200, 201, 202});
  const auto keep = decimate_pose_track(tr, PoseTolerance{}, must);
  for (std::size_t k : {199u, 200u, 201u, 202u}) CHECK(contains(keep, k));
  // the closest kept sample is the true closest sample
  double best = 1e9;
  for (std::size_t k : keep) best = std::min(best, tr.pos_m[k].norm());
  double truth = 1e9;
  for (const Vec3& p : tr.pos_m) truth = std::min(truth, p.norm());
  CHECK(best == truth);
}

TEST_CASE("add_samples_around brackets a time, clamps at the ends and takes an exact hit once") {
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0, 4.0};
  std::vector<std::size_t> out;
  add_samples_around(t, 2.0, 0, out);
  CHECK(out == std::vector<std::size_t>{2});
  out.clear();
  add_samples_around(t, 2.5, 0, out);
  CHECK(out == std::vector<std::size_t>{2, 3});
  out.clear();
  add_samples_around(t, 0.2, 2, out);
  CHECK(out == std::vector<std::size_t>{0, 1, 2, 3});
  out.clear();
  add_samples_around(t, 9.0, 1, out);
  CHECK(out == std::vector<std::size_t>{3, 4});
  out.clear();
  add_samples_around(t, -1.0, 1, out);
  CHECK(out == std::vector<std::size_t>{0, 1});
  out.clear();
  add_samples_around(t, std::numeric_limits<double>::infinity(), 1, out);
  CHECK(out.empty());
}

TEST_CASE("angle_between and the interpolation helpers") {
  const Quat a = Quat::Identity();
  const Quat b(Eigen::AngleAxisd(30 * kDegToRad, Vec3::UnitX()));
  CHECK(angle_between(a, b) == doctest::Approx(30 * kDegToRad).epsilon(1e-12));
  // q and -q are one orientation
  Quat nb = b;
  nb.coeffs() = -nb.coeffs();
  CHECK(angle_between(b, nb) == doctest::Approx(0.0).epsilon(1e-7));
  PoseTrack tr;
  tr.t_s = {0.0, 10.0};
  tr.pos_m = {Vec3(0, 0, 0), Vec3(10, -20, 4)};
  tr.quat = {a, b};
  CHECK((interpolate_position(tr, 0, 1, 2.5) - Vec3(2.5, -5, 1)).norm() < 1e-12);
  CHECK(angle_between(interpolate_quat(tr, 0, 1, 5.0),
                      Quat(Eigen::AngleAxisd(15 * kDegToRad, Vec3::UnitX()))) < 1e-9);
}
