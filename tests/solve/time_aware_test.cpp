// The time-aware path stage (decoupled+): the envelope-theorem gradient of
// stage 2's optimum against finite differences of re-solved optima, and the
// outer loop against the decoupled method it starts from.
#include <gtest/gtest.h>

#include <cstdio>

#include "io/sketch_io.hpp"
#include "solve/sketch_solver.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

std::vector<MimicTarget> LoopsTargets(const RobotModel& model) {
  auto sketch = ReadSketchCsv(testing::SourcePath("assets/sketches/planar4_loops.csv"));
  EXPECT_TRUE(sketch.ok());
  return {MimicTarget{RobotPoint{*model.FindLink("tip"), Eigen::Vector3d::Zero()}, *sketch, 1.0}};
}

// A stage-1 path of the loops (the decoupled method's, 16 control points).
JointPath LoopsPath(std::shared_ptr<const RobotModel> model, const std::vector<MimicTarget>& targets,
                    SketchTiming* timing, int segments) {
  auto solver = SketchSolver::Create(model, targets);
  EXPECT_TRUE(solver.ok());
  SolveOptions o;
  o.geometric.alpha = 1e-8;
  o.geometric.control_points = 16;
  o.timing.segments = segments;
  auto r = (*solver)->Solve(o);
  EXPECT_TRUE(r.ok()) << r.status().message();
  *timing = MakeSketchTiming((*solver)->parameterization(), segments);
  return r->trajectory.path;
}

// beta f_t + gamma t_f at the optimum of a fresh solve of this path.
double InnerOptimum(std::shared_ptr<const RobotModel> model, const JointPath& path, const SketchTiming& timing,
                    const TimingOptions& options, double beta, double gamma) {
  auto solver = TimingSolver::Create(model, path, timing, options);
  EXPECT_TRUE(solver.ok()) << solver.status().message();
  auto r = (*solver)->Solve(beta, gamma);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return beta * r->temporal_error + gamma * r->scaling.duration();
}

void ExpectGradientMatchesDifferences(std::shared_ptr<const RobotModel> model, double beta, double gamma) {
  const auto targets = LoopsTargets(*model);
  SketchTiming timing;
  const int segments = 60;
  const JointPath path = LoopsPath(model, targets, &timing, segments);
  TimingOptions o;
  o.segments = segments;
  o.smooth_profile = true;
  o.max_refinements = 0;        // the same constraint points for every re-solve
  o.uniform_slowdown = false;
  o.objective_tolerance = 1e-12;
  auto solver = TimingSolver::Create(model, path, timing, o);
  ASSERT_TRUE(solver.ok());
  ASSERT_TRUE((*solver)->Solve(beta, gamma).ok());
  auto g = (*solver)->ObjectiveGradient(beta, gamma);
  ASSERT_TRUE(g.ok()) << g.status().message();
  ASSERT_EQ(g->rows(), path.basis.num_control_points());
  ASSERT_EQ(g->cols(), model->nq());
  // Central differences of the re-solved optimum along every joint of a few
  // control points, and along one random direction through all of them.
  const double h = 1e-5;
  int compared = 0;
  double worst = 0.0;
  const double scale = g->cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (int a : {2, 5, 8, 11, 13}) {
    for (int j = 0; j < model->nq(); ++j) {
      JointPath up = path, down = path;
      up.control_points(a, j) += h;
      down.control_points(a, j) -= h;
      const double fd = (InnerOptimum(model, up, timing, o, beta, gamma) -
                         InnerOptimum(model, down, timing, o, beta, gamma)) / (2 * h);
      worst = std::max(worst, std::abs(fd - (*g)(a, j)) / scale);
      ++compared;
      EXPECT_NEAR((*g)(a, j), fd, 2e-3 * scale) << "control point " << a << ", joint " << j;
    }
  }
  std::printf("beta %g: %d entries, worst difference %.2e of the largest entry %.3g\n", beta, compared, worst, scale);
  Eigen::MatrixXd dir = Eigen::MatrixXd::Random(path.control_points.rows(), path.control_points.cols());
  JointPath up = path, down = path;
  up.control_points += h * dir;
  down.control_points -= h * dir;
  const double fd =
      (InnerOptimum(model, up, timing, o, beta, gamma) - InnerOptimum(model, down, timing, o, beta, gamma)) / (2 * h);
  const double analytic = (g->array() * dir.array()).sum();
  EXPECT_NEAR(analytic, fd, 2e-3 * std::abs(fd));
}

TEST(TimeAware, EnvelopeGradientMatchesDifferencesOfTheOptimumWithJerkLimits) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  ASSERT_TRUE(model->has_jerk_limits());
  ExpectGradientMatchesDifferences(model, 1.0, 0.01);
  ExpectGradientMatchesDifferences(model, 0.0, 0.01);
}

TEST(TimeAware, EnvelopeGradientMatchesDifferencesOfTheOptimumWithoutJerkLimits) {
  auto model = std::make_shared<const RobotModel>(
      WithoutJerkLimits(*testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"))));
  ExpectGradientMatchesDifferences(model, 10.0, 0.01);
}

TEST(TimeAware, LowersTheObjectiveOfTheDecoupledSolveAndKeepsEveryLimit) {
  auto model = std::make_shared<const RobotModel>(
      WithoutJerkLimits(*testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"))));
  const auto targets = LoopsTargets(*model);
  auto solver = SketchSolver::Create(model, targets);
  ASSERT_TRUE(solver.ok());
  SolveOptions o;
  o.geometric.alpha = 1e-8;
  o.geometric.control_points = 16;
  o.timing.segments = 60;
  o.timing.beta = 1.0;
  o.timing.gamma = 0.01;
  std::vector<double> objectives;
  auto r = (*solver)->SolveTimeAware(o, {}, [&](const ProgressReport& p) {
    if (p.stage == SolveStage::kTimeAware) objectives.push_back(p.objective);
  });
  ASSERT_TRUE(r.ok()) << r.status().message();
  const SolveMetrics& m = r->metrics;
  std::printf("J %.5f from decoupled %.5f in %d outer steps (%zu tried), %.1f ms; f_g %.3g t_f %.3f\n", m.objective,
              m.decoupled_objective, m.outer_iterations, objectives.size(), m.diagnostics.total_ms, m.geometric_mse,
              m.duration);
  EXPECT_GE(m.outer_iterations, 1);
  EXPECT_LT(m.objective, 0.9 * m.decoupled_objective);
  for (size_t k = 1; k < objectives.size(); ++k) EXPECT_LE(objectives[k], objectives[k - 1]);
  EXPECT_TRUE(m.feasible);
  EXPECT_LE(m.ratios.Max(), 1.0 + 1e-3);
  // The cache is the decoupled method's again for a plain solve.
  auto plain = (*solver)->Solve(o);
  ASSERT_TRUE(plain.ok());
  EXPECT_NEAR(plain->metrics.objective, m.decoupled_objective, 1e-9);
}

}  // namespace
}  // namespace sketchmimic
