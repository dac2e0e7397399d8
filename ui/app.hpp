// The editor application: document, viewport interaction, solve requests,
// playback and panels. Platform- and thread-agnostic: main.cpp drives it once
// per frame with the current time; GL happens only in RenderScene.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autosave.hpp"
#include "document.hpp"
#include "file_browser.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/robot_view.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"
#include "sketch/bvh.hpp"
#include "solve/sketch_solver.hpp"
#include "solve_worker.hpp"

namespace sketchmimic {
struct SceneFile;
}

namespace sketchmimic::ui {

struct AppOptions {
  std::string robot_path;   ///< URDF to open first (default: robots/planar4.urdf with its example stroke).
  std::string robots_dir;   ///< Folder listed in the robot picker.
  std::string scene_path;   ///< Scene to open instead.
  bool default_sketch = true;  ///< Start with the example stroke on planar4's tip.
  std::string state_dir;       ///< Autosave folder (see autosave.hpp); "" disables autosave and restore.
};

/// What is shown of a solve result, derived once when it arrives.
struct ResultView {
  SolveResult result;
  uint64_t revision = 0;
  std::vector<std::vector<Eigen::Vector3f>> tip_paths;   ///< Executed path of each mimicked point.
  std::vector<std::vector<float>> tip_speeds;            ///< Its speed (m/s).
  // Sampled for plots (100 Hz).
  std::vector<float> t;
  std::vector<std::vector<float>> q, qd, tau;            ///< [joint][sample]
  // Tip speed along the normalized path s of the active point (paper Fig. 6).
  std::vector<float> s, speed_desired, speed_executed;
};

class App {
 public:
  explicit App(AppOptions options);
  ~App();
  /// Needs a current GL context. Returns an error message or "".
  std::string Init();
  /// Builds the panels and handles viewport input. Call between ImGui::NewFrame
  /// and ImGui::Render; `now` is the time in seconds (real or scripted).
  void Frame(int framebuffer_width, int framebuffer_height, double now);
  /// Draws the 3D scene into the current framebuffer.
  void RenderScene(int framebuffer_width, int framebuffer_height);
  /// After the frame is rendered (before swap): takes a pending screenshot.
  void AfterRender(int framebuffer_width, int framebuffer_height);
  void Shutdown();

  // Actions, also used by scripts and headless runs.
  bool OpenRobot(const std::string& urdf_path, bool keep_points = false);
  bool OpenScene(const std::string& path);
  Status SaveScene(const std::string& path);
  Status ExportTrajectory(const std::string& path, const std::string& format);
  Status ExportPath(const std::string& path);
  /// Adds a mimicked point (and makes it active).
  Status AddPoint(const std::string& link, const Eigen::Vector3d& offset);
  /// Reads a sketch CSV as the active point's stroke.
  Status ImportSketch(const std::string& path);
  /// Reads a BVH file and opens the joint-mapping dialog; on error shows the message.
  bool OpenBvh(const std::string& path);
  void RequestScreenshot(const std::string& path) { screenshot_path_ = path; }
  const std::string& last_screenshot_error() const { return screenshot_error_; }
  /// Solves now if anything changed (normally solves start by themselves).
  void RequestSolve();
  /// Stops the running solve; the last good result stays.
  void CancelSolve();
  bool solving() const;
  /// Blocks until the worker is idle and takes its outcome (scripts, headless).
  void WaitForSolve();
  bool has_current_result() const { return view_ && !result_stale_; }
  const ResultView* result() const { return view_.get(); }
  void SetPlayback(double time, bool playing);
  void FitView();
  void SetWeights(double alpha, double beta, double gamma, int control_points);
  /// Screen position (pixels, top-left origin) of a link's origin; nullopt if off screen.
  std::optional<Eigen::Vector2d> LinkScreenPosition(const std::string& link) const;
  const std::string& message() const { return message_; }
  /// An autosave left by a session that did not exit cleanly, offered for restore.
  bool has_restore_offer() const { return restore_offer_.has_value(); }
  bool RestoreAutosave();
  void DiscardAutosave();
  /// This session's autosave file ("" when autosave is off).
  std::string autosave_path() const;
  const Document& document() const { return doc_; }
  Document& document() { return doc_; }
  /// Records the document as an undoable edit and re-solves if needed.
  void CommitEdit();
  void Undo();
  void Redo();

 private:
  // [SECTION] Frame parts
  void Layout(int width, int height);
  void DrainOutcomes();
  void HandleViewportInput(double now);
  void AdvancePlayback(double dt);
  // [SECTION] Panels (panels.cpp)
  void PanelSidebar();
  void PanelRobot();
  void PanelPoints();
  void PanelSolver();
  void PanelPlayback();
  void PanelMetrics();
  void PanelPlots();
  void PanelExport();
  void OverlayViewport();
  void PopupMocapImport();
  void PopupRestore();
  void MaybeAutosave(double now);
  // [SECTION] Helpers
  void SetMessage(const std::string& text, bool error);
  void BuildView(SolveResult result, uint64_t revision);
  std::vector<SketchTarget> Targets() const;
  Eigen::VectorXd DisplayedConfiguration() const;
  bool PointWorld(int point, const RobotData& data, Eigen::Vector3d& out) const;
  double MaxDisplayedSpeed() const;
  void ApplyScene(const SceneFile& scene);

  AppOptions options_;
  Renderer renderer_;
  OrbitCamera camera_;
  std::shared_ptr<const RobotModel> model_;
  std::unique_ptr<RobotData> data_;
  std::unique_ptr<RobotGeometry> geometry_;
  RobotView view_mesh_;
  GpuMesh marker_mesh_;
  Eigen::VectorXd q_;                     ///< Joint sliders.
  std::vector<std::string> robot_paths_;
  std::vector<std::string> example_paths_;
  std::unique_ptr<Autosave> autosave_;
  std::optional<std::string> restore_offer_;
  bool restore_popup_ = false;
  uint64_t autosave_key_seen_ = ~uint64_t(0), autosave_key_saved_ = ~uint64_t(0);
  double autosave_changed_at_ = 0.0;
  bool autosave_error_shown_ = false;  ///< assets/scenes/*.scene.json, offered in the robot menu.

  Document doc_;
  UndoStack undo_;
  uint64_t revision_ = 1;                 ///< Bumped on every edit that changes the solve.
  uint64_t targets_revision_ = 1;         ///< Bumped when robot, points or strokes change.
  uint64_t submitted_revision_ = 0;
  bool awaiting_ = false;                 ///< A solve for the current revision is under way.
  bool add_point_mode_ = false;
  SolveWorker worker_;
  std::unique_ptr<ResultView> view_;
  bool result_stale_ = false;
  std::string solve_error_;

  // Viewport gesture.
  enum class Gesture { kNone, kOrbit, kPan, kDrawing };
  Gesture gesture_ = Gesture::kNone;
  Sketch live_stroke_;
  Eigen::Vector3d plane_point_ = Eigen::Vector3d::Zero(), plane_normal_ = Eigen::Vector3d::UnitY();
  double stroke_start_time_ = 0.0;
  int hover_link_ = -1;
  bool camera_moved_ = false;             ///< The user moved the camera since the last fit.

  // Playback.
  bool playing_ = true, loop_ = true;
  double play_time_ = 0.0;
  float play_speed_ = 1.0f;
  double last_now_ = -1.0;

  FileBrowser browser_;
  // Motion-capture import: the file being mapped onto mimicked points.
  std::unique_ptr<BvhMotion> mocap_;
  std::string mocap_path_;
  BvhPlacement mocap_placement_;
  bool mocap_placed_ = false;            ///< Translation fixed by a first import from this file.
  int mocap_joint_ = 0, mocap_first_frame_ = 1;
  bool mocap_popup_ = false;
  std::string message_;
  bool message_is_error_ = false;
  std::string screenshot_path_, screenshot_error_;
  int sidebar_width_ = 340;
  bool show_plots_ = true;
  int plots_height_ = 210;
  int joint_plot_ = 0;
  bool speed_at_sketch_tempo_ = true;
  double grid_z_ = 0.0;                   ///< Height of the ground grid (below the robot's motion).
  int viewport_x_ = 340, viewport_y_ = 0, viewport_width_ = 1, viewport_height_ = 1, framebuffer_height_ = 1;
};

}  // namespace sketchmimic::ui
