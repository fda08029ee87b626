#pragma once
// Triangles of the convex hull of a point set, for drawing convex-hull shapes in the report.

#include <array>
#include <vector>

#include "core/types.hpp"

namespace mast::report {

/// The hull's faces as triangles of point indices, counter-clockwise seen from outside (the
/// outward normal is (b - a) x (c - a)). Coplanar points on a face are fanned from its 2D hull.
/// Brute force over point triples, meant for the few dozen points of a scenario's hull; empty
/// for fewer than 4 points or a flat set.
std::vector<std::array<int, 3>> convex_hull_triangles(const std::vector<Vec3>& points);

}  // namespace mast::report
