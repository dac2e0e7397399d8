// Solve while drawing (issue 13): stage 1 fitted to a stroke as it grows,
// each fit started from the one before, and the solve at release started
// from the last fit.
#include "solve/drawing_fit.hpp"

#include <gtest/gtest.h>

#include "geometric/grow_path.hpp"
#include "io/collision_io.hpp"
#include "io/sketch_io.hpp"
#include "geometric/path_fit.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

// The stroke as drawn up to `seconds`.
MimicTarget Prefix(const MimicTarget& target, double seconds) {
  return MimicTarget{target.point, SketchUntil(target.stroke, seconds), target.weight};
}

SolveOptions Defaults() {
  SolveOptions o;  // the CLI's weights, the automatic control-point count
  o.geometric.alpha = 1e-8;
  o.timing.beta = 1.0;
  o.timing.gamma = 0.01;
  return o;
}

// Where the earlier (shorter) sketch covers a time, the grown path puts the
// point where the earlier path did; beyond, IK follows the new part.
TEST(GrowPath, KeepsTheEarlierFitAndFollowsTheNewPart) {
  auto ex = testing::Planar4Loops();
  const MimicTarget whole{ex.targets[0].point, ex.sketch, 1.0};
  const std::vector<MimicTarget> part = {Prefix(whole, 2.0)};
  auto part_param = ParameterizeTargets(part);
  ASSERT_TRUE(part_param.ok());
  auto earlier = FitPath(*ex.model, part, *part_param, Defaults().geometric);
  ASSERT_TRUE(earlier.ok()) << earlier.status().message();
  auto param = ParameterizeTargets({whole});
  ASSERT_TRUE(param.ok());
  const BSplineBasis basis = PathBasis({whole}, *param, Defaults().geometric);
  auto cp = GrowControlPoints(*ex.model, {whole}, *param, basis, earlier->path, *part_param);
  ASSERT_TRUE(cp.ok()) << cp.status().message();
  const JointPath grown{basis, *cp};
  RobotData a(*ex.model), b(*ex.model);
  double worst_kept = 0.0, worst_new = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double s = i / 200.0;
    const double time = param->TimeAt(s);
    ASSERT_TRUE(ForwardKinematics(*ex.model, a, grown.Position(s)).ok());
    const Eigen::Vector3d x = PointPosition(*ex.model, a, whole.point);
    if (time < 1.9) {
      ASSERT_TRUE(ForwardKinematics(*ex.model, b, earlier->path.Position(part_param->ParameterAtTime(time))).ok());
      worst_kept = std::max(worst_kept, (x - PointPosition(*ex.model, b, whole.point)).norm());
    } else if (time > 2.1) {
      worst_new = std::max(worst_new, (x - param->PositionAt(0, s)).norm());
    }
  }
  // The loops span about 3 m; 16-26 control points fitted by least squares.
  EXPECT_LT(worst_kept, 0.05) << "m from the earlier fit";
  EXPECT_LT(worst_new, 0.05) << "m from the new part of the stroke";
}

// The editor's cadence, coarsened: a fit every 0.25 s of stroke, then the
// solve at release. It starts from the fits, takes fewer stage-1 iterations
// than a cold solve, and fits as well.
TEST(DrawingFit, TheSolveAtReleaseStartsFromTheFitsAndFitsAsWellAsAColdSolve) {
  auto ex = testing::Planar4Loops();
  const MimicTarget whole{ex.targets[0].point, ex.sketch, 1.0};
  const SolveOptions options = Defaults();
  DrawingFit fit;
  for (double t = 0.25; t < whole.stroke.duration(); t += 0.25) {
    ASSERT_TRUE(fit.Update(ex.model, {Prefix(whole, t)}, options).ok()) << "at " << t << " s";
  }
  EXPECT_EQ(fit.fits() - fit.cold_fits(), 10) << "one grown fit per update after the first";
  EXPECT_GE(fit.cold_fits(), 3) << "cold fits compete as the stroke grows by half";
  auto solver = fit.Finish(ex.model, {whole}, options);
  ASSERT_TRUE(solver.ok());
  auto drawn = (*solver)->Solve(options);
  ASSERT_TRUE(drawn.ok()) << drawn.status().message();
  auto cold_solver = SketchSolver::Create(ex.model, {whole});
  ASSERT_TRUE(cold_solver.ok());
  auto cold = (*cold_solver)->Solve(options);
  ASSERT_TRUE(cold.ok());
  EXPECT_TRUE(drawn->metrics.diagnostics.geometric_grown);
  EXPECT_FALSE(drawn->metrics.diagnostics.geometric_competed) << "the fits kept up: no competition";
  EXPECT_FALSE(cold->metrics.diagnostics.geometric_grown);
  EXPECT_LT(drawn->metrics.diagnostics.geometric_iterations, cold->metrics.diagnostics.geometric_iterations);
  // As well as: stage 1's objective (f_g + alpha f_c and any clearance
  // penalty), which is what it minimizes. Its parts trade against each other
  // between minima of the redundant arm: with stage 1's iterated step
  // corrections this stroke's drawn fit ends 0.9 % above the cold one's
  // objective (1.5 % before them) with a 41 % higher MSE (7 % lower before).
  // The bench's drawing replay is the wider measure (docs/performance.md).
  EXPECT_LE((*solver)->path_objective(), 1.05 * (*cold_solver)->path_objective())
      << "drawn " << (*solver)->path_objective() << ", cold " << (*cold_solver)->path_objective();
  EXPECT_TRUE(drawn->metrics.feasible);
}

// A fit that is stopped (the stroke was released) keeps the fit before it.
TEST(DrawingFit, AStoppedFitKeepsTheOneBefore) {
  auto ex = testing::Planar4Loops();
  const MimicTarget whole{ex.targets[0].point, ex.sketch, 1.0};
  DrawingFit fit;
  ASSERT_TRUE(fit.Update(ex.model, {Prefix(whole, 1.0)}, Defaults()).ok());
  StopSource stop;
  stop.RequestStop();
  EXPECT_EQ(fit.Update(ex.model, {Prefix(whole, 1.5)}, Defaults(), stop.token()).code(), StatusCode::kCancelled);
  EXPECT_EQ(fit.fits(), 1);
  EXPECT_FALSE(fit.empty());
  // Within half again of the last cold fit: the release grows from it (no competition).
  auto solver = fit.Finish(ex.model, {Prefix(whole, 1.4)}, Defaults());
  ASSERT_TRUE(solver.ok());
  auto result = (*solver)->Solve(Defaults());
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_TRUE(result->metrics.diagnostics.geometric_grown);
}

// Found by the editor test under ASan, where fits lag the stroke: the fits
// stopped at 0.22 s and 0.87 s of a 1.52 s hook that dips to the floor (the
// cold fit competing at 0.87 s was stopped by the release), and the solve at
// release, grown from the last fit by IK along the unfitted 43 %, put link2
// 1.2 m under the floor with 16 times a cold solve's stage-1 objective. When
// the strokes grew by half since the last cold fit, the release is a fit
// like any other: a cold fit competes and the better one is timed.
TEST(DrawingFit, ASolveAtReleaseFarBeyondTheLastFitIsAsGoodAsAColdOne) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  auto stroke = ReadSketchCsv(testing::SourcePath("tests/data/strokes/planar4_editor_hook.csv"));
  ASSERT_TRUE(stroke.ok()) << stroke.status().message();
  const MimicTarget whole{RobotPoint{*model->FindLink("tip"), Eigen::Vector3d(-0.015624113196696321, -0.06689036189038688,
                                                                               0.011400104477812922)},
                          *stroke, 1.0};
  CollisionSettings checks;  // the editor's new document: self and the floor
  auto world = LoadCollisionWorld(*model, checks, nullptr);
  ASSERT_TRUE(world.ok()) << world.status().message();
  SolveOptions options = Defaults();
  options.geometric.collision = *world;
  auto cold_solver = SketchSolver::Create(model, {whole});
  ASSERT_TRUE(cold_solver.ok());
  auto cold = (*cold_solver)->Solve(options);
  ASSERT_TRUE(cold.ok()) << cold.status().message();
  ASSERT_TRUE(cold->metrics.collision_free()) << cold->metrics.clearance.min_pair;
  // One fit of the first 0.22 s (then a 7-fold growth, as when no other fit keeps up),
  // and the fits of the ASan run.
  for (const std::vector<double>& fits : {std::vector<double>{0.216667}, std::vector<double>{0.216667, 0.866667}}) {
    DrawingFit fit;
    for (double t : fits) ASSERT_TRUE(fit.Update(model, {Prefix(whole, t)}, options).ok()) << t;
    auto solver = fit.Finish(model, {whole}, options);
    ASSERT_TRUE(solver.ok()) << solver.status().message();
    auto drawn = (*solver)->Solve(options);
    ASSERT_TRUE(drawn.ok()) << drawn.status().message();
    EXPECT_EQ(drawn->metrics.diagnostics.geometric_iterations, 0) << "Finish fitted stage 1 (the competition)";
    EXPECT_TRUE(drawn->metrics.diagnostics.geometric_competed);
    EXPECT_TRUE(drawn->metrics.collision_free()) << drawn->metrics.clearance.min_pair << " "
                                                 << drawn->metrics.clearance.min_distance;
    EXPECT_TRUE(drawn->metrics.feasible);
    EXPECT_LE((*solver)->path_objective(), 1.05 * (*cold_solver)->path_objective())
        << "drawn " << (*solver)->path_objective() << ", cold " << (*cold_solver)->path_objective();
  }
}

}  // namespace
}  // namespace sketchmimic
