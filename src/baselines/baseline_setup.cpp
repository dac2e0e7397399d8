#include "baselines/baseline_setup.hpp"

#include <cmath>

#include "geometric/initial_path.hpp"
#include "geometric/resolution.hpp"
#include "solve/metrics.hpp"
#include "spline/knots.hpp"
#include "timing/time_optimizer.hpp"

namespace sketchmimic::baselines {

Expected<Setup> MakeSetup(const RobotModel& model, const std::vector<MimicTarget>& targets,
                          const BaselineOptions& options) {
  SM_RETURN_IF_ERROR(CheckPlannable(model));
  if (options.segments < 2 || options.segments > 2000) {
    return InvalidInput("the baselines need 2..2000 time segments, got " + std::to_string(options.segments));
  }
  if (options.control_points != 0 && (options.control_points < 4 || options.control_points > 200)) {
    return InvalidInput("the baselines need 4..200 control points, got " + std::to_string(options.control_points));
  }
  if (options.max_iterations < 1) return InvalidInput("max iterations must be >= 1");
  if (!(options.max_seconds > 0.0)) return InvalidInput("max seconds must be > 0");
  SM_RETURN_IF_ERROR(ValidateTimingWeights(options.beta, options.gamma));
  SM_RETURN_IF_ERROR(ValidateTargets(model, targets));
  auto param = ParameterizeTargets(targets);
  if (!param.ok()) return param.status();
  Setup s{targets, std::move(param).value(), {}, {}, {}};
  s.basis = CurvatureBasedBasis(s.param.curves(), options.control_points > 0 ? options.control_points
                                                                             : AutomaticControlPoints(s.targets));
  auto cp = InitialControlPoints(model, s.targets, s.param, s.basis, 4, 1);
  if (!cp.ok()) return cp.status();
  s.initial = *cp;
  s.timing = MakeSketchTiming(s.param, options.segments);
  return s;
}

BaselineResult Finish(const RobotModel& model, const Setup& setup, const JointPath& path, const TimeScaling& scaling,
                      bool torque) {
  BaselineResult r;
  r.trajectory = Trajectory{path, scaling};
  r.metrics = ComputeMetrics(model, setup.targets, setup.param, r.trajectory, torque, 1e-3);
  return r;
}

NlpOptions OuterOptions(const BaselineOptions& options) {
  NlpOptions o;
  o.max_iterations = options.max_iterations;
  o.max_seconds = options.max_seconds;
  o.tolerance = 1e-6;
  o.acceptable_tolerance = 1e-4;
  o.constraint_tolerance = 1e-6;
  o.use_exact_hessian = false;  // L-BFGS
  o.mu_strategy = "adaptive";
  return o;
}

}  // namespace sketchmimic::baselines
