// Trajectory files a robot controller can take: CSV, JSON and
// trajectory_msgs/JointTrajectory YAML (ROS 2's builtin_interfaces Duration
// with sec/nanosec, or ROS 1's secs/nsecs), and reading every one of them
// back for `check`.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {

enum class TrajectoryFormat {
  kCsv,
  kJson,
  kRos,   ///< ROS 2 trajectory_msgs/msg/JointTrajectory YAML (Durations as sec/nanosec).
  kRos1,  ///< ROS 1 trajectory_msgs/JointTrajectory YAML (Durations as secs/nsecs).
};

/// "csv", "json", "ros" (ROS 2) or "ros1".
Expected<TrajectoryFormat> ParseTrajectoryFormat(const std::string& name);

std::string FormatTrajectoryCsv(const SampledTrajectory& trajectory);
std::string FormatTrajectoryJson(const SampledTrajectory& trajectory);
/// ROS 2 layout unless `ros1`.
std::string FormatTrajectoryRosYaml(const SampledTrajectory& trajectory, bool ros1 = false);

/// Formats and writes atomically.
Status WriteTrajectory(const std::string& path, const SampledTrajectory& trajectory, TrajectoryFormat format);

/// Parses a trajectory CSV (header t,<joint>...,qd_<joint>...,qdd_<joint>...[,tau_<joint>...][,qddd_<joint>...]).
/// Joints must exist in the robot; robot joints missing from the file are
/// held at `hold` (zero velocity and acceleration).
Expected<SampledTrajectory> ParseTrajectoryCsv(const std::string& text, const std::string& source,
                                               const RobotModel& model, const Eigen::VectorXd& hold);
Expected<SampledTrajectory> ReadTrajectoryCsv(const std::string& path, const RobotModel& model,
                                              const Eigen::VectorXd& hold);

/// Parses the JSON this tool writes: {"joint_names": [...], "points":
/// [{"time_from_start", "positions", "velocities", "accelerations",
/// optional "effort" and "jerks"}]}.
Expected<SampledTrajectory> ParseTrajectoryJson(const std::string& text, const std::string& source,
                                               const RobotModel& model, const Eigen::VectorXd& hold);
/// Parses JointTrajectory YAML, ROS 2 (sec/nanosec) or ROS 1 (secs/nsecs).
Expected<SampledTrajectory> ParseTrajectoryRosYaml(const std::string& text, const std::string& source,
                                                  const RobotModel& model, const Eigen::VectorXd& hold);
/// Reads any format this tool writes: by extension (.csv, .json, .yaml/.yml),
/// else by its first characters.
Expected<SampledTrajectory> ReadTrajectoryFile(const std::string& path, const RobotModel& model,
                                               const Eigen::VectorXd& hold);

}  // namespace sketchmimic
