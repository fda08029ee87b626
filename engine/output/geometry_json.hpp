#pragma once
// geometry.json: what a run's bodies look like, for the visual report (docs/report.md). Per
// body: name, role, CoG in the body frame, collision-sphere radius and every convex shape in
// the body frame (the upper stage's tagged with the part it belongs to: core, module or
// dispenser); and the collision settings the report's plots draw.

#include <string>

#include "sim/simulation.hpp"

namespace mast {

/// geometry.json of a simulation's bodies (valid at any time: geometry does not change).
std::string geometry_json(const Simulation& sim);

}  // namespace mast
