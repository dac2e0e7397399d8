// The pose the editor shows comes from the worker's pose track, not from
// forward kinematics on the UI thread (issue 26, item 4): the track's pose at
// any time is forward kinematics' within its interpolation bound, playing a result runs no
// kinematics and no distance query, a hand-set pose is computed once per
// change, and the links near a collision are the worker's at every sample.
#include "state/display_pose.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "io/collision_io.hpp"
#include "robot/kinematics.hpp"
#include "state/robot_geometry.hpp"
#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"

namespace sketchmimic::ui {
namespace {

std::shared_ptr<const ResultView> Solved(const testing::Example& ex, const CollisionWorld* world = nullptr) {
  auto solver = SketchSolver::Create(ex.model, ex.targets);
  EXPECT_TRUE(solver.ok()) << solver.status().message();
  auto result = (*solver)->Solve(SolveOptions{});
  EXPECT_TRUE(result.ok()) << result.status().message();
  return BuildResultView(*ex.model, ex.targets, 0, std::move(result).value(), 1, world);
}

void ExpectTrackIsForwardKinematics(const testing::Example& ex) {
  const auto view = Solved(ex);
  const Trajectory& tr = view->result.trajectory;
  ASSERT_FALSE(view->poses.empty());
  RobotData fk(*ex.model), track(*ex.model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> time(-0.1, tr.duration() + 0.1);  // clamped outside
  double worst_m = 0.0, worst_rad = 0.0;
  for (int i = 0; i < 500; ++i) {
    const double t = time(rng);
    ASSERT_TRUE(ForwardKinematics(*ex.model, fk, tr.At(std::clamp(t, 0.0, tr.duration())).q).ok());
    view->poses.At(t, track);
    for (int b = 0; b < fk.num_bodies; ++b) {
      worst_m = std::max(worst_m, (fk.world_from_body[b].translation - track.world_from_body[b].translation).norm());
      const Eigen::AngleAxisd error(fk.world_from_body[b].rotation.transpose() * track.world_from_body[b].rotation);
      worst_rad = std::max(worst_rad, std::abs(error.angle()));
    }
  }
  // Interpolating between samples dt apart is off by at most a dt^2 / 8 for
  // a motion of acceleration a: a body turns with at most the sum of its
  // joints' accelerations plus the square of the sum of their speeds, and a
  // point of it moves with that times its distance from the base.
  double acceleration = 0.0, speed = 0.0, dt = 0.0, reach = 0.0;
  for (const DofLimits& l : ex.model->limits()) {
    acceleration += l.acceleration;
    speed += l.velocity;
  }
  for (size_t k = 1; k < view->poses.t.size(); ++k) dt = std::max(dt, view->poses.t[k] - view->poses.t[k - 1]);
  for (const Eigen::Vector3d& p : view->link_positions) reach = std::max(reach, p.norm());
  const double turn = (acceleration + speed * speed) * dt * dt / 8.0;
  EXPECT_GT(dt, 0.0);
  EXPECT_LT(worst_rad, turn) << "body rotations";
  EXPECT_LT(worst_m, turn * reach) << "body positions";
}

TEST(DisplayPose, TheTracksPoseIsForwardKinematicsOnPlanar4) { ExpectTrackIsForwardKinematics(testing::Planar4Loops()); }

TEST(DisplayPose, TheTracksPoseIsForwardKinematicsOnTheTx90l) { ExpectTrackIsForwardKinematics(testing::Tx90lHello()); }

TEST(DisplayPose, PlayingAResultRunsNoKinematicsAndAHandSetPoseRunsItOncePerChange) {
  const testing::Example ex = testing::Planar4Loops();
  const auto view = Solved(ex);
  DisplayPose pose;
  const double duration = view->result.trajectory.duration();
  for (int frame = 0; frame <= 120; ++frame) pose.Pose(ex.model, view.get(), duration * frame / 120, {});
  EXPECT_EQ(pose.kinematics_runs(), 0);
  Eigen::VectorXd q = ex.model->NeutralConfiguration();
  for (int frame = 0; frame < 30; ++frame) pose.Pose(ex.model, nullptr, 0.0, q);
  EXPECT_EQ(pose.kinematics_runs(), 1);
  q[1] += 0.2;  // a slider moved
  RobotData fk(*ex.model);
  ASSERT_TRUE(ForwardKinematics(*ex.model, fk, q).ok());
  for (int frame = 0; frame < 30; ++frame) {
    EXPECT_EQ(pose.Pose(ex.model, nullptr, 0.0, q).world_from_body.back().translation,
              fk.world_from_body.back().translation);
  }
  EXPECT_EQ(pose.kinematics_runs(), 2);
}

TEST(DisplayPose, TheLinksNearACollisionAreTheWorkersAtEverySample) {
  const testing::Example ex = testing::Tx90lHello();
  const auto collision = LoadRobotCollision(*ex.model);
  ASSERT_TRUE(collision->error.empty()) << collision->error;
  // A margin wide enough that the arm comes within it of the floor.
  CollisionSettings settings;
  settings.floor = true;
  settings.self = false;
  settings.margin = 0.9;
  auto world = SceneCollisionWorld(*ex.model, collision->shapes, collision->pairs, settings);
  ASSERT_TRUE(world.ok() && *world) << world.status().message();
  const auto view = Solved(ex, world->get());
  ASSERT_EQ(view->touching.size(), view->t.size());
  DisplayPose pose;
  RobotData fk(*ex.model);
  int near = 0;
  for (size_t k = 0; k < view->t.size(); ++k) {
    Eigen::VectorXd q(ex.model->nq());
    for (int j = 0; j < ex.model->nq(); ++j) q[j] = view->q[j][k];
    ASSERT_TRUE(ForwardKinematics(*ex.model, fk, q).ok());
    EXPECT_EQ(view->touching[k], TouchingLinks(**world, *ex.model, fk)) << "sample " << k;
    pose.Pose(ex.model, view.get(), view->t[k], {});
    EXPECT_EQ(pose.Touching(*world), view->touching[k]) << "sample " << k;
    if (!view->touching[k].empty()) ++near;
  }
  EXPECT_GT(near, 0) << "the test needs samples near the floor";
  EXPECT_LT(near, static_cast<int>(view->t.size())) << "and samples clear of it";
  EXPECT_EQ(pose.distance_runs(), 0);
}

}  // namespace
}  // namespace sketchmimic::ui
