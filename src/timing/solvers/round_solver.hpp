// The one interface of stage 2's solvers: a round solves the time scaling on
// the constraints placed so far; TimingSolver (timing/time_optimizer.hpp)
// then checks the result densely, adds constraint points where it broke a
// limit, and runs another round, warm-started from this one.
//
// Two implementations, one per discretization of the limits:
//  * PiecewiseRounds (solvers/piecewise_rounds.hpp): the paper's
//    piecewise-linear scaling on constraints/piecewise_rows.hpp, by
//    reachability (beta = 0), the banded barrier method (beta > 0) or Ipopt
//    (the cross-check);
//  * SmoothRounds (solvers/smooth_rounds.hpp): the jerk-limited scaling on
//    constraints/smooth_terms.hpp, by the segment interior-point method
//    (started from coarser grids) or Ipopt (the cross-check, beta = 0).
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "timing/constraints/path_constraints.hpp"
#include "timing/scaling/time_scaling.hpp"
#include "timing/timing_problem.hpp"

namespace sketchmimic {

/// What a round returns.
struct TimingRound {
  Eigen::VectorXd y;          ///< The round's variables (scaled squared speeds, or the smooth profile's parameters).
  int iterations = 0;
  TimingStatus status = TimingStatus::kConverged;
  std::string detail;         ///< One line for traces (variables, rows, iterations).
};

/// The weights and the settings a round needs.
struct RoundSettings {
  double beta = 0.0, gamma = 1.0;
  int round = 0;                   ///< Refinement round (labels progress reports).
  int max_iterations = 500;
  double objective_tolerance = 1e-4;
  double max_duration = 3600.0;    ///< Refuse paths whose fastest timing is longer (s).
};

class RoundSolver {
 public:
  virtual ~RoundSolver() = default;
  /// Solves on the current constraints, from the previous round's solution
  /// when there is one (ResetWarmStart forgets it).
  virtual Expected<TimingRound> Solve(const RoundSettings& settings, const ProgressCallback& progress,
                                      const StopToken& stop) = 0;
  /// The constraints the rounds hold (refinement adds points to them).
  virtual PathConstraints& constraints() = 0;
  /// Rows or terms in the problem now.
  virtual int num_constraints() const = 0;
  /// The time scaling of a round's variables.
  virtual TimeScaling Scaling(const Eigen::VectorXd& y) const = 0;
  virtual void ResetWarmStart() = 0;
};

}  // namespace sketchmimic
