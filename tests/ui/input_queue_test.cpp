// The input queue between GLFW and ImGui 1.86: pointer moves keep their
// order and times, and a press keeps the position it happened at.
#include "input_queue.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

namespace sketchmimic::ui {
namespace {

class InputQueueTest : public testing::Test {
 protected:
  void SetUp() override { ImGui::CreateContext(); }
  void TearDown() override { ImGui::DestroyContext(); }
  InputQueue queue;
};

// Regression: at 10 frames a second a press was picked where GLFW's cursor
// was when the frame began (the server's current position, 4 moves = 12 px
// past the press), so the stroke's first sample jumped 3 moves in 20 ms and
// a press on a thin link could miss it.
TEST_F(InputQueueTest, APressIsWhereTheLastMoveBeforeItLeftThePointer) {
  queue.EndPoll(1.0);
  queue.PointerUntimed(10, 20);
  queue.PointerUntimed(13, 21);
  queue.Press(0);
  queue.PointerUntimed(16, 22);
  queue.EndPoll(1.1);
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(40, 30);  // where GLFW says the pointer is now
  queue.Apply(io);
  EXPECT_FLOAT_EQ(io.MousePos.x, 13.0f);
  EXPECT_FLOAT_EQ(io.MousePos.y, 21.0f);
  const auto samples = queue.TakePointerSamples();
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_EQ(samples[2].press, 0);
  EXPECT_EQ(samples[1].press, -1);
  // Spread over the poll's interval, in order, the last one at the poll.
  for (size_t k = 1; k < samples.size(); ++k) EXPECT_GT(samples[k].time, samples[k - 1].time);
  EXPECT_GT(samples[0].time, 1.0);
  EXPECT_DOUBLE_EQ(samples.back().time, 1.1);
  // The next frame has no press: GLFW's position stands.
  io.MousePos = ImVec2(40, 30);
  queue.Apply(io);
  EXPECT_FLOAT_EQ(io.MousePos.x, 40.0f);
}

TEST_F(InputQueueTest, APressBeforeAnyMoveLeavesGlfwsPosition) {
  queue.Press(0);
  queue.EndPoll(0.5);
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(40, 30);
  queue.Apply(io);
  EXPECT_FLOAT_EQ(io.MousePos.x, 40.0f);
  EXPECT_TRUE(queue.TakePointerSamples().empty());
}

// Untimed events between two timed moves fall strictly between them (a press
// stamped at the next move's time made that move the stroke's second sample
// at t = 0, which a stroke drops).
TEST_F(InputQueueTest, UntimedEventsBetweenTimedMovesFallStrictlyBetween) {
  queue.EndPoll(1.0);
  queue.Pointer(10, 20, 1.02);
  queue.Press(0);
  queue.Pointer(13, 21, 1.04);
  queue.PointerUntimed(16, 22);
  queue.PointerUntimed(19, 23);
  queue.Pointer(22, 24, 1.10);
  queue.EndPoll(1.2);
  const auto s = queue.TakePointerSamples();
  ASSERT_EQ(s.size(), 6u);
  EXPECT_DOUBLE_EQ(s[1].time, 1.03);
  EXPECT_DOUBLE_EQ(s[3].time, 1.06);
  EXPECT_DOUBLE_EQ(s[4].time, 1.08);
  EXPECT_DOUBLE_EQ(s[5].time, 1.10);
}

}  // namespace
}  // namespace sketchmimic::ui
