// The editor's background solver: real solves on a worker thread, superseded,
// cancelled and destroyed mid-solve while the "UI" thread reads its progress.
// Also run under ThreadSanitizer (scripts/test).
#include "state/solve_worker.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "support/test_support.hpp"
#include "io/sketch_io.hpp"

namespace sketchmimic::ui {
namespace {

SolveRequest LoopsRequest(uint64_t revision, double beta = 1.0) {
  static const auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  static const Sketch sketch = *ReadSketchCsv(testing::SourcePath("assets/sketches/planar4_loops.csv"));
  SolveRequest r;
  r.revision = revision;
  r.targets_revision = 1;
  r.model = model;
  r.targets = {MimicTarget{RobotPoint{*model->FindLink("tip"), Eigen::Vector3d::Zero()}, sketch, 1.0}};
  r.options.timing.beta = beta;
  r.options.timing.gamma = 0.01;
  return r;
}

std::vector<SolveOutcome> Drain(SolveWorker& worker) {
  std::vector<SolveOutcome> out;
  while (auto o = worker.Poll()) out.push_back(std::move(*o));
  return out;
}

// The outcomes that are not previews.
std::vector<SolveOutcome> Final(std::vector<SolveOutcome> outcomes) {
  std::erase_if(outcomes, [](const SolveOutcome& o) { return o.provisional; });
  return outcomes;
}

TEST(SolveWorker, DeliversAPreviewThenAFeasibleResult) {
  SolveWorker worker;
  worker.Submit(LoopsRequest(7));
  worker.WaitIdle();
  const auto outcomes = Drain(worker);
  ASSERT_EQ(outcomes.size(), 2u);
  // The path as soon as stage 1 has it, timed without jerk limits, uncertified.
  EXPECT_TRUE(outcomes[0].provisional);
  EXPECT_EQ(outcomes[0].revision, 7u);
  ASSERT_TRUE(outcomes[0].result.has_value() && outcomes[0].view);
  EXPECT_TRUE(outcomes[0].result->metrics.preview);
  EXPECT_FALSE(outcomes[0].result->metrics.feasible);
  EXPECT_FALSE(outcomes[1].provisional);
  EXPECT_EQ(outcomes[1].revision, 7u);
  ASSERT_TRUE(outcomes[1].result.has_value()) << outcomes[1].status.message();
  EXPECT_FALSE(outcomes[1].result->metrics.preview);
  EXPECT_TRUE(outcomes[1].result->metrics.feasible);
  EXPECT_FALSE(worker.progress().busy.load());
}

TEST(SolveWorker, ALiveSliderPreviewGetsNoPreviewOfItsOwn) {
  SolveWorker worker;
  SolveRequest r = LoopsRequest(3);
  r.preview = true;
  worker.Submit(r);
  worker.WaitIdle();
  const auto outcomes = Drain(worker);
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_FALSE(outcomes[0].provisional);
  EXPECT_TRUE(outcomes[0].result.has_value());
}

TEST(SolveWorker, ANewerRequestSupersedesTheRunningOne) {
  SolveWorker worker;
  worker.Submit(LoopsRequest(1));
  // Let it start, then supersede it (the designer moved a slider).
  while (!worker.progress().busy.load()) std::this_thread::yield();
  worker.Submit(LoopsRequest(2, 10.0));
  worker.WaitIdle();
  const auto outcomes = Drain(worker);
  ASSERT_FALSE(outcomes.empty());
  EXPECT_EQ(outcomes.back().revision, 2u);
  ASSERT_TRUE(outcomes.back().result.has_value()) << outcomes.back().status.message();
  for (const auto& o : outcomes) {
    if (o.revision == 1 && !o.result) EXPECT_EQ(o.status.code(), StatusCode::kCancelled);
  }
}

TEST(SolveWorker, SliderDragOfManyRequestsEndsWithTheLast) {
  SolveWorker worker;
  for (uint64_t rev = 1; rev <= 60; ++rev) {
    worker.Submit(LoopsRequest(rev, 0.1 * static_cast<double>(rev)));
    // The UI thread reads progress every "frame".
    (void)worker.progress().iteration.load();
    (void)worker.progress().objective.load();
    std::this_thread::sleep_for(std::chrono::microseconds(300));
  }
  worker.WaitIdle();
  const auto outcomes = Drain(worker);
  ASSERT_FALSE(outcomes.empty());
  EXPECT_LT(outcomes.size(), 60u) << "superseded requests must not all be solved";
  EXPECT_EQ(outcomes.back().revision, 60u);
  ASSERT_TRUE(outcomes.back().result.has_value()) << outcomes.back().status.message();
  EXPECT_TRUE(outcomes.back().result->metrics.feasible);
}

// A drawing fit of the stroke's first `seconds`.
SolveRequest DrawingRequest(double seconds) {
  SolveRequest r = LoopsRequest(0);
  r.targets[0].stroke = SketchUntil(r.targets[0].stroke, seconds);
  r.drawing = true;
  r.drawing_id = 5;
  return r;
}

// Solve while drawing: fits of the growing stroke while the worker is free,
// never in place of a solve; the solve at release grows from them.
TEST(SolveWorker, FitsWhileDrawingNeverDisplaceASolveAndSeedTheRelease) {
  SolveWorker worker;
  worker.Submit(LoopsRequest(1));
  while (!worker.progress().busy.load()) std::this_thread::yield();
  worker.Submit(DrawingRequest(1.0));  // dropped: a solve is running
  worker.WaitIdle();
  auto outcomes = Final(Drain(worker));
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_FALSE(outcomes[0].drawing);
  EXPECT_TRUE(outcomes[0].result.has_value());
  for (double t = 0.5; t < 2.9; t += 0.2) {
    worker.Submit(DrawingRequest(t));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    (void)worker.progress().drawing_fits.load();
  }
  worker.WaitIdle();
  outcomes = Drain(worker);
  ASSERT_FALSE(outcomes.empty());
  for (const auto& o : outcomes) {
    EXPECT_TRUE(o.drawing);
    EXPECT_FALSE(o.result.has_value()) << "a fit while drawing has no result to show";
  }
  EXPECT_GE(worker.progress().drawing_fits.load(), 1);
  SolveRequest release = LoopsRequest(2);
  release.targets_revision = 2;
  release.drawing_id = 5;
  worker.Submit(release);
  worker.WaitIdle();
  outcomes = Drain(worker);
  // At once the last fit while drawing, timed (a preview); then the preview
  // of the whole stroke's path; then the certified result.
  ASSERT_EQ(outcomes.size(), 3u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(outcomes[i].provisional);
    ASSERT_TRUE(outcomes[i].result.has_value());
    EXPECT_TRUE(outcomes[i].result->metrics.preview);
  }
  EXPECT_LT(outcomes[0].result->metrics.sketch_duration, outcomes[1].result->metrics.sketch_duration)
      << "the first preview is of the stroke as far as it was fitted while drawn";
  outcomes = Final(std::move(outcomes));
  ASSERT_EQ(outcomes.size(), 1u);
  ASSERT_TRUE(outcomes[0].result.has_value()) << outcomes[0].status.message();
  EXPECT_TRUE(outcomes[0].result->metrics.diagnostics.geometric_grown);
  EXPECT_TRUE(outcomes[0].result->metrics.feasible);
}

TEST(SolveWorker, CancelStopsTheSolveAndDropsThePendingOne) {
  SolveWorker worker;
  worker.Submit(LoopsRequest(1));
  while (!worker.progress().busy.load()) std::this_thread::yield();
  worker.Submit(LoopsRequest(2));
  worker.Cancel();
  worker.WaitIdle();
  for (const auto& o : Drain(worker)) {
    EXPECT_NE(o.revision, 2u) << "the pending request was dropped";
    if (!o.result) EXPECT_EQ(o.status.code(), StatusCode::kCancelled);
  }
  // Still usable afterwards.
  worker.Submit(LoopsRequest(3));
  worker.WaitIdle();
  const auto after = Final(Drain(worker));
  ASSERT_EQ(after.size(), 1u);
  EXPECT_TRUE(after[0].result.has_value());
}

TEST(SolveWorker, DestroyedMidSolveWithoutHangingOrCrashing) {
  for (int i = 0; i < 5; ++i) {
    SolveWorker worker;
    worker.Submit(LoopsRequest(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(2 * i));
  }
  SUCCEED();
}

TEST(SolveWorker, ReportsABadRequestAsAStatus) {
  SolveWorker worker;
  SolveRequest bad = LoopsRequest(5);
  bad.options.geometric.control_points = 2;
  worker.Submit(bad);
  worker.WaitIdle();
  const auto outcomes = Drain(worker);
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_FALSE(outcomes[0].result.has_value());
  EXPECT_EQ(outcomes[0].status.code(), StatusCode::kInvalidInput);
}

}  // namespace
}  // namespace sketchmimic::ui
