// Pose pins in stage 2: the time into a segment against the profile's own
// clock and finite differences, and pins held as hard constraints (within
// kPinTolerance) by the jerk-limited scaling, with and without the temporal
// term, with the result still feasible; a pin asked earlier than the robot
// can get there is reported with the time it does reach.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometric/path_fit.hpp"
#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"
#include "timing/constraints/smooth_terms.hpp"
#include "timing/sampling.hpp"
#include "timing/time_optimizer.hpp"

namespace sketchmimic {
namespace {

struct Case {
  std::shared_ptr<const RobotModel> model;
  JointPath path;
  SketchTiming timing;
  int segments = 0;
};

const Case& Planar4() {
  static const Case c = [] {
    testing::Example ex = testing::Planar4Loops();
    GeometricOptions options;
    options.control_points = 16;
    options.alpha = 1e-9;
    auto fitted = FitPath(*ex.model, ex.targets, *ex.param, options);
    EXPECT_TRUE(fitted.ok()) << fitted.status().message();
    Case out;
    out.model = ex.model;
    out.path = fitted->path;
    out.segments = DefaultTimingSegments(ex.param->duration(), options.control_points);
    out.timing = MakeSketchTiming(*ex.param, out.segments);
    return out;
  }();
  return c;
}

Expected<TimingResult> Solve(const Case& c, const std::vector<TimePin>& pins, double beta, TimingOptions options = {}) {
  options.segments = c.segments;
  SketchTiming timing = c.timing;
  timing.pins = pins;
  auto solver = TimingSolver::Create(c.model, c.path, timing, options);
  if (!solver.ok()) return solver.status();
  return (*solver)->Solve(beta, 1.0);
}

TEST(PinTiming, TheTimeIntoASegmentIsTheProfilesOwnAndItsGradientMatchesFiniteDifferences) {
  const Case& c = Planar4();
  const double t_ref = 2.0;
  auto rows = SmoothTerms::Create(c.model, c.path, 12, t_ref, true);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.05, 0.3);
  Eigen::VectorXd v(rows->num_variables());
  for (int i = 0; i < v.size(); ++i) v[i] = u(rng);
  SmoothProfile profile = rows->Profile(v);
  for (int m = 0; m < 12; ++m) {
    for (double lambda : {0.0, 0.13, 0.5, 0.87, 1.0}) {
      double delta = 0.0;
      WindowVector g;
      ASSERT_TRUE(rows->PartialSegmentTime(v, m, lambda, delta, g));
      // The profile is in seconds for x = y / t_ref^2; the model's time is in t_ref.
      EXPECT_NEAR(delta * t_ref, profile.TimeInSegment(m + 1, lambda), 1e-9 * (1.0 + delta)) << m << " " << lambda;
      double full = 0.0;
      WindowVector gf;
      ASSERT_TRUE(rows->SegmentTime(v, m, full, gf, nullptr));
      if (lambda == 1.0) EXPECT_NEAR(delta, full, 1e-12 * full);
      for (int j = 0; j < g.window.count; ++j) {
        const double step = 1e-7;
        Eigen::VectorXd vp = v, vm = v;
        vp[g.window.first + j] += step;
        vm[g.window.first + j] -= step;
        double dp = 0.0, dm = 0.0;
        WindowVector unused;
        ASSERT_TRUE(rows->PartialSegmentTime(vp, m, lambda, dp, unused));
        ASSERT_TRUE(rows->PartialSegmentTime(vm, m, lambda, dm, unused));
        EXPECT_NEAR(g.g[j], (dp - dm) / (2 * step), 1e-6 * (1.0 + std::abs(g.g[j]))) << m << " " << lambda;
      }
    }
  }
}

TEST(PinTiming, PinsAreMetWithinAMillisecondAndTheResultStaysFeasible) {
  const Case& c = Planar4();
  auto free = Solve(c, {}, 0.0);
  ASSERT_TRUE(free.ok()) << free.status().message();
  const TimeScaling& fastest = free->scaling;
  // Later than the time-optimal motion gets there, and not in proportion.
  const std::vector<TimePin> pins = {{0.3, fastest.TimeAt(0.3) + 0.8}, {0.62, fastest.TimeAt(0.62) + 1.1},
                                     {1.0, fastest.duration() + 2.0}};
  for (double beta : {0.0, 0.5}) {
    auto pinned = Solve(c, pins, beta);
    ASSERT_TRUE(pinned.ok()) << pinned.status().message();
    ASSERT_EQ(pinned->pin_times.size(), pins.size());
    for (size_t p = 0; p < pins.size(); ++p) {
      EXPECT_NEAR(pinned->pin_times[p], pins[p].time, kPinTolerance) << "beta " << beta << " pin " << p;
      EXPECT_NEAR(pinned->scaling.TimeAt(pins[p].s), pinned->pin_times[p], 1e-12);
    }
    EXPECT_TRUE(pinned->feasible) << "beta " << beta << ": " << pinned->ratios.Max();
    EXPECT_TRUE(pinned->jerk_limited);
    EXPECT_DOUBLE_EQ(pinned->slowdown, 1.0);
  }
}

TEST(PinTiming, APinOnARobotWithoutJerkLimitsUsesTheSmoothScaling) {
  const Case& c = Planar4();
  TimingOptions options;
  options.jerk_limits = false;
  auto free = Solve(c, {}, 0.0, options);
  ASSERT_TRUE(free.ok()) << free.status().message();
  EXPECT_FALSE(free->jerk_limited);
  const std::vector<TimePin> pins = {{0.5, free->scaling.TimeAt(0.5) + 0.5}};
  auto pinned = Solve(c, pins, 0.0, options);
  ASSERT_TRUE(pinned.ok()) << pinned.status().message();
  ASSERT_EQ(pinned->pin_times.size(), 1u);
  EXPECT_NEAR(pinned->pin_times[0], pins[0].time, kPinTolerance);
  EXPECT_TRUE(pinned->feasible);
  EXPECT_FALSE(pinned->jerk_limited) << "smooth, but it holds no jerk limits: it must not say so";
}

TEST(PinTiming, APinEarlierThanTheRobotCanGetThereIsMissedAndTheResultStaysFeasible) {
  const Case& c = Planar4();
  auto free = Solve(c, {}, 0.0);
  ASSERT_TRUE(free.ok()) << free.status().message();
  const double fastest = free->scaling.TimeAt(0.5);
  auto pinned = Solve(c, {{0.5, 0.5 * fastest}}, 0.0);
  ASSERT_TRUE(pinned.ok()) << pinned.status().message();
  ASSERT_EQ(pinned->pin_times.size(), 1u);
  // The robot gets there no earlier than its fastest motion does (within
  // the grid's 1 %), and the result holds every limit.
  EXPECT_GT(pinned->pin_times[0], 0.99 * fastest);
  EXPECT_TRUE(pinned->feasible);
}

}  // namespace
}  // namespace sketchmimic
