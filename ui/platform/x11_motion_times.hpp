// When the pointer really moved, on X11: the X server stamps every motion
// event (milliseconds), but GLFW reports moves only when its events are
// polled, once a frame, and without their times. This reads the stamps of the
// queued motion events before GLFW takes them (leaving them queued), so each
// move GLFW then reports gets the time it happened, whatever the frame rate.
// Only this file and its .cpp see Xlib.
#pragma once

#include <deque>
#include <memory>

struct GLFWwindow;

namespace sketchmimic::ui {

class X11MotionTimes {
 public:
  /// Null where GLFW does not run on X11 (then moves are timed per poll).
  static std::unique_ptr<X11MotionTimes> ForWindow(GLFWwindow* window);
  ~X11MotionTimes();

  /// Before the poll: the stamps of the motion events queued for the window,
  /// `now` on the editor's clock (seconds) to place the server's clock on it.
  void Scan(double now);
  /// The time (editor's clock) of the move to (x, y) that GLFW reports now,
  /// oldest first; NaN when none was scanned there.
  double TakeTime(double x, double y);

 private:
  X11MotionTimes(void* display, unsigned long window) : display_(display), window_(window) {}
  struct Motion {
    double server_seconds;
    int x, y;
  };
  void* display_;
  unsigned long window_;
  std::deque<Motion> pending_;
  bool have_offset_ = false;
  double offset_ = 0.0;   ///< Editor clock minus server clock: the least seen (events are seen after they happen).
  double last_time_ = -1e300;
};

}  // namespace sketchmimic::ui
