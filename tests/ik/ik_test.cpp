// IK converges to reachable targets within the joint limits, and gets as close
// as it can to unreachable ones.
#include "ik/ik.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

TEST(Ik, ConvergesToRandomReachableTargetsWithinLimits) {
  for (const auto& [name, link] : {std::pair<std::string, std::string>{"planar4", "tip"}, {"staubli_tx90l", "tool0"}}) {
    const auto model = testing::LoadOrDie(testing::SourcePath("robots/" + name + ".urdf"));
    RobotData data(*model);
    std::mt19937_64 rng(5);
    const RobotPoint tip{*model->FindLink(link), Eigen::Vector3d::Zero()};
    int converged = 0;
    const int trials = 50;
    for (int k = 0; k < trials; ++k) {
      const Eigen::VectorXd goal_q = testing::RandomConfiguration(*model, rng);
      ASSERT_TRUE(ForwardKinematics(*model, data, goal_q).ok());
      const Eigen::Vector3d goal = PointPosition(*model, data, tip);
      // Seed near the goal configuration, as the path initialization does.
      const Eigen::VectorXd seed = ClampToLimits(*model, goal_q + 0.3 * Eigen::VectorXd::Random(model->nq()));
      auto result = SolveIk(*model, data, {IkTarget{tip, goal, 1.0}}, seed);
      ASSERT_TRUE(result.ok());
      for (int j = 0; j < model->nq(); ++j) {
        EXPECT_GE(result->q[j], model->limits()[j].lower);
        EXPECT_LE(result->q[j], model->limits()[j].upper);
      }
      converged += result->converged;
      if (result->converged) EXPECT_LT(result->error, 1e-6);
    }
    EXPECT_GE(converged, trials * 9 / 10) << name;
  }
}

TEST(Ik, UnreachableTargetGivesTheClosestPoint) {
  const auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  RobotData data(*model);
  const RobotPoint tip{*model->FindLink("tip"), Eigen::Vector3d::Zero()};
  auto result = SolveIk(*model, data, {IkTarget{tip, Eigen::Vector3d(10, 0, 0), 1.0}}, Eigen::VectorXd::Constant(4, 0.2));
  ASSERT_TRUE(result.ok());
  EXPECT_FALSE(result->converged);
  EXPECT_NEAR(result->error, 4.0, 1e-3) << "the arm of reach 6 stretches towards x = 10";
}

TEST(Ik, RejectsBadArguments) {
  const auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  RobotData data(*model);
  const RobotPoint tip{*model->FindLink("tip"), Eigen::Vector3d::Zero()};
  EXPECT_FALSE(SolveIk(*model, data, {IkTarget{tip, Eigen::Vector3d(1, 0, 0), 1.0}}, Eigen::VectorXd::Zero(3)).ok());
  EXPECT_FALSE(SolveIk(*model, data, {}, Eigen::VectorXd::Zero(4)).ok());
  EXPECT_FALSE(SolveIk(*model, data, {IkTarget{tip, Eigen::Vector3d(NAN, 0, 0), 1.0}}, Eigen::VectorXd::Zero(4)).ok());
}

}  // namespace
}  // namespace sketchmimic
