// The editor's state without GL: undo and redo (also across robot switches),
// one solve state that every label reads, cancel, and results whose display
// samples were taken on the worker. Also run under ThreadSanitizer.
#include "state/editor_state.hpp"
#include "state/playback.hpp"
#include "platform/shortcuts.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "io/sketch_io.hpp"
#include "editor_state/editor_state_support.hpp"
#include "support/test_support.hpp"

namespace sketchmimic::ui {
namespace {

using ::testing::HasSubstr;

using testing_support::Load;
using testing_support::Planar4WithLoops;

TEST(EditorState, ASolvedStrokeIsCurrentAndSampledForDisplay) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  state.Reset(Planar4WithLoops(planar4), planar4);
  EXPECT_EQ(state.solve_state(), SolveState::kSolving);
  state.WaitForSolve();
  ASSERT_EQ(state.solve_state(), SolveState::kCurrent) << state.solve_message();
  ASSERT_TRUE(state.has_current_result());
  EXPECT_EQ(state.StatusLine(), "");
  const ResultView* view = state.view();
  ASSERT_EQ(view->tip_paths.size(), 1u);
  EXPECT_GT(view->tip_paths[0].size(), 100u);
  EXPECT_EQ(view->q.size(), 4u);
  EXPECT_FALSE(view->s.empty()) << "the speed profile of the active point";
  EXPECT_FALSE(view->link_positions.empty());
  EXPECT_TRUE(view->result.metrics.feasible);
}

TEST(EditorState, UndoAndRedoStepThroughEdits) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  state.Reset(Planar4WithLoops(planar4), planar4);
  state.edit().settings.beta = 10.0;
  state.CommitEdit();
  state.edit().points[0].weight = 2.0;
  state.CommitEdit();
  EXPECT_TRUE(state.CanUndo());
  state.Undo();
  EXPECT_EQ(state.doc().points[0].weight, 1.0);
  EXPECT_EQ(state.doc().settings.beta, 10.0);
  state.Undo();
  EXPECT_EQ(state.doc().settings.beta, 1.0);
  EXPECT_FALSE(state.CanUndo());
  state.Redo();
  EXPECT_EQ(state.doc().settings.beta, 10.0);
  state.WaitForSolve();
  EXPECT_EQ(state.solve_state(), SolveState::kCurrent);
  EXPECT_EQ(state.view()->result.metrics.sketch_duration, 3.0);
}

TEST(EditorState, ARobotSwitchIsUndoable) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  const LoadedRobot tx90l = Load(library, "robots/staubli_tx90l.urdf");
  state.Reset(Planar4WithLoops(planar4), planar4);
  Document other;
  other.robot_path = tx90l.path;
  state.Replace(other, tx90l);
  EXPECT_EQ(state.model()->name(), "staubli_tx90l");
  EXPECT_TRUE(state.doc().points.empty());
  EXPECT_EQ(state.solve_state(), SolveState::kNothingToSolve);
  ASSERT_TRUE(state.CanUndo());
  state.Undo();
  EXPECT_EQ(state.model()->name(), "planar4") << "the robot comes back with its points";
  ASSERT_EQ(state.doc().DrawnPoints(), 1);
  EXPECT_EQ(state.robot().geometry, planar4.geometry) << "from the library's cache, not reloaded";
  state.Redo();
  EXPECT_EQ(state.model()->name(), "staubli_tx90l");
  state.Undo();
  state.WaitForSolve();
  EXPECT_EQ(state.solve_state(), SolveState::kCurrent);
}

// A robot the library did not load (a scene's, a test's) is kept there when it
// is adopted: undoing back to it takes it from the cache instead of loading
// its URDF on the UI thread (issue 26, item 4).
TEST(EditorState, UndoingBackToARobotLoadedElsewhereLoadsNothing) {
  RobotLibrary library, elsewhere;
  EditorState state(library);
  const LoadedRobot planar4 = Load(elsewhere, "robots/planar4.urdf");
  const LoadedRobot tx90l = Load(library, "robots/staubli_tx90l.urdf");
  ASSERT_FALSE(library.Find(planar4.path, planar4.limits));
  state.Reset(Planar4WithLoops(planar4), planar4);
  ASSERT_TRUE(library.Find(planar4.path, planar4.limits));
  Document other;
  other.robot_path = tx90l.path;
  state.Replace(other, tx90l);
  state.Undo();
  EXPECT_EQ(state.model(), planar4.model.get()) << "the very model adopted, not one loaded again";
  EXPECT_EQ(state.robot().geometry, planar4.geometry);
  EXPECT_EQ(library.Busy(), "");
}

// One source of truth: no label can say "re-solving" or "failed" when nothing runs.
TEST(EditorState, TheSolveStateNeverSticks) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  Document empty;
  empty.robot_path = planar4.path;
  state.Reset(empty, planar4);
  EXPECT_EQ(state.solve_state(), SolveState::kNothingToSolve);
  state.edit() = Planar4WithLoops(planar4);
  state.CommitEdit();
  state.WaitForSolve();
  ASSERT_EQ(state.solve_state(), SolveState::kCurrent);
  // Undo back to no stroke: nothing to solve, nothing shown, nothing "out of date".
  state.Undo();
  EXPECT_EQ(state.solve_state(), SolveState::kNothingToSolve);
  EXPECT_EQ(state.view(), nullptr);
  EXPECT_THAT(state.StatusLine(), HasSubstr("Press on the robot"));
  state.WaitForSolve();
  EXPECT_EQ(state.solve_state(), SolveState::kNothingToSolve) << "no late outcome changes it";
  // Cancel: the state says cancelled, keeps the last good result, and a new edit solves again.
  state.Redo();
  state.WaitForSolve();
  state.edit().settings.beta = 30.0;
  state.CommitEdit();
  state.CancelSolve();
  EXPECT_EQ(state.solve_state(), SolveState::kCancelled);
  EXPECT_THAT(state.StatusLine(), HasSubstr("solve cancelled"));
  EXPECT_THAT(state.StatusLine(), ::testing::Not(HasSubstr("failed")));
  ASSERT_NE(state.view(), nullptr);
  EXPECT_FALSE(state.has_current_result());
  state.WaitForSolve();
  EXPECT_EQ(state.solve_state(), SolveState::kCancelled);
  state.RequestSolve();
  state.WaitForSolve();
  EXPECT_EQ(state.solve_state(), SolveState::kCurrent);
  EXPECT_TRUE(state.has_current_result());
}

// Polls until the running solve's preview is shown or the solve ends; true if it was shown.
bool WaitForPreview(EditorState& state) {
  while (state.solve_state() == SolveState::kSolving) {
    state.Poll();
    if (state.showing_preview()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

TEST(EditorState, APreviewIsShownWhileTheCertifiedResultIsMadeAndNeverExported) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  state.Reset(Planar4WithLoops(planar4), planar4);
  ASSERT_TRUE(WaitForPreview(state)) << "stage 2 of planar4's loops takes tens of ms: the preview comes first";
  EXPECT_FALSE(state.has_current_result()) << "a preview is not a result to export or save";
  EXPECT_TRUE(state.view()->result.metrics.preview);
  EXPECT_FALSE(state.view()->result.metrics.feasible);
  EXPECT_THAT(state.StatusLine(), HasSubstr("preview"));
  EXPECT_GT(state.preview_latency_ms(), 0.0);
  state.WaitForSolve();
  ASSERT_EQ(state.solve_state(), SolveState::kCurrent) << state.solve_message();
  EXPECT_TRUE(state.has_current_result());
  EXPECT_FALSE(state.view()->result.metrics.preview) << "the certified result replaces the preview";
  EXPECT_TRUE(state.view()->result.metrics.feasible);
  EXPECT_EQ(state.provisional_shown(), 1);
}

TEST(EditorState, ACancelledSolveTakesItsPreviewAway) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  state.Reset(Planar4WithLoops(planar4), planar4);
  state.WaitForSolve();
  const ResultView* certified = state.view();
  ASSERT_TRUE(certified && !certified->result.metrics.preview);
  state.edit().settings.alpha = 1e-6;  // a new path: stage 1 runs and is previewed
  state.CommitEdit();
  ASSERT_TRUE(WaitForPreview(state));
  state.CancelSolve();
  EXPECT_EQ(state.view(), certified) << "back to the last certified result";
  state.WaitForSolve();
  EXPECT_EQ(state.view(), certified);
  EXPECT_EQ(state.solve_state(), SolveState::kCancelled);
}

TEST(EditorState, AFailedSolveSaysWhyAndKeepsTheLastResult) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  state.Reset(Planar4WithLoops(planar4), planar4);
  state.WaitForSolve();
  ASSERT_EQ(state.solve_state(), SolveState::kCurrent);
  state.edit().settings.control_points = 2;  // below the 4 a cubic spline needs
  state.CommitEdit();
  state.WaitForSolve();
  EXPECT_EQ(state.solve_state(), SolveState::kFailed);
  EXPECT_THAT(state.solve_message(), HasSubstr("at least 4 control points"));
  EXPECT_THAT(state.StatusLine(), HasSubstr("solve failed"));
  EXPECT_NE(state.view(), nullptr) << "the last good result stays";
  EXPECT_FALSE(state.has_current_result());
  state.Undo();
  state.WaitForSolve();
  EXPECT_EQ(state.solve_state(), SolveState::kCurrent);
  EXPECT_EQ(state.solve_message(), "");
}

}  // namespace
// Defect: the readout ran past the end ("t = 7.36 / 7.02 s") while the last
// pose was held before the loop starts over.
TEST(Playback, TheReadoutNeverRunsPastTheEnd) {
  Playback p;
  const double duration = 7.02;
  for (int frame = 0; frame < 1000; ++frame) {
    p.Advance(1.0 / 60.0, duration);
    EXPECT_LE(p.Shown(duration), duration);
    if (p.time > duration) EXPECT_EQ(p.Readout(duration, 3.0), "t = 7.02 / 7.02 s   (sketch: 3.00 s)");
  }
  p.loop = false;
  p.playing = true;
  p.time = duration - 0.01;
  for (int frame = 0; frame < 100; ++frame) p.Advance(1.0 / 60.0, duration);
  EXPECT_FALSE(p.playing);
  EXPECT_EQ(p.Readout(duration, 3.0), "t = 7.02 / 7.02 s   (sketch: 3.00 s)");
}

// The timeline's loop range: playback runs from its in point to its out
// point and over again (or stops at the out point without loop); frame steps
// pause and stay within the motion; a range is cleared back to the whole.
TEST(Playback, ALoopRangeKeepsPlaybackInsideIt) {
  Playback p;
  const double duration = 5.0;
  p.range_in = 1.0;
  p.range_out = 2.0;
  ASSERT_TRUE(p.HasRange(duration));
  for (int frame = 0; frame < 600; ++frame) {
    p.Advance(1.0 / 60.0, duration);
    ASSERT_GE(p.Shown(duration), 1.0);
    ASSERT_LE(p.Shown(duration), 2.0);
  }
  p.loop = false;
  for (int frame = 0; frame < 120; ++frame) p.Advance(1.0 / 60.0, duration);
  EXPECT_FALSE(p.playing);
  EXPECT_DOUBLE_EQ(p.Shown(duration), 2.0);
  p.range_out = 9.0;  // past the end: the end
  EXPECT_DOUBLE_EQ(p.RangeOut(duration), duration);
  p.ClearRange();
  EXPECT_FALSE(p.HasRange(duration));
  p.playing = true;
  p.time = 0.01;
  p.Step(-1, duration);
  EXPECT_FALSE(p.playing);
  EXPECT_DOUBLE_EQ(p.time, 0.0);
  p.Step(3, duration);
  EXPECT_NEAR(p.time, 0.1, 1e-12);
}

// Issue 27, item 11: frame steps and frame numbers at the timeline's frame
// rate; a step from between two frames lands on the frame's time.
// Issue 27, item 11: the timeline zooms about the pointer (the share under
// it stays put), pans within the clock, and never shows less than 1 %.
TEST(Playback, TheTimelineZoomsAboutThePointerAndPansWithinTheClock) {
  Playback p;
  p.Zoom(0.5, 0.25);  // about a quarter of the way along
  EXPECT_NEAR(p.zoom_to - p.zoom_from, 0.5, 1e-12);
  EXPECT_NEAR((0.25 - p.zoom_from) / (p.zoom_to - p.zoom_from), 0.25, 1e-12) << "the pointer's share stays under it";
  p.Pan(10.0);
  EXPECT_DOUBLE_EQ(p.zoom_to, 1.0);
  EXPECT_NEAR(p.zoom_from, 0.5, 1e-12);
  p.Pan(-10.0);
  EXPECT_DOUBLE_EQ(p.zoom_from, 0.0);
  for (int i = 0; i < 100; ++i) p.Zoom(0.5, 0.9);
  EXPECT_NEAR(p.zoom_to - p.zoom_from, 0.01, 1e-12);
  EXPECT_GE(p.zoom_from, 0.0);
  EXPECT_LE(p.zoom_to, 1.0);
  for (int i = 0; i < 100; ++i) p.Zoom(2.0, 0.1);
  EXPECT_DOUBLE_EQ(p.zoom_from, 0.0);
  EXPECT_DOUBLE_EQ(p.zoom_to, 1.0);
}

TEST(Playback, FramesStepAtTheTimelinesRate) {
  Playback p;
  const double duration = 5.0;
  p.time = 1.0;
  EXPECT_EQ(p.Frame(duration, 24), 24);
  p.Step(1, duration, 24);
  EXPECT_NEAR(p.time, 25.0 / 24.0, 1e-12);
  EXPECT_EQ(p.Frame(duration, 24), 25);
  p.time = 1.01;
  p.Step(1, duration, 25);
  EXPECT_NEAR(p.time, 26.0 / 25.0, 1e-12);
  p.Step(-2, duration, 60);
  EXPECT_NEAR(p.time, 60.0 / 60.0, 1e-12) << "1.04 s is frame 62 at 60 fps: two back is frame 60";
  p.time = 9.0;
  EXPECT_EQ(p.Frame(duration, 30), 150) << "the last frame of a 5 s motion";
}

// The in-app list and the user's guide say the same: every shortcut of
// ui/shortcuts.hpp is in docs/editor.md.
TEST(Shortcuts, EveryShortcutIsInTheGuide) {
  std::ifstream in(testing::SourcePath("docs/editor.md"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string guide = ss.str();
  ASSERT_FALSE(guide.empty());
  for (const Shortcut& s : kShortcuts) EXPECT_NE(guide.find(std::string("| ") + s.keys + " |"), std::string::npos) << s.keys;
}

}  // namespace sketchmimic::ui
