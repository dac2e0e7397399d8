// Key, character and mouse-button events between the platform (GLFW
// callbacks, or a test script) and ImGui 1.86, which has no input queue of
// its own: they are queued in the order they happened and applied to ImGuiIO
// before ImGui::NewFrame, a frame taking them as far as ImGui can tell them
// apart (issue 27, item 1: at 7 frames a second, typed characters reached the
// previous field, a view shortcut, or nothing).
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
  /// A character was typed (after its key's press, before its release).
  void Char(unsigned int codepoint);
  /// A mouse button went down (Press, below) or up (ImGui's button index).
  /// From the first call on, the queue owns io.MouseDown (a script that sets
  /// it itself never calls this).
  void Button(int button, bool down);
  /// Applies queued events in order: to io.KeysDown and the modifier flags,
  /// io.AddInputCharacter and io.MouseDown. Later events wait for a later
  /// frame where ImGui 1.86 would lose them or take them in another order:
  ///  * a key or button that already changed this frame (a tap is down for
  ///    one frame, up the next), except printable keys while a text field
  ///    is active (their characters carry them);
  ///  * everything after a button press, so that what the press activates
  ///    (a slider's text field, Ctrl+click) gets the keys typed after it, and
  ///    they are not read as view shortcuts;
  ///  * everything after an editing key's press (Enter, Tab, Escape,
  ///    Backspace, Delete, arrows, Home, End, or any key with Ctrl or Super):
  ///    ImGui's text field takes a frame's characters before its keys, so a
  ///    character typed after Enter would join the field Enter closed.
  /// Puts io.MousePos where the frame's first press happened.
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
  /// pointer, in order among the moves (and timed with them), and as the
  /// button's event (Button). The frame that applies it gets this position
  /// as io.MousePos (Apply): GLFW's cursor position is the server's current
  /// one, which at a low frame rate is already several moves past the press.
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
  enum class Kind { kKey, kChar, kButton };
  struct Event {
    Kind kind = Kind::kKey;
    int code = 0;  ///< Key, codepoint or button.
    bool down = false;
    double x = 0.0, y = 0.0;  ///< A button press: where the pointer was (has_xy).
    bool has_xy = false;
  };
  std::deque<Event> events_;
  bool owns_buttons_ = false;
  bool buttons_[5] = {};
};

}  // namespace sketchmimic::ui
