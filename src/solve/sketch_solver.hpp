// The decoupled pipeline (paper IV): stage 1 fits the path, stage 2 times it,
// q(t) = p(s(t)). Keeps what it computed so that re-tuning is cheap:
//  * only beta or gamma changed: stage 2 re-runs from its previous solution;
//  * alpha changed: stage 1 re-runs from the previous control points;
//  * anything else: a full solve.
// A solver of a stroke that grew while it was drawn can start its stage 1
// from the solver of the stroke's first part (GrowFrom) instead of IK.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "geometric/path_fit.hpp"
#include "robot/robot_model.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "solve/metrics.hpp"
#include "timing/time_optimizer.hpp"

namespace sketchmimic {

struct SolveOptions {
  GeometricOptions geometric;  ///< alpha, control points, knots, IK seeds.
  TimingOptions timing;        ///< beta, gamma, segments, torque limits, dense check.

  bool operator==(const SolveOptions& other) const = default;
};

/// Checks every option of both stages and the weights, once, before any work.
Status ValidateSolveOptions(const SolveOptions& options);

/// The time-aware path stage (`solve --method decoupled+`, solve/time_aware.cpp).
struct TimeAwareOptions {
  int max_outer_iterations = 16;  ///< Outer steps tried (each a stage-2 solve on a moved path).
  double tolerance = 1e-4;        ///< Stop when an accepted step lowers J by less than this (relative).
};

struct SolveResult {
  Trajectory trajectory;
  SolveMetrics metrics;
  /// Which limit binds where (AnalyzeBinding's points; metrics.binding is
  /// their summary), computed once with the metrics. Empty for a result that
  /// did not come from SketchSolver::Solve (a preview, a restored scene).
  std::vector<BindingPoint> binding;
};

class SketchSolver;
/// Called by Solve once stage 1 has fitted a new path, before stage 2 times it
/// (the editor shows a Preview of it meanwhile).
using PathReadyCallback = std::function<void(const SketchSolver&)>;

class SketchSolver {
 public:
  /// Validates the targets (every one drawn) and builds their common parameterization.
  static Expected<std::unique_ptr<SketchSolver>> Create(std::shared_ptr<const RobotModel> model,
                                                        std::vector<MimicTarget> targets);

  /// Solves, reusing earlier work where the options allow (see above).
  Expected<SolveResult> Solve(const SolveOptions& options, const ProgressCallback& progress = {},
                              const StopToken& stop = {}, const PathReadyCallback& path_ready = {});
  /// A quick look at the cached path's motion while the certified result is
  /// being made: the path timed for options' weights and tempo without jerk
  /// limits, refinement rounds, the uniform slowdown or the dense collision
  /// check, on a quarter of stage 2's grid (a 100 Hz look at the limits
  /// only; durations within about 1 % of the full grid's), metrics marked
  /// `preview` and never feasible. The cache is left as it was.
  /// InvalidInput when no path is cached.
  Expected<SolveResult> Preview(const SolveOptions& options, const StopToken& stop = {}) const;
  /// The time-aware path stage: the decoupled solve, then stage 1's path
  /// moved to lower f_g + alpha f_c + min over the timing of (beta f_t +
  /// gamma t_f), the inner minimum's gradient by the envelope theorem from
  /// stage 2's multipliers (TimingSolver::ObjectiveGradient), in a few
  /// Levenberg-Marquardt steps that each keep J monotone. Stage 2 then times
  /// the final path exactly as the decoupled method would (same limits,
  /// dense check). Progress reports outer steps as SolveStage::kTimeAware.
  Expected<SolveResult> SolveTimeAware(const SolveOptions& options, const TimeAwareOptions& time_aware = {},
                                       const ProgressCallback& progress = {}, const StopToken& stop = {});

  /// Stage 1 alone (the editor fits a stroke while it is drawn); the path
  /// stays cached, so a Solve with the same options only times it. Returns
  /// stage 1's iterations.
  Expected<int> FitPathOnly(const SolveOptions& options, const ProgressCallback& progress = {},
                            const StopToken& stop = {});
  /// The next stage 1 without a cached path starts from `earlier`'s path, a
  /// fit of the first part of these strokes, continued by IK along the rest
  /// (GrowControlPoints), instead of the IK seeds. Nothing happens if
  /// `earlier` has no path for this robot.
  void GrowFrom(const SketchSolver& earlier);
  /// The cached path won a release's competition between a grown and a cold
  /// fit (DrawingFit::Finish): the metrics say so until stage 1 runs anew.
  void MarkCompeted() { competed_ = true; }
  /// Takes `path` as stage 1's result for `options.geometric` (a scene's
  /// saved path, solved for exactly these strokes and stage-1 settings): a
  /// Solve with those settings then only times it, as after a solve of its
  /// own. Its tolerance reference is unknown, so an alpha change re-fits it
  /// to its own first gradient. InvalidInput if the path does not fit the
  /// robot or leaves its joint limits.
  Status UseStoredPath(const JointPath& path, const SolveOptions& options);
  /// Stage 1's objective f_g + alpha f_c of the cached path (infinity: none).
  double path_objective() const;

  /// Drops cached stages: the next Solve is a full solve.
  void Reset();

  const RobotModel& model() const { return *model_; }
  const SketchParameterization& parameterization() const { return param_; }
  const std::vector<MimicTarget>& targets() const { return targets_; }

 private:
  SketchSolver(std::shared_ptr<const RobotModel> model, std::vector<MimicTarget> targets,
               SketchParameterization param);
  /// Stage 1 from the last path (`warm`) or the IK seeds. `refit`: a refit of
  /// the dense collision check's, a step of the penalty continuation that
  /// stops at kContinuationSettle.
  Expected<int> RunStageOne(const SolveOptions& options, bool warm, const ProgressCallback& progress,
                            const StopToken& stop, double& ms, bool refit = false);
  Status PrepareStageTwo(const SolveOptions& options, double pace);
  // InvalidInput when stage 1's path holds every joint still (nothing to time).
  Status CheckPathMoves() const;
  /// Stage 2's segments for the current path (SketchTimingSegments unless set; cached per path).
  int TimingSegments(const SolveOptions& options) const;
  mutable int segments_ = 0;
  mutable uint64_t segments_path_ = ~uint64_t{0};
  mutable bool segments_torque_ = false;
  // Stage 2; with tempo "sketch", the pace raised (up to kMaxPace) until the
  // duration is the sketch's where the limits allow.
  Expected<TimingResult> SolveTiming(const SolveOptions& options, const ProgressCallback& progress,
                                     const StopToken& stop);
  /// The result with its metrics and the certificate's verdict; `clearance`
  /// is the last refinement round's check of the certificate's samples.
  Expected<SolveResult> Finish(const SolveOptions& options, const TimingResult& timing,
                               const ClearanceReport* clearance) const;
  // The time-aware stage's pieces (solve/time_aware.cpp).
  struct OuterPoint;
  Expected<OuterPoint> EvaluateOuter(const SolveOptions& options, const JointPath& path, bool gradient,
                                     const StopToken& stop) const;
  Expected<OuterPoint> StartOuter(const SolveOptions& options, const ProgressCallback& progress,
                                  const StopToken& stop) const;
  Expected<OuterPoint> OuterSteps(const SolveOptions& options, OuterPoint start, const TimeAwareOptions& time_aware,
                                  const ProgressCallback& progress, const StopToken& stop, int* accepted) const;
  Status AdoptPath(const SolveOptions& options, const OuterPoint& point);
  // Puts back the decoupled path a time-aware solve replaced (its cache is
  // for the decoupled method only).
  void RestoreDecoupledPath();
  std::unique_ptr<GeometricResult> decoupled_geometric_;  ///< Set while geometric_ is a time-aware path.
  // The 1 kHz collision check; where it fails, stage 1 re-runs with collision
  // points there and stage 2 after it (at most kCollisionRounds times).
  Expected<TimingResult> KeepClearDensely(const SolveOptions& options, TimingResult timing, ClearanceReport* report,
                                          int* rounds, const ProgressCallback& progress, const StopToken& stop);

  std::shared_ptr<const RobotModel> model_;
  SolveDiagnostics::StageTwoProfile profile_;  ///< Of the solve under way.
  std::vector<MimicTarget> targets_;
  SketchParameterization param_;
  // Cache of the last solve.
  std::unique_ptr<GeometricOptions> last_geometric_;
  std::unique_ptr<TimingOptions> last_timing_;
  std::unique_ptr<GeometricResult> geometric_;
  std::unique_ptr<TimingSolver> timing_solver_;
  double geometric_mse_ = 0.0;  ///< Metric of the cached path.
  std::vector<double> extra_collision_points_;  ///< Added where the dense collision check failed.
  uint64_t path_revision_ = 0;                  ///< Bumped by every stage-1 result.
  uint64_t gave_way_path_ = ~uint64_t{0};       ///< Path revision gave_way_ was computed for.
  std::string gave_way_;                        ///< GaveWayWarning of that path.
  std::string reach_warning_;                   ///< ReachWarning of the current path.
  // GrowFrom's path and the parameterization it was fitted on (used once).
  std::unique_ptr<JointPath> grow_path_;
  std::unique_ptr<SketchParameterization> grow_param_;
  double grow_reference_ = 0.0;  ///< Its fit's GeometricResult::reference_gradient.
  bool grown_ = false;  ///< The cached path descends from a grown start (metrics).
  bool competed_ = false;  ///< It won a competition at a release (MarkCompeted).
  double pace_ = 1.0;   ///< The pace the cached stage 2 was built with (tempo "sketch").
};

}  // namespace sketchmimic
