// Helpers shared by the tests: the shipped robots and seeded random states.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "robot/robot_model.hpp"

namespace sketchmimic::testing {

/// Absolute path of a file in the source tree, e.g. SourcePath("robots/planar4.urdf").
std::string SourcePath(const std::string& relative);

/// Every URDF shipped in robots/ (sorted).
std::vector<std::string> ShippedRobotPaths();

/// Loads a robot or fails the calling test with the loader's message.
std::shared_ptr<const RobotModel> LoadOrDie(const std::string& urdf_path);

/// Uniform configuration within the position limits ([-pi, pi] when unbounded).
Eigen::VectorXd RandomConfiguration(const RobotModel& model, std::mt19937_64& rng);
/// Uniform vector in [-scale_i, scale_i] per dof.
Eigen::VectorXd RandomSymmetric(const Eigen::VectorXd& scale, std::mt19937_64& rng);
Eigen::VectorXd VelocityLimits(const RobotModel& model);
Eigen::VectorXd AccelerationLimits(const RobotModel& model);

bool FileExists(const std::string& path);

/// A fresh temporary directory, removed when the object goes away.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  /// Writes a file inside the directory and returns its path.
  std::string Write(const std::string& name, const std::string& content) const;

 private:
  std::string path_;
};

}  // namespace sketchmimic::testing
