// Faults inside a solve come back as a status, never as an exception or a
// crash, and the solver keeps its last good result for the next solve.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "io/scene_io.hpp"
#include "optim/nlp.hpp"
#include "solve/sketch_solver.hpp"
#include "support/test_support.hpp"
#include "timing/feasibility.hpp"
#include "io/sketch_io.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

// min (x - 1)^2 over x in [-10, 10], with a fault injected after a few evaluations.
class FaultyProblem : public NlpProblem {
 public:
  enum class Fault { kNaN, kThrow, kRefuse };
  explicit FaultyProblem(Fault fault) : fault_(fault) {}
  int num_variables() const override { return 1; }
  int num_constraints() const override { return 0; }
  void Bounds(Vec xl, Vec xu, Vec, Vec) const override {
    xl[0] = -10;
    xu[0] = 10;
  }
  void InitialPoint(Vec x) const override { x[0] = 5; }
  bool Objective(ConstVec x, double& f) override {
    if (++calls_ > 3) {
      if (fault_ == Fault::kThrow) throw std::runtime_error("injected");
      if (fault_ == Fault::kRefuse) return false;
      f = std::nan("");
      return true;
    }
    f = (x[0] - 1) * (x[0] - 1);
    return true;
  }
  bool Gradient(ConstVec x, Vec g) override {
    g[0] = 2 * (x[0] - 1);
    return true;
  }

 private:
  Fault fault_;
  int calls_ = 0;
};

TEST(Faults, NaNsThrowsAndRefusalsInsideIpoptBecomeAStatus) {
  for (auto fault : {FaultyProblem::Fault::kNaN, FaultyProblem::Fault::kThrow, FaultyProblem::Fault::kRefuse}) {
    FaultyProblem problem(fault);
    NlpOptions o;
    o.max_iterations = 50;
    NlpResult r;
    ASSERT_NO_THROW(r = SolveNlp(problem, o, nullptr, SolveStage::kGeometric, {}, {}));
    EXPECT_NE(r.status, NlpStatus::kSolved) << static_cast<int>(fault);
  }
}

TEST(Faults, IterationLimitsAreReportedNotHidden) {
  FaultyProblem problem(FaultyProblem::Fault::kNaN);
  NlpOptions o;
  o.max_iterations = 1;
  const NlpResult r = SolveNlp(problem, o, nullptr, SolveStage::kGeometric, {}, {});
  EXPECT_TRUE(r.status == NlpStatus::kIterationLimit || r.status == NlpStatus::kNumericalFailure);
}

std::unique_ptr<SketchSolver> LoopsSolver() {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  auto sketch = ReadSketchCsv(testing::SourcePath("assets/sketches/planar4_loops.csv"));
  EXPECT_TRUE(sketch.ok());
  auto solver = SketchSolver::Create(model, {MimicTarget{RobotPoint{*model->FindLink("tip"), Eigen::Vector3d::Zero()}, *sketch, 1.0}});
  EXPECT_TRUE(solver.ok());
  return std::move(solver).value();
}

TEST(Faults, AFailedOrCancelledSolveKeepsTheLastGoodResult) {
  auto solver = LoopsSolver();
  SolveOptions good;
  auto first = solver->Solve(good);
  ASSERT_TRUE(first.ok()) << first.status().message();

  SolveOptions bad = good;
  bad.timing.segments = -3;
  auto failed = solver->Solve(bad);
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.status().code(), StatusCode::kInvalidInput);

  StopSource stop;
  stop.RequestStop();
  SolveOptions other = good;
  other.geometric.alpha = 1e-6;  // forces stage 1 to run, and be cancelled
  auto cancelled = solver->Solve(other, {}, stop.token());
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.status().code(), StatusCode::kCancelled);

  auto again = solver->Solve(good);
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_DOUBLE_EQ(again->metrics.duration, first->metrics.duration);
  EXPECT_DOUBLE_EQ(again->metrics.geometric_mse, first->metrics.geometric_mse);
  EXPECT_TRUE(again->metrics.feasible);
}

TEST(Faults, StarvedSolversNeverReportAnInfeasibleTrajectoryAsFeasible) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  for (int iterations : {1, 2, 5}) {
    auto solver = LoopsSolver();
    SolveOptions o;
    o.geometric.max_iterations = iterations;
    o.timing.max_iterations = iterations;
    o.timing.max_refinements = 0;
    auto r = solver->Solve(o);
    if (!r.ok()) {
      EXPECT_NE(r.status().code(), StatusCode::kInternal) << r.status().message();
      continue;
    }
    const FeasibilityReport dense = CheckTrajectory(*model, r->trajectory, 1000.0, true);
    EXPECT_EQ(r->metrics.feasible, dense.Feasible(1e-3)) << iterations;
  }
}

TEST(Faults, WritersReportInvalidTextInsteadOfThrowing) {
  testing::TempDir dir;
  SceneFile scene;
  scene.robot = "robot\xff\xfe.urdf";  // not UTF-8: JSON cannot hold it
  Status s;
  ASSERT_NO_THROW(s = WriteSceneFile(dir.path() + "/bad.scene.json", scene));
  EXPECT_FALSE(s.ok());
  EXPECT_THAT(s.message(), HasSubstr("writing a scene"));
  EXPECT_FALSE(testing::FileExists(dir.path() + "/bad.scene.json"));
}

}  // namespace
}  // namespace sketchmimic

namespace sketchmimic {
namespace {

// Without refinement rounds the limits hold only at the constraint points;
// the last-resort uniform slowdown still returns a trajectory that passes the
// 1 kHz check, with the same relative timing.
TEST(Faults, UniformSlowdownRescuesAProfileRefinementCouldNotFix) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  auto solver = LoopsSolver();
  auto full = solver->Solve(SolveOptions{});
  ASSERT_TRUE(full.ok());
  const JointPath& path = full->trajectory.path;
  const SketchTiming timing = MakeSketchTiming(solver->parameterization(), 60);
  for (double beta : {0.0, 1.0}) {
    TimingOptions o;
    o.segments = 60;
    o.max_refinements = 0;
    auto ts = TimingSolver::Create(model, path, timing, o);
    ASSERT_TRUE(ts.ok());
    auto r = (*ts)->Solve(beta, 0.01);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_LT(r->slowdown, 1.0) << "60 segments without refinement should break a limit between points";
    EXPECT_TRUE(r->feasible);
    EXPECT_TRUE(CheckTrajectory(*model, Trajectory{path, r->scaling}, 1000.0, true).Feasible(1e-3));
  }
}

}  // namespace
}  // namespace sketchmimic
