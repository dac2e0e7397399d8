// The decoupled pipeline (paper IV): stage 1 fits the path, stage 2 times it,
// q(t) = p(s(t)). Keeps what it computed so that re-tuning is cheap:
//  * only beta or gamma changed: stage 2 re-runs from its previous solution;
//  * alpha changed: stage 1 re-runs from the previous control points;
//  * anything else: a full solve.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "geometric/path_fit.hpp"
#include "robot/robot_model.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/sketch.hpp"
#include "timing/time_optimizer.hpp"

namespace sketchmimic {

/// One mimicked (point, sketch) pair.
struct SketchTarget {
  RobotPoint point;
  Sketch sketch;
  double weight = 1.0;
};

struct SolveOptions {
  GeometricOptions geometric;  ///< alpha, control points, knots, IK seeds.
  TimingOptions timing;        ///< beta, gamma, segments, torque limits, dense check.
};

/// The paper's metrics plus the dense-check ratios and solve times.
struct SolveMetrics {
  double geometric_mse = 0.0;  ///< eq. 3: integral of ||FK(q(t_q(s))) - x(t_x(s))||^2 ds (m^2; weighted mean over points).
  double temporal_mse = 0.0;   ///< eq. 4: integral of (t_q(s) - t_x(s) t_f / T_f)^2 ds (s^2).
  double duration = 0.0;       ///< t_f (s).
  double sketch_duration = 0.0;///< T_f (s).
  LimitRatios ratios;          ///< Worst |value| / limit when re-sampled at 1 kHz.
  bool feasible = false;
  bool torque_checked = false;
  double geometric_ms = 0.0, timing_ms = 0.0, total_ms = 0.0;
  int geometric_iterations = 0, timing_iterations = 0;
  int timing_refinements = 0;
  bool geometric_warm = false, timing_warm = false;
  std::string geometric_status, timing_status;
  std::vector<std::string> warnings;  ///< E.g. a sketch mostly out of reach.  ///< Each stage's solver status (e.g. "solved", "iteration_limit").
};

struct SolveResult {
  Trajectory trajectory;
  SolveMetrics metrics;
};

class SketchSolver {
 public:
  /// Validates the targets and builds the common sketch parameterization.
  static Expected<std::unique_ptr<SketchSolver>> Create(std::shared_ptr<const RobotModel> model,
                                                        std::vector<SketchTarget> targets);

  /// Solves, reusing earlier work where the options allow (see above).
  Expected<SolveResult> Solve(const SolveOptions& options, const ProgressCallback& progress = {},
                              const StopToken& stop = {});
  /// Drops cached stages: the next Solve is a full solve.
  void Reset();

  const RobotModel& model() const { return *model_; }
  const SketchParameterization& parameterization() const { return param_; }
  const std::vector<SketchTarget>& targets() const { return targets_; }
  const std::vector<PathTarget>& path_targets() const { return path_targets_; }

 private:
  SketchSolver(std::shared_ptr<const RobotModel> model, std::vector<SketchTarget> targets,
               SketchParameterization param);
  Expected<SolveResult> Finish(const SolveOptions& options, const JointPath& path, const TimingResult& timing);

  std::shared_ptr<const RobotModel> model_;
  std::vector<SketchTarget> targets_;
  std::vector<PathTarget> path_targets_;
  SketchParameterization param_;
  // Cache of the last solve.
  std::unique_ptr<GeometricOptions> last_geometric_;
  std::unique_ptr<TimingOptions> last_timing_;
  std::unique_ptr<GeometricResult> geometric_;
  std::unique_ptr<TimingSolver> timing_solver_;
  double geometric_mse_ = 0.0;  ///< Metric of the cached path.
};

/// The sketch timing along s for a K-segment time scaling.
SketchTiming MakeSketchTiming(const SketchParameterization& param, int segments);

/// Metrics of a trajectory against sketches (used by every method and `check`).
SolveMetrics ComputeMetrics(const RobotModel& model, const std::vector<PathTarget>& targets,
                            const SketchParameterization& param, const Trajectory& trajectory, bool check_torque,
                            double tolerance);

}  // namespace sketchmimic
