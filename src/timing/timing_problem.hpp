// What every stage-2 strategy shares: the sketch's timing along the path,
// the stage's options, and how a solve ended.
#pragma once

#include <cstddef>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic {

/// A pose pin on the path: the motion passes s at `time` (seconds from its start).
struct TimePin {
  double s = 0.0;
  double time = 0.0;
  bool operator==(const TimePin& other) const = default;
};

/// The largest |achieved - asked| a pin is met within (s).
inline constexpr double kPinTolerance = 1e-3;

/// Sketch timing along the path's parameter: normalized times t_x(s_i) / T_f
/// at the nodes and the sketch's speed there (for the initial guess), and
/// the pins the timing must meet (hard constraints, held by the jerk-limited
/// scaling's interior point; any pin makes a solve use it).
struct SketchTiming {
  double duration = 0.0;             ///< T_f of the sketch (s); 0 when there is no sketch.
  std::vector<double> normalized;    ///< t_x(s_i) / T_f at i = 0..K (empty: no temporal term).
  std::vector<double> initial_speed; ///< sd guess 1 / t_x'(s_i) at the nodes (empty: uniform).
  std::vector<TimePin> pins;         ///< By increasing s and time, 0 < s <= 1.
};

/// How the last solve of a time scaling ended (failures are error statuses).
enum class TimingStatus {
  kTimeOptimal,   ///< beta = 0 by reachability: its greedy profile (within 1 % of the optimum, reachability.hpp).
  kConverged,     ///< An iterative solver (barrier, or Ipopt at its tolerance) converged.
  kNotConverged,  ///< It stopped at its iteration limit; the profile is feasible but may not be optimal.
};
const char* TimingStatusName(TimingStatus status);

/// How the beta = 0 (time-optimal) problem is solved.
enum class TimeOptimalSolver {
  kReachability,  ///< Backward/forward reachability passes, O(K): greedy, within 1 % of the optimum.
  kIpopt,         ///< The same problem through Ipopt (kept as the cross-check).
};

/// How the beta > 0 (temporal mimicking) problem is solved.
enum class TemporalSolver {
  kBarrier,  ///< Banded primal barrier Newton method (optim/barrier_solver.hpp).
  kIpopt,    ///< Ipopt on the same problem in the paper's variables (the cross-check).
};

/// What the sketch's timing asks of the robot (TimingOptions::tempo).
enum class Tempo {
  kRelative,  ///< The paper's eq. 4: the sketch's timing relative to its duration, traded by beta and gamma against t_f.
  kSketch,    ///< The sketch's own pace: at every point of the path as fast as the sketch was drawn there where the
              ///< limits allow, never faster, slower only where a limit forces it (beta and gamma do not apply).
};
const char* TempoName(Tempo tempo);

/// Tempo "sketch": at most this much faster than the sketch anywhere.
inline constexpr double kMaxPace = 1.05;

/// Upper bound on K (a 1000 s motion at 20 segments per second).
inline constexpr int kMaxTimingSegments = 20000;

/// A pose pin as the user gives it: sample `sample` (0-based) of target
/// `target`'s stroke is passed at `time` (seconds from the motion's start).
struct PosePin {
  int target = 0;
  int sample = 0;
  double time = 0.0;
  /// The sample's number as the user gave it, where alignment renumbered it (-1: `sample`).
  int label = -1;
  int shown_sample() const { return label >= 0 ? label : sample; }
  bool operator==(const PosePin& other) const = default;
};

/// At most this many pins (each adds a dense column to stage 2's Newton system).
inline constexpr size_t kMaxPins = 64;

struct TimingOptions {
  double beta = 0.0;             ///< Weight of the relative temporal deviation f_t (s^-2).
  double gamma = 1.0;            ///< Weight of the total time t_f (s^-1).
  int segments = 0;              ///< K; 0 picks from the sketch duration and path detail.
  bool torque_limits = true;     ///< Enforce effort limits (needs inertials).
  int max_refinements = 8;       ///< Dense-check refinement rounds.
  double check_rate_hz = 1000.0; ///< Dense check sampling rate.
  double feasibility_tolerance = 1e-3;  ///< Accept a worst ratio up to 1 + this.
  int max_iterations = 500;
  TimeOptimalSolver time_optimal_solver = TimeOptimalSolver::kReachability;
  TemporalSolver temporal_solver = TemporalSolver::kBarrier;
  /// Barrier solver: stop when the objective changes less than this (relative)
  /// three iterations running. Tighter for finite differences of the optimum.
  double objective_tolerance = 1e-4;
  /// Refuse (kInfeasible) paths whose fastest feasible timing is longer than
  /// this (s): limits that tight are a mistake, and checking such a motion at
  /// 1 kHz would take minutes.
  double max_duration = 3600.0;
  /// When refinement leaves a limit broken, slow the profile down uniformly
  /// until the dense check passes. Off only for inner solves that must be a
  /// smooth function of the path (the iterative-decoupled baseline).
  bool uniform_slowdown = true;
  /// Enforce the robot's jerk limits where it has any (a smooth scaling with
  /// continuous acceleration); off: the paper's piecewise-linear scaling.
  bool jerk_limits = true;
  /// The smooth scaling (continuous acceleration) even where the robot has
  /// no jerk limits to hold, so that ObjectiveGradient works on any robot
  /// (the time-aware path stage's inner solves).
  bool smooth_profile = false;
  /// A cold jerk-limited solve by the interior-point method starts from the
  /// same problem solved on coarser grids (timing/solvers/coarse_start.hpp); off:
  /// from the start guess itself.
  bool coarse_start = true;
  Tempo tempo = Tempo::kRelative;
  /// Hard temporal constraints (SketchSolver maps them onto the path; any
  /// pin makes stage 2 use the smooth scaling, which holds them).
  std::vector<PosePin> pins;

  bool operator==(const TimingOptions& other) const = default;
};

/// Checks the ranges of segments, iteration and refinement counts, check
/// rate, feasibility tolerance and max duration (not the weights), and that
/// every pin's time is finite and >= 0 and its indices >= 0.
Status ValidateTimingOptions(const TimingOptions& options);

/// Checks weights for a solve: finite, >= 0, not both 0.
Status ValidateTimingWeights(double beta, double gamma);

}  // namespace sketchmimic
