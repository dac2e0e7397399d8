// Key events between the platform (GLFW callbacks, or a test script) and
// ImGui 1.86, which has no input queue of its own: the events of a frame are
// queued and applied to ImGuiIO before ImGui::NewFrame.
#pragma once

#include <deque>

struct ImGuiIO;

namespace sketchmimic::ui {

class InputQueue {
 public:
  /// A key went down or up (GLFW key codes, which are ImGui 1.86's KeysDown indices).
  void Key(int key, bool down);
  /// Applies queued events to io.KeysDown and the modifier flags, each key
  /// changing at most once per frame (later events wait for later frames).
  void Apply(ImGuiIO& io);
  bool empty() const { return events_.empty(); }

 private:
  struct Event {
    int key;
    bool down;
  };
  std::deque<Event> events_;
};

}  // namespace sketchmimic::ui
