// What the coupled and iterative-decoupled baselines share with the decoupled
// method: the targets' parameterization, the knots and the IK-seeded initial
// control points, and Ipopt's settings for their outer loop.
#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include "baselines/baselines.hpp"
#include "optim/nlp.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "spline/bspline.hpp"
#include "timing/timing_problem.hpp"

namespace sketchmimic::baselines {

struct Setup {
  std::vector<MimicTarget> targets;
  SketchParameterization param;
  BSplineBasis basis;
  Eigen::MatrixXd initial;   ///< IK-seeded control points (n_cp x nq).
  SketchTiming timing;       ///< On options.segments segments.
};

/// Validates the options and the targets and builds the shared setup.
Expected<Setup> MakeSetup(const RobotModel& model, const std::vector<MimicTarget>& targets,
                          const BaselineOptions& options);


/// The result for a path and its timing, with the same metrics and dense check as every method.
BaselineResult Finish(const RobotModel& model, const Setup& setup, const JointPath& path, const TimeScaling& scaling,
                      bool torque);

/// Ipopt's settings for the outer loop (L-BFGS, adaptive barrier, the budget).
NlpOptions OuterOptions(const BaselineOptions& options);

inline double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace sketchmimic::baselines
