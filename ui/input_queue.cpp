#include "input_queue.hpp"

#include <imgui.h>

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
  if (pointer_.size() >= kMaxSamples) pointer_.erase(pointer_.begin());
  pointer_.push_back(PointerSample{x, y, time});
}

double InputQueue::Now() const {
  return SteadySeconds() - origin_;
}

std::vector<InputQueue::PointerSample> InputQueue::TakePointerSamples() {
  std::vector<PointerSample> out;
  out.swap(pointer_);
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
}

}  // namespace sketchmimic::ui
