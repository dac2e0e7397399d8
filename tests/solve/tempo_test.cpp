// Tempo "sketch" (issue 14, "keep my tempo"): the robot moves at the
// sketch's own pace wherever its limits allow and slows down only where a
// limit forces it; tempo "relative" (the paper's eq. 4) is unchanged.
#include <gtest/gtest.h>

#include <cmath>

#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"
#include "timing/binding.hpp"

namespace sketchmimic {
namespace {

SolveOptions Options(Tempo tempo) {
  SolveOptions o;  // the CLI's defaults: jerk and torque limits on
  o.geometric.alpha = 1e-8;
  o.timing.beta = 1.0;
  o.timing.gamma = 0.01;
  o.timing.tempo = tempo;
  return o;
}

// The loops drawn `factor` times slower.
MimicTarget Slowed(const testing::Example& ex, double factor) {
  MimicTarget t{ex.targets[0].point, ex.sketch, 1.0};
  for (double& time : t.stroke.t) time *= factor;
  return t;
}

Expected<SolveResult> SolveLoops(double factor, Tempo tempo) {
  auto ex = testing::Planar4Loops();
  auto solver = SketchSolver::Create(ex.model, {Slowed(ex, factor)});
  if (!solver.ok()) return solver.status();
  return (*solver)->Solve(Options(tempo));
}

// A sketch slow enough for the robot keeps its duration (within 1 %); the
// paper's relative tempo finishes it as fast as the limits allow instead.
TEST(Tempo, AFeasibleSlowSketchKeepsItsDuration) {
  auto sketch = SolveLoops(6.0, Tempo::kSketch);
  ASSERT_TRUE(sketch.ok()) << sketch.status().message();
  const SolveMetrics& m = sketch->metrics;
  EXPECT_TRUE(m.feasible);
  EXPECT_EQ(m.tempo, Tempo::kSketch);
  EXPECT_NEAR(m.duration, m.sketch_duration, 0.01 * m.sketch_duration)
      << "robot " << m.duration << " s, sketch " << m.sketch_duration << " s";
  auto relative = SolveLoops(6.0, Tempo::kRelative);
  ASSERT_TRUE(relative.ok());
  EXPECT_LT(relative->metrics.duration, 0.7 * m.sketch_duration) << "relative tempo hurries";
}

// Regression (issue 24, item 13): a 10 s stroke that eases in and out, slow
// enough for every limit, kept its whole duration without jerk limits but
// took 10.28 s (cosine ease), 10.22 s (cubic) and 10.84 s (quintic) with
// them: the jerk-limited profile's end patches were capped by the stroke's
// speed averaged over two segments, about half its speed where they end.
TEST(Tempo, AnEasedSlowStrokeKeepsItsWholeDuration) {
  auto ex = testing::Planar4Loops();
  const std::vector<std::pair<const char*, double (*)(double)>> eases = {
      {"cosine", [](double u) { return 0.5 - 0.5 * std::cos(M_PI * u); }},
      {"cubic", [](double u) { return u * u * (3 - 2 * u); }},
      {"quintic", [](double u) { return u * u * u * (u * (6 * u - 15) + 10); }}};
  for (const auto& [name, ease] : eases) {
    MimicTarget t{ex.targets[0].point, Sketch{}, 1.0};
    for (int i = 0; i <= 300; ++i) {  // a quarter circle of 1 m radius in the arm's plane, over 10 s
      const double time = 10.0 * i / 300, a = 0.5 * M_PI * ease(time / 10.0);
      t.stroke.t.push_back(time);
      t.stroke.x.emplace_back(2.0 + std::cos(a), 0.0, 1.0 + std::sin(a));
    }
    auto solver = SketchSolver::Create(ex.model, {t});
    ASSERT_TRUE(solver.ok()) << solver.status().message();
    auto r = (*solver)->Solve(Options(Tempo::kSketch));
    ASSERT_TRUE(r.ok()) << name << ": " << r.status().message();
    const SolveMetrics& m = r->metrics;
    EXPECT_TRUE(m.jerk_limited) << name;
    EXPECT_TRUE(m.feasible) << name;
    EXPECT_LT(m.ratios.Max(), 0.6) << name << ": every limit well under its bound";
    EXPECT_NEAR(m.duration, 10.0, 0.01 * 10.0) << name;
  }
}

// The loops as drawn (3 s) are too fast for planar4: the robot is never
// (much) faster than the sketch, and wherever it is slower a limit binds nearby.
TEST(Tempo, AnInfeasibleSketchIsSlowedOnlyWhereALimitForcesIt) {
  auto ex = testing::Planar4Loops();
  auto solver = SketchSolver::Create(ex.model, {Slowed(ex, 1.0)});
  ASSERT_TRUE(solver.ok());
  auto result = (*solver)->Solve(Options(Tempo::kSketch));
  ASSERT_TRUE(result.ok()) << result.status().message();
  const SolveMetrics& m = result->metrics;
  EXPECT_TRUE(m.feasible);
  EXPECT_GT(m.duration, 1.05 * m.sketch_duration) << "the sketch is too fast for the robot";
  const SketchParameterization& param = (*solver)->parameterization();
  const BindingReport binding = AnalyzeBinding(*ex.model, result->trajectory, true);
  int slower = 0, at_pace = 0;
  for (const BindingPoint& p : binding.points) {
    if (p.s < 0.02 || p.s > 0.98) continue;  // starting and stopping at rest
    const double sketch_sd = 1.0 / param.AverageTimeDerivative(p.s, 0.01);
    // The pace may rise to kMaxPace to make up for starting at rest; 5 % more
    // for the sketch speed's sampling (its average over 1/K of the path).
    EXPECT_LE(p.sd, 1.05 * kMaxPace * sketch_sd) << "faster than the sketch at s = " << p.s;
    if (p.sd >= 0.95 * sketch_sd) {
      ++at_pace;
      continue;
    }
    ++slower;
    // A limit binds within 0.3 s of robot time (the slowdown before and after it).
    bool near = false;
    for (const BindingPoint& q : binding.points) near |= std::abs(q.t - p.t) < 0.3 && q.ratio >= 0.95;
    EXPECT_TRUE(near) << "slower than the sketch at s = " << p.s << " (t = " << p.t << " s) with no limit near";
  }
  EXPECT_GT(at_pace, 0) << "the robot never keeps the sketch's pace";
  EXPECT_GT(slower, 0) << "the robot is never slowed";
}

// Relative tempo is the default and unchanged.
TEST(Tempo, RelativeIsTheDefault) {
  EXPECT_EQ(SolveOptions{}.timing.tempo, Tempo::kRelative);
  EXPECT_STREQ(TempoName(Tempo::kSketch), "sketch");
  EXPECT_STREQ(TempoName(Tempo::kRelative), "relative");
}

}  // namespace
}  // namespace sketchmimic
