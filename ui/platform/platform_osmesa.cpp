#include <GL/osmesa.h>
#include <imgui.h>

#include <vector>

#include "platform/platform.hpp"

namespace sketchmimic::ui {

namespace {

void* OsMesaProc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsMesaPlatform : public Platform {
 public:
  OsMesaPlatform(OSMesaContext context, int width, int height, std::vector<unsigned char> buffer)
      : context_(context), width_(width), height_(height), buffer_(std::move(buffer)) {}
  ~OsMesaPlatform() override { OSMesaDestroyContext(context_); }
  GlProcLoader proc_loader() const override { return &OsMesaProc; }
  bool ShouldClose() const override { return close_; }
  void RequestClose() override { close_ = true; }
  void PollEvents() override {}
  void InitImGui() override {
    ImGuiIO& io = ImGui::GetIO();
    io.BackendPlatformName = "sketchmimic_osmesa";
    // The same key codes as the GLFW backend (GLFW_KEY_*), so scripts behave alike.
    io.KeyMap[ImGuiKey_Tab] = 258;
    io.KeyMap[ImGuiKey_LeftArrow] = 263;
    io.KeyMap[ImGuiKey_RightArrow] = 262;
    io.KeyMap[ImGuiKey_UpArrow] = 265;
    io.KeyMap[ImGuiKey_DownArrow] = 264;
    io.KeyMap[ImGuiKey_Home] = 268;
    io.KeyMap[ImGuiKey_End] = 269;
    io.KeyMap[ImGuiKey_Delete] = 261;
    io.KeyMap[ImGuiKey_Backspace] = 259;
    io.KeyMap[ImGuiKey_Space] = 32;
    io.KeyMap[ImGuiKey_Enter] = 257;
    io.KeyMap[ImGuiKey_Escape] = 256;
  }
  void ShutdownImGui() override {}
  void NewImGuiFrame() override {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = 1.0f / 60.0f;  // headless frames advance a fixed 1/60 s
  }
  void SwapBuffers() override { glFinish(); }  // OSMesa's own export: this context is the current one
  int framebuffer_width() const override { return width_; }
  int framebuffer_height() const override { return height_; }
  bool headless() const override { return true; }
  void SetTitle(const std::string&) override {}

 private:
  OSMesaContext context_;
  int width_, height_;
  std::vector<unsigned char> buffer_;
  bool close_ = false;
};

}  // namespace

std::unique_ptr<Platform> CreateOsMesaPlatform(int width, int height, std::string& error) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context) {
    error = "cannot create an OSMesa OpenGL 3.3 core context";
    return nullptr;
  }
  std::vector<unsigned char> buffer(static_cast<size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context);
    error = "cannot make the OSMesa context current";
    return nullptr;
  }
  return std::make_unique<OsMesaPlatform>(context, width, height, std::move(buffer));
}

}  // namespace sketchmimic::ui
