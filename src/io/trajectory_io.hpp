// Trajectory files a robot controller can take: CSV, JSON and ROS
// trajectory_msgs/JointTrajectory YAML, and reading CSV back for `check`.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {

enum class TrajectoryFormat { kCsv, kJson, kRos };

/// "csv", "json" or "ros".
Expected<TrajectoryFormat> ParseTrajectoryFormat(const std::string& name);

std::string FormatTrajectoryCsv(const SampledTrajectory& trajectory);
std::string FormatTrajectoryJson(const SampledTrajectory& trajectory);
std::string FormatTrajectoryRosYaml(const SampledTrajectory& trajectory);

/// Formats and writes atomically.
Status WriteTrajectory(const std::string& path, const SampledTrajectory& trajectory, TrajectoryFormat format);

/// Parses a trajectory CSV (header t,<joint>...,qd_<joint>...,qdd_<joint>...[,tau_<joint>...][,qddd_<joint>...]).
/// Joints must exist in the robot; robot joints missing from the file are
/// held at `hold` (zero velocity and acceleration).
Expected<SampledTrajectory> ParseTrajectoryCsv(const std::string& text, const std::string& source,
                                               const RobotModel& model, const Eigen::VectorXd& hold);
Expected<SampledTrajectory> ReadTrajectoryCsv(const std::string& path, const RobotModel& model,
                                              const Eigen::VectorXd& hold);

}  // namespace sketchmimic
