// The editor's message line and its log, and the reach shells kept for the
// points picked: both left App (issue 26, item 3) and are tested here, the
// shells' sampling thread also under ThreadSanitizer.
#include "state/messages.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "state/reach_shells.hpp"
#include "support/examples.hpp"

namespace sketchmimic::ui {
namespace {

TEST(MessageBoard, AMessageTiedToTheDocumentLeavesWithTheNextEdit) {
  MessageBoard board;
  board.SetTime(1.0);
  board.Set("deleted the point", false);
  board.Age(/*revision=*/4, nullptr);  // the frame after: tied to revision 4
  board.Age(4, nullptr);
  EXPECT_EQ(board.text(), "deleted the point");
  board.Age(5, nullptr);
  EXPECT_EQ(board.text(), "");
  ASSERT_EQ(board.log().size(), 1u);  // the log keeps it
  EXPECT_EQ(board.log()[0].text, "deleted the point");
  EXPECT_DOUBLE_EQ(board.log()[0].time, 1.0);
}

TEST(MessageBoard, AResultMessageLeavesWithANewResultAndAnUntiedOneStays) {
  int view_a = 0, view_b = 0;
  MessageBoard board;
  board.Set("export refused: the result is a preview", true, MessageTie::kResult);
  board.Age(2, &view_a);
  board.Age(2, &view_a);
  EXPECT_FALSE(board.text().empty());
  board.Age(2, &view_b);
  EXPECT_EQ(board.text(), "");
  board.Set("autosave is off", true, MessageTie::kNone);
  board.Age(2, &view_b);
  board.Age(9, &view_a);
  EXPECT_EQ(board.text(), "autosave is off");
  EXPECT_TRUE(board.error());
  board.Dismiss();
  EXPECT_EQ(board.text(), "");
}

TEST(MessageBoard, NotesFadeAndErrorsStay) {
  MessageBoard board;
  board.SetTime(10.0);
  board.Set("a note", false, MessageTie::kNone);
  board.Age(1, nullptr);
  board.SetTime(10.0 + MessageBoard::kNoteSeconds - 0.1);
  board.Age(1, nullptr);
  EXPECT_EQ(board.text(), "a note");
  board.SetTime(10.0 + MessageBoard::kNoteSeconds + 0.1);
  board.Age(1, nullptr);
  EXPECT_EQ(board.text(), "");
  board.Set("an error", true, MessageTie::kNone);
  board.SetTime(1000.0);
  board.Age(1, nullptr);
  board.Age(1, nullptr);
  EXPECT_EQ(board.text(), "an error");
}

TEST(MessageBoard, TheLogKeepsTheNewestAndNoEmptyLines) {
  MessageBoard board;
  for (size_t i = 0; i < MessageBoard::kLogSize + 5; ++i) board.Set("message " + std::to_string(i), false);
  board.Set("", false);
  ASSERT_EQ(board.log().size(), MessageBoard::kLogSize);
  EXPECT_EQ(board.log().front().text, "message 5");
  EXPECT_EQ(board.log().back().text, "message " + std::to_string(MessageBoard::kLogSize + 4));
}

const ReachShell* WaitForShell(ReachShells& shells, const std::shared_ptr<const RobotModel>& model, const RobotPoint& p) {
  for (int i = 0; i < 600; ++i) {  // up to a minute under the sanitizers
    if (const ReachShell* shell = shells.Of(model, p)) return shell;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return nullptr;
}

TEST(ReachShells, SampledBesideTheCallerThenKeptAndNoted) {
  const testing::Example ex = testing::Planar4Loops();
  ReachShells shells;
  const MimicTarget& target = ex.targets.front();
  EXPECT_EQ(shells.Of(ex.model, target.point), nullptr);  // sampling starts, nothing waits for it
  const ReachShell* shell = WaitForShell(shells, ex.model, target.point);
  ASSERT_NE(shell, nullptr);
  EXPECT_EQ(shells.Of(ex.model, target.point), shell);  // kept: the same shell, not sampled again
  // The example stroke is within reach: no note.
  EXPECT_EQ(shells.Note(ex.model, target), "");
  // The same stroke moved 10 m away is beyond reach everywhere.
  MimicTarget far = target;
  for (Eigen::Vector3d& x : far.stroke.x) x += Eigen::Vector3d(10.0, 0.0, 0.0);
  EXPECT_EQ(shells.Note(ex.model, far, /*brief=*/true).rfind("100 % beyond reach (magenta, ", 0), 0u)
      << shells.Note(ex.model, far, true);
  const std::string note = shells.Note(ex.model, far);
  EXPECT_NE(note.find("tip's stroke leaves its reach on 100 % of its length"), std::string::npos) << note;
  EXPECT_EQ(shells.Note(nullptr, far), "");
}

}  // namespace
}  // namespace sketchmimic::ui
