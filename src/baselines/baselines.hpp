// Baselines from the paper's comparison (section V), on the same problem the
// decoupled method solves:
//
//  * iterative decoupled (eq. 10): min over control points P of
//    f_g(P) + min over the timing of (beta f_t + gamma t_f); the inner problem
//    is stage 2 (our solvers) and the outer gradient of its optimal value is
//    taken by finite differences; Ipopt (L-BFGS) runs the outer loop;
//  * coupled (eq. 9): control points and path speeds optimized together by
//    Ipopt, the limits as nonlinear constraints at the time grid's nodes and
//    segment midpoints (derivatives in P by finite differences, L-BFGS Hessian).
//    Between those points the limits can break; the executable result keeps
//    the coupled path and re-times it with stage 2 (1 kHz check), and the raw
//    coupled timing's metrics are reported beside it.
//
// Both start from the decoupled method's initial path (same knots, IK-seeded
// control points), as in the paper's Fig. 5, and stop at an iteration or time
// budget. Their results are plain Trajectories, checked like any other.
#pragma once

#include <memory>
#include <vector>

#include "core/progress.hpp"
#include "optim/nlp.hpp"
#include "sketch/target.hpp"
#include "solve/metrics.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

struct BaselineOptions {
  double beta = 1.0, gamma = 0.01;
  int control_points = 0;     ///< 0: AutomaticControlPoints (geometric/resolution.hpp).
  int segments = 60;          ///< Time grid (kept small: these methods are slow).
  int max_iterations = 200;   ///< Outer (Ipopt) iterations.
  double max_seconds = 120.0;
  bool torque_limits = true;
};

struct BaselineResult {
  Trajectory trajectory;
  SolveMetrics metrics;       ///< Same metrics and dense 1 kHz check as the decoupled method.
  SolveMetrics uncertified;   ///< Coupled: its own timing, limits only at collocation points.
  double compute_ms = 0.0;
  int iterations = 0;
  int evaluations = 0;        ///< Inner stage-2 solves (iterative) or constraint evaluations (coupled).
  NlpStatus status = NlpStatus::kNumericalFailure;  ///< How the outer Ipopt loop ended.
};

Expected<BaselineResult> SolveIterativeDecoupled(std::shared_ptr<const RobotModel> model,
                                                 const std::vector<MimicTarget>& targets,
                                                 const BaselineOptions& options, const ProgressCallback& progress = {},
                                                 const StopToken& stop = {});

Expected<BaselineResult> SolveCoupled(std::shared_ptr<const RobotModel> model, const std::vector<MimicTarget>& targets,
                                      const BaselineOptions& options, const ProgressCallback& progress = {},
                                      const StopToken& stop = {});

}  // namespace sketchmimic
