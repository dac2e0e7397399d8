#include "platform/input_queue.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <limits>
#include <set>

#include "state/clock.hpp"

namespace sketchmimic::ui {

namespace {

// GLFW's codes of the modifier keys.
constexpr int kLeftShift = 340, kLeftControl = 341, kLeftAlt = 342, kLeftSuper = 343;
constexpr int kRightShift = 344, kRightControl = 345, kRightAlt = 346, kRightSuper = 347;

bool IsModifier(int key) { return key >= kLeftShift && key <= kRightSuper; }

// Keys whose character is the whole of their meaning in a text field
// (GLFW: space to the world keys, and the keypad's digits and operators).
bool IsPrintable(int key) { return (key >= 32 && key <= 162) || (key >= 320 && key <= 334); }

// Keys a text field acts on itself (GLFW: Escape .. End, and keypad Enter).
bool IsEditing(int key) { return (key >= 256 && key <= 269) || key == 335; }

}  // namespace

void InputQueue::Key(int key, bool down) {
  if (key < 0 || key >= static_cast<int>(sizeof(ImGuiIO::KeysDown) / sizeof(bool))) return;
  events_.push_back(Event{Kind::kKey, key, down});
}

void InputQueue::Char(unsigned int codepoint) {
  if (codepoint == 0) return;
  events_.push_back(Event{Kind::kChar, static_cast<int>(codepoint), true});
}

void InputQueue::Button(int button, bool down) {
  if (button < 0 || button >= 5) return;
  owns_buttons_ = true;
  Event e{Kind::kButton, button, down};
  if (down && has_position_) {
    e.x = last_x_;
    e.y = last_y_;
    e.has_xy = true;
  }
  events_.push_back(e);
}

void InputQueue::Pointer(double x, double y, double time) {
  // A frame that never comes (minimized window) must not grow this forever.
  constexpr size_t kMaxSamples = 4096;
  if (pointer_.size() >= kMaxSamples) {
    pointer_.erase(pointer_.begin());
    if (untimed_from_ > 0) --untimed_from_;
  }
  if (!has_untimed_) untimed_from_ = pointer_.size();
  pointer_.push_back(PointerSample{x, y, time});
  last_x_ = x;
  last_y_ = y;
  has_position_ = true;
}

void InputQueue::Press(int button) {
  Button(button, true);  // where the pointer is now (no move seen yet: GLFW's position stands)
  if (!has_position_) return;
  PointerUntimed(last_x_, last_y_);
  pointer_.back().press = button;
}

void InputQueue::PointerUntimed(double x, double y) {
  if (!has_untimed_) untimed_from_ = pointer_.size();
  Pointer(x, y, std::numeric_limits<double>::quiet_NaN());
  has_untimed_ = true;
}

void InputQueue::EndPoll(double now) {
  if (has_untimed_) {
    // Spread over (from, now]: from the last poll, or the last timed move before them.
    double from = last_poll_ >= 0.0 ? std::max(last_poll_, now - 0.25) : now - 0.25;
    if (untimed_from_ > 0 && !std::isnan(pointer_[untimed_from_ - 1].time)) {
      from = std::max(from, pointer_[untimed_from_ - 1].time);
    }
    from = std::min(from, now);
    // Timed moves among them keep their times; the untimed ones between are spread.
    size_t k = untimed_from_;
    while (k < pointer_.size()) {
      if (!std::isnan(pointer_[k].time)) {
        from = std::max(from, pointer_[k].time);
        ++k;
        continue;
      }
      size_t end = k;
      while (end < pointer_.size() && std::isnan(pointer_[end].time)) ++end;
      // Up to `now` the last one is at now (the poll saw it); before a timed
      // move they are all before it.
      const bool before_timed = end < pointer_.size();
      const double to = before_timed ? std::max(from, pointer_[end].time) : now;
      const size_t n = end - k, slots = before_timed ? n + 1 : n;
      for (size_t i = 0; i < n; ++i) pointer_[k + i].time = from + (to - from) * static_cast<double>(i + 1) / slots;
      from = to;
      k = end;
    }
    has_untimed_ = false;
  }
  untimed_from_ = pointer_.size();
  last_poll_ = now;
}

double InputQueue::Now() const {
  return SteadySeconds() - origin_;
}

std::vector<InputQueue::PointerSample> InputQueue::TakePointerSamples() {
  std::vector<PointerSample> out;
  out.swap(pointer_);
  untimed_from_ = 0;
  has_untimed_ = false;
  return out;
}

void InputQueue::Apply(ImGuiIO& io) {
  // A text field was active in the frame just drawn (io.WantTextInput is a
  // frame older).
  const ImGuiContext* context = ImGui::GetCurrentContext();
  const bool text_field = context && context->WantTextInputNextFrame == 1;
  std::set<int> changed;
  bool buttons_changed[5] = {};
  while (!events_.empty()) {
    const Event e = events_.front();
    if (e.kind == Kind::kChar) {
      io.AddInputCharacter(static_cast<unsigned int>(e.code));
      events_.pop_front();
      continue;
    }
    if (e.kind == Kind::kButton) {
      if (buttons_changed[e.code]) break;
      buttons_changed[e.code] = buttons_[e.code] != e.down;
      buttons_[e.code] = e.down;
      events_.pop_front();
      if (!e.down) continue;
      if (e.has_xy) io.MousePos = ImVec2(static_cast<float>(e.x), static_cast<float>(e.y));
      break;  // what the press activates gets the rest next frame
    }
    const bool command = io.KeysDown[kLeftControl] || io.KeysDown[kRightControl] || io.KeysDown[kLeftSuper] ||
                         io.KeysDown[kRightSuper];
    const bool typed = text_field && IsPrintable(e.code) && !command;
    if (!typed && changed.count(e.code)) break;
    if (io.KeysDown[e.code] != e.down) changed.insert(e.code);
    io.KeysDown[e.code] = e.down;
    events_.pop_front();
    if (e.down && (IsEditing(e.code) || (command && !IsModifier(e.code)))) break;
  }
  io.KeyCtrl = io.KeysDown[kLeftControl] || io.KeysDown[kRightControl];
  io.KeyShift = io.KeysDown[kLeftShift] || io.KeysDown[kRightShift];
  io.KeyAlt = io.KeysDown[kLeftAlt] || io.KeysDown[kRightAlt];
  io.KeySuper = io.KeysDown[kLeftSuper] || io.KeysDown[kRightSuper];
  if (owns_buttons_) {
    for (int b = 0; b < 5; ++b) io.MouseDown[b] = buttons_[b];
  }
}

}  // namespace sketchmimic::ui
