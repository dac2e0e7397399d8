// Key events between the platform (GLFW callbacks, or a test script) and
// ImGui 1.86, which has no input queue of its own: the events of a frame are
// queued and applied to ImGuiIO before ImGui::NewFrame.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

struct ImGuiIO;

namespace sketchmimic::ui {

class InputQueue {
 public:
  /// A key went down or up (GLFW key codes, which are ImGui 1.86's KeysDown indices).
  void Key(int key, bool down);
  /// Applies queued events to io.KeysDown and the modifier flags, each key
  /// changing at most once per frame (later events wait for later frames),
  /// and puts io.MousePos where the frame's first press happened.
  void Apply(ImGuiIO& io);
  bool empty() const { return events_.empty(); }

  /// The pointer moved to (x, y) (window pixels, as ImGui's MousePos) at
  /// `time` (the clock App::Frame's `now` uses): every move the window
  /// reports, with its own time, so a stroke keeps its detail at any frame rate.
  struct PointerSample {
    double x, y, time;
    int press = -1;  ///< A button went down here (ImGui's button index), or -1: a move.
  };
  void Pointer(double x, double y, double time);
  /// A mouse button went down: where the last reported move left the
  /// pointer, in order among the moves (and timed with them). The frame that
  /// sees the press gets this position as io.MousePos (Apply): GLFW's cursor
  /// position is the server's current one, which at a low frame rate is
  /// already several moves past the press.
  void Press(int button);
  /// A move whose time the platform does not know (it reports the moves of
  /// a frame together, when its events are polled): timed by EndPoll.
  void PointerUntimed(double x, double y);
  /// The events of a poll are in: untimed moves since the last poll are
  /// spread evenly over the time since then (at most 0.25 s back), in order,
  /// never before a timed move they follow nor at or after one they precede.
  void EndPoll(double now);
  /// The window's moves are timed from here (steady clock seconds): the
  /// origin of App::Frame's `now`.
  void set_time_origin(double steady_seconds) { origin_ = steady_seconds; }
  double Now() const;
  /// The moves since the last call, oldest first.
  std::vector<PointerSample> TakePointerSamples();

 private:
  std::vector<PointerSample> pointer_;
  size_t untimed_from_ = 0;        ///< First sample of pointer_ still waiting for EndPoll.
  bool has_untimed_ = false;
  bool has_position_ = false;      ///< A move was reported: last_x_, last_y_ hold it.
  double last_x_ = 0.0, last_y_ = 0.0;
  double last_poll_ = -1.0;        ///< `now` of the last EndPoll.
  double origin_ = 0.0;
  struct Event {
    int key;
    bool down;
  };
  std::deque<Event> events_;
};

}  // namespace sketchmimic::ui
