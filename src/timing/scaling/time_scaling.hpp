// A time scaling s(t) of a path on a uniform grid of K segments (paper IV-C),
// of one of two kinds:
//
// * piecewise linear (the paper's): the path velocity sd is piecewise linear
//   in time, i.e. s(t) is piecewise quadratic with constant acceleration u_i
//   on segment i. We store the squared path speed x = sd^2 at the nodes
//   s_i = i/K: within a segment x is linear in s and u_i = (x_i - x_{i-1}) /
//   (2 ds), so every velocity, acceleration and torque constraint is linear
//   in x (the "numerically kinder" variable). Segment times are
//   dt_i = 2 ds / (sqrt(x_{i-1}) + sqrt(x_i)). The path acceleration jumps
//   at the nodes: the jerk is unbounded there.
// * smooth (jerk-limited): x(s) is C1 (timing/scaling/smooth_profile.hpp), so the
//   path acceleration is continuous, zero at both ends, and the path jerk
//   sddd is bounded.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "spline/bspline.hpp"
#include "timing/scaling/smooth_profile.hpp"

namespace sketchmimic {

struct PathState {
  double s = 0.0;    ///< Path parameter.
  double sd = 0.0;   ///< ds/dt.
  double sdd = 0.0;  ///< d2s/dt2 (constant within a segment of a piecewise-linear scaling).
  int segment = 1;   ///< 1..K.
  double sddd = 0.0; ///< d3s/dt3 (0 inside the segments of a piecewise-linear scaling).
};

class TimeScaling {
 public:
  enum class Kind {
    kPiecewiseLinear,  ///< x linear in s on each segment (constant path acceleration).
    kSmooth,           ///< x C1 in s (continuous acceleration, bounded jerk).
  };

  TimeScaling() = default;
  /// Piecewise linear: x has K + 1 entries (x_0 and x_K are normally 0:
  /// start and end at rest).
  explicit TimeScaling(std::vector<double> x);
  /// Smooth: at rest with zero acceleration at both ends.
  explicit TimeScaling(SmoothProfile profile);

  Kind kind() const { return kind_; }
  bool smooth() const { return kind_ == Kind::kSmooth; }
  int segments() const { return smooth() ? profile_.segments() : static_cast<int>(x_.size()) - 1; }
  double ds() const { return 1.0 / segments(); }
  /// Squared path speed at the nodes 0..K (both kinds).
  const std::vector<double>& x() const { return x_; }
  /// The smooth profile (empty for a piecewise-linear scaling).
  const SmoothProfile& profile() const { return profile_; }
  /// Time at each node (t_0 = 0).
  const std::vector<double>& node_times() const { return t_; }
  double duration() const { return t_.empty() ? 0.0 : t_.back(); }
  bool empty() const { return x_.size() < 2; }
  /// Path state at (segment 1..K, lambda in [0, 1]): both sides of a node are reachable.
  PathState AtSegment(int segment, double lambda) const;
  /// The same scaling with x scaled by f everywhere (a uniform slowdown: time
  /// stretches by 1 / sqrt(f)).
  TimeScaling Scaled(double f) const;

  /// Path state at time t (clamped to [0, duration]).
  PathState AtTime(double t) const;
  /// Time at which the path reaches s (the robot's t_q(s)).
  double TimeAt(double s) const;
  /// Squared speed and acceleration at s within a segment.
  PathState AtParameter(double s) const;

 private:
  Kind kind_ = Kind::kPiecewiseLinear;
  std::vector<double> x_;
  std::vector<double> t_;
  SmoothProfile profile_;
};

/// The scaling whose interior nodes 1..K-1 have the squared path speeds
/// y_i / t_ref^2 (the solvers' variables, in units of t_ref; negative values
/// count as rest), at rest at both ends: K = y.size() + 1 segments.
TimeScaling ScalingFromScaledSpeeds(const Eigen::VectorXd& y, double t_ref);

/// q(t) and its first three time derivatives on the trajectory q(t) = p(s(t)).
struct TrajectoryPoint {
  double t = 0.0;
  Eigen::VectorXd q, qd, qdd;
  Eigen::VectorXd qddd;  ///< Only filled by EvaluateInto with a third-derivative buffer.
  PathState state;
};

/// Workspace for Trajectory::EvaluateInto: the path's derivatives in s.
struct PathDerivatives {
  Eigen::VectorXd dq, ddq, dddq;
};

/// The robot trajectory: a fixed path and its time scaling.
struct Trajectory {
  JointPath path;
  TimeScaling scaling;

  double duration() const { return scaling.duration(); }
  TrajectoryPoint At(double t) const;
  /// Evaluates at a path state: qd = p' sd, qdd = p'' sd^2 + p' sdd and
  /// qddd = p' sddd + 3 p'' sd sdd + p''' sd^3.
  TrajectoryPoint AtState(const PathState& state, double t) const;
  /// The same into `out`, reusing its storage (no allocation after the first
  /// call); qddd only when `jerk` is set.
  void EvaluateInto(const PathState& state, double t, TrajectoryPoint& out, PathDerivatives& work,
                    bool jerk = false) const;
};

}  // namespace sketchmimic
