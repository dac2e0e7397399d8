// The decoupled pipeline: a full solve, warm-started re-tunes, multiple
// points, progress and cancellation.
#include "solve/sketch_solver.hpp"

#include <gtest/gtest.h>

#include <optional>

#include "core/parallel.hpp"
#include "io/collision_io.hpp"
#include "solve/collision_check.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

std::unique_ptr<SketchSolver> Planar4Solver() {
  auto ex = testing::Planar4Loops();
  auto solver = SketchSolver::Create(ex.model, {MimicTarget{ex.targets[0].point, ex.sketch, 1.0}});
  EXPECT_TRUE(solver.ok()) << solver.status().message();
  return std::move(solver).value();
}

SolveOptions Options(double alpha, double beta, double gamma) {
  SolveOptions o;
  o.geometric.alpha = alpha;
  o.geometric.control_points = 16;
  o.timing.beta = beta;
  o.timing.gamma = gamma;
  return o;
}

TEST(SketchSolver, FullSolveIsFeasibleAndFollowsTheSketch) {
  auto solver = Planar4Solver();
  auto result = solver->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_TRUE(result.ok()) << result.status().message();
  const SolveMetrics& m = result->metrics;
  EXPECT_TRUE(m.feasible);
  EXPECT_LE(m.ratios.Max(), 1.001);
  EXPECT_LT(std::sqrt(m.geometric_mse), 0.02) << "RMS deviation (m) on a 10 m stroke";
  EXPECT_NEAR(m.sketch_duration, 3.0, 1e-12);
  EXPECT_GT(m.duration, 3.0) << "planar4 cannot draw this stroke as fast as it was sketched";
  EXPECT_GT(m.diagnostics.geometric_iterations, 0);
  EXPECT_GE(m.diagnostics.total_ms, m.diagnostics.geometric_ms);
  // Where stage 2 went: its parts are measured, and all but the setup lie within it.
  const SolveDiagnostics::StageTwoProfile& p = m.diagnostics.stage2;
  EXPECT_GT(p.setup, 0.0);
  EXPECT_GT(p.rounds, 0.0);
  EXPECT_GT(p.check, 0.0);
  EXPECT_GT(p.certificate, 0.0);
  EXPECT_EQ(p.clearance, 0.0) << "no collision world";
  EXPECT_EQ(p.refit, 0.0);
  EXPECT_LE(p.rounds + p.check + p.certificate + p.clearance + p.refit + p.finish,
            m.diagnostics.timing_ms * (1.0 + 1e-9));
  // The trajectory ends where the path ends, at rest.
  const TrajectoryPoint end = result->trajectory.At(result->trajectory.duration());
  EXPECT_LT(end.qd.norm(), 1e-9);
  EXPECT_LT((end.q - result->trajectory.path.Position(1.0)).norm(), 1e-9);
}

// A sketch drawn ten times slower than the robot can move: its 30 s would
// ask for 1000 segments, the robot's own motion of a few seconds far fewer;
// half the sketch's density stays. The coarser grid keeps at least 40
// segments per second of the motion and loses little against the sketch's.
TEST(SketchSolver, ASlowSketchOfAFastMotionIsTimedOnTheMotionsGrid) {
  auto ex = testing::Planar4Loops();
  Sketch slow = ex.sketch;
  for (double& t : slow.t) t *= 10.0;
  auto solver = SketchSolver::Create(ex.model, {MimicTarget{ex.targets[0].point, slow, 1.0}});
  ASSERT_TRUE(solver.ok()) << solver.status().message();
  auto result = (*solver)->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_TRUE(result.ok()) << result.status().message();
  ASSERT_TRUE(result->metrics.feasible);
  const JointPath& path = result->trajectory.path;
  const int by_sketch = DefaultTimingSegments(slow.duration(), 16);
  const int k = SketchTimingSegments(ex.model, path, slow.duration(), true);
  EXPECT_EQ(by_sketch, 1000);
  EXPECT_EQ(k, DefaultTimingSegments(0.5 * slow.duration(), 16)) << "the robot takes far less than 15 s";
  EXPECT_LT(k, by_sketch);
  EXPECT_GE(k, 40.0 * result->metrics.duration) << "segments per second of the motion";
  // On the sketch's own grid: about the same motion. The objective J is what
  // both minimize (the coarser grid's is lower here, 0.2 %); the duration is
  // what the weights trade against the timing (gamma = 0.01), held to the
  // bench's quality bar of 2 %.
  SolveOptions fine = Options(1e-8, 1.0, 0.01);
  fine.timing.segments = by_sketch;
  auto reference = SketchSolver::Create(ex.model, {MimicTarget{ex.targets[0].point, slow, 1.0}});
  ASSERT_TRUE(reference.ok());
  auto fine_result = (*reference)->Solve(fine);
  ASSERT_TRUE(fine_result.ok()) << fine_result.status().message();
  EXPECT_TRUE(fine_result->metrics.feasible);
  EXPECT_NEAR(result->metrics.duration, fine_result->metrics.duration, 0.02 * fine_result->metrics.duration);
  EXPECT_NEAR(result->metrics.objective, fine_result->metrics.objective, 0.01 * fine_result->metrics.objective);
  // A sketch the robot is slower than keeps the sketch's rule.
  EXPECT_EQ(SketchTimingSegments(ex.model, path, ex.sketch.duration(), true),
            DefaultTimingSegments(ex.sketch.duration(), 16));
}

// The dense check and the certificate sample ranges of the trajectory on the
// solver's threads: one thread and two give the same worst ratios (the first
// of equals, at the same joint and time), the same samples and the same
// recorded states in order.
TEST(SketchSolver, TheDenseCheckIsTheSameOnOneAndTwoThreads) {
  auto solver = Planar4Solver();
  auto result = solver->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_TRUE(result.ok()) << result.status().message();
  const int saved = SolverThreads();
  const auto check = [&](int threads) {
    SetSolverThreads(threads);
    return CheckTrajectory(solver->model(), result->trajectory, 1000.0, true, -0.5);  // records most samples
  };
  const FeasibilityReport one = check(1), two = check(2);
  // The certificate's samples too (the verdict): the same worst ratios and column agreement.
  SetSolverThreads(1);
  auto cert_one = CheckResultSamples(solver->model(), result->trajectory, true);
  SetSolverThreads(2);
  auto cert_two = CheckResultSamples(solver->model(), result->trajectory, true);
  SetSolverThreads(saved);
  ASSERT_TRUE(cert_one.ok() && cert_two.ok());
  EXPECT_EQ(cert_one->samples, cert_two->samples);
  EXPECT_EQ(cert_one->ratios.Max(), cert_two->ratios.Max());
  EXPECT_EQ(cert_one->ratios[LimitKind::kTorque].ratio, cert_two->ratios[LimitKind::kTorque].ratio);
  EXPECT_EQ(cert_one->ratios[LimitKind::kTorque].time, cert_two->ratios[LimitKind::kTorque].time);
  EXPECT_EQ(cert_one->ratios[LimitKind::kTorque].implied, cert_two->ratios[LimitKind::kTorque].implied);
  EXPECT_EQ(cert_one->ratios[LimitKind::kJerk].time, cert_two->ratios[LimitKind::kJerk].time);
  EXPECT_EQ(cert_one->agreement.ratio, cert_two->agreement.ratio);
  EXPECT_EQ(cert_one->agreement.time, cert_two->agreement.time);
  EXPECT_EQ(cert_one->agreement.joint, cert_two->agreement.joint);
  EXPECT_GT(one.samples, 1000);
  EXPECT_GT(one.violations.size(), 100u);
  EXPECT_EQ(one.samples, two.samples);
  EXPECT_EQ(one.violation_ratios, two.violation_ratios);
  ASSERT_EQ(one.violations.size(), two.violations.size());
  for (size_t i = 0; i < one.violations.size(); ++i) EXPECT_EQ(one.violations[i].s, two.violations[i].s);
  const LimitRatios &a = one.ratios, &b = two.ratios;
  EXPECT_EQ(a[LimitKind::kVelocity].ratio, b[LimitKind::kVelocity].ratio);
  EXPECT_EQ(a[LimitKind::kAcceleration].ratio, b[LimitKind::kAcceleration].ratio);
  EXPECT_EQ(a[LimitKind::kTorque].ratio, b[LimitKind::kTorque].ratio);
  EXPECT_EQ(a[LimitKind::kJerk].ratio, b[LimitKind::kJerk].ratio);
  EXPECT_EQ(a[LimitKind::kVelocity].joint, b[LimitKind::kVelocity].joint);
  EXPECT_EQ(a[LimitKind::kTorque].time, b[LimitKind::kTorque].time);
  EXPECT_EQ(a[LimitKind::kJerk].time, b[LimitKind::kJerk].time);
}

// The collision check of a result takes the positions the certificate
// sampled (TimingResult::certified_samples) instead of sampling again: the
// same report as sampling the trajectory, on a motion whose loops cross a
// wall (violations) and with the wall out of reach.
TEST(SketchSolver, TheCollisionCheckOfTheCertificatesSamplesIsTheTrajectorysOwn) {
  auto solver = Planar4Solver();
  auto result = solver->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_TRUE(result.ok()) << result.status().message();
  const Trajectory& trajectory = result->trajectory;
  auto samples = CertificateSamples(solver->model(), trajectory);
  ASSERT_TRUE(samples.ok());
  for (const double reach : {10.0, 3.0}) {
    ObstacleSet plane;
    CollisionShape shape;
    shape.kind = CollisionShape::Kind::kPlane;
    shape.normal = -Eigen::Vector3d::UnitX();  // free where x <= -offset
    shape.offset = -reach;
    plane.obstacles.push_back(Obstacle{"plane", shape, "", Eigen::Vector3d::Ones()});
    std::vector<std::string> warnings;
    CollisionOptions wall_only;
    wall_only.self = false;  // the loops were solved without collisions: links cross
    auto world = LoadCollisionWorld(solver->model(), plane, wall_only, &warnings);
    ASSERT_TRUE(world.ok()) << world.status().message();
    std::vector<double> s_sampled, s_own;
    const ClearanceReport sampled =
        CheckSampledClearance(solver->model(), **world, *samples, trajectory.scaling, &s_sampled);
    const ClearanceReport own = CheckTrajectoryClearance(solver->model(), **world, trajectory, &s_own);
    EXPECT_EQ(reach < 5.0, !own.clear()) << "a wall at x = " << reach << ": " << own.min_distance;
    EXPECT_FALSE(own.clear() && own.violations.size() + 100 > static_cast<size_t>(own.samples))
        << "the wall should cut some samples, not all";
    EXPECT_EQ(sampled.samples, own.samples);
    EXPECT_EQ(sampled.min_distance, own.min_distance);
    EXPECT_EQ(sampled.min_time, own.min_time);
    EXPECT_EQ(sampled.min_pair, own.min_pair);
    EXPECT_EQ(sampled.violations, own.violations);
    EXPECT_EQ(s_sampled, s_own);
  }
}

TEST(SketchSolver, RetuningBetaReusesTheGeometricStage) {
  auto solver = Planar4Solver();
  ASSERT_TRUE(solver->Solve(Options(1e-8, 1.0, 0.01)).ok());
  auto retuned = solver->Solve(Options(1e-8, 10.0, 0.01));
  ASSERT_TRUE(retuned.ok());
  EXPECT_EQ(retuned->metrics.diagnostics.geometric_iterations, 0) << "stage 1 must not re-run for a beta change";
  EXPECT_TRUE(retuned->metrics.diagnostics.timing_warm);
  EXPECT_TRUE(retuned->metrics.feasible);
  // Same answer as a cold solve with the same weights.
  auto cold = Planar4Solver()->Solve(Options(1e-8, 10.0, 0.01));
  ASSERT_TRUE(cold.ok());
  EXPECT_NEAR(retuned->metrics.duration, cold->metrics.duration, 5e-3 * cold->metrics.duration);
  EXPECT_NEAR(retuned->metrics.geometric_mse, cold->metrics.geometric_mse, 1e-12);
}

// A scene's saved path (issue 25, item 5): the editor opened the G1 golf
// scene and its first re-tune ran both stages again (22 s). A new solver
// that takes the stored path re-times it, as the solver that found it does.
TEST(SketchSolver, APreviewOfTheNewPathComesBeforeStageTwoAndChangesNothing) {
  auto solver = Planar4Solver();
  EXPECT_EQ(solver->Preview(Options(1e-8, 1.0, 0.01)).status().code(), StatusCode::kInvalidInput)
      << "nothing to preview before a path is fitted";
  int ready = 0;
  std::optional<SolveResult> preview;
  const PathReadyCallback path_ready = [&](const SketchSolver& s) {
    ++ready;
    auto p = s.Preview(Options(1e-8, 1.0, 0.01));
    ASSERT_TRUE(p.ok()) << p.status().message();
    preview = std::move(p).value();
  };
  auto result = solver->Solve(Options(1e-8, 1.0, 0.01), {}, {}, path_ready);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ASSERT_EQ(ready, 1);
  ASSERT_TRUE(preview.has_value());
  // A preview never claims what only the certificate can say.
  EXPECT_TRUE(preview->metrics.preview);
  EXPECT_FALSE(preview->metrics.feasible);
  EXPECT_NE(Verdict(preview->metrics).find("PREVIEW"), std::string::npos);
  EXPECT_FALSE(result->metrics.preview);
  EXPECT_TRUE(result->metrics.feasible);
  // Same path, timed.
  EXPECT_EQ(preview->trajectory.path.control_points, result->trajectory.path.control_points);
  EXPECT_NEAR(preview->metrics.geometric_mse, result->metrics.geometric_mse, 1e-15);
  EXPECT_GT(preview->metrics.duration, 0.0);
  // The preview left the solver's cache alone: the result equals a solve without it.
  auto plain = Planar4Solver()->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->trajectory.path.control_points, result->trajectory.path.control_points);
  EXPECT_EQ(plain->metrics.duration, result->metrics.duration);
  // A re-tune fits no new path: nothing to preview.
  ASSERT_TRUE(solver->Solve(Options(1e-8, 10.0, 0.01), {}, {}, path_ready).ok());
  EXPECT_EQ(ready, 1);
  // Time-optimal (beta = 0): without jerk limits the preview is faster than
  // the result, give or take its coarser grid (~1 %).
  auto fastest = solver->Solve(Options(1e-8, 0.0, 1.0));
  auto fastest_preview = solver->Preview(Options(1e-8, 0.0, 1.0));
  ASSERT_TRUE(fastest.ok() && fastest_preview.ok());
  EXPECT_LE(fastest_preview->metrics.duration, 1.01 * fastest->metrics.duration);
  EXPECT_GE(fastest_preview->metrics.duration, 0.9 * fastest->metrics.duration);
}

TEST(SketchSolver, AStoredPathIsOnlyRetimed) {
  auto original = Planar4Solver();
  auto first = original->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_TRUE(first.ok());
  auto reopened = Planar4Solver();
  ASSERT_TRUE(reopened->UseStoredPath(first->trajectory.path, Options(1e-8, 1.0, 0.01)).ok());
  auto retuned = reopened->Solve(Options(1e-8, 10.0, 0.01));
  ASSERT_TRUE(retuned.ok()) << retuned.status().message();
  EXPECT_EQ(retuned->metrics.diagnostics.geometric_iterations, 0) << "stage 1 must not re-run on a stored path";
  EXPECT_EQ(retuned->trajectory.path.control_points, first->trajectory.path.control_points);
  EXPECT_TRUE(retuned->metrics.feasible);
  EXPECT_NEAR(retuned->metrics.geometric_mse, first->metrics.geometric_mse, 1e-12);
  auto same = original->Solve(Options(1e-8, 10.0, 0.01));
  ASSERT_TRUE(same.ok());
  EXPECT_NEAR(retuned->metrics.duration, same->metrics.duration, 5e-3 * same->metrics.duration);
  // Other stage-1 settings fit a path of their own.
  SolveOptions more = Options(1e-8, 10.0, 0.01);
  more.geometric.control_points = 20;
  auto refit = reopened->Solve(more);
  ASSERT_TRUE(refit.ok());
  EXPECT_GT(refit->metrics.diagnostics.geometric_iterations, 0);
  EXPECT_EQ(refit->metrics.control_points, 20);
}

TEST(SketchSolver, AStoredPathForAnotherRobotOrBeyondItsLimitsIsRefused) {
  auto ex = testing::Planar4Loops();
  auto solved = Planar4Solver()->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_TRUE(solved.ok());
  JointPath narrow = solved->trajectory.path;
  narrow.control_points.conservativeResize(Eigen::NoChange, narrow.control_points.cols() - 1);
  const Status wrong = Planar4Solver()->UseStoredPath(narrow, Options(1e-8, 1.0, 0.01));
  EXPECT_EQ(wrong.code(), StatusCode::kInvalidInput);
  EXPECT_NE(wrong.message().find("joints"), std::string::npos) << wrong.message();
  JointPath far = solved->trajectory.path;
  far.control_points(0, 0) = ex.model->limits()[0].upper + 1.0;
  const Status beyond = Planar4Solver()->UseStoredPath(far, Options(1e-8, 1.0, 0.01));
  EXPECT_EQ(beyond.code(), StatusCode::kInvalidInput);
  EXPECT_NE(beyond.message().find("limits"), std::string::npos) << beyond.message();
}

TEST(SketchSolver, ChangingAlphaWarmStartsStageOne) {
  auto solver = Planar4Solver();
  auto first = solver->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_TRUE(first.ok());
  auto smoother = solver->Solve(Options(1e-6, 1.0, 0.01));
  ASSERT_TRUE(smoother.ok());
  EXPECT_TRUE(smoother->metrics.diagnostics.geometric_warm);
  EXPECT_GT(smoother->metrics.geometric_mse, first->metrics.geometric_mse) << "more smoothing, more deviation";
  EXPECT_LT(smoother->metrics.duration, first->metrics.duration * 1.05) << "a smoother path is not slower";
}

TEST(SketchSolver, ProgressReportsBothStagesAndCancelStops) {
  auto solver = Planar4Solver();
  bool saw_geometric = false, saw_timing = false;
  auto result = solver->Solve(Options(1e-8, 1.0, 0.01), [&](const ProgressReport& r) {
    saw_geometric |= r.stage == SolveStage::kGeometric;
    saw_timing |= r.stage == SolveStage::kTiming;
  });
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(saw_geometric);
  EXPECT_TRUE(saw_timing);

  auto fresh = Planar4Solver();
  StopSource stop;
  auto cancelled = fresh->Solve(Options(1e-8, 1.0, 0.01), [&](const ProgressReport& r) {
    if (r.stage == SolveStage::kTiming) stop.RequestStop();
  }, stop.token());
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.status().code(), StatusCode::kCancelled);
}

TEST(SketchSolver, SeveralPointsFollowTheirOwnSketches) {
  const auto model = testing::LoadOrDie(testing::SourcePath("robots/staubli_tx90l.urdf"));
  const RobotPoint tool{*model->FindLink("tool0"), Eigen::Vector3d::Zero()};
  const RobotPoint wrist{*model->FindLink("link_4"), Eigen::Vector3d::Zero()};
  // Two strokes from one joint motion: both reachable at once.
  const Sketch a = testing::ReachableStroke(*model, tool, 3.0);
  const Sketch b = testing::ReachableStroke(*model, wrist, 3.0);
  auto solver = SketchSolver::Create(model, {MimicTarget{tool, a, 1.0}, MimicTarget{wrist, b, 1.0}});
  ASSERT_TRUE(solver.ok()) << solver.status().message();
  SolveOptions options = Options(0.0, 1.0, 0.01);
  options.geometric.control_points = 20;
  auto result = (*solver)->Solve(options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_LT(std::sqrt(result->metrics.geometric_mse), 0.01);
  EXPECT_TRUE(result->metrics.feasible);
}

TEST(SketchSolver, UnreachableSketchIsFollowedAsCloselyAsPossible) {
  auto ex = testing::Planar4Loops();
  Sketch far = ex.sketch;
  for (auto& x : far.x) x += Eigen::Vector3d(4.0, 0, 0);  // partly beyond the 6 m reach
  auto solver = SketchSolver::Create(ex.model, {MimicTarget{ex.targets[0].point, far, 1.0}});
  ASSERT_TRUE(solver.ok());
  auto result = (*solver)->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_GT(result->metrics.geometric_mse, 0.1);
  EXPECT_TRUE(result->metrics.feasible);
}

TEST(SketchSolver, RobotWithoutAccelerationLimitsIsRefusedClearly) {
  auto ex = testing::Planar4Loops();
  RobotDescription d = ex.model->description();
  for (auto& l : d.limits) l.acceleration = std::numeric_limits<double>::infinity();
  auto bare = std::make_shared<const RobotModel>(std::move(d));
  auto solver = SketchSolver::Create(bare, {MimicTarget{ex.targets[0].point, ex.sketch, 1.0}});
  ASSERT_TRUE(solver.ok());
  auto result = (*solver)->Solve(Options(1e-8, 1.0, 0.01));
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("no acceleration limits"), std::string::npos);
}

}  // namespace
}  // namespace sketchmimic
