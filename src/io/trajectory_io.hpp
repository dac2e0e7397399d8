// Trajectory files a robot controller can take: CSV, JSON and ROS
// trajectory_msgs/JointTrajectory YAML, and reading CSV back for `check`.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "timing/feasibility.hpp"
#include "timing/time_scaling.hpp"

namespace sketchmimic {

/// A trajectory sampled at fixed times: row k of each matrix is sample k.
struct SampledTrajectory {
  std::vector<std::string> joint_names;
  std::vector<double> t;
  Eigen::MatrixXd q, qd, qdd, tau;  ///< samples x joints; tau may be empty (no inertials).
  std::vector<std::string> header_notes;  ///< Lines written as comments at the top of CSV/YAML.

  int samples() const { return static_cast<int>(t.size()); }
};

/// Samples at `rate_hz` from t = 0, plus the exact end point; torques by
/// inverse dynamics when the robot has inertials.
Expected<SampledTrajectory> SampleTrajectory(const RobotModel& model, const Trajectory& trajectory, double rate_hz);

enum class TrajectoryFormat { kCsv, kJson, kRos };

/// "csv", "json" or "ros".
Expected<TrajectoryFormat> ParseTrajectoryFormat(const std::string& name);

std::string FormatTrajectoryCsv(const SampledTrajectory& trajectory);
std::string FormatTrajectoryJson(const SampledTrajectory& trajectory);
std::string FormatTrajectoryRosYaml(const SampledTrajectory& trajectory);

/// Formats and writes atomically.
Status WriteTrajectory(const std::string& path, const SampledTrajectory& trajectory, TrajectoryFormat format);

/// Parses a trajectory CSV (header t,<joint>...,qd_<joint>...,qdd_<joint>...[,tau_<joint>...]).
/// Joints must exist in the robot; robot joints missing from the file are
/// held at `hold` (zero velocity and acceleration).
Expected<SampledTrajectory> ParseTrajectoryCsv(const std::string& text, const std::string& source,
                                               const RobotModel& model, const Eigen::VectorXd& hold);
Expected<SampledTrajectory> ReadTrajectoryCsv(const std::string& path, const RobotModel& model,
                                              const Eigen::VectorXd& hold);

/// What `sketchmimic check` measures: every row's velocities, accelerations
/// and torques, and torques at 1 kHz between rows (states interpolated
/// linearly, which cannot exceed the rows' own velocities and accelerations).
LimitRatios CheckSampledTrajectory(const RobotModel& model, const SampledTrajectory& trajectory, bool check_torque);

}  // namespace sketchmimic
