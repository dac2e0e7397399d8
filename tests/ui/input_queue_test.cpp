// The input queue between GLFW and ImGui 1.86: pointer moves keep their
// order and times, and a press keeps the position it happened at.
#include "platform/input_queue.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <string>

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

// Issue 27, item 1: ImGui 1.86 takes a frame's characters before its keys
// and drops those of the frame a field opens in. The queue hands them over
// in order, a frame at a time where ImGui could not tell them apart.
class TypingTest : public InputQueueTest {
 protected:
  static constexpr int kCtrl = 341, kEnter = 257, kA = 65;
  void Type(const std::string& text) {
    for (char ch : text) {
      queue.Key(ch, true);
      queue.Char(static_cast<unsigned char>(ch));
      queue.Key(ch, false);
    }
  }
  // One frame: what reaches ImGui, as text ("" when nothing did).
  std::string Frame(bool text_field) {
    ImGui::GetCurrentContext()->WantTextInputNextFrame = text_field ? 1 : -1;
    ImGuiIO& io = ImGui::GetIO();
    io.InputQueueCharacters.resize(0);  // ImGui's EndFrame does this
    queue.Apply(io);
    std::string out;
    for (ImWchar c : io.InputQueueCharacters) out += static_cast<char>(c);
    return out;
  }
};

TEST_F(TypingTest, CharactersAfterEnterWaitForTheNextFrame) {
  Type("250");
  queue.Key(kEnter, true);
  queue.Key(kEnter, false);
  Type("450");
  ImGuiIO& io = ImGui::GetIO();
  EXPECT_EQ(Frame(true), "250") << "a field takes a frame's characters, then its keys";
  EXPECT_TRUE(io.KeysDown[kEnter]) << "Enter closes the field after its text";
  std::string rest;
  for (int f = 0; f < 8 && !queue.empty(); ++f) rest += Frame(false);
  EXPECT_FALSE(io.KeysDown[kEnter]);
  EXPECT_EQ(rest, "450") << "after Enter's frame, in order, none lost";
}

TEST_F(TypingTest, WhatIsTypedAfterAPressWaitsForWhatThePressOpens) {
  ImGuiIO& io = ImGui::GetIO();
  queue.Key(kCtrl, true);
  queue.PointerUntimed(100, 50);
  queue.Press(0);
  queue.Button(0, false);
  queue.Key(kCtrl, false);
  Type("5");
  EXPECT_EQ(Frame(false), "");
  EXPECT_TRUE(io.MouseDown[0]);
  EXPECT_TRUE(io.KeyCtrl) << "Ctrl+click: Ctrl is down with the press";
  EXPECT_FLOAT_EQ(io.MousePos.x, 100.0f);
  EXPECT_FALSE(io.KeysDown['5']) << "not a view shortcut in the frame the field opens";
  // The field is open now: the digit is text, and its key's tap needs no frame of its own.
  EXPECT_EQ(Frame(true), "5");
  EXPECT_FALSE(io.MouseDown[0]);
  EXPECT_FALSE(io.KeyCtrl);
  EXPECT_TRUE(queue.empty());
}

TEST_F(TypingTest, ShortcutsStillGetAFrameForEachTap) {
  ImGuiIO& io = ImGui::GetIO();
  queue.Key('5', true);
  queue.Key('5', false);
  Frame(false);
  EXPECT_TRUE(io.KeysDown['5']) << "no text field: the tap is a shortcut, down for a frame";
  Frame(false);
  EXPECT_FALSE(io.KeysDown['5']);
}

TEST_F(TypingTest, CtrlAIsSeenBeforeWhatIsTypedAfterIt) {
  ImGuiIO& io = ImGui::GetIO();
  Type("12");
  queue.Key(kCtrl, true);
  queue.Key(kA, true);
  queue.Key(kA, false);
  queue.Key(kCtrl, false);
  Type("7");
  EXPECT_EQ(Frame(true), "12");
  EXPECT_TRUE(io.KeyCtrl && io.KeysDown[kA]) << "Ctrl+A in this frame, after the text";
  std::string rest;
  for (int f = 0; f < 8 && !queue.empty(); ++f) rest += Frame(true);
  EXPECT_EQ(rest, "7") << "typed after Ctrl+A: a frame later";
}

}  // namespace
}  // namespace sketchmimic::ui
