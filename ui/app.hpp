// The editor application: state, per-frame UI and scene drawing. Platform-
// and thread-agnostic; main.cpp drives it once per frame.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/robot_view.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic::ui {

struct AppOptions {
  std::string robot_path;   ///< URDF to open first (default: robots/planar4.urdf).
  std::string robots_dir;   ///< Folder listed in the robot picker.
};

class App {
 public:
  explicit App(AppOptions options);
  /// Needs a current GL context. Returns an error message or "".
  std::string Init();
  /// Builds the ImGui panels and handles viewport input. Call between ImGui::NewFrame and ImGui::Render.
  void Frame(int framebuffer_width, int framebuffer_height);
  /// Draws the 3D scene into the current framebuffer.
  void RenderScene(int framebuffer_width, int framebuffer_height);
  void Shutdown();

  /// Loads a robot; on failure the current robot stays and the message is shown.
  bool OpenRobot(const std::string& urdf_path);
  const std::string& status_message() const { return message_; }
  void FitView();

 private:
  void PanelRobot();
  void PanelMessages();
  void HandleViewportInput();
  /// Lays out the sidebar and the 3D viewport for this framebuffer size.
  void Layout(int framebuffer_width, int framebuffer_height);

  AppOptions options_;
  Renderer renderer_;
  OrbitCamera camera_;
  std::shared_ptr<const RobotModel> model_;
  std::unique_ptr<RobotData> data_;
  std::unique_ptr<RobotGeometry> geometry_;
  RobotView view_;
  Eigen::VectorXd q_;
  std::vector<std::string> robot_paths_;
  std::string message_;
  bool message_is_error_ = false;
  // The 3D viewport: the framebuffer right of the sidebar (pixels, top-left origin).
  int sidebar_width_ = 320;
  int viewport_x_ = 320, viewport_width_ = 1, viewport_height_ = 1;
};

}  // namespace sketchmimic::ui
