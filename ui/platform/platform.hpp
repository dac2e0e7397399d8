// A thin platform adapter: a GL 3.3 context with a framebuffer to draw in,
// either a GLFW window or an OSMesa offscreen buffer (headless). Application
// code only sees this interface, so the same frame code runs in both.
#pragma once

#include <memory>
#include <string>

#include "platform/input_queue.hpp"

namespace sketchmimic::ui {

/// Looks up a GL function of the platform's context by name.
using GlProcLoader = void* (*)(const char* name);

class Platform {
 public:
  virtual ~Platform() = default;
  /// Loader for GL function pointers of this platform's context.
  virtual GlProcLoader proc_loader() const = 0;
  virtual bool ShouldClose() const = 0;
  virtual void RequestClose() = 0;
  /// Polls window events (no-op headless).
  virtual void PollEvents() = 0;
  /// Connects the platform to ImGui (after ImGui::CreateContext) and back.
  virtual void InitImGui() = 0;
  virtual void ShutdownImGui() = 0;
  /// Starts an ImGui frame for the platform (input, display size, time step).
  virtual void NewImGuiFrame() = 0;
  virtual void SwapBuffers() = 0;
  virtual int framebuffer_width() const = 0;
  virtual int framebuffer_height() const = 0;
  virtual bool headless() const = 0;
  /// Sets the window title (no-op headless).
  virtual void SetTitle(const std::string& title) = 0;
  /// Where the window's key events go (after InitImGui); none headless.
  virtual void SetInputQueue(InputQueue* queue) {}
};

/// Opens a window; returns nullptr and sets `error` if there is no display.
std::unique_ptr<Platform> CreateGlfwPlatform(int width, int height, const std::string& title, std::string& error);
/// Creates an offscreen OSMesa context of the given size.
std::unique_ptr<Platform> CreateOsMesaPlatform(int width, int height, std::string& error);

}  // namespace sketchmimic::ui
