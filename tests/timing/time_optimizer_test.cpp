// Stage 2 (the paper's piecewise-linear scaling): the time-optimal solution
// against an independent TOPP-RA on a fine grid, the solvers against Ipopt,
// and the dense 1 kHz feasibility guarantee.
#include "timing/time_optimizer.hpp"

#include <gtest/gtest.h>

#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"
#include "reference/toppra_reference.hpp"

namespace sketchmimic {
namespace {

struct FittedPath {
  testing::Example example;
  JointPath path;
};

// The paper's scaling (constant acceleration per segment): the robots without
// their jerk limits (tests/timing/jerk_timing_test.cpp has the jerk-limited one).
FittedPath Fit(testing::Example ex, int control_points, double alpha) {
  ex.model = std::make_shared<const RobotModel>(WithoutJerkLimits(*ex.model));
  GeometricOptions options;
  options.control_points = control_points;
  options.alpha = alpha;
  auto fitted = FitPath(*ex.model, ex.targets, *ex.param, options);
  EXPECT_TRUE(fitted.ok()) << fitted.status().message();
  return FittedPath{std::move(ex), fitted->path};
}

const FittedPath& Planar4() {
  static const FittedPath f = Fit(testing::Planar4Loops(), 16, 1e-9);
  return f;
}
const FittedPath& Tx90l() {
  static const FittedPath f = Fit(testing::Tx90lHello(), 32, 1e-9);
  return f;
}

Expected<TimingResult> Solve(const FittedPath& f, double beta, double gamma, TimingOptions options = {}) {
  options.beta = beta;
  options.gamma = gamma;
  const int k = DefaultTimingSegments(f.example.param->duration(), f.path.basis.num_control_points());
  auto solver = TimingSolver::Create(f.example.model, f.path, MakeSketchTiming(*f.example.param, k), options);
  if (!solver.ok()) return solver.status();
  return (*solver)->Solve(beta, gamma);
}

class TimeOptimal : public ::testing::TestWithParam<int> {
 protected:
  const FittedPath& Path() const { return GetParam() == 0 ? Planar4() : Tx90l(); }
};

TEST_P(TimeOptimal, WithinOnePercentOfTopprOnAFineGrid) {
  const FittedPath& f = Path();
  auto ours = Solve(f, 0.0, 1.0);
  ASSERT_TRUE(ours.ok()) << ours.status().message();
  const testing::ToppraResult reference = testing::ToppraTimeOptimal(*f.example.model, f.path, 2000, true);
  ASSERT_TRUE(reference.feasible);
  const double ratio = ours->scaling.duration() / reference.duration;
  // Ours enforces the limits everywhere (dense check), the reference only at its grid points.
  EXPECT_LT(std::abs(ratio - 1.0), 0.01) << "ours " << ours->scaling.duration() << " s, TOPP-RA " << reference.duration << " s";
  EXPECT_TRUE(ours->feasible);
}

TEST_P(TimeOptimal, IpoptAgreesWithReachability) {
  const FittedPath& f = Path();
  TimingOptions options;
  options.time_optimal_solver = TimeOptimalSolver::kIpopt;
  auto ipopt = Solve(f, 0.0, 1.0, options);
  auto reach = Solve(f, 0.0, 1.0);
  ASSERT_TRUE(ipopt.ok()) << ipopt.status().message();
  ASSERT_TRUE(reach.ok());
  EXPECT_NEAR(ipopt->scaling.duration(), reach->scaling.duration(), 1e-3 * reach->scaling.duration());
}

TEST_P(TimeOptimal, DenseCheckHoldsForEveryBeta) {
  const FittedPath& f = Path();
  for (double beta : {0.0, 0.1, 1.0, 10.0}) {
    auto r = Solve(f, beta, 0.01);
    ASSERT_TRUE(r.ok()) << "beta " << beta << ": " << r.status().message();
    // Re-check independently at 1 kHz (and every segment boundary).
    const FeasibilityReport report =
        CheckTrajectory(*f.example.model, Trajectory{f.path, r->scaling}, 1000.0, true);
    EXPECT_LE(report.ratios.Max(), 1.001) << "beta " << beta << ": "
                                         << DescribeRatios(*f.example.model, report.ratios, true);
    EXPECT_LE(report.ratios.position_excess, 1e-9);
    // Starts and ends at rest.
    EXPECT_EQ(r->scaling.x().front(), 0.0);
    EXPECT_EQ(r->scaling.x().back(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, TimeOptimal, ::testing::Values(0, 1),
                         [](const auto& info) { return info.param == 0 ? std::string("planar4") : std::string("tx90l"); });

TEST(TemporalMimicking, BarrierMatchesOrBeatsIpopt) {
  const FittedPath& f = Planar4();
  for (double beta : {0.3, 3.0, 30.0}) {
    TimingOptions ipopt_options;
    ipopt_options.temporal_solver = TemporalSolver::kIpopt;
    auto barrier = Solve(f, beta, 0.01);
    auto ipopt = Solve(f, beta, 0.01, ipopt_options);
    ASSERT_TRUE(barrier.ok()) << barrier.status().message();
    ASSERT_TRUE(ipopt.ok()) << ipopt.status().message();
    const auto objective = [&](const TimingResult& r) { return beta * r.temporal_error + 0.01 * r.scaling.duration(); };
    // The problem is not convex: the two may stop in different local minima,
    // but the barrier method must not be worse than Ipopt by more than 1%.
    EXPECT_LE(objective(*barrier), 1.01 * objective(*ipopt))
        << "beta " << beta << ": barrier t_f " << barrier->scaling.duration() << " f_t " << barrier->temporal_error
        << ", ipopt t_f " << ipopt->scaling.duration() << " f_t " << ipopt->temporal_error;
  }
}

TEST(TemporalMimicking, TemporalErrorFallsAsBetaRises) {
  const FittedPath& f = Planar4();
  double last_error = 1e300, last_duration = 0.0;
  for (double beta : {0.0, 0.1, 1.0, 10.0, 100.0}) {
    auto r = Solve(f, beta, 0.01);
    ASSERT_TRUE(r.ok());
    const double error = RelativeTemporalError(r->scaling, MakeSketchTiming(*f.example.param, r->scaling.segments()).normalized);
    EXPECT_LE(error, last_error * 1.001) << "beta " << beta;
    EXPECT_GE(r->scaling.duration(), last_duration * 0.999) << "beta " << beta;
    last_error = error;
    last_duration = r->scaling.duration();
  }
}

TEST(TimeScaling, RobotThatCannotHoldItselfIsInfeasible) {
  const FittedPath& f = Planar4();
  RobotDescription d = f.example.model->description();
  d.limits[0].effort = 50.0;  // the shoulder needs up to ~440 N m against gravity
  auto weak = std::make_shared<const RobotModel>(std::move(d));
  auto solver = TimingSolver::Create(weak, f.path, SketchTiming{}, TimingOptions{});
  ASSERT_FALSE(solver.ok());
  EXPECT_EQ(solver.status().code(), StatusCode::kInfeasible);
  EXPECT_NE(solver.status().message().find("joint 'joint1' cannot hold the path"), std::string::npos)
      << solver.status().message();
}

TEST(TimeScaling, WarmRetuneEqualsColdSolve) {
  const FittedPath& f = Planar4();
  const int k = DefaultTimingSegments(f.example.param->duration(), 16);
  auto solver = TimingSolver::Create(f.example.model, f.path, MakeSketchTiming(*f.example.param, k), TimingOptions{});
  ASSERT_TRUE(solver.ok());
  ASSERT_TRUE((*solver)->Solve(1.0, 0.01).ok());
  auto warm = (*solver)->Solve(3.0, 0.01);
  auto cold = Solve(f, 3.0, 0.01);
  ASSERT_TRUE(warm.ok());
  ASSERT_TRUE(cold.ok());
  EXPECT_NEAR(warm->scaling.duration(), cold->scaling.duration(), 5e-3 * cold->scaling.duration());
  EXPECT_TRUE(warm->feasible);
}

TEST(TimeScaling, BadWeightsAreRejected) {
  const FittedPath& f = Planar4();
  EXPECT_FALSE(Solve(f, -1.0, 0.01).ok());
  EXPECT_FALSE(Solve(f, 0.0, 0.0).ok());
  EXPECT_FALSE(Solve(f, NAN, 0.01).ok());
}

}  // namespace
}  // namespace sketchmimic
