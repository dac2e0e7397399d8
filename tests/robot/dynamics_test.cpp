// Inverse dynamics, mass matrix and bias terms: against KDL on every shipped
// robot, against each other (CRBA vs RNEA columns), and their structure.
#include "robot/dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <filesystem>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include "robot/kinematics.hpp"
#include "reference/kdl_reference.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::ShippedRobotPaths;

constexpr int kStates = 120;
constexpr double kRelTol = 1e-9;

std::string RobotName(const ::testing::TestParamInfo<std::string>& info) {
  return std::filesystem::path(info.param).stem().string();
}

class DynamicsOnShippedRobot : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    model_ = testing::LoadOrDie(GetParam());
    if (!model_->has_inertials()) GTEST_SKIP() << "robot has no inertials";
  }
  std::shared_ptr<const RobotModel> model_;
};

// The drives' rotor inertias by joint name, for KDL (its joints' inertia).
std::map<std::string, double> Armature(const RobotModel& model) {
  std::map<std::string, double> out;
  for (int j = 0; j < model.nq(); ++j) out[model.DofName(j)] = model.limits()[j].armature;
  return out;
}

TEST_P(DynamicsOnShippedRobot, InverseDynamicsMatchesKdl) {
  const RobotModel& model = *model_;
  const auto ref = testing::BuildKdlReference(GetParam(), Armature(model));
  const KDL::Vector g(model.gravity().x(), model.gravity().y(), model.gravity().z());
  KDL::TreeIdSolver_RNE solver(ref.tree, g);
  RobotData data(model);
  std::mt19937_64 rng(17);
  const int n = model.nq();
  Eigen::VectorXd tau(n);
  for (int k = 0; k < kStates; ++k) {
    const Eigen::VectorXd q = testing::RandomConfiguration(model, rng);
    const Eigen::VectorXd qd = testing::RandomSymmetric(testing::VelocityLimits(model), rng);
    const Eigen::VectorXd qdd = testing::RandomSymmetric(testing::AccelerationLimits(model), rng);
    ASSERT_TRUE(InverseDynamics(model, data, q, qd, qdd, tau).ok());
    KDL::JntArray kq(n), kqd(n), kqdd(n), ktau(n);
    for (int i = 0; i < n; ++i) {
      const int ki = ref.q_index_of_joint.at(model.DofName(i));
      kq(ki) = q[i];
      kqd(ki) = qd[i];
      kqdd(ki) = qdd[i];
    }
    ASSERT_GE(solver.CartToJnt(kq, kqd, kqdd, KDL::WrenchMap(), ktau), 0);
    Eigen::VectorXd expected(n);
    for (int i = 0; i < n; ++i) expected[i] = ktau(ref.q_index_of_joint.at(model.DofName(i)));
    const double scale = std::max(1.0, expected.norm());
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(tau[i], expected[i], kRelTol * scale) << "dof " << model.DofName(i) << " state " << k;
    }
  }
}

TEST_P(DynamicsOnShippedRobot, MassMatrixEqualsRneaColumnsAndIsSymmetricPositiveDefinite) {
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937_64 rng(23);
  const int n = model.nq();
  Eigen::MatrixXd mass(n, n);
  Eigen::VectorXd g(n), column(n);
  for (int k = 0; k < kStates; ++k) {
    const Eigen::VectorXd q = testing::RandomConfiguration(model, rng);
    ASSERT_TRUE(MassMatrix(model, data, q, mass).ok());
    ASSERT_TRUE(GravityForces(model, data, q, g).ok());
    const double scale = std::max(1.0, mass.norm());
    for (int j = 0; j < n; ++j) {
      ASSERT_TRUE(InverseDynamics(model, data, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Unit(n, j), column).ok());
      column -= g;
      for (int i = 0; i < n; ++i) EXPECT_NEAR(mass(i, j), column[i], kRelTol * scale) << "M(" << i << "," << j << ") state " << k;
    }
    EXPECT_LT((mass - mass.transpose()).norm(), 1e-14 * scale) << "state " << k;
    const Eigen::LLT<Eigen::MatrixXd> llt(mass);
    EXPECT_EQ(llt.info(), Eigen::Success) << "M not positive definite at state " << k;
  }
}

TEST_P(DynamicsOnShippedRobot, BiasTermsSplitInverseDynamics) {
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937_64 rng(29);
  const int n = model.nq();
  Eigen::MatrixXd mass(n, n);
  Eigen::VectorXd c(n), c2(n), g(n), tau(n);
  for (int k = 0; k < kStates; ++k) {
    const Eigen::VectorXd q = testing::RandomConfiguration(model, rng);
    const Eigen::VectorXd qd = testing::RandomSymmetric(testing::VelocityLimits(model), rng);
    const Eigen::VectorXd qdd = testing::RandomSymmetric(testing::AccelerationLimits(model), rng);
    ASSERT_TRUE(MassMatrix(model, data, q, mass).ok());
    ASSERT_TRUE(CoriolisForces(model, data, q, qd, c).ok());
    ASSERT_TRUE(GravityForces(model, data, q, g).ok());
    ASSERT_TRUE(InverseDynamics(model, data, q, qd, qdd, tau).ok());
    const Eigen::VectorXd sum = mass * qdd + c + g;
    EXPECT_LT((sum - tau).norm(), kRelTol * std::max(1.0, tau.norm())) << "state " << k;
    // C(q, qd) is quadratic in qd.
    ASSERT_TRUE(CoriolisForces(model, data, q, 2.5 * qd, c2).ok());
    EXPECT_LT((c2 - 6.25 * c).norm(), kRelTol * std::max(1.0, c2.norm())) << "state " << k;
  }
}

TEST_P(DynamicsOnShippedRobot, PathDynamicsMatchesInverseDynamics) {
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937_64 rng(31);
  const int n = model.nq();
  Eigen::VectorXd a(n), b(n), c(n), tau(n), g(n);
  for (int k = 0; k < kStates; ++k) {
    const Eigen::VectorXd q = testing::RandomConfiguration(model, rng);
    const Eigen::VectorXd dq = testing::RandomSymmetric(Eigen::VectorXd::Constant(n, 2.0), rng);
    const Eigen::VectorXd ddq = testing::RandomSymmetric(Eigen::VectorXd::Constant(n, 5.0), rng);
    ASSERT_TRUE(PathDynamics(model, data, q, dq, ddq, a, b, c).ok());
    // For any sd, sdd: tau(q, q' sd, q'' sd^2 + q' sdd) = a sdd + b sd^2 + c.
    const double sd = 0.7, sdd = -1.3;
    ASSERT_TRUE(InverseDynamics(model, data, q, dq * sd, ddq * sd * sd + dq * sdd, tau).ok());
    EXPECT_LT((a * sdd + b * sd * sd + c - tau).norm(), kRelTol * std::max(1.0, tau.norm())) << "state " << k;
    ASSERT_TRUE(GravityForces(model, data, q, g).ok());
    EXPECT_LT((c - g).norm(), kRelTol * std::max(1.0, g.norm())) << "state " << k;
  }
}

TEST_P(DynamicsOnShippedRobot, SerialChainMassMatrixMatchesKdl) {
  const RobotModel& model = *model_;
  const auto ref = testing::BuildKdlReference(GetParam(), Armature(model));
  // Only serial robots: the chain from the root to the deepest link.
  int deepest = 0;
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    if (model.links()[l].body > model.links()[deepest].body) deepest = l;
  }
  int moving_on_path = 0;
  for (int b = model.links()[deepest].body; b > 0; b = model.bodies()[b].parent) ++moving_on_path;
  if (moving_on_path != model.nq()) GTEST_SKIP() << "not a serial chain";
  KDL::Chain chain;
  ASSERT_TRUE(ref.tree.getChain(ref.root, model.links()[deepest].name, chain));
  const KDL::Vector g(model.gravity().x(), model.gravity().y(), model.gravity().z());
  KDL::ChainDynParam dyn(chain, g);
  RobotData data(model);
  std::mt19937_64 rng(37);
  const int n = model.nq();
  Eigen::MatrixXd mass(n, n);
  for (int k = 0; k < kStates; ++k) {
    const Eigen::VectorXd q = testing::RandomConfiguration(model, rng);
    ASSERT_TRUE(MassMatrix(model, data, q, mass).ok());
    KDL::JntArray kq(n);
    for (int i = 0; i < n; ++i) kq(i) = q[i];  // chain order is the dof order for a serial robot
    KDL::JntSpaceInertiaMatrix km(n);
    ASSERT_GE(dyn.JntToMass(kq, km), 0);
    const double scale = std::max(1.0, mass.norm());
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) EXPECT_NEAR(mass(i, j), km(i, j), kRelTol * scale) << "M(" << i << "," << j << ")";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, DynamicsOnShippedRobot, ::testing::ValuesIn(ShippedRobotPaths()), RobotName);

TEST(Dynamics, WrongSizesAreReported) {
  const auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  RobotData data(*model);
  Eigen::VectorXd tau(4);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(4), bad = Eigen::VectorXd::Zero(3);
  const Status status = InverseDynamics(*model, data, ok, bad, ok, tau);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("qd has size 3"), std::string::npos) << status.message();
  Eigen::MatrixXd mass(3, 3);
  EXPECT_FALSE(MassMatrix(*model, data, ok, mass).ok());
}

TEST(Dynamics, Planar4HoldsItselfHorizontalWithinEffortLimits) {
  // The shipped limits must let the arm hold any pose against gravity
  // (otherwise no motion is feasible), but not by a huge margin.
  const auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  RobotData data(*model);
  Eigen::VectorXd g(4);
  ASSERT_TRUE(GravityForces(*model, data, Eigen::VectorXd::Zero(4), g).ok());
  for (int i = 0; i < 4; ++i) {
    const double ratio = std::abs(g[i]) / model->limits()[i].effort;
    EXPECT_LT(ratio, 0.9) << model->DofName(i);
    EXPECT_GT(ratio, 0.25) << model->DofName(i);
  }
}

}  // namespace
}  // namespace sketchmimic
