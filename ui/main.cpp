// sketchmimic-editor: GLFW (or OSMesa when --headless), GL loader, ImGui
// context and backends, then one frame per loop: poll, new frame, build UI,
// render, swap. Shutdown in reverse.
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "app/app.hpp"
#include "state/clock.hpp"
#include "core/file_util.hpp"
#include "core/text.hpp"
#include "platform/platform.hpp"
#include "render/gl.hpp"
#include "io/png_io.hpp"
#include "render/renderer.hpp"
#include "script/script.hpp"

namespace {

bool ParseSize(const std::string& text, int& width, int& height) {
  return std::sscanf(text.c_str(), "%dx%d", &width, &height) == 2 && width >= 64 && height >= 64 && width <= 8192 &&
         height <= 8192;
}

struct EditorArgs {
  bool headless = false, no_autosave = false;
  std::string robot, scene, screenshot, script_path, video, size = "1280x800";
  bool video_plots = false;
  double time = -1.0;
  int frames = 3;
  int width = 0, height = 0;
};

// The command line; an exit code when it is wrong (or asked for help).
std::optional<int> ParseArgs(int argc, char** argv, EditorArgs& a) {
  CLI::App cli{"sketchmimic-editor: sketch a stroke, get a feasible robot motion"};
  cli.add_flag("--headless", a.headless, "Render offscreen through OSMesa (no display needed)");
  cli.add_flag("--no-autosave", a.no_autosave, "Neither autosave the scene nor offer to restore a crashed session");
  cli.add_option("--robot", a.robot, "URDF to open (default: robots/planar4.urdf with its example stroke)");
  cli.add_option("--scene", a.scene, "Scene file (.scene.json) to open");
  cli.add_option("--time", a.time, "Show the result at this time (s), paused");
  cli.add_option("--screenshot", a.screenshot, "Write a PNG after the first frames, then exit");
  cli.add_option("--script", a.script_path, "Replay input events from a script file, then exit");
  cli.add_option("--video", a.video, "Record the result's playback at the scene's frame rate to OUT.mp4 or OUT.gif, then exit");
  cli.add_flag("--video-plots", a.video_plots, "The video shows the timeline and plots below the viewport");
  cli.add_option("--size", a.size, "Window or image size WxH")->capture_default_str();
  cli.add_option("--frames", a.frames, "Frames to render before a screenshot")->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);
    std::fprintf(stderr, "sketchmimic-editor: %s (see --help)\n", e.what());
    return 2;
  }
  if (!ParseSize(a.size, a.width, a.height)) {
    std::fprintf(stderr, "sketchmimic-editor: --size '%s' must be WxH between 64 and 8192, e.g. 1280x800\n",
                 a.size.c_str());
    return 2;
  }
  if (a.headless && a.screenshot.empty() && a.script_path.empty() && a.video.empty()) {
    std::fprintf(stderr, "sketchmimic-editor: --headless needs --screenshot OUT.png, --video OUT.mp4 or --script FILE\n");
    return 2;
  }
  if (!a.video.empty() && (!a.screenshot.empty() || !a.script_path.empty())) {
    std::fprintf(stderr, "sketchmimic-editor: --video records on its own (not with --screenshot or --script)\n");
    return 2;
  }
  // A screenshot or video that cannot be written is refused before anything renders.
  for (const auto& [flag, out] : {std::pair<const char*, std::string>{"--screenshot", a.screenshot}, {"--video", a.video}}) {
    if (out.empty()) continue;
    std::error_code ec;
    const std::string folder = sketchmimic::DirectoryOf(out);
    std::string problem;
    if (!std::filesystem::is_directory(folder, ec)) problem = "folder " + folder + " does not exist";
    else if (std::filesystem::is_directory(out, ec)) problem = "is a directory (give a file name)";
    else if (!a.scene.empty() && sketchmimic::SameFile(out, a.scene)) problem = "is the --scene file: refusing to overwrite it";
    else if (!a.script_path.empty() && sketchmimic::SameFile(out, a.script_path)) problem = "is the --script file: refusing to overwrite it";
    else if (!a.robot.empty() && sketchmimic::SameFile(out, a.robot)) problem = "is the --robot file: refusing to overwrite it";
    if (!problem.empty()) {
      std::fprintf(stderr, "sketchmimic-editor: %s %s: %s\n", flag, sketchmimic::Ellipsize(out, 200).c_str(), problem.c_str());
      return 2;
    }
  }
  return std::nullopt;
}

void InitImGui(sketchmimic::ui::Platform& platform) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // layouts are not persisted between runs
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  platform.InitImGui();
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

void Shutdown(sketchmimic::ui::App& app, sketchmimic::ui::Platform& platform) {
  app.Shutdown();
  ImGui_ImplOpenGL3_Shutdown();
  platform.ShutdownImGui();
  ImGui::DestroyContext();
}

// --video: once the recording ends, says how and asks the window to close.
void EndVideo(const sketchmimic::ui::App& app, sketchmimic::ui::Platform& platform, int& exit_code) {
  if (!app.last_video_error().empty()) {
    std::fprintf(stderr, "sketchmimic-editor: %s\n", app.last_video_error().c_str());
    exit_code = 1;
  } else {
    std::printf("%s\n", app.message().c_str());
  }
  platform.RequestClose();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sketchmimic::ui;
  EditorArgs a;
  if (const auto exit_code = ParseArgs(argc, argv, a)) return *exit_code;
  // SIGINT, SIGTERM and SIGHUP end the main loop, so that unsaved edits stay
  // in the autosave (App::CloseBySignal); a killed autosave or export leaves
  // no hidden temporary file.
  sketchmimic::InstallQuitOnSignal();
  std::optional<ScriptPlayer> script;
  if (!a.script_path.empty()) {
    auto loaded = ScriptPlayer::Load(a.script_path);
    if (!loaded.ok()) {
      std::fprintf(stderr, "sketchmimic-editor: %s\n", loaded.status().message().c_str());
      return 2;
    }
    script = std::move(loaded).value();
  }

  std::string error;
  std::unique_ptr<Platform> platform = a.headless ? CreateOsMesaPlatform(a.width, a.height, error)
                                                  : CreateGlfwPlatform(a.width, a.height, "sketchmimic", error);
  if (!platform) {
    std::fprintf(stderr, "sketchmimic-editor: %s%s\n", error.c_str(),
                 a.headless ? "" : " (use --headless --screenshot OUT.png without a display)");
    return 1;
  }
  if (const char* missing = sketchmimic::gl::LoadFunctions(platform->proc_loader())) {
    std::fprintf(stderr, "sketchmimic-editor: OpenGL function %s is not available\n", missing);
    return 1;
  }

  InitImGui(*platform);
  ImGuiIO& io = ImGui::GetIO();
  InputQueue input;  // key events of the window or the script, fed to ImGui per frame
  platform->SetInputQueue(&input);
  if (script) script->set_input(&input);

  AppOptions options;
  options.robot_path = a.robot;
  options.scene_path = a.scene;
  options.default_sketch = a.robot.empty() && a.scene.empty();
  // One-shot renders and scripts start from a loaded robot; interactive runs load it in the background.
  options.blocking_load = a.headless || script.has_value();
  options.silent = a.headless;
  // One-shot renders neither autosave nor offer to restore.
  if (!a.no_autosave && ((a.screenshot.empty() && a.video.empty()) || script)) options.state_dir = DefaultStateDir();
  App app(options);
  const sketchmimic::Status init = app.Init();
  if (!init.ok()) {
    std::fprintf(stderr, "sketchmimic-editor: %s\n", init.message().c_str());
    if (a.headless || script) return 2;  // nothing to show; interactive runs keep going with the message
  }
  // Screenshots and --time show a finished result, paused.
  const bool still = !a.screenshot.empty() && !script;
  if (still || a.time >= 0.0) {
    app.WaitForSolve();
    app.SetPlayback(std::max(0.0, a.time), false);
  }

  // A video: the finished result, recorded from its start, then the editor closes.
  const bool video = !a.video.empty();
  int exit_code = 0;
  if (video) {
    app.WaitForSolve();
    const sketchmimic::Status started = app.StartVideo(a.video, a.video_plots);
    if (!started.ok()) {
      std::fprintf(stderr, "sketchmimic-editor: --video %s\n", started.message().c_str());
      Shutdown(app, *platform);
      return 2;
    }
  }
  int frame = 0;
  const double start = SteadySeconds();
  input.set_time_origin(start);
  while (!platform->ShouldClose() && !sketchmimic::QuitSignal()) {
    platform->PollEvents();
    platform->NewImGuiFrame();
    if (script) {
      script->BeforeFrame(app, io);
      if (script->finished()) platform->RequestClose();
    }
    input.Apply(io);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    const int fb_w = platform->framebuffer_width(), fb_h = platform->framebuffer_height();
    app.set_pointer_samples(input.TakePointerSamples());
    app.Frame(fb_w, fb_h, script ? script->now() : SteadySeconds() - start);
    ImGui::Render();
    app.RenderScene(fb_w, fb_h);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frame;
    if (still && frame >= a.frames) app.RequestScreenshot(a.screenshot);
    app.AfterRender(fb_w, fb_h);
    if (!app.last_screenshot_error().empty() && exit_code == 0) {
      std::fprintf(stderr, "sketchmimic-editor: %s\n", app.last_screenshot_error().c_str());
      exit_code = 1;
    }
    if (still && frame >= a.frames) platform->RequestClose();
    if (video && !app.recording()) EndVideo(app, *platform, exit_code);
    platform->SwapBuffers();
    if (script) script->AdvanceClock();
  }
  if (script && !script->error().empty()) {
    std::fprintf(stderr, "sketchmimic-editor: %s\n", script->error().c_str());
    exit_code = 1;
  }

  if (const int signal_number = sketchmimic::QuitSignal()) {
    const bool kept = app.CloseBySignal(signal_number);
    std::fprintf(stderr, "sketchmimic-editor: closed by %s%s\n", sketchmimic::SignalName(signal_number).c_str(),
                 kept ? " (the edits not saved to a scene are kept in " : "");
    if (kept) std::fprintf(stderr, "  %s; the next editor offers them back)\n", app.autosave_path().c_str());
    exit_code = 128 + signal_number;
  }
  Shutdown(app, *platform);
  return exit_code;
}
