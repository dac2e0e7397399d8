// RobotData: per-thread scratch space for the algorithms in kinematics.hpp and
// dynamics.hpp. Create one per thread from the model it will be used with; it
// holds the results of the last ForwardKinematics call (body poses) and the
// intermediate quantities of the recursive algorithms.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "robot/robot_model.hpp"

namespace sketchmimic {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct RobotData {
  explicit RobotData(const RobotModel& model);

  int nq = 0;
  int num_bodies = 0;
  /// Joint transforms at the last configuration: pose of body i in its parent body.
  std::vector<Transform> parent_from_body;
  /// Poses of the bodies in the root frame at the last configuration.
  std::vector<Transform> world_from_body;

  // Recursive Newton-Euler workspace, per body, in body coordinates:
  // angular/linear velocity (w, v), spatial acceleration (dw, dv), force (n, f).
  std::vector<Eigen::Vector3d> w, v, dw, dv, n, f;
  // Second acceleration/force set, used by PathDynamics.
  std::vector<Eigen::Vector3d> dw2, dv2, n2, f2, n3, f3;
  // Composite rigid-body inertias for the mass matrix.
  std::vector<Matrix6d> composite_inertia;
};

}  // namespace sketchmimic
