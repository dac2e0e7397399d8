// The reach shell the editor draws while a stroke is drawn (issue 14): it
// holds every configuration's point, ends where the arm stretched out ends,
// and cuts planar4's plane in the circle of its reach.
#include "robot/reach_shell.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::LoadOrDie;
using testing::SourcePath;

RobotPoint Tip(const RobotModel& model, const std::string& link) { return RobotPoint{*model.FindLink(link), Eigen::Vector3d::Zero()}; }

TEST(ReachShell, Planar4ReachesTheLengthOfItsArmAndNoFarther) {
  const auto model = LoadOrDie(SourcePath("robots/planar4.urdf"));
  const RobotPoint tip = Tip(*model, "tip");
  const ReachShell shell = ReachShell::Sample(*model, tip);
  // Stretched out (all joints at 0) is the farthest the tip gets.
  RobotData data(*model);
  (void)ForwardKinematics(*model, data, Eigen::VectorXd::Zero(model->nq()));
  const Eigen::Vector3d straight = PointPosition(*model, data, tip) - shell.centre();
  EXPECT_NEAR(shell.max_radius(), straight.norm(), 1e-9);
  EXPECT_NEAR(shell.RadiusAlong(straight), straight.norm(), 1e-9);
  // Every reachable point is inside; a point a tenth beyond the reach is not.
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k) {
    (void)ForwardKinematics(*model, data, testing::RandomConfiguration(*model, rng));
    const Eigen::Vector3d p = PointPosition(*model, data, tip);
    ASSERT_TRUE(shell.Contains(p)) << k;
    const Eigen::Vector3d d = p - shell.centre();
    if (d.norm() > 0.1) EXPECT_FALSE(shell.Contains(shell.centre() + 1.1 * straight.norm() * d.normalized())) << k;
  }
  // planar4 moves in XZ: the cut there is the circle of its reach.
  const auto loop = shell.PlaneCut(shell.centre(), Eigen::Vector3d::UnitY(), 90);
  ASSERT_GE(loop.size(), 80u) << "the plane meets the shell all round";
  for (const Eigen::Vector3d& p : loop) {
    EXPECT_NEAR((p - shell.centre()).norm(), straight.norm(), 0.03 * straight.norm());
    EXPECT_NEAR(p.y(), shell.centre().y(), 1e-9);
  }
}

TEST(ReachShell, TheTx90lShellHoldsItsConfigurationsAndIsRepeatable) {
  const auto model = LoadOrDie(SourcePath("robots/staubli_tx90l.urdf"));
  const RobotPoint tip = Tip(*model, "tool0");
  const ReachShell shell = ReachShell::Sample(*model, tip);
  RobotData data(*model);
  std::mt19937_64 rng(3);
  int inside = 0;
  for (int k = 0; k < 500; ++k) {
    (void)ForwardKinematics(*model, data, testing::RandomConfiguration(*model, rng));
    inside += shell.Contains(PointPosition(*model, data, tip), 0.02);
  }
  EXPECT_GE(inside, 495) << "a fresh configuration's point is inside (2 cm to spare)";
  EXPECT_FALSE(shell.Contains(shell.centre() + Eigen::Vector3d(0, 0, 1.2 * shell.max_radius())));
  const ReachShell again = ReachShell::Sample(*model, tip);
  EXPECT_EQ(again.max_radius(), shell.max_radius()) << "seeded";
}

}  // namespace
}  // namespace sketchmimic
