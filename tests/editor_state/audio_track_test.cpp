// The music on the editor's timeline (issue 27, item 8): decoded off the UI
// thread, put on and taken off in undoable edits that never start a solve,
// and a file that is not audio said once, the document kept. Also under TSan.
#include "state/audio_track.hpp"
#include "state/editor_state.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "editor_state/editor_state_support.hpp"
#include "support/test_support.hpp"

namespace sketchmimic::ui {
namespace {

const std::string kClick = testing::SourcePath("assets/audio/click_120bpm.wav");

TEST(AudioTrack, DecodesTheWantedFileOnItsOwnThread) {
  AudioTrack track;
  EXPECT_EQ(track.audio(), nullptr);
  track.Want(kClick);
  EXPECT_EQ(track.audio(), nullptr) << "nothing is shown until the decode is taken";
  track.Wait();
  ASSERT_NE(track.audio(), nullptr) << track.error();
  EXPECT_NEAR(track.audio()->clip.duration(), 8.0, 1e-9);
  EXPECT_FALSE(track.audio()->waveform.low.empty());
  // Another file while one decodes: the last one asked for is the one shown.
  testing::TempDir dir;
  const std::string bad = dir.path() + "/memo.wav";
  std::ofstream(bad) << "not audio";
  track.Want("");
  EXPECT_EQ(track.audio(), nullptr) << "none wanted";
  track.Want(bad);
  track.Want(kClick);
  track.Want(bad);
  track.Wait();
  EXPECT_EQ(track.audio(), nullptr);
  EXPECT_NE(track.error().find(bad + ": cannot read audio"), std::string::npos) << track.error();
  track.Want(kClick);
  EXPECT_NE(track.audio(), nullptr) << "decoded before: shown at once";
  EXPECT_EQ(track.error(), "");
}

TEST(AudioTrack, MusicGoesOnAndOffTheTimelineInUndoableEditsThatSolveNothing) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = testing_support::Load(library, "robots/planar4.urdf");
  const Document doc = testing_support::Planar4WithLoops(planar4);
  state.Reset(doc, planar4);
  state.WaitForSolve();
  ASSERT_TRUE(state.has_current_result()) << state.solve_message();
  const uint64_t revision = state.revision();

  auto decoded = DecodeAudio(kClick);
  ASSERT_TRUE(decoded.ok()) << decoded.status().message();
  state.SetAudio(kClick, *decoded);
  EXPECT_EQ(state.doc().audio.file_resolved, kClick);
  ASSERT_NE(state.audio().audio(), nullptr) << "the browser's decode is shown, not decoded again";
  state.edit().audio.beats.bpm = 120.0;
  state.edit().audio.offset = 0.25;
  state.CommitEdit();
  EXPECT_EQ(state.revision(), revision) << "music is not solved";
  EXPECT_TRUE(state.has_current_result());

  state.Undo();  // the beat grid and the offset
  EXPECT_FALSE(state.doc().audio.beats.on());
  EXPECT_EQ(state.doc().audio.file_resolved, kClick);
  state.Undo();  // the music
  state.Poll();
  EXPECT_EQ(state.doc().audio.file_resolved, "");
  EXPECT_EQ(state.audio().audio(), nullptr);
  state.Redo();
  state.WaitForSolve();
  ASSERT_NE(state.audio().audio(), nullptr);
  EXPECT_TRUE(state.has_current_result()) << "no solve was lost to the music";
  state.SetAudio("", nullptr);
  state.Poll();
  EXPECT_EQ(state.audio().audio(), nullptr);
}

}  // namespace
}  // namespace sketchmimic::ui
