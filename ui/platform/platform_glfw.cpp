#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <cmath>

#include "platform/platform.hpp"
#include "platform/x11_motion_times.hpp"

namespace sketchmimic::ui {

namespace {

std::string g_glfw_error;

void OnGlfwError(int code, const char* description) { g_glfw_error = description ? description : "GLFW error"; }

void* GlfwProc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

class GlfwPlatform : public Platform {
 public:
  explicit GlfwPlatform(GLFWwindow* window) : window_(window), motion_times_(X11MotionTimes::ForWindow(window)) {}
  ~GlfwPlatform() override {
    ShutdownImGui();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  GlProcLoader proc_loader() const override { return &GlfwProc; }
  bool ShouldClose() const override { return glfwWindowShouldClose(window_); }
  void RequestClose() override { glfwSetWindowShouldClose(window_, 1); }
  // Every move with the time it happened: X11's stamps where there are
  // (read before GLFW takes the events), else spread over the poll's interval.
  void PollEvents() override {
    if (queue_ && motion_times_) motion_times_->Scan(queue_->Now());
    glfwPollEvents();
    if (queue_) queue_->EndPoll(queue_->Now());
  }
  void InitImGui() override {
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    imgui_initialized_ = true;
  }
  void ShutdownImGui() override {
    if (imgui_initialized_) ImGui_ImplGlfw_Shutdown();
    imgui_initialized_ = false;
  }
  void NewImGuiFrame() override { ImGui_ImplGlfw_NewFrame(); }
  void SwapBuffers() override { glfwSwapBuffers(window_); }
  int framebuffer_width() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
  }
  int framebuffer_height() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
  }
  bool headless() const override { return false; }
  void SetTitle(const std::string& title) override { glfwSetWindowTitle(window_, title.c_str()); }
  // Keys, characters and buttons go to the queue instead of straight into
  // ImGui (whose 1.86 backend would lose a press and release that arrive
  // within one frame, and takes a frame's characters before its keys).
  void SetInputQueue(InputQueue* queue) override {
    queue_ = queue;
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* window, int key, int, int action, int) {
      auto* self = static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(window));
      if (self && self->queue_ && action != GLFW_REPEAT) self->queue_->Key(key, action == GLFW_PRESS);
    });
    // A press where the pointer was when it happened (ImGui's own callback,
    // installed before, still runs first and sees the button).
    imgui_button_callback_ = glfwSetMouseButtonCallback(window_, [](GLFWwindow* window, int button, int action, int mods) {
      auto* self = static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(window));
      if (!self) return;
      if (self->imgui_button_callback_) self->imgui_button_callback_(window, button, action, mods);
      if (!self->queue_) return;
      if (action == GLFW_PRESS) {
        self->queue_->Press(button);
      } else {
        self->queue_->Button(button, false);
      }
    });
    glfwSetCharCallback(window_, [](GLFWwindow* window, unsigned int codepoint) {
      auto* self = static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(window));
      if (self && self->queue_) self->queue_->Char(codepoint);
    });
    // Every move with its own time: ImGui 1.86 polls the pointer once a frame.
    glfwSetCursorPosCallback(window_, [](GLFWwindow* window, double x, double y) {
      auto* self = static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(window));
      if (!self || !self->queue_) return;
      const double t = self->motion_times_ ? self->motion_times_->TakeTime(x, y) : std::nan("");
      if (std::isnan(t)) {
        self->queue_->PointerUntimed(x, y);
      } else {
        self->queue_->Pointer(x, y, t);
      }
    });
  }

 private:
  GLFWwindow* window_;
  std::unique_ptr<X11MotionTimes> motion_times_;
  InputQueue* queue_ = nullptr;
  GLFWmousebuttonfun imgui_button_callback_ = nullptr;
  bool imgui_initialized_ = false;
};

}  // namespace

std::unique_ptr<Platform> CreateGlfwPlatform(int width, int height, const std::string& title, std::string& error) {
  glfwSetErrorCallback(OnGlfwError);
  if (!glfwInit()) {
    error = "cannot open a window: " + (g_glfw_error.empty() ? std::string("no display") : g_glfw_error);
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    error = "cannot create an OpenGL 3.3 window: " + g_glfw_error;
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  return std::make_unique<GlfwPlatform>(window);
}

}  // namespace sketchmimic::ui
