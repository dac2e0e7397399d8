#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "io/robot_loader.hpp"
#include "robot/dynamics.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::testing {

namespace fs = std::filesystem;

std::string SourcePath(const std::string& relative) { return (fs::path(SKETCHMIMIC_SOURCE_DIR) / relative).string(); }

std::vector<std::string> ShippedRobotPaths() {
  std::vector<std::string> paths;
  for (const auto& entry : fs::directory_iterator(SourcePath("robots"))) {
    if (entry.path().extension() == ".urdf") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::shared_ptr<const RobotModel> LoadOrDie(const std::string& urdf_path) {
  auto model = LoadRobot(urdf_path);
  if (!model.ok()) {
    ADD_FAILURE() << "cannot load " << urdf_path << ": " << model.status().message();
    std::abort();
  }
  return *model;
}

Eigen::VectorXd RandomConfiguration(const RobotModel& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.nq());
  for (int i = 0; i < model.nq(); ++i) {
    const DofLimits& l = model.limits()[i];
    const double lo = std::isfinite(l.lower) ? l.lower : -M_PI;
    const double hi = std::isfinite(l.upper) ? l.upper : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

Eigen::VectorXd RandomSymmetric(const Eigen::VectorXd& scale, std::mt19937_64& rng) {
  Eigen::VectorXd v(scale.size());
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < scale.size(); ++i) v[i] = scale[i] * unit(rng);
  return v;
}

Eigen::VectorXd VelocityLimits(const RobotModel& model) {
  Eigen::VectorXd v(model.nq());
  for (int i = 0; i < model.nq(); ++i) v[i] = std::isfinite(model.limits()[i].velocity) ? model.limits()[i].velocity : 3.0;
  return v;
}

Eigen::VectorXd AccelerationLimits(const RobotModel& model) {
  Eigen::VectorXd v(model.nq());
  for (int i = 0; i < model.nq(); ++i) {
    v[i] = std::isfinite(model.limits()[i].acceleration) ? model.limits()[i].acceleration : 10.0;
  }
  return v;
}

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "sketchmimic-test-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) std::abort();
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::Write(const std::string& name, const std::string& content) const {
  const std::string p = (fs::path(path_) / name).string();
  fs::create_directories(fs::path(p).parent_path());
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

}  // namespace sketchmimic::testing

namespace sketchmimic::testing {
bool FileExists(const std::string& path) { return std::filesystem::exists(path); }

Eigen::Vector3d CentreOfMass(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  EXPECT_TRUE(ForwardKinematics(model, data, q).ok());
  return sketchmimic::CentreOfMass(model, data);
}

Eigen::Matrix<double, 6, 1> Momentum(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qd) {
  Eigen::MatrixXd mass(model.nq() + 6, model.nq() + 6);
  EXPECT_TRUE(FloatingMassMatrix(model, data, q, mass).ok());
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nq() + 6);
  v.tail(model.nq()) = qd;
  return (mass * v).head<6>();
}

}  // namespace sketchmimic::testing
