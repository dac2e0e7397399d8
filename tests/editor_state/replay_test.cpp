// The editor's replay in MuJoCo (issue 28, item 5): with the toggle on,
// each certified result is replayed on the idle worker and its replay
// follows the shown result; an edit makes the next result's replay. Also
// run under ThreadSanitizer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "editor_state/editor_state_support.hpp"
#include "state/editor_state.hpp"

namespace sketchmimic::ui {
namespace {

using ::testing::HasSubstr;
using testing_support::Load;
using testing_support::Planar4WithLoops;

TEST(Replay, EachCertifiedResultIsReplayedOnceTheSolveIsDone) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  state.Reset(Planar4WithLoops(planar4), planar4);
  state.WaitForSolve();
  ASSERT_TRUE(state.has_current_result()) << state.solve_message();
  EXPECT_EQ(state.replay(), nullptr) << "off by default";
  EXPECT_FALSE(state.replaying());
  state.SetSimulate(true);
  EXPECT_TRUE(state.replaying());
  state.WaitForSolve();
  const ReplayView* replay = state.replay();
  ASSERT_NE(replay, nullptr) << state.replay_message();
  EXPECT_EQ(replay->of, state.view());
  EXPECT_TRUE(replay->report.tracked) << replay->report.first_failure;
  EXPECT_THAT(replay->summary, HasSubstr("tracked in MuJoCo"));
  // Its tracks cover the motion and the hold, for the ghost and the plots.
  const double shown_until = state.view()->result.trajectory.duration() + 0.5;  // the motion and the hold, in whole steps
  EXPECT_GE(replay->poses.t.back(), shown_until - 1e-9);
  EXPECT_LE(replay->poses.t.back(), shown_until + 0.001);
  ASSERT_EQ(replay->error.size(), 4u);
  EXPECT_EQ(replay->error[0].size(), replay->t.size());
  EXPECT_EQ(replay->saturated.size(), replay->t.size());
  float worst = 0.0f;
  for (const auto& e : replay->error) {
    for (float v : e) worst = std::max(worst, std::abs(v));
  }
  EXPECT_GT(worst, 0.0f);
  EXPECT_LE(worst, 0.02f);
  EXPECT_TRUE(replay->report.simulated.t.empty()) << "the 1 kHz samples are dropped once sampled";
  // A re-tune shows a new result, still only re-timed (the replay left the
  // worker's solver alone); its replay follows, never the old one's.
  state.edit().settings.beta = 3.0;
  state.CommitEdit();
  if (state.replay()) EXPECT_EQ(state.replay()->of, state.view()) << "the old result's, while it is shown";
  state.WaitForSolve();
  ASSERT_TRUE(state.has_current_result());
  EXPECT_EQ(state.view()->result.metrics.diagnostics.geometric_iterations, 0);
  ASSERT_NE(state.replay(), nullptr) << state.replay_message();
  EXPECT_EQ(state.replay()->of, state.view());
  // Off: nothing is kept.
  state.SetSimulate(false);
  EXPECT_EQ(state.replay(), nullptr);
  EXPECT_FALSE(state.replaying());
}

TEST(Replay, AnEditStopsTheReplayAndTheNextResultIsReplayed) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  state.Reset(Planar4WithLoops(planar4), planar4);
  state.SetSimulate(true);
  state.WaitForSolve();
  ASSERT_NE(state.replay(), nullptr) << state.replay_message();
  // Two edits in a row, the second while the first one's solve or replay may run.
  for (double beta : {2.0, 4.0}) {
    state.edit().settings.beta = beta;
    state.CommitEdit();
    state.Poll();
  }
  state.WaitForSolve();
  ASSERT_TRUE(state.has_current_result());
  ASSERT_NE(state.replay(), nullptr) << state.replay_message();
  EXPECT_EQ(state.replay()->of, state.view());
  EXPECT_NEAR(state.replay()->report.duration, state.view()->result.trajectory.duration(), 1e-9);
}

}  // namespace
}  // namespace sketchmimic::ui
