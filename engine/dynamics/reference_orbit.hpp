#pragma once
// The reference orbit of the relative (Encke) frame: a free-falling point propagated with RK4
// under the scenario's gravity field. Bodies keep their translational state relative to it.

#include <vector>

#include "core/orbital_elements.hpp"
#include "environment/gravity.hpp"

namespace mast {

class ReferenceOrbit {
 public:
  /// max_dt_s: the largest RK4 step of the reference, s (typical 0.5).
  ReferenceOrbit(GravityField gravity, double max_dt_s);

  /// Puts the reference point at an ECI state at time t_s.
  void reset(double t_s, const CartesianState& eci);
  /// Propagates to t_s (> time_s()) in RK4 steps of at most max_dt_s, landing exactly on t_s;
  /// the nodes of this interval and of the one before it stay available to position_at() (the
  /// fly-by refinement re-reads the step before the last).
  void advance_to(double t_s);
  /// Moves the reference point by (dpos_m, dvel_mps) at the current time (rectification).
  void shift(const Vec3& dpos_m, const Vec3& dvel_mps);

  double time_s() const { return nodes_.back().t_s; }
  /// ECI state at the current time.
  CartesianState state() const { return {nodes_.back().pos_m, nodes_.back().vel_mps}; }
  /// ECI position at a time inside the last two advanced intervals (quintic Hermite on the RK4
  /// nodes, error far below the RK4 error itself), m.
  Vec3 position_at(double t_s) const;
  /// ECI velocity at a time inside the last advanced interval (the derivative of the same
  /// Hermite), m/s.
  Vec3 velocity_at(double t_s) const;
  const GravityField& gravity() const { return gravity_; }

 private:
  struct Node {
    double t_s;
    Vec3 pos_m, vel_mps, acc_mps2;
  };
  Node make_node(double t_s, const Vec3& pos, const Vec3& vel) const;
  // the index of the node that ends the segment holding t_s (nodes_.size() >= 2)
  size_t segment_end(double t_s) const;

  GravityField gravity_;
  double max_dt_s_;
  // nodes_[0] = start of the interval before the last, nodes_[last_start_] = start of the
  // last, back() = now
  std::vector<Node> nodes_;
  size_t last_start_ = 0;
};

}  // namespace mast
