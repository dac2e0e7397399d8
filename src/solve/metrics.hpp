// The paper's metrics of a trajectory against its sketches (eqs. 3 and 4), the
// dense-check ratios and the solve's own figures: what every method reports.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "geometric/path_fit.hpp"
#include "robot/robot_model.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "collision/clearance.hpp"
#include "timing/binding.hpp"
#include "timing/feasibility.hpp"
#include "timing/sampling.hpp"
#include "timing/time_optimizer.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

/// Whether a result may be sent to a robot (the report's "status").
enum class ResultStatus {
  kOk,          ///< Every limit holds at the 1 kHz check.
  kInfeasible,  ///< Some limit breaks at the 1 kHz check.
};
/// "ok" or "infeasible".
const char* ResultStatusName(ResultStatus status);

/// How a solve went, beside what its result is: times, iterations, warm
/// starts, how each stage's solver ended and stage 1's collision rounds
/// (the report's solve_ms and iterations, the editor's F3 readout).
struct SolveDiagnostics {
  double geometric_ms = 0.0, timing_ms = 0.0, total_ms = 0.0;
  /// Where stage 2 went (ms; a solve's collision rounds add to every part).
  struct StageTwoProfile {
    double setup = 0.0;        ///< The timing problem's rows (before timing_ms starts).
    double rounds = 0.0;       ///< The timing solver's rounds.
    double check = 0.0;        ///< The dense limit checks and refinement.
    double certificate = 0.0;  ///< The certificate's limit samples (with any uniform slowdown).
    double clearance = 0.0;    ///< The 1 kHz collision checks.
    double refit = 0.0;        ///< Stage 1 re-run where that check failed.
    double finish = 0.0;       ///< The verdict, the binding summary and the metrics.
  } stage2;
  int geometric_iterations = 0, timing_iterations = 0;
  int timing_refinements = 0;
  bool geometric_warm = false, timing_warm = false;
  /// Stage 1 started from the fit of the stroke's first part (solve while drawing).
  bool geometric_grown = false;
  /// The stroke's fits fell behind it, so at its release a cold fit competed
  /// with the grown one (DrawingFit::Finish) and stage 1 ran before this
  /// solve (its iterations and time are not in these figures).
  bool geometric_competed = false;
  PathFitStatus geometric_status = PathFitStatus::kConverged;  ///< How stage 1's solver ended.
  TimingStatus timing_status = TimingStatus::kConverged;       ///< How stage 2's last solve ended.
  int collision_refinements = 0;  ///< Stage-1 re-solves with collision points where the check failed.
  double stage1_clearance = 0.0;  ///< Closest pair at stage 1's collision points (m).
  int collision_rounds = 0;       ///< Stage 1's penalty rounds (weight raised tenfold each).
  /// Standing: the resting centre of mass's smallest margin inside the
  /// shrunk support polygon at stage 1's points (m), and its penalty rounds.
  double stage1_com_margin = 0.0;
  int balance_rounds = 0;
};

/// When a result passes a pose pin (solve/pins.hpp).
struct PinOutcome {
  PosePin pin;
  std::string point;      ///< The pinned point's link.
  double s = 0.0;         ///< Where it is on the path.
  double achieved = 0.0;  ///< When the result passes it (s).
  double earliest = 0.0;  ///< When the fastest timing within the limits does (0: unknown).
  bool met() const { return std::abs(achieved - pin.time) <= kPinTolerance; }
};

/// What a result is: the paper's metrics, the 1 kHz check's ratios and
/// verdict, the binding limits and the clearance; then how the solve went
/// (diagnostics) and what to tell the user (warnings).
struct SolveMetrics {
  double geometric_mse = 0.0;  ///< eq. 3: integral of ||FK(q(t_q(s))) - x(t_x(s))||^2 ds (m^2; weighted mean over points).
  double temporal_mse = 0.0;   ///< eq. 4: integral of (t_q(s) - t_x(s) t_f / T_f)^2 ds (s^2).
  double duration = 0.0;       ///< t_f (s).
  double sketch_duration = 0.0;///< T_f (s).
  LimitRatios ratios;          ///< Worst |value| / limit when re-sampled at 1 kHz (limits planned with; see limit_scale).
  ColumnAgreement agreement;   ///< Of the certificate's samples (solve/certificate.hpp): near 0 for a result.
  double limit_scale = 1.0;    ///< After OfFullLimits: ratios are to the robot's full limits, planned within this share.
  bool feasible = false;
  /// A preview (SketchSolver::Preview): the path timed without jerk limits,
  /// refinement or the dense collision check, and not certified; never
  /// feasible, never exported. The certified result follows it.
  bool preview = false;
  bool torque_checked = false;
  bool balance_checked = false;    ///< A standing robot's balance was checked (with the torques).
  int control_points = 0;       ///< Of the path stage 1 fitted (chosen automatically unless set).
  bool jerk_limited = false;        ///< Stage 2 held jerk limits (continuous acceleration).
  Tempo tempo = Tempo::kRelative;   ///< What the sketch's timing asked of stage 2.
  double jerk_free_duration = 0.0;  ///< The jerk-free time-optimal duration (s), when jerk-limited.
  BindingSummary binding;           ///< Which limits bind how much of the time (timing/binding.hpp).
  ClearanceReport clearance;        ///< The 1 kHz collision check (checked: a collision world was given).
  /// J = f_g + beta f_t + gamma t_f (geometric_mse, temporal_mse, duration)
  /// with the weights the solve used (WithObjective); every method reports it.
  double objective = 0.0;
  double objective_beta = 0.0, objective_gamma = 0.0;
  /// decoupled+: accepted outer steps, and J of the decoupled solve it started from.
  int outer_iterations = 0;
  double decoupled_objective = 0.0;

  std::vector<PinOutcome> pins;       ///< One per pose pin, in the options' order.
  SolveDiagnostics diagnostics;       ///< How the solve went (not what the result is).
  std::vector<std::string> warnings;  ///< What the user should know of it, e.g. a sketch mostly out of reach.

  /// No checked pair came closer than the margin at 1 kHz (true when nothing was checked).
  bool collision_free() const { return !clearance.checked || clearance.clear(); }
  ResultStatus status() const { return feasible && collision_free() ? ResultStatus::kOk : ResultStatus::kInfeasible; }
};

/// The one verdict of a result, for the CLI's summary and the editor's panel:
/// "feasible at 1 kHz, collision-free", "feasible at 1 kHz (collisions not
/// checked)", "COLLIDES at 1 kHz (every limit holds)" or "NOT feasible at 1
/// kHz" (", and collides"). Never "feasible" beside a collision.
std::string Verdict(const SolveMetrics& metrics);

/// The metrics of a plan made within limit_scale x the robot's limits, with
/// its ratios to the full limits (each ratio times limit_scale: at most
/// limit_scale where the plan is feasible), as `check` reports them.
SolveMetrics OfFullLimits(SolveMetrics metrics, double limit_scale);

/// The metrics with objective set to J under these weights.
SolveMetrics WithObjective(SolveMetrics metrics, double beta, double gamma);

/// The sketch timing along s for a K-segment time scaling.
SketchTiming MakeSketchTiming(const SketchParameterization& param, int segments);

/// eq. 3 as a weighted mean over the mimicked points, on 1001 parameters (m^2).
double GeometricMse(const RobotModel& model, const std::vector<MimicTarget>& targets,
                    const SketchParameterization& param, const JointPath& path);
/// eq. 4 on 1001 uniform parameters (s^2).
double TemporalMse(const SketchParameterization& param, const TimeScaling& scaling);

/// Metrics of a trajectory against the targets' sketches, with a dense 1 kHz
/// check (used by every method and by scenes restored with their result).
SolveMetrics ComputeMetrics(const RobotModel& model, const std::vector<MimicTarget>& targets,
                            const SketchParameterization& param, const Trajectory& trajectory, bool check_torque,
                            double tolerance);

/// A warning when the strokes cover different times (the common span is
/// under 98 % of the longest): only their common span is mimicked, so the
/// rest of the longer strokes is left out, and the user must hear of it.
/// Empty otherwise.
std::string TimeSpanWarning(const RobotModel& model, const std::vector<MimicTarget>& targets);

}  // namespace sketchmimic
