// Why the robot is slow: the binding limit at every grid node and quarter
// point. On a time-optimal profile some limit binds (or, jerk-limited, nearly
// binds) almost everywhere, the path speed never exceeds the velocity-limit
// curve, and where it touches the curve the velocity binds.
#include "timing/binding.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "timing/time_optimizer.hpp"

namespace sketchmimic {
namespace {

Trajectory TimeOptimal(const testing::Example& ex, bool jerk) {
  GeometricOptions g;
  g.control_points = 16;
  g.alpha = 1e-8;
  auto fitted = FitPath(*ex.model, ex.targets, *ex.param, g);
  EXPECT_TRUE(fitted.ok());
  TimingOptions o;
  o.jerk_limits = jerk;
  auto solver = TimingSolver::Create(ex.model, fitted->path, SketchTiming{}, o);
  EXPECT_TRUE(solver.ok());
  auto r = (*solver)->Solve(0.0, 1.0);
  EXPECT_TRUE(r.ok());
  return Trajectory{fitted->path, r->scaling};
}

TEST(Binding, TimeOptimalProfilesBindSomeLimitAlmostEverywhere) {
  const testing::Example ex = testing::Planar4Loops();
  for (const bool jerk : {false, true}) {
    SCOPED_TRACE(jerk ? "jerk-limited" : "jerk-free");
    const RobotModel model = jerk ? *ex.model : WithoutJerkLimits(*ex.model);
    const Trajectory tr = TimeOptimal(ex, jerk);
    const BindingReport report = AnalyzeBinding(model, tr, true);
    ASSERT_EQ(static_cast<int>(report.points.size()), kBindingSamplesPerSegment * tr.scaling.segments() + 1);
    double total = 0.0;
    for (const double share : report.summary.share) total += share;
    EXPECT_NEAR(total, 1.0, 1e-9);
    if (!jerk) {
      EXPECT_LT(report.summary.share[static_cast<int>(LimitKind::kNone)], 0.1);
    } else {
      // The smooth profile is a quadratic B-spline: each coefficient is shared
      // by neighbouring segments, so between two binding points the profile
      // cannot follow the limits exactly, and the end patches have a fixed
      // path-jerk shape. Its limits stay close to binding nonetheless.
      EXPECT_LT(report.summary.share[static_cast<int>(LimitKind::kNone)], 0.2);
      double near = 0.0;
      for (size_t i = 0; i + 1 < report.points.size(); ++i) {
        const BindingPoint& a = report.points[i];
        const BindingPoint& b = report.points[i + 1];
        if (std::min(a.ratio, b.ratio) >= 0.9) near += b.t - a.t;
      }
      EXPECT_GT(near / tr.duration(), 0.85);
    }
    EXPECT_EQ(report.summary.share[static_cast<int>(LimitKind::kJerk)] > 0.0, jerk);
    ASSERT_FALSE(report.summary.top_joints.empty());
    EXPECT_LE(report.summary.top_joints.size(), 3u);
    for (const BindingPoint& p : report.points) {
      EXPECT_LE(p.sd, p.sd_max * 1.001) << "s " << p.s;
      // On the curve the velocity binds (another limit may bind as hard there).
      if (p.sd >= 0.999 * p.sd_max) EXPECT_GE(p.ratio, 0.999) << "s " << p.s;
      if (p.kind != LimitKind::kNone) EXPECT_GE(p.ratio, kBindingRatio);
    }
    EXPECT_NE(DescribeBinding(model, report.summary).find("most:"), std::string::npos);
  }
}

}  // namespace
}  // namespace sketchmimic
