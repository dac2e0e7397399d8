// Jerk-limited stage 2: paths of planar4, the TX90L and random B-splines,
// checked independently at 1 kHz (finite differences of the samples for
// jerk, and every other limit), against Ipopt on the same discretization,
// against the jerk-free optimum (a lower bound), and at the edges (a jerk
// limit of zero, a tiny one).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometric/path_fit.hpp"
#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"
#include "timing/sampling.hpp"
#include "timing/time_optimizer.hpp"

namespace sketchmimic {
namespace {

// The model with jerk limits of `factor` x each acceleration limit (1/s: the
// acceleration ramps from 0 to its limit in 1 / factor seconds).
std::shared_ptr<const RobotModel> WithJerk(const RobotModel& model, double factor) {
  RobotDescription d = model.description();
  for (DofLimits& l : d.limits) l.jerk = factor * l.acceleration;
  return std::make_shared<const RobotModel>(RobotModel(std::move(d)));
}

struct Case {
  std::shared_ptr<const RobotModel> model;
  JointPath path;
  SketchTiming timing;
  int segments = 0;
};

Case FitCase(testing::Example ex, int control_points, double jerk_factor) {
  GeometricOptions options;
  options.control_points = control_points;
  options.alpha = 1e-9;
  auto fitted = FitPath(*ex.model, ex.targets, *ex.param, options);
  EXPECT_TRUE(fitted.ok()) << fitted.status().message();
  Case c;
  c.model = WithJerk(*ex.model, jerk_factor);
  c.path = fitted->path;
  c.segments = DefaultTimingSegments(ex.param->duration(), control_points);
  c.timing = MakeSketchTiming(*ex.param, c.segments);
  return c;
}

const Case& Planar4() {
  static const Case c = FitCase(testing::Planar4Loops(), 16, 10.0);
  return c;
}
const Case& Tx90l() {
  static const Case c = FitCase(testing::Tx90lHello(), 32, 10.0);
  return c;
}

Expected<TimingResult> Solve(const Case& c, double beta, double gamma, TimingOptions options = {}) {
  options.segments = c.segments;
  auto solver = TimingSolver::Create(c.model, c.path, c.timing, options);
  if (!solver.ok()) return solver.status();
  return (*solver)->Solve(beta, gamma);
}

// The samples at 1 kHz checked without the solver's own formulas: jerk and
// acceleration as finite differences of the sampled accelerations and
// velocities (mean values over each millisecond, which never exceed the
// largest pointwise value), velocity and torque of every sample.
void ExpectDenseFeasible(const RobotModel& model, const Trajectory& trajectory, const std::string& what) {
  auto samples = SampleTrajectory(model, trajectory, 1000.0);
  ASSERT_TRUE(samples.ok()) << samples.status().message();
  const LimitRatios r = CheckSamples(model, *samples, true).ratios;
  EXPECT_LE(r[LimitKind::kVelocity].ratio, 1.001) << what;
  EXPECT_LE(r[LimitKind::kAcceleration].ratio, 1.001) << what;
  EXPECT_LE(r[LimitKind::kTorque].ratio, 1.001) << what;
  const int n = model.nq();
  double worst_jerk = 0.0, worst_acc_fd = 0.0;
  for (int k = 0; k + 1 < samples->samples(); ++k) {
    const double dt = samples->t[k + 1] - samples->t[k];
    if (dt < 1e-4) continue;  // the exact end point just after the last full millisecond
    for (int j = 0; j < n; ++j) {
      const DofLimits& l = model.limits()[j];
      const double jerk = (samples->qdd(k + 1, j) - samples->qdd(k, j)) / dt;
      worst_jerk = std::max(worst_jerk, std::abs(jerk) / l.jerk);
      const double acc = (samples->qd(k + 1, j) - samples->qd(k, j)) / dt;
      worst_acc_fd = std::max(worst_acc_fd, std::abs(acc) / l.acceleration);
      // The sampled acceleration is the derivative of the sampled velocity:
      // with |jerk| <= J the mean of qdd over dt is within J dt / 4 of the
      // mean of its end values.
      const double mid = 0.5 * (samples->qdd(k + 1, j) + samples->qdd(k, j));
      EXPECT_NEAR(acc, mid, 0.26 * l.jerk * dt + 1e-6 * l.acceleration) << what << ": joint " << j << " t " << samples->t[k];
    }
  }
  EXPECT_LE(worst_jerk, 1.001) << what;
  EXPECT_LE(worst_acc_fd, 1.001) << what;
  // Rest with zero acceleration at both ends.
  const int last = samples->samples() - 1;
  for (int j = 0; j < n; ++j) {
    EXPECT_NEAR(samples->qd(0, j), 0.0, 1e-12) << what;
    EXPECT_NEAR(samples->qdd(0, j), 0.0, 1e-9) << what;
    EXPECT_NEAR(samples->qd(last, j), 0.0, 1e-12) << what;
    EXPECT_NEAR(samples->qdd(last, j), 0.0, 1e-9) << what;
  }
}

class JerkLimited : public ::testing::TestWithParam<int> {
 protected:
  const Case& C() const { return GetParam() == 0 ? Planar4() : Tx90l(); }
};

TEST_P(JerkLimited, PassesAnIndependentDenseCheckForEveryBeta) {
  for (double beta : {0.0, 1.0, 10.0}) {
    auto r = Solve(C(), beta, 0.01);
    ASSERT_TRUE(r.ok()) << "beta " << beta << ": " << r.status().message();
    EXPECT_TRUE(r->jerk_limited);
    EXPECT_TRUE(r->scaling.smooth());
    EXPECT_TRUE(r->feasible) << "beta " << beta << ": " << DescribeRatios(*C().model, r->ratios, true);
    EXPECT_LE(r->ratios[LimitKind::kJerk].ratio, 1.001);
    ExpectDenseFeasible(*C().model, Trajectory{C().path, r->scaling}, "beta " + std::to_string(beta));
  }
}

TEST_P(JerkLimited, TimeOptimalAgreesWithIpoptWithinOnePercent) {
  // The same discretization for both; the TX90L's on a coarser grid than
  // its default (Ipopt takes ~50 s on the default 485 segments).
  Case c = C();
  c.timing = SketchTiming{};  // beta = 0: no sketch timing needed
  if (GetParam() == 1) c.segments = 120;
  TimingOptions ipopt;
  ipopt.time_optimal_solver = TimeOptimalSolver::kIpopt;
  auto ours = Solve(c, 0.0, 1.0);
  auto reference = Solve(c, 0.0, 1.0, ipopt);
  ASSERT_TRUE(ours.ok()) << ours.status().message();
  ASSERT_TRUE(reference.ok()) << reference.status().message();
  EXPECT_TRUE(reference->feasible);
  EXPECT_NEAR(ours->scaling.duration(), reference->scaling.duration(), 0.01 * reference->scaling.duration())
      << "interior point " << ours->scaling.duration() << " s, Ipopt " << reference->scaling.duration() << " s";
}

TEST_P(JerkLimited, NeverFasterThanTheJerkFreeOptimum) {
  auto jerk = Solve(C(), 0.0, 1.0);
  TimingOptions off;
  off.jerk_limits = false;
  auto free = Solve(C(), 0.0, 1.0, off);
  ASSERT_TRUE(jerk.ok()) << jerk.status().message();
  ASSERT_TRUE(free.ok()) << free.status().message();
  EXPECT_FALSE(free->jerk_limited);
  EXPECT_FALSE(free->scaling.smooth());
  EXPECT_GE(jerk->scaling.duration(), free->scaling.duration());
  EXPECT_GE(jerk->scaling.duration(), jerk->jerk_free_duration);
  EXPECT_NEAR(jerk->jerk_free_duration, free->scaling.duration(), 0.01 * free->scaling.duration());
  // A jerk limit costs time but not an absurd amount on these paths.
  EXPECT_LT(jerk->scaling.duration(), 2.0 * free->scaling.duration());
}

TEST_P(JerkLimited, RetuningWarmStarts) {
  TimingOptions options;
  options.segments = C().segments;
  auto solver = TimingSolver::Create(C().model, C().path, C().timing, options);
  ASSERT_TRUE(solver.ok()) << solver.status().message();
  auto first = (*solver)->Solve(1.0, 0.01);
  auto second = (*solver)->Solve(1.5, 0.02);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_TRUE(second->feasible);
  // Same answer as a cold solve of the new weights, to the solver's tolerance,
  // for no more work (the cold solve also re-finds the refinement points).
  auto cold = Solve(C(), 1.5, 0.02);
  ASSERT_TRUE(cold.ok());
  EXPECT_LE(second->iterations, cold->iterations);
  EXPECT_LE(second->refinements, cold->refinements);
  EXPECT_NEAR(second->scaling.duration(), cold->scaling.duration(), 0.01 * cold->scaling.duration());
}

TEST_P(JerkLimited, ACoarseStartReachesTheColdStartsOptimum) {
  // The coarse-to-fine start changes where the interior-point method starts,
  // not what it solves: the same objective, to the solver's tolerance, and
  // a certified result either way.
  TimingOptions off;
  off.coarse_start = false;
  for (const auto& weights : {std::pair{0.0, 1.0}, std::pair{1.0, 0.01}, std::pair{10.0, 0.01}}) {
    const double beta = weights.first, gamma = weights.second;
    auto coarse = Solve(C(), beta, gamma), cold = Solve(C(), beta, gamma, off);
    ASSERT_TRUE(coarse.ok() && cold.ok()) << "beta " << beta;
    EXPECT_TRUE(coarse->feasible && cold->feasible) << "beta " << beta;
    const auto objective = [&](const TimingResult& r) {
      return beta * r.temporal_error + gamma * r.scaling.duration();
    };
    EXPECT_NEAR(objective(*coarse), objective(*cold), 2e-3 * objective(*cold)) << "beta " << beta;
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, JerkLimited, ::testing::Values(0, 1),
                         [](const auto& info) { return info.param == 0 ? "Planar4" : "Tx90l"; });

// Random smooth paths of planar4 within its joint range.
TEST(JerkLimitedRandom, RandomPathsPassTheDenseCheck) {
  const auto base = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  std::mt19937_64 rng(20261216);
  for (int trial = 0; trial < 6; ++trial) {
    const double factor = trial % 2 ? 5.0 : 25.0;
    const auto model = WithJerk(*base, factor);
    JointPath path;
    const int cps = 6 + trial;
    path.basis = BSplineBasis::Uniform(cps);
    path.control_points.resize(cps, model->nq());
    for (int i = 0; i < cps; ++i) path.control_points.row(i) = testing::RandomConfiguration(*model, rng).transpose() * 0.6;
    TimingOptions options;
    auto solver = TimingSolver::Create(model, path, SketchTiming{}, options);
    ASSERT_TRUE(solver.ok()) << solver.status().message();
    auto r = (*solver)->Solve(0.0, 1.0);
    ASSERT_TRUE(r.ok()) << "trial " << trial << ": " << r.status().message();
    EXPECT_TRUE(r->feasible) << "trial " << trial << ": " << DescribeRatios(*model, r->ratios, true);
    EXPECT_GE(r->scaling.duration(), r->jerk_free_duration);
    ExpectDenseFeasible(*model, Trajectory{path, r->scaling}, "trial " + std::to_string(trial));
  }
}

TEST(JerkLimitedEdges, AZeroJerkLimitIsAClearError) {
  RobotDescription d = Planar4().model->description();
  d.limits[2].jerk = 0.0;
  const auto model = std::make_shared<const RobotModel>(RobotModel(std::move(d)));
  auto solver = TimingSolver::Create(model, Planar4().path, Planar4().timing, TimingOptions{});
  ASSERT_FALSE(solver.ok());
  EXPECT_NE(solver.status().message().find("jerk limit of 0"), std::string::npos) << solver.status().message();
}

TEST(JerkLimitedEdges, ATinyJerkLimitGivesASlowValidMotion) {
  const auto model = WithJerk(*Planar4().model, 1e-3);  // reaching full acceleration would take 1000 s
  TimingOptions options;
  options.segments = Planar4().segments;
  auto solver = TimingSolver::Create(model, Planar4().path, Planar4().timing, options);
  ASSERT_TRUE(solver.ok()) << solver.status().message();
  auto r = (*solver)->Solve(0.0, 1.0);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->feasible) << DescribeRatios(*model, r->ratios, true);
  EXPECT_GT(r->scaling.duration(), 2.0 * r->jerk_free_duration);
  ExpectDenseFeasible(*model, Trajectory{Planar4().path, r->scaling}, "tiny jerk");
}

TEST(JerkLimitedEdges, TooFewSegmentsIsAClearError) {
  TimingOptions options;
  options.segments = 3;
  auto solver = TimingSolver::Create(Planar4().model, Planar4().path, SketchTiming{}, options);
  ASSERT_FALSE(solver.ok());
  EXPECT_NE(solver.status().message().find("at least 4 segments"), std::string::npos) << solver.status().message();
}

}  // namespace
}  // namespace sketchmimic
