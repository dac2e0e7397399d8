// sketchmimic-editor: GLFW (or OSMesa when --headless), GL loader, ImGui
// context and backends, then one frame per loop: poll, new frame, build UI,
// render, swap. Shutdown in reverse.
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "app.hpp"
#include "platform/platform.hpp"
#include "render/gl.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

namespace {

bool ParseSize(const std::string& text, int& width, int& height) {
  return std::sscanf(text.c_str(), "%dx%d", &width, &height) == 2 && width > 0 && height > 0 && width <= 8192 &&
         height <= 8192;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sketchmimic::ui;
  CLI::App cli{"sketchmimic-editor: sketch a stroke, get a feasible robot motion"};
  bool headless = false;
  std::string robot, screenshot, size = "1280x800";
  int frames = 3;
  cli.add_flag("--headless", headless, "Render offscreen through OSMesa (no display needed)");
  cli.add_option("--robot", robot, "URDF to open (default: robots/planar4.urdf)");
  cli.add_option("--screenshot", screenshot, "Write a PNG of the window after the first frames, then exit");
  cli.add_option("--size", size, "Window or image size WxH")->capture_default_str();
  cli.add_option("--frames", frames, "Frames to render before a screenshot")->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);
    std::fprintf(stderr, "sketchmimic-editor: %s (see --help)\n", e.what());
    return 2;
  }
  int width = 0, height = 0;
  if (!ParseSize(size, width, height)) {
    std::fprintf(stderr, "sketchmimic-editor: --size '%s' must be WxH, e.g. 1280x800\n", size.c_str());
    return 2;
  }
  if (headless && screenshot.empty()) {
    std::fprintf(stderr, "sketchmimic-editor: --headless needs --screenshot OUT.png\n");
    return 2;
  }

  std::string error;
  std::unique_ptr<Platform> platform = headless ? CreateOsMesaPlatform(width, height, error)
                                                : CreateGlfwPlatform(width, height, "sketchmimic", error);
  if (!platform) {
    std::fprintf(stderr, "sketchmimic-editor: %s%s\n", error.c_str(),
                 headless ? "" : " (use --headless --screenshot OUT.png without a display)");
    return 1;
  }
  if (const char* missing = sketchmimic::gl::LoadFunctions(platform->proc_loader())) {
    std::fprintf(stderr, "sketchmimic-editor: OpenGL function %s is not available\n", missing);
    return 1;
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // layouts are not persisted between runs
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  platform->InitImGui();
  ImGui_ImplOpenGL3_Init("#version 330 core");

  App app(AppOptions{robot, ""});
  const std::string init_error = app.Init();
  if (!init_error.empty()) {
    std::fprintf(stderr, "sketchmimic-editor: %s\n", init_error.c_str());
    // Keep going: the message is shown in the viewport and another robot can be picked.
  }

  int frame = 0;
  int exit_code = 0;
  while (!platform->ShouldClose()) {
    platform->PollEvents();
    platform->NewImGuiFrame();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    const int fb_w = platform->framebuffer_width(), fb_h = platform->framebuffer_height();
    app.Frame(fb_w, fb_h);
    ImGui::Render();
    app.RenderScene(fb_w, fb_h);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frame;
    if (!screenshot.empty() && frame >= frames) {
      const auto pixels = ReadPixels(fb_w, fb_h);
      const sketchmimic::Status status = WritePng(screenshot, fb_w, fb_h, pixels);
      if (!status.ok()) {
        std::fprintf(stderr, "sketchmimic-editor: %s\n", status.message().c_str());
        exit_code = 1;
      }
      platform->RequestClose();
    }
    platform->SwapBuffers();
  }

  app.Shutdown();
  ImGui_ImplOpenGL3_Shutdown();
  platform->ShutdownImGui();
  ImGui::DestroyContext();
  return exit_code;
}
