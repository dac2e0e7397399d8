// Time-optimal time scaling by reachability (TOPP-RA style) on the rows of
// timing/constraints/piecewise_rows.hpp: a backward pass finds at every node
// the largest squared speed from which rest at s = 1 stays reachable (the
// controllable set), a forward pass then takes each node as close to a guess
// as the previous node and the controllable set allow, in O(K). With an
// infinite guess that is a feasible profile, but the optimum of the
// discretized problem only where its rows have the lattice property (the
// largest of two feasible profiles is feasible). A row inside a segment bounds
// both of its nodes' speeds from above at once, which breaks it: the greedy
// profile took 0.60 % longer than Ipopt's optimum of the same rows on planar4
// and 0.056 % on the TX90L (tests/timing/round_solver_test.cpp).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/status.hpp"
#include "timing/constraints/piecewise_rows.hpp"

namespace sketchmimic {

class Reachability {
 public:
  /// Works on `rows`, which must outlive it; rows added later are picked up.
  explicit Reachability(const PiecewiseRows& rows) : rows_(&rows) {}

  /// Each y_i as close to guess_i as feasibility allows (K - 1 entries).
  Eigen::VectorXd ForwardPass(const Eigen::VectorXd& guess);
  /// The time-optimal profile: ForwardPass with an infinite guess.
  Eigen::VectorXd TimeOptimal();

 private:
  void IndexRows();
  void ComputeControllable();
  double LargestFeasible(int segment, double cap, double hi) const;
  std::pair<double, double> NextInterval(int segment, double y_prev, double cap) const;

  const PiecewiseRows* rows_;
  std::vector<std::vector<int>> segment_rows_;  // rows of each segment (rebuilt when rows change)
  std::vector<double> controllable_;           // largest y_i from which rest at s = 1 is reachable
  size_t rows_indexed_ = 0;
  size_t controllable_rows_ = 0;  // how many rows controllable_ was computed with (rows are only ever added)
  bool controllable_valid_ = false;
};

/// Refuses paths the limits make absurdly slow: kInfeasible when the fastest
/// feasible profile y (scaled by t_ref) takes longer than max_duration seconds,
/// or cannot move at all somewhere.
Status CheckMinimumDuration(const Eigen::VectorXd& fastest, double t_ref, double max_duration);

}  // namespace sketchmimic
