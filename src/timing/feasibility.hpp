// Dense feasibility checks: how close a trajectory comes to each limit.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

/// Worst |value| / limit over joints (1 = at the limit), and where it happened.
struct LimitRatios {
  double velocity = 0.0;
  double acceleration = 0.0;
  double torque = 0.0;
  double jerk = 0.0;             ///< Only where the robot has jerk limits; infinite where the acceleration jumps.
  double position_excess = 0.0;  ///< Largest distance beyond a position limit (rad or m); 0 if within.
  int velocity_joint = -1, acceleration_joint = -1, torque_joint = -1, jerk_joint = -1, position_joint = -1;
  double velocity_time = 0.0, acceleration_time = 0.0, torque_time = 0.0, jerk_time = 0.0, position_time = 0.0;
  /// The worst value of its kind was not a value of the samples but implied by
  /// them: a mean velocity from two positions, a mean acceleration from two
  /// velocities, a divided difference of positions (timing/sampling.hpp).
  bool velocity_implied = false, acceleration_implied = false, torque_implied = false, jerk_implied = false;

  double Max() const { return std::max({velocity, acceleration, torque, jerk}); }
  /// Merges another sample's ratios into this one.
  void Merge(const LimitRatios& other);
};

/// Ratios of one state; torques by inverse dynamics (skipped when
/// check_torque is false or the robot has no inertials). tau receives them.
/// Jerks are checked when qddd is given (joints without a jerk limit skipped).
LimitRatios EvaluateLimits(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, bool check_torque, double t,
                           Eigen::VectorXd* tau = nullptr, const Eigen::VectorXd* qddd = nullptr);

struct FeasibilityReport {
  LimitRatios ratios;
  int samples = 0;
  /// States whose worst ratio exceeded the threshold (for refinement).
  std::vector<PathState> violations;
  std::vector<double> violation_ratios;
  bool Feasible(double tolerance) const { return ratios.Max() <= 1.0 + tolerance && ratios.position_excess <= 1e-9; }
};

/// Samples the trajectory at `rate_hz` plus its end point and at every
/// segment boundary (both sides), and records states whose worst ratio
/// exceeds 1 + record_threshold. Where the robot has jerk limits, jerk is
/// checked too: a smooth scaling's at every sample, a piecewise-linear
/// scaling's is infinite (its acceleration jumps at the nodes).
FeasibilityReport CheckTrajectory(const RobotModel& model, const Trajectory& trajectory, double rate_hz,
                                  bool check_torque, double record_threshold = 1e300);

/// A human-readable summary, e.g. "velocity 0.98 (joint2 at 1.23 s), ...";
/// jerk is included where the robot has jerk limits.
std::string DescribeRatios(const RobotModel& model, const LimitRatios& ratios, bool torque_checked);

}  // namespace sketchmimic
