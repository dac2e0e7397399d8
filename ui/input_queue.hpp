// Key events between the platform (GLFW callbacks, or a test script) and
// ImGui 1.86, which has no input queue of its own: the events of a frame are
// queued and applied to ImGuiIO before ImGui::NewFrame.
#pragma once

#include <deque>
#include <vector>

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

  /// The pointer moved to (x, y) (window pixels, as ImGui's MousePos) at
  /// `time` (the clock App::Frame's `now` uses): every move the window
  /// reports, with its own time, so a stroke keeps its detail at any frame rate.
  struct PointerSample {
    double x, y, time;
  };
  void Pointer(double x, double y, double time);
  /// The window's moves are timed from here (steady clock seconds): the
  /// origin of App::Frame's `now`.
  void set_time_origin(double steady_seconds) { origin_ = steady_seconds; }
  double Now() const;
  /// The moves since the last call, oldest first.
  std::vector<PointerSample> TakePointerSamples();

 private:
  std::vector<PointerSample> pointer_;
  double origin_ = 0.0;
  struct Event {
    int key;
    bool down;
  };
  std::deque<Event> events_;
};

}  // namespace sketchmimic::ui
