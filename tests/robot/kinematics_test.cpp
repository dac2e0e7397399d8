// Forward kinematics and point Jacobians, checked against KDL on every shipped
// robot and against finite differences.
#include "robot/kinematics.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treejnttojacsolver.hpp>

#include "reference/kdl_reference.hpp"
#include "robot/dynamics.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::BuildKdlReference;
using testing::ShippedRobotPaths;

constexpr int kStates = 120;
constexpr double kRelTol = 1e-9;

std::string RobotName(const ::testing::TestParamInfo<std::string>& info) {
  return std::filesystem::path(info.param).stem().string();
}

KDL::JntArray ToKdlJoints(const RobotModel& model, const testing::KdlReference& ref, const Eigen::VectorXd& q) {
  KDL::JntArray out(ref.tree.getNrOfJoints());
  for (int i = 0; i < model.nq(); ++i) out(ref.q_index_of_joint.at(model.DofName(i))) = q[i];
  return out;
}

class KinematicsVsKdl : public ::testing::TestWithParam<std::string> {};

TEST_P(KinematicsVsKdl, LinkPosesMatch) {
  const auto model = testing::LoadOrDie(GetParam());
  const auto ref = BuildKdlReference(GetParam());
  ASSERT_EQ(static_cast<int>(ref.tree.getNrOfJoints()), model->nq());
  KDL::TreeFkSolverPos_recursive fk(ref.tree);
  RobotData data(*model);
  std::mt19937_64 rng(7);
  for (int k = 0; k < kStates; ++k) {
    const Eigen::VectorXd q = testing::RandomConfiguration(*model, rng);
    ASSERT_TRUE(ForwardKinematics(*model, data, q).ok());
    const KDL::JntArray qk = ToKdlJoints(*model, ref, q);
    for (int l = 0; l < static_cast<int>(model->links().size()); ++l) {
      const std::string& name = model->links()[l].name;
      KDL::Frame frame;
      ASSERT_GE(fk.JntToCart(qk, frame, name), 0) << name;
      const Transform pose = LinkPose(*model, data, l);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(pose.translation[r], frame.p(r), kRelTol * std::max(1.0, frame.p.Norm()))
            << "link " << name << " state " << k;
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(pose.rotation(r, c), frame.M(r, c), kRelTol) << "link " << name << " state " << k;
        }
      }
    }
  }
}

TEST_P(KinematicsVsKdl, PointJacobiansMatch) {
  const auto model = testing::LoadOrDie(GetParam());
  const auto ref = BuildKdlReference(GetParam());
  KDL::TreeJntToJacSolver jac_solver(ref.tree);
  RobotData data(*model);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  Eigen::Matrix3Xd jacobian(3, model->nq());
  for (int k = 0; k < kStates; ++k) {
    const Eigen::VectorXd q = testing::RandomConfiguration(*model, rng);
    ASSERT_TRUE(ForwardKinematics(*model, data, q).ok());
    const KDL::JntArray qk = ToKdlJoints(*model, ref, q);
    for (int l = 1; l < static_cast<int>(model->links().size()); ++l) {
      const RobotPoint point{l, Eigen::Vector3d(offset(rng), offset(rng), offset(rng))};
      ASSERT_TRUE(PointJacobian(*model, data, point, jacobian).ok());
      KDL::Jacobian jk(model->nq());
      ASSERT_GE(jac_solver.JntToJac(qk, jk, model->links()[l].name), 0);
      // KDL's reference point is the link origin: shift it to the point.
      const Transform pose = LinkPose(*model, data, l);
      const Eigen::Vector3d shift = pose.rotation * point.offset;
      jk.changeRefPoint(KDL::Vector(shift.x(), shift.y(), shift.z()));
      const double scale = std::max(1.0, jacobian.norm());
      for (int i = 0; i < model->nq(); ++i) {
        const int ki = ref.q_index_of_joint.at(model->DofName(i));
        for (int r = 0; r < 3; ++r) {
          EXPECT_NEAR(jacobian(r, i), jk(r, ki), kRelTol * scale)
              << "link " << model->links()[l].name << " dof " << i << " row " << r << " state " << k;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, KinematicsVsKdl, ::testing::ValuesIn(ShippedRobotPaths()), RobotName);

class KinematicsFiniteDifference : public ::testing::TestWithParam<std::string> {};

TEST_P(KinematicsFiniteDifference, PointJacobianMatchesCentralDifferences) {
  const auto model = testing::LoadOrDie(GetParam());
  RobotData data(*model);
  std::mt19937_64 rng(3);
  Eigen::Matrix3Xd jacobian(3, model->nq());
  const double h = 1e-6;
  for (int k = 0; k < 30; ++k) {
    const Eigen::VectorXd q = testing::RandomConfiguration(*model, rng);
    const int link = static_cast<int>(model->links().size()) - 1;
    const RobotPoint point{link, Eigen::Vector3d(0.1, -0.05, 0.2)};
    ASSERT_TRUE(ForwardKinematics(*model, data, q).ok());
    ASSERT_TRUE(PointJacobian(*model, data, point, jacobian).ok());
    for (int i = 0; i < model->nq(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      ASSERT_TRUE(ForwardKinematics(*model, data, qp).ok());
      const Eigen::Vector3d pp = PointPosition(*model, data, point);
      ASSERT_TRUE(ForwardKinematics(*model, data, qm).ok());
      const Eigen::Vector3d pm = PointPosition(*model, data, point);
      const Eigen::Vector3d fd = (pp - pm) / (2 * h);
      EXPECT_LT((fd - jacobian.col(i)).norm(), 1e-7 * std::max(1.0, fd.norm())) << "dof " << i << " state " << k;
    }
  }
}

// The unchecked calls for configurations known to fit (issue 26, item 5) are
// the checked ones without the checks: the same poses, J qd and torques.
TEST_P(KinematicsFiniteDifference, UncheckedCallsMatchTheCheckedOnes) {
  const auto model = testing::LoadOrDie(GetParam());
  RobotData checked(*model), fitted(*model);
  std::mt19937_64 rng(5);
  Eigen::Matrix3Xd jacobian(3, model->nq());
  Eigen::VectorXd tau_checked(model->nq()), tau_fitted(model->nq());
  const RobotPoint point{static_cast<int>(model->links().size()) - 1, Eigen::Vector3d(0.1, -0.05, 0.2)};
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = testing::RandomConfiguration(*model, rng);
    const Eigen::VectorXd qd = Eigen::VectorXd::Random(model->nq()), qdd = Eigen::VectorXd::Random(model->nq());
    ASSERT_TRUE(ForwardKinematics(*model, checked, q).ok());
    PoseBodies(*model, fitted, q);
    for (int b = 0; b < checked.num_bodies; ++b) {
      EXPECT_EQ(checked.world_from_body[b].translation, fitted.world_from_body[b].translation);
      EXPECT_EQ(checked.world_from_body[b].rotation, fitted.world_from_body[b].rotation);
    }
    ASSERT_TRUE(PointJacobian(*model, checked, point, jacobian).ok());
    const Eigen::Vector3d v = jacobian * qd;
    EXPECT_LT((PointVelocity(*model, fitted, point, qd) - v).norm(), 1e-12 * std::max(1.0, v.norm()));
    ASSERT_TRUE(InverseDynamics(*model, checked, q, qd, qdd, tau_checked).ok());
    JointTorques(*model, fitted, q, qd, qdd, tau_fitted);
    EXPECT_EQ(tau_checked, tau_fitted);
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, KinematicsFiniteDifference, ::testing::ValuesIn(ShippedRobotPaths()),
                         RobotName);

TEST(Kinematics, WrongSizesAreReported) {
  const auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  RobotData data(*model);
  const Status status = ForwardKinematics(*model, data, Eigen::VectorXd::Zero(model->nq() + 1));
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("expected nq = 4"), std::string::npos) << status.message();
  Eigen::Matrix3Xd wrong(3, 2);
  ASSERT_TRUE(ForwardKinematics(*model, data, Eigen::VectorXd::Zero(model->nq())).ok());
  EXPECT_FALSE(PointJacobian(*model, data, RobotPoint{1, Eigen::Vector3d::Zero()}, wrong).ok());
  Eigen::Matrix3Xd jac(3, model->nq());
  EXPECT_FALSE(PointJacobian(*model, data, RobotPoint{99, Eigen::Vector3d::Zero()}, jac).ok());
}

TEST(Kinematics, Planar4ReachIsSixInItsVerticalPlane) {
  const auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  RobotData data(*model);
  ASSERT_TRUE(ForwardKinematics(*model, data, Eigen::VectorXd::Zero(4)).ok());
  const int tip = *model->FindLink("tip");
  EXPECT_NEAR((PointPosition(*model, data, RobotPoint{tip, Eigen::Vector3d::Zero()}) - Eigen::Vector3d(6, 0, 0)).norm(),
              0.0, 1e-12);
  Eigen::VectorXd up = Eigen::VectorXd::Zero(4);
  up[0] = M_PI / 2;  // positive joint1 raises the arm towards +z
  ASSERT_TRUE(ForwardKinematics(*model, data, up).ok());
  EXPECT_NEAR((PointPosition(*model, data, RobotPoint{tip, Eigen::Vector3d::Zero()}) - Eigen::Vector3d(0, 0, 6)).norm(),
              0.0, 1e-12);
}

}  // namespace
}  // namespace sketchmimic
