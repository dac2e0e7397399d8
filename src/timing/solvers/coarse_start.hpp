// A cold start for the jerk-limited solve from the same problem on coarser
// grids (a coarse-to-fine continuation).
//
// The interior-point method (optim/segment_barrier.hpp) takes 40-70
// iterations from a cold start on a fine grid: most of them walk the profile
// from the start guess to the optimum's shape while terms join one by one.
// On a grid kCoarseFactor times coarser each iteration costs that much less,
// and the coarse optimum, resampled, is a start next to the fine one: the
// fine solve then starts with a small barrier weight and takes the 10-20
// iterations of a re-tune. The coarse problem is itself started from a
// coarser one while that still has kMinCoarseSegments segments.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "spline/bspline.hpp"
#include "timing/constraints/smooth_terms.hpp"
#include "timing/solvers/round_solver.hpp"
#include "timing/timing_problem.hpp"

namespace sketchmimic {

/// Each coarser grid has this many times fewer segments ...
inline constexpr int kCoarseFactor = 4;
/// ... and is used only while it keeps at least this many.
inline constexpr int kMinCoarseSegments = 40;

/// The segments of the next coarser grid for a grid of `segments`, or 0 if none.
int CoarserSegments(int segments);

/// Values given at the K + 1 nodes of a uniform grid, interpolated linearly
/// at the `segments` + 1 nodes of another.
std::vector<double> ResampleNodes(const std::vector<double>& values, int segments);

/// The free parameters on `to` of the profile `v` on `from` (both scaled by
/// the same t_ref): each coefficient x - x'' h^2 / 8 of the profile at the
/// middle of its segment, which on a nested grid is the coarse profile
/// itself (the end patches' from their inner node).
Eigen::VectorXd ResampleProfile(const SmoothTerms& from, const Eigen::VectorXd& v, const SmoothTerms& to);

/// What the fine grid's problem is besides its rows (which give its
/// segments and time unit): the path and limits, and what it mimics.
struct FineProblem {
  std::shared_ptr<const RobotModel> model;
  const JointPath* path = nullptr;
  bool torque = false;
  std::vector<double> speed_cap;  ///< At the K + 1 nodes (tempo "sketch"); empty: none.
  const SketchTiming* timing = nullptr;
};

struct CoarseStart {
  Eigen::VectorXd v;   ///< Free parameters on the fine grid (scaled).
  int iterations = 0;  ///< The coarse solves' iterations, all levels.
};

/// Solves the problem on the coarser grids, from `node_guess` (the fine
/// grid's start guess: scaled squared speeds at its nodes 1..K-1), and
/// returns the finest coarse solution resampled onto the fine grid.
/// kNotFound where the grid is too coarse to have a coarser one.
Expected<CoarseStart> SolveOnCoarserGrids(const FineProblem& fine, const SmoothTerms& fine_rows,
                                          const Eigen::VectorXd& node_guess, const RoundSettings& settings,
                                          const StopToken& stop);

}  // namespace sketchmimic
