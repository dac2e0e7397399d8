// The one export pipeline (solve/export.hpp): rate, thinning, the infeasible
// gate and its header, with a result that stays infeasible after every
// fallback (a starved refinement budget, no uniform slowdown, no tolerance).
#include "solve/export.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/examples.hpp"
#include "solve/sketch_solver.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

SolveResult LoopsSolve(bool starve) {
  const auto ex = testing::Planar4Loops();
  auto solver = SketchSolver::Create(ex.model, ex.targets);
  EXPECT_TRUE(solver.ok());
  SolveOptions o;
  o.geometric.alpha = 1e-7;
  if (starve) {
    o.timing.max_refinements = 0;
    o.timing.uniform_slowdown = false;
    o.timing.feasibility_tolerance = 0.0;
  }
  auto r = (*solver)->Solve(o);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return *r;
}

TEST(Export, SamplesAFeasibleResultAtTheRateWithAHeader) {
  const auto ex = testing::Planar4Loops();
  const SolveResult r = LoopsSolve(false);
  ASSERT_TRUE(r.metrics.feasible);
  ExportOptions o;
  o.rate_hz = 100.0;
  o.origin = "test export";
  auto samples = ExportSamples(*ex.model, r.trajectory, r.metrics, o);
  ASSERT_TRUE(samples.ok()) << samples.status().message();
  EXPECT_NEAR(samples->t[1] - samples->t[0], 0.01, 1e-12);
  EXPECT_NEAR(samples->t.back(), r.trajectory.duration(), 1e-12);
  ASSERT_EQ(samples->header_notes.size(), 1u);
  EXPECT_EQ(samples->header_notes[0], "test export for robot 'planar4'");
  o.rate_hz = 0.0;
  EXPECT_THAT(ExportSamples(*ex.model, r.trajectory, r.metrics, o).status().message(), HasSubstr("must be in (0, 100000]"));
}

TEST(Export, AnInfeasibleResultIsRefusedUnlessAllowedAndThenMarked) {
  const auto ex = testing::Planar4Loops();
  const SolveResult r = LoopsSolve(true);
  ASSERT_FALSE(r.metrics.feasible) << "the starved solve should break a limit between its constraint points";
  ExportOptions o;
  auto refused = ExportSamples(*ex.model, r.trajectory, r.metrics, o);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kInfeasible);
  EXPECT_THAT(refused.status().message(), HasSubstr("breaks a limit when re-sampled at 1 kHz"));
  EXPECT_THAT(refused.status().message(), HasSubstr("not exported"));
  o.allow_infeasible = true;
  auto allowed = ExportSamples(*ex.model, r.trajectory, r.metrics, o);
  ASSERT_TRUE(allowed.ok());
  ASSERT_EQ(allowed->header_notes.size(), 2u);
  EXPECT_THAT(allowed->header_notes[1], HasSubstr("INFEASIBLE: breaks a limit at 1 kHz"));
}

TEST(Export, FixedRateSamplesAreThinnedToTheRate) {
  SampledTrajectory full;
  full.joint_names = {"j"};
  const int n = 1001;
  full.q.resize(n, 1);
  full.qd.setZero(n, 1);
  full.qdd.setZero(n, 1);
  for (int k = 0; k < n; ++k) {
    full.t.push_back(k / 1000.0);
    full.q(k, 0) = k;
  }
  const RobotModel model;
  SolveMetrics m;
  m.feasible = true;
  ExportOptions o;
  o.rate_hz = 250.0;
  auto thinned = ExportSamples(model, full, 1000.0, m, o);
  ASSERT_TRUE(thinned.ok()) << thinned.status().message();
  ASSERT_EQ(thinned->samples(), 251);
  EXPECT_DOUBLE_EQ(thinned->t[1], 0.004);
  EXPECT_DOUBLE_EQ(thinned->q(250, 0), 1000.0) << "the last sample is always kept";
  m.feasible = false;
  EXPECT_EQ(ExportSamples(model, full, 1000.0, m, o).status().code(), StatusCode::kInfeasible);
}

}  // namespace
}  // namespace sketchmimic
