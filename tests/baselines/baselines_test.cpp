// The paper's baselines: Pollard-style tracking keeps the sketch's clock and
// the limits; coupled and iterative decoupled improve on their common start
// and return trajectories that pass the 1 kHz check.
#include <gtest/gtest.h>

#include "baselines/baselines.hpp"
#include "baselines/pollard.hpp"
#include "geometric/initial_path.hpp"
#include "geometric/path_fit.hpp"
#include "spline/knots.hpp"
#include "support/test_support.hpp"
#include "io/sketch_io.hpp"

namespace sketchmimic {
namespace {

std::vector<MimicTarget> LoopsTargets(const RobotModel& model, double time_scale = 1.0) {
  auto sketch = ReadSketchCsv(testing::SourcePath("assets/sketches/planar4_loops.csv"));
  EXPECT_TRUE(sketch.ok());
  for (double& t : sketch->t) t *= time_scale;
  return {MimicTarget{RobotPoint{*model.FindLink("tip"), Eigen::Vector3d::Zero()}, *sketch, 1.0}};
}

double Objective(const SolveMetrics& m, double beta, double gamma) {
  return m.geometric_mse + beta * m.temporal_mse + gamma * m.duration;
}

// J of the baselines' common starting point: the IK-seeded initial path, time-optimally timed.
double StartObjective(std::shared_ptr<const RobotModel> model, const std::vector<MimicTarget>& targets,
                      const BaselineOptions& o) {
  auto param = ParameterizeTargets(targets);
  EXPECT_TRUE(param.ok());
  const BSplineBasis basis = CurvatureBasedBasis(param->curves(), o.control_points);
  auto cp = InitialControlPoints(*model, targets, *param, basis, 4, 1);
  EXPECT_TRUE(cp.ok());
  const JointPath path{basis, *cp};
  TimingOptions to;
  to.segments = o.segments;
  const SketchTiming timing = MakeSketchTiming(*param, o.segments);
  auto ts = TimingSolver::Create(model, path, timing, to);
  EXPECT_TRUE(ts.ok());
  auto r = (*ts)->Solve(o.beta, o.gamma);
  EXPECT_TRUE(r.ok());
  const SolveMetrics m = ComputeMetrics(*model, targets, *param,
                                        Trajectory{path, r->scaling}, true, 1e-3);
  return Objective(m, o.beta, o.gamma);
}

// The paper's baselines time-scale without jerk limits (the CLI drops them for these methods).
TEST(Pollard, KeepsTheSketchClockAndEveryLimit) {
  auto model = std::make_shared<const RobotModel>(
      WithoutJerkLimits(*testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"))));
  const auto targets = LoopsTargets(*model);
  auto r = SolvePollard(model, targets);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_NEAR(r->trajectory.t.back(), 3.0, 1e-9);
  EXPECT_LE(r->metrics.ratios.Max(), 1.0 + 1e-9) << DescribeRatios(*model, r->metrics.ratios, true);
  EXPECT_LE(r->metrics.ratios.position_excess, 1e-9);
  // The same samples through the check `sketchmimic check` runs.
  const LimitRatios checked = CheckSamples(*model, r->trajectory, true).ratios;
  EXPECT_LE(checked.Max(), 1.0 + 1e-3);
  // Too fast for planar4: the tip cannot stay on the path.
  EXPECT_GT(r->metrics.geometric_mse, 0.1);
}

TEST(Pollard, FollowsASketchSlowEnoughForTheRobot) {
  // Pollard-style tracking steps its acceleration: it plans without jerk limits (as the CLI does).
  auto model = std::make_shared<const RobotModel>(
      WithoutJerkLimits(*testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"))));
  auto r = SolvePollard(model, LoopsTargets(*model, 6.0));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_NEAR(r->trajectory.t.back(), 18.0, 1e-9);
  EXPECT_LT(r->metrics.geometric_mse, 1e-3);
  EXPECT_TRUE(r->metrics.feasible);
  EXPECT_LE(r->metrics.ratios.Max(), 1.0 + 1e-9);
}

TEST(Pollard, ItsStepsBreakAJerkLimitAndItsCertificateSaysSo) {
  // Regression: Pollard's own check never looked at jerk, so on a robot with
  // jerk limits its stepped accelerations were "feasible". The certificate
  // (the one `check` runs) sees the mean jerk between samples.
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  ASSERT_TRUE(model->has_jerk_limits());
  auto r = SolvePollard(model, LoopsTargets(*model, 6.0));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_FALSE(r->metrics.feasible);
  EXPECT_GT(r->metrics.ratios[LimitKind::kJerk].ratio, 2.0);
  EXPECT_TRUE(r->metrics.ratios[LimitKind::kJerk].implied);
}

TEST(Coupled, ImprovesOnItsStartAndPassesTheDenseCheck) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  const auto targets = LoopsTargets(*model);
  BaselineOptions o;
  o.beta = 1.0;
  o.gamma = 0.01;
  o.segments = 40;
  o.max_iterations = 60;
  auto r = SolveCoupled(model, targets, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->metrics.feasible) << r->metrics.ratios.Max();
  EXPECT_GT(r->iterations, 0);
  EXPECT_LT(Objective(r->metrics, o.beta, o.gamma), StartObjective(model, targets, o));
}

TEST(IterativeDecoupled, ImprovesOnItsStartAndPassesTheDenseCheck) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  const auto targets = LoopsTargets(*model);
  BaselineOptions o;
  o.beta = 0.0;
  o.gamma = 0.01;
  o.segments = 30;
  o.max_iterations = 4;
  auto r = SolveIterativeDecoupled(model, targets, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->metrics.feasible) << r->metrics.ratios.Max();
  EXPECT_GT(r->evaluations, 4 * 64);  // every outer gradient is 64 inner stage-2 solves
  EXPECT_LT(Objective(r->metrics, o.beta, o.gamma), StartObjective(model, targets, o));
}

TEST(Baselines, StopWhenCancelled) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  StopSource stop;
  stop.RequestStop();
  BaselineOptions o;
  o.segments = 30;
  auto c = SolveCoupled(model, LoopsTargets(*model), o, {}, stop.token());
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().code(), StatusCode::kCancelled);
}

}  // namespace
}  // namespace sketchmimic
