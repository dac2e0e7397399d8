// One round of the stage-2 solve on the current rows, by each strategy:
//  * beta = 0: reachability (exact for the discretized problem);
//  * beta > 0: the banded barrier method (optim/barrier_solver.hpp);
//  * either weights: Ipopt in the paper's variables (the cross-check).
// A round returns the scaled squared speeds y at nodes 1..K-1 and updates the
// warm start that the next round (after refinement) or re-tune starts from.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "optim/nlp.hpp"
#include "timing/constraint_rows.hpp"
#include "timing/reachability.hpp"
#include "timing/timing_problem.hpp"

namespace sketchmimic {

/// What a solve leaves for the next one to start from.
struct TimingWarmStart {
  bool valid = false;         ///< A previous solution is held.
  bool ipopt_temporal = false;///< It came from Ipopt with beta > 0 (point.x holds the node times too).
  NlpPoint point;             ///< x: scaled speeds v = sqrt(y) at nodes 1..K-1 (then times); Ipopt's duals.
  Eigen::VectorXd barrier_z;  ///< The barrier method's multipliers ...
  size_t barrier_rows = 0;    ///< ... over this many rows.
};

struct TimingRound {
  Eigen::VectorXd y;          ///< Scaled squared path speeds at nodes 1..K-1.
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

Expected<TimingRound> SolveTimeOptimalRound(const TimingRows& rows, Reachability& reach, const RoundSettings& settings,
                                            TimingWarmStart& warm, const ProgressCallback& progress,
                                            const StopToken& stop);

Expected<TimingRound> SolveBarrierRound(const TimingRows& rows, Reachability& reach, const SketchTiming& timing,
                                        const RoundSettings& settings, TimingWarmStart& warm,
                                        const ProgressCallback& progress, const StopToken& stop);

Expected<TimingRound> SolveIpoptRound(const TimingRows& rows, Reachability& reach, const SketchTiming& timing,
                                      const RoundSettings& settings, TimingWarmStart& warm,
                                      const ProgressCallback& progress, const StopToken& stop);

/// The paper's initial guess (the sketch's own speed, sd_i = 1 / t_x'(s_i)),
/// slowed uniformly if the robot cannot keep the sketch's tempo, then pulled
/// into the feasible set by a forward pass.
Eigen::VectorXd SketchTimingGuess(const TimingRows& rows, Reachability& reach, const SketchTiming& timing);

}  // namespace sketchmimic
