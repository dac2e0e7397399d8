// Damped least-squares (Levenberg-Marquardt) inverse kinematics for one or
// several points on the robot, respecting joint limits (paper IV-B's IK(q, x)).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/status.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic {

struct IkTarget {
  RobotPoint point;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double weight = 1.0;
};

struct IkOptions {
  int max_iterations = 100;
  double tolerance = 1e-7;      ///< Stop when the weighted RMS error (m) is below this.
  double initial_damping = 1e-3;///< Levenberg-Marquardt lambda (relative to the largest J^T J entry).
  double max_step = 0.5;        ///< Largest change of one joint per iteration (rad or m).
};

struct IkResult {
  Eigen::VectorXd q;
  double error = 0.0;           ///< Weighted RMS distance of the points from their targets (m).
  int iterations = 0;
  bool converged = false;       ///< error <= tolerance; otherwise q is the closest found.
};

/// Moves the points towards their targets from `seed`, staying within the
/// joint limits. An unreachable target is not an error: the result is the
/// closest configuration found (converged = false).
Expected<IkResult> SolveIk(const RobotModel& model, RobotData& data, const std::vector<IkTarget>& targets,
                           const Eigen::VectorXd& seed, const IkOptions& options = {});

/// Clamps q into the joint position limits.
Eigen::VectorXd ClampToLimits(const RobotModel& model, const Eigen::VectorXd& q);
/// Clamps every row (a configuration) of a matrix into the joint limits.
Eigen::MatrixXd ClampRowsToLimits(const RobotModel& model, const Eigen::MatrixXd& rows);

}  // namespace sketchmimic
