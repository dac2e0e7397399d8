// Helpers shared by the tests: the shipped robots and seeded random states.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "robot/robot_data.hpp"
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

/// The robot's centre of mass at q, the root fixed (the core's CentreOfMass
/// after forward kinematics; the tests check it against the ZMP at rest,
/// which comes from the dynamics).
Eigen::Vector3d CentreOfMass(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);
/// Its spatial momentum (angular about the world origin, linear) at (q, qd),
/// the root fixed: the first six rows of FloatingMassMatrix times (0, qd).
Eigen::Matrix<double, 6, 1> Momentum(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qd);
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

/// A reader's refusal: expects kInvalidInput and one line, returns the
/// message ("(accepted)" when the reader took the input).
template <typename T>
std::string RefusalMessage(const Expected<T>& read) {
  if (read.ok()) return "(accepted)";
  EXPECT_EQ(read.status().code(), StatusCode::kInvalidInput) << read.status().message();
  EXPECT_EQ(read.status().message().find('\n'), std::string::npos) << read.status().message();
  return read.status().message();
}

}  // namespace sketchmimic::testing
