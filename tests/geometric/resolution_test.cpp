// How many control points a stroke gets, and telling a stroke out of reach
// from a path with too few control points (issue 13: a circle drawn 8 times
// round well inside planar4's reach was called "out of reach" at 16).
#include "geometric/resolution.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A circle in planar4's XZ plane drawn `turns` times round at 160 Hz; jitter
// adds mouse-like noise (in metres) to every sample.
Sketch Circle(double turns, double seconds, double radius = 1.2, double jitter = 0.0) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, jitter > 0.0 ? jitter : 1.0);
  Sketch s;
  s.source = "circle";
  const int n = static_cast<int>(seconds * 160.0);
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n, a = 2.0 * M_PI * turns * u;
    Eigen::Vector3d x(3.0 + radius * std::cos(a), 0.0, 2.0 + radius * std::sin(a));
    if (jitter > 0.0) x += Eigen::Vector3d(noise(rng), 0.0, noise(rng));
    s.t.push_back(seconds * u);
    s.x.push_back(x);
  }
  return s;
}

TEST(Resolution, TurnsCountFullTurnsOfTheStrokeNotItsJitter) {
  for (double turns : {1.0, 3.0, 8.0}) {
    EXPECT_NEAR(StrokeTurns(Circle(turns, 5.0 * turns)), turns, 0.1 * turns) << turns;
    // 1 cm of jitter on a 1.2 m circle, as a mouse draws it.
    EXPECT_NEAR(StrokeTurns(Circle(turns, 5.0 * turns, 1.2, 0.01)), turns, 0.15 * turns) << turns;
  }
  Sketch line;
  for (int i = 0; i <= 100; ++i) {
    line.t.push_back(0.01 * i);
    line.x.push_back(Eigen::Vector3d(0.02 * i, 0.0, 1.0));
  }
  EXPECT_LT(StrokeTurns(line), 0.01);
}

TEST(Resolution, TheAutomaticCountFollowsTheTurningWithinItsBounds) {
  const auto target = [](Sketch s) { return std::vector<MimicTarget>{MimicTarget{RobotPoint{1}, std::move(s), 1.0}}; };
  EXPECT_EQ(AutomaticControlPoints(target(Circle(0.3, 2.0))), kMinAutomaticControlPoints);
  const int three = AutomaticControlPoints(target(Circle(3.0, 10.0)));
  const int eight = AutomaticControlPoints(target(Circle(8.0, 50.0)));
  EXPECT_GT(three, kMinAutomaticControlPoints);
  EXPECT_GT(eight, three);
  EXPECT_EQ(AutomaticControlPoints(target(Circle(30.0, 60.0))), kMaxAutomaticControlPoints);
  // The most turning stroke decides when there are several.
  std::vector<MimicTarget> both = target(Circle(0.3, 50.0));
  both.push_back(target(Circle(8.0, 50.0))[0]);
  EXPECT_EQ(AutomaticControlPoints(both), eight);
}

SolveResult SolveCircle(int control_points) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  auto solver = SketchSolver::Create(model, {MimicTarget{RobotPoint{*model->FindLink("tip")}, Circle(8.0, 50.0), 1.0}});
  EXPECT_TRUE(solver.ok()) << solver.status().message();
  SolveOptions o;
  o.geometric.alpha = 1e-8;
  o.geometric.control_points = control_points;
  auto r = (*solver)->Solve(o);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return *r;
}

TEST(Resolution, AReachableStrokeWithTooFewControlPointsIsCalledUnderResolvedNotOutOfReach) {
  const SolveResult sixteen = SolveCircle(16);
  EXPECT_GT(std::sqrt(sixteen.metrics.geometric_mse), 0.1);
  ASSERT_EQ(sixteen.metrics.warnings.size(), 1u);
  EXPECT_THAT(sixteen.metrics.warnings[0], HasSubstr("16 control points are too few for this stroke (try 32)"));
  EXPECT_THAT(sixteen.metrics.warnings[0], Not(HasSubstr("out of reach")));
  // The automatic count follows the eight turns, and no warning is needed.
  const SolveResult automatic = SolveCircle(kAutomaticControlPoints);
  EXPECT_GE(automatic.metrics.control_points, 50);
  EXPECT_LT(std::sqrt(automatic.metrics.geometric_mse), 0.05);
  EXPECT_TRUE(automatic.metrics.warnings.empty()) << automatic.metrics.warnings[0];
}

}  // namespace
}  // namespace sketchmimic
