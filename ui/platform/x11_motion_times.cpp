#include "platform/x11_motion_times.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>

// GLFW's X11 native access (glfw3native.h declares these, but with
// GLFW_EXPOSE_NATIVE_X11 it also wants the XRandR headers).
extern "C" {
Display* glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow* window);
}

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <limits>
#include <vector>

namespace sketchmimic::ui {

namespace {

struct ScanState {
  Window window;
  std::vector<XMotionEvent>* found;
};

// XCheckIfEvent's predicate: notes every motion event of the window and
// matches none, so the scan leaves the queue as it was.
Bool NoteMotion(Display*, XEvent* event, XPointer arg) {
  auto* state = reinterpret_cast<ScanState*>(arg);
  if (event->type == MotionNotify && event->xmotion.window == state->window) state->found->push_back(event->xmotion);
  return False;
}

}  // namespace

std::unique_ptr<X11MotionTimes> X11MotionTimes::ForWindow(GLFWwindow* window) {
  // SKETCHMIMIC_X11_MOTION_TIMES=0: time moves per poll instead (how other platforms run; for tests).
  if (const char* use = std::getenv("SKETCHMIMIC_X11_MOTION_TIMES"); use && std::string(use) == "0") return nullptr;
  // glfwGetX11Display reports an error (and returns null) where GLFW is not on X11.
  GLFWerrorfun previous = glfwSetErrorCallback(nullptr);
  Display* display = glfwGetX11Display();
  const Window x_window = display ? glfwGetX11Window(window) : 0;
  glfwSetErrorCallback(previous);
  if (!display || !x_window) return nullptr;
  return std::unique_ptr<X11MotionTimes>(new X11MotionTimes(display, x_window));
}

X11MotionTimes::~X11MotionTimes() = default;

void X11MotionTimes::Scan(double now) {
  pending_.clear();
  Display* display = static_cast<Display*>(display_);
  std::vector<XMotionEvent> found;
  ScanState state{static_cast<Window>(window_), &found};
  XEvent unused;
  XCheckIfEvent(display, &unused, NoteMotion, reinterpret_cast<XPointer>(&state));
  for (const XMotionEvent& m : found) {
    const double server = static_cast<double>(m.time) * 1e-3;
    const double offset = now - server;
    if (!have_offset_ || offset < offset_) offset_ = offset;
    have_offset_ = true;
    pending_.push_back(Motion{server, m.x, m.y});
  }
}

double X11MotionTimes::TakeTime(double x, double y) {
  while (!pending_.empty()) {
    const Motion m = pending_.front();
    pending_.pop_front();
    if (std::abs(m.x - x) <= 0.5 && std::abs(m.y - y) <= 0.5) {
      last_time_ = std::max(last_time_, m.server_seconds + offset_);  // in order, whatever the offset learned since
      return last_time_;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace sketchmimic::ui
