// A self-colliding motion fixed: the G1's golf swing (the mocap hands pass
// through the robot's hips) drives the arms through the body when collisions
// are not checked; with self-collision on (the two hands on the club may
// touch) the result keeps every other pair 10 mm apart at every millisecond,
// and still follows the swing. About 20 s in Release: the sanitizer runs
// leave it out (scripts/test).
#include <gtest/gtest.h>

#include "collision/clearance.hpp"
#include "io/collision_io.hpp"
#include "io/scene_io.hpp"
#include "io/sketch_io.hpp"
#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {
namespace {

ClearanceReport Check(const RobotModel& model, const CollisionWorld& world, const Trajectory& trajectory) {
  auto sampled = SampleTrajectory(model, trajectory, 1000.0);
  EXPECT_TRUE(sampled.ok());
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k < sampled->samples(); ++k) q.push_back(sampled->q.row(k).transpose());
  return CheckClearance(model, world, q, sampled->t);
}

TEST(SelfCollision, TheG1GolfSwingThroughItsHipsIsFixed) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/unitree_g1_29dof.urdf"));
  const std::vector<MimicTarget> targets = testing::G1GolfTargets(*model);
  // The hands and wrists that hold the club together, as the shipped scene allows them.
  auto scene = ReadSceneFile(testing::SourcePath("assets/scenes/g1_golf.scene.json"));
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  ASSERT_TRUE(scene->collision.has_value());
  ASSERT_FALSE(scene->collision->allowed.empty());
  std::vector<std::string> warnings;
  CollisionOptions options;
  options.allowed = scene->collision->allowed;
  auto world = LoadCollisionWorld(*model, ObstacleSet{}, options, &warnings);
  ASSERT_TRUE(world.ok()) << world.status().message();
  SolveOptions o;
  o.geometric.control_points = 24;  // as the golf scene
  o.geometric.alpha = 1e-8;  // the golf scene's weights
  o.timing.beta = 800.0;
  o.timing.gamma = 0.01;

  auto blind = SketchSolver::Create(model, targets);
  ASSERT_TRUE(blind.ok());
  auto through = (*blind)->Solve(o);
  ASSERT_TRUE(through.ok()) << through.status().message();
  const ClearanceReport before = Check(*model, **world, through->trajectory);
  EXPECT_LT(before.min_distance, -0.05) << "the collision-blind swing should pass through the body: " << before.min_pair;

  o.geometric.collision = *world;
  auto solver = SketchSolver::Create(model, targets);
  ASSERT_TRUE(solver.ok());
  auto clear = (*solver)->Solve(o);
  ASSERT_TRUE(clear.ok()) << clear.status().message();
  EXPECT_TRUE(clear->metrics.collision_free()) << clear->metrics.clearance.min_pair << " "
                                               << clear->metrics.clearance.min_distance;
  EXPECT_TRUE(clear->metrics.feasible);
  const ClearanceReport after = Check(*model, **world, clear->trajectory);
  EXPECT_TRUE(after.clear()) << after.min_pair << " " << after.min_distance;
  EXPECT_GE(after.min_distance, options.margin - 1e-4) << after.min_pair << " at t = " << after.min_time;
  // It still swings: within 0.1 m RMS of the mocap (0.03 m without the checks).
  EXPECT_LT(clear->metrics.geometric_mse, 0.01);
}

}  // namespace
}  // namespace sketchmimic
