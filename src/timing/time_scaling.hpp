// A time scaling s(t) of a path on a uniform grid of K segments (paper IV-C).
//
// The path velocity sd is piecewise linear in time, i.e. s(t) is piecewise
// quadratic with constant acceleration u_i on segment i. We store the squared
// path speed x = sd^2 at the nodes s_i = i/K: within a segment x is linear in
// s and u_i = (x_i - x_{i-1}) / (2 ds), so every velocity, acceleration and
// torque constraint is linear in x (the "numerically kinder" variable).
// Segment times are dt_i = 2 ds / (sqrt(x_{i-1}) + sqrt(x_i)).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "spline/bspline.hpp"

namespace sketchmimic {

struct PathState {
  double s = 0.0;    ///< Path parameter.
  double sd = 0.0;   ///< ds/dt.
  double sdd = 0.0;  ///< d2s/dt2 (constant within a segment).
  int segment = 1;   ///< 1..K.
};

class TimeScaling {
 public:
  TimeScaling() = default;
  /// x has K + 1 entries (x_0 and x_K are normally 0: start and end at rest).
  explicit TimeScaling(std::vector<double> x);

  int segments() const { return static_cast<int>(x_.size()) - 1; }
  double ds() const { return 1.0 / segments(); }
  const std::vector<double>& x() const { return x_; }
  /// Time at each node (t_0 = 0).
  const std::vector<double>& node_times() const { return t_; }
  double duration() const { return t_.empty() ? 0.0 : t_.back(); }
  bool empty() const { return x_.size() < 2; }

  /// Path state at time t (clamped to [0, duration]).
  PathState AtTime(double t) const;
  /// Time at which the path reaches s (the robot's t_q(s)).
  double TimeAt(double s) const;
  /// Squared speed and acceleration at s within a segment.
  PathState AtParameter(double s) const;

 private:
  std::vector<double> x_;
  std::vector<double> t_;
};

/// The scaling whose interior nodes 1..K-1 have the squared path speeds
/// y_i / t_ref^2 (the solvers' variables, in units of t_ref; negative values
/// count as rest), at rest at both ends: K = y.size() + 1 segments.
TimeScaling ScalingFromScaledSpeeds(const Eigen::VectorXd& y, double t_ref);

/// q(t), qd(t), qdd(t) of the trajectory q(t) = p(s(t)).
struct TrajectoryPoint {
  double t = 0.0;
  Eigen::VectorXd q, qd, qdd;
  PathState state;
};

/// The robot trajectory: a fixed path and its time scaling.
struct Trajectory {
  JointPath path;
  TimeScaling scaling;

  double duration() const { return scaling.duration(); }
  TrajectoryPoint At(double t) const;
  /// Evaluates at a path state (qd = p' sd, qdd = p'' sd^2 + p' sdd).
  TrajectoryPoint AtState(const PathState& state, double t) const;
  /// The same into `out`, reusing its storage (no allocation after the first call).
  void EvaluateInto(const PathState& state, double t, TrajectoryPoint& out, Eigen::VectorXd& dq_ds,
                    Eigen::VectorXd& d2q_ds2) const;
};

}  // namespace sketchmimic
