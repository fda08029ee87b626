// Bounds on the work a valid scenario may ask for, beyond the per-body limits: every monitored
// pair of bodies compares each shape of one with each shape of the other whenever the two are
// close (or within the report distance), so the product of shape counts over the pairs is
// bounded. 1000 free payloads of 64 spheres each (2e9 shape pairs) ran for hours.

#include <algorithm>
#include <string>

#include "scenario/assembly.hpp"
#include "scenario/validate.hpp"

namespace mast::detail {

double monitored_shape_pairs(const Scenario& sc) {
  // a body without shapes is a point: one "shape"
  auto count = [](std::size_t n) { return static_cast<double>(std::max<std::size_t>(n, 1)); };
  const double stage = count(upper_stage_shapes(sc).size());
  double total = 0.0, squares = 0.0;
  for (const PayloadSpec& p : sc.payloads) {
    const double n = count(p.shapes.size());
    total += n;
    squares += n * n;
  }
  // every payload against the upper stage, and every pair of payloads
  return stage * total + 0.5 * (total * total - squares);
}

void check_work_bounds(const Scenario& sc, Diagnostics& diag) {
  const double pairs = monitored_shape_pairs(sc);
  if (pairs <= kMaxMonitoredShapePairs) return;
  diag.add("/payloads", "the monitored pairs of bodies would compare " + format_number(pairs) +
                            " pairs of shapes (at most " + format_number(kMaxMonitoredShapePairs) +
                            " are allowed: each close pair compares every shape of one body "
                            "with every shape of the other); use fewer shapes per body or fewer "
                            "payloads");
}

}  // namespace mast::detail
