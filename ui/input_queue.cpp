#include "input_queue.hpp"

#include <imgui.h>

#include <cmath>
#include <limits>
#include <set>

#include "clock.hpp"

namespace sketchmimic::ui {

namespace {

// GLFW's codes of the modifier keys.
constexpr int kLeftShift = 340, kLeftControl = 341, kLeftAlt = 342, kLeftSuper = 343;
constexpr int kRightShift = 344, kRightControl = 345, kRightAlt = 346, kRightSuper = 347;

}  // namespace

void InputQueue::Key(int key, bool down) {
  if (key < 0 || key >= static_cast<int>(sizeof(ImGuiIO::KeysDown) / sizeof(bool))) return;
  events_.push_back(Event{key, down});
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
  if (!has_position_) return;  // no move seen yet: GLFW's position is all there is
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
  // Each key changes at most once per frame: a press and a release that came
  // within one frame are a press now and a release next frame, so the frame
  // in between sees the key down (ImGui 1.86 would see neither). Events stay
  // in order: the first one that must wait holds back the ones after it.
  std::set<int> changed;
  while (!events_.empty()) {
    const Event e = events_.front();
    if (changed.count(e.key)) break;
    if (io.KeysDown[e.key] != e.down) changed.insert(e.key);
    io.KeysDown[e.key] = e.down;
    events_.pop_front();
  }
  io.KeyCtrl = io.KeysDown[kLeftControl] || io.KeysDown[kRightControl];
  io.KeyShift = io.KeysDown[kLeftShift] || io.KeysDown[kRightShift];
  io.KeyAlt = io.KeysDown[kLeftAlt] || io.KeysDown[kRightAlt];
  io.KeySuper = io.KeysDown[kLeftSuper] || io.KeysDown[kRightSuper];
  for (const PointerSample& s : pointer_) {
    if (s.press < 0) continue;
    io.MousePos = ImVec2(static_cast<float>(s.x), static_cast<float>(s.y));
    break;
  }
}

}  // namespace sketchmimic::ui
