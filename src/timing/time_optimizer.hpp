// Stage 2: time scaling along a fixed path (paper eq. 8)
//
//   min  beta f_t + gamma t_f   s.t.  start and end at rest,
//        velocity, acceleration and torque limits along the path,
//
// with f_t the relative temporal deviation of eq. 4. Variables are the squared
// path speeds x_i = sd_i^2 at K + 1 uniform nodes (see scaling/time_scaling.hpp), so
// all limits are linear constraints; with beta = 0 the problem is convex
// (time-optimal path parameterization). With beta > 0 the node times are
// extra variables tied to x by one equality per segment, which keeps every
// matrix sparse.
//
// Limits are enforced at both ends and the middle of every segment
// (timing/constraints/piecewise_rows.hpp); a round of a solver behind
// timing/solvers/round_solver.hpp solves on them, the result is re-sampled
// densely (1 kHz and every segment boundary) and, where a limit is exceeded
// between constraint points, a constraint point is added there and the
// problem re-solved from the previous solution, until the dense check passes.
//
// Where the robot has jerk limits (and TimingOptions::jerk_limits is set),
// the scaling is smooth instead (timing/scaling/smooth_profile.hpp):
// continuous acceleration, zero at both ends, and every jerk limit held. Its
// terms are in timing/constraints/smooth_terms.hpp and its rounds in
// timing/solvers/smooth_rounds.hpp; the dense check then covers jerk too.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "spline/bspline.hpp"
#include "timing/feasibility.hpp"
#include "timing/sampling.hpp"
#include "timing/scaling/time_scaling.hpp"
#include "timing/timing_problem.hpp"

namespace sketchmimic {

struct TimingResult {
  TimeScaling scaling;
  LimitRatios ratios;              ///< From the final dense check and the certificate's samples.
  bool feasible = false;           ///< Both within the tolerance.
  /// The limits part of the certificate of the final scaling on this path
  /// (timing/sampling.hpp CheckResultSamples), for the solver's verdict;
  /// empty where a result was made without it.
  std::optional<SampleCheck> certified;
  /// The samples `certified` checked (CertificateSamples of the final
  /// scaling), so that the collision check of the same samples need not
  /// sample the trajectory again; null where `certified` is empty.
  std::shared_ptr<const SampledTrajectory> certified_samples;
  double temporal_error = 0.0;     ///< f_t (s^2) at the nodes.
  std::vector<double> pin_times;   ///< When the result passes each of the sketch timing's pins (s).
  std::vector<double> pin_earliest;///< When the jerk-free time-optimal timing passes them (a lower bound, s).
  int iterations = 0;              ///< Solver iterations over all (re-)solves.
  int refinements = 0;             ///< Constraint points added by the dense check.
  double slowdown = 1.0;           ///< Speed factor of a last-resort uniform slowdown (1: none was needed).
  LimitRatios slowed_from;         ///< When slowed: the ratios of the timing it slowed (what its rows let through).
  int solves = 0;
  double solve_ms = 0.0;           ///< All solves and dense checks.
  double setup_ms = 0.0;           ///< Path dynamics precomputation.
  /// Where solve_ms went: the rounds' solvers, the dense checks (with
  /// refinement), and the verdict's certificate samples (with any slowdown).
  double rounds_ms = 0.0, check_ms = 0.0, certificate_ms = 0.0;
  TimingStatus status = TimingStatus::kConverged;  ///< How the last round's solve ended.
  int constraints = 0;             ///< Limit rows (terms when jerk-limited) in the final problem.
  bool jerk_limited = false;       ///< The scaling is smooth and holds the jerk limits.
  /// The time-optimal duration without jerk limits on the same grid (s): a
  /// lower bound of any jerk-limited duration. 0 unless jerk_limited.
  double jerk_free_duration = 0.0;
};

/// Precomputes the path's constraint data once and solves (and re-solves for
/// new beta/gamma, warm-started) the time scaling. Not thread-safe; one per thread.
class TimingSolver {
 public:
  /// sketch_timing.normalized must have segments + 1 entries when given.
  /// `pace` (tempo "sketch"): the robot's path speed is held below this
  /// times the sketch's, in [1, kMaxPace] (SketchSolver raises it so that
  /// what starting and stopping at rest lose is made up and a feasible
  /// sketch keeps its duration; the solver's choice, not an option).
  static Expected<std::unique_ptr<TimingSolver>> Create(std::shared_ptr<const RobotModel> model, JointPath path,
                                                        SketchTiming sketch_timing, const TimingOptions& options,
                                                        double pace = 1.0);
  ~TimingSolver();

  /// Solves for the given weights. The first call starts from the paper's
  /// initial guess; later calls warm-start from the previous solution.
  Expected<TimingResult> Solve(double beta, double gamma, const ProgressCallback& progress = {},
                               const StopToken& stop = {});

  int segments() const;
  const JointPath& path() const;
  /// Whether solves hold jerk limits (the robot has them and they are on).
  bool jerk_limited() const;
  /// Forgets the previous solution (next Solve starts cold).
  void ResetWarmStart();

  /// The gradient in the path's control points (n_cp x nq, row a = control
  /// point a) of the last Solve's optimal beta f_t + gamma t_f (the weights
  /// given here, which must be the ones that solve used), by the envelope
  /// theorem: the timing held at its optimum, the objective does not depend
  /// on the path, so the gradient is minus the multiplier-weighted
  /// derivative of the limit terms (SmoothTerms::
  /// WeightedTermPathGradient), scaled to the objective's units. Needs a
  /// jerk-limited solver (jerk_limited()) that has solved.
  Expected<Eigen::MatrixXd> ObjectiveGradient(double beta, double gamma);

  class Impl;

 private:
  explicit TimingSolver(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Number of segments picked when TimingOptions::segments is 0.
int DefaultTimingSegments(double sketch_duration, int num_control_points);

/// The segments for timing `path` against a sketch of `sketch_duration` s:
/// DefaultTimingSegments with the sketch's duration capped at twice the
/// path's jerk-free time-optimal duration (reachability on the path's own
/// grid, 12 segments per control point), but never below half the sketch's
/// density: a robot much faster than the sketch moves for a fraction of its
/// time (the results of the bench strokes take 1.06-1.8 times that
/// duration), while the sketch's relative timing still asks for nodes.
/// Never more than DefaultTimingSegments; falls back to it where the path
/// cannot be timed on that grid.
int SketchTimingSegments(std::shared_ptr<const RobotModel> model, const JointPath& path, double sketch_duration,
                         bool torque);

/// Relative temporal deviation (eq. 4) of a scaling against sketch times
/// t_x(s) / T_f given at `samples` uniform parameters: the integral over s of
/// (t_q(s) - t_x(s) t_f / T_f)^2 by the trapezoid rule.
double RelativeTemporalError(const TimeScaling& scaling, const std::vector<double>& normalized_sketch_times);

}  // namespace sketchmimic
