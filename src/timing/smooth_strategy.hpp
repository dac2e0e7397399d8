// One round of the jerk-limited stage-2 solve on the current terms
// (timing/smooth_rows.hpp): the segment-structured interior-point method
// (optim/segment_barrier.hpp) for any weights, or Ipopt on the same problem
// for beta = 0 (the cross-check).
#pragma once

#include <Eigen/Core>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "timing/smooth_rows.hpp"
#include "timing/strategies.hpp"
#include "timing/timing_problem.hpp"

namespace sketchmimic {

/// What a jerk-limited solve leaves for the next one.
struct SmoothWarmStart {
  bool valid = false;
  Eigen::VectorXd v;  ///< Scaled free parameters of the profile.
  Eigen::VectorXd z;  ///< The interior-point method's multipliers (one per term when it ended).
};

/// A start for a first solve from a piecewise-linear profile (scaled squared
/// speeds at nodes 1..K-1 on the same grid and time unit): the smooth profile
/// through its segment midpoints (a round shrinks it until it holds every term).
Eigen::VectorXd SmoothStartFromNodes(const SmoothTimingRows& rows, const Eigen::VectorXd& node_y);

/// v scaled down (towards rest, where every term holds) until every term is
/// strictly positive, as little as it can. kInfeasible if even rest fails.
Expected<Eigen::VectorXd> ShrinkToInterior(const SmoothTimingRows& rows, Eigen::VectorXd v);

/// A round by the interior-point method; `cold_start` is used when `warm` is
/// not valid. Terms far from their limits are left inactive (rows.Activate)
/// until a solution comes near them: the result holds every term.
Expected<TimingRound> SolveSmoothRound(SmoothTimingRows& rows, const SketchTiming& timing,
                                       const RoundSettings& settings, const Eigen::VectorXd& cold_start,
                                       SmoothWarmStart& warm, const ProgressCallback& progress,
                                       const StopToken& stop);

/// The same round (beta = 0 only) by Ipopt with exact Hessians: the jerk
/// limits as the smooth constraints J / sqrt(x) -+ L(v) >= 0.
Expected<TimingRound> SolveSmoothIpoptRound(SmoothTimingRows& rows, const RoundSettings& settings,
                                            const Eigen::VectorXd& cold_start, SmoothWarmStart& warm,
                                            const ProgressCallback& progress, const StopToken& stop);

}  // namespace sketchmimic
