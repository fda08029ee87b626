#pragma once
// Decimation of sampled trajectories for the visual report (docs/report.md): drop the samples
// that the page's interpolation (linear for positions, slerp for orientations) reproduces
// within a tolerance, and always keep the samples that must not be lost (the close
// approaches, the events, the first and the last).

#include <cstddef>
#include <functional>
#include <vector>

#include "core/types.hpp"

namespace mast::report {

/// The normalised error of sample k when it is interpolated between samples i < k < j
/// (1 = exactly at the tolerance).
using InterpolationError = std::function<double(std::size_t i, std::size_t k, std::size_t j)>;

/// Indices of the samples to keep out of n, sorted, without duplicates: 0, n - 1, every index
/// of must_keep (< n), and enough others that every dropped sample k between kept neighbours
/// i < k < j has err(i, k, j) <= 1 (Ramer-Douglas-Peucker between consecutive must-keep
/// samples: the worst sample of a span is kept and the span split there).
std::vector<std::size_t> decimate_indices(std::size_t n, const std::vector<std::size_t>& must_keep,
                                          const InterpolationError& err);

/// A pose sampled in time: CoG position and orientation (both in one frame).
struct PoseTrack {
  std::vector<double> t_s;
  std::vector<Vec3> pos_m;
  std::vector<Quat> quat;
};

/// Tolerances of the pose interpolation.
struct PoseTolerance {
  /// Position, m. Typical 0.01.
  double pos_m = 0.01;
  /// Orientation, rad. Typical 0.2 deg.
  double angle_rad = 0.2 * kDegToRad;
};

/// Linear interpolation of the position between samples i and j at time t.
Vec3 interpolate_position(const PoseTrack& tr, std::size_t i, std::size_t j, double t_s);
/// Spherical linear interpolation of the orientation between samples i and j at time t (the
/// shorter arc, as the page does).
Quat interpolate_quat(const PoseTrack& tr, std::size_t i, std::size_t j, double t_s);
/// Rotation angle between two orientations, rad, in [0, pi].
double angle_between(const Quat& a, const Quat& b);

/// decimate_indices for a pose track: err = max(position error / tol.pos_m, angle error /
/// tol.angle_rad).
std::vector<std::size_t> decimate_pose_track(const PoseTrack& tr, const PoseTolerance& tol,
                                             const std::vector<std::size_t>& must_keep);

/// Adds to out the indices of the samples around time t_s: the last sample at or before t_s
/// and the first at or after it, and `neighbours` more on each side. t_s must be sorted
/// ascending.
void add_samples_around(const std::vector<double>& t_s, double t, int neighbours,
                        std::vector<std::size_t>& out);

}  // namespace mast::report
