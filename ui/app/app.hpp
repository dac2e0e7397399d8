// The editor application: a thin frame over the testable state. It owns the
// editor state (document, undo, solving; editor_state.hpp), the robot library
// (background loading; robot_library.hpp), the viewport controller, playback
// and the dialogs, and per frame: takes finished loads and solves, builds the
// panels, handles input, and draws. Platform-agnostic: main.cpp drives it with
// the time; GL happens only in RenderScene (app_render.cpp).
#pragma once

#include <algorithm>
#include <future>
#include <memory>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "state/autosave.hpp"
#include "panels/dialogs.hpp"
#include "state/display_pose.hpp"
#include "state/document.hpp"
#include "state/messages.hpp"
#include "state/reach_shells.hpp"
#include "panels/editor_actions.hpp"
#include "panels/panel_context.hpp"
#include "robot/reach_shell.hpp"
#include "state/editor_state.hpp"
#include "panels/file_browser.hpp"
#include "state/music_player.hpp"
#include "state/playback.hpp"
#include "render/renderer.hpp"
#include "platform/video_writer.hpp"
#include "render/robot_view.hpp"
#include "robot/robot_data.hpp"
#include "state/robot_library.hpp"
#include "viewport/viewport.hpp"

namespace sketchmimic::ui {

struct AppOptions {
  std::string robot_path;      ///< URDF to open first (default: robots/planar4.urdf with its example stroke).
  std::string robots_dir;      ///< Folder listed in the robot picker.
  std::string scene_path;      ///< Scene to open instead.
  bool default_sketch = true;  ///< Start with the example stroke on planar4's tip.
  std::string state_dir;       ///< Autosave folder (see autosave.hpp); "" disables autosave and restore.
  /// Init waits for the first robot or scene to load (headless and scripted
  /// runs); interactive runs show the editor at once and load in the background.
  bool blocking_load = false;
  /// No sound (headless): the music plays through SDL's dummy driver, at the same pace.
  bool silent = false;
};

class App : public EditorActions {
 public:
  explicit App(AppOptions options);
  ~App();
  /// Needs a current GL context. Returns an error message or "".
  Status Init();
  /// Builds the panels and handles viewport input. Call between ImGui::NewFrame
  /// and ImGui::Render; `now` is the time in seconds (real or scripted).
  void Frame(int framebuffer_width, int framebuffer_height, double now);
  /// Draws the 3D scene into the current framebuffer.
  void RenderScene(int framebuffer_width, int framebuffer_height);
  /// After the frame is rendered (before swap): takes a pending screenshot.
  void AfterRender(int framebuffer_width, int framebuffer_height);
  void Shutdown();
  /// The editor was asked to end by a signal (core/file_util.hpp QuitSignal):
  /// with edits not saved to a scene, the autosave is brought up to date and
  /// kept, marked with the signal, for the next editor to offer back
  /// (Shutdown then leaves it). True when it was kept.
  bool CloseBySignal(int signal_number);
  /// Edits since the robot or scene was opened or the scene saved (the camera aside).
  bool has_unsaved_edits() const;

  // [SECTION] Actions, also used by scripts and headless runs (these wait for their load).
  Status OpenRobot(const std::string& urdf_path);
  Status OpenScene(const std::string& path);
  Status SaveScene(const std::string& path) override;
  /// Samples and writes the result shown; waits for it (scripts). The Files
  /// panel starts it off the UI thread instead (StartExportTrajectory).
  Status ExportTrajectory(const std::string& path, const std::string& format, double rate_hz = 250.0);
  std::shared_future<Status> StartExportTrajectory(const std::string& path, const std::string& format,
                                                   double rate_hz) override;
  Status ExportPath(const std::string& path) override;
  /// Adds a mimicked point (and makes it active).
  Status AddPoint(const std::string& link, const Eigen::Vector3d& offset) override;
  /// Reads a sketch CSV as the active point's stroke.
  Status ImportSketch(const std::string& path) override;
  /// Reads a BVH file and opens the joint-mapping dialog; on error shows the message.
  Status OpenBvh(const std::string& path) override;
  void RequestScreenshot(const std::string& path) override { screenshot_path_ = path; }
  Status StartVideo(const std::string& path, bool with_plots) override;
  /// A video is being recorded (app_video.cpp).
  bool recording() const { return video_.active; }
  /// How the last video ended ("" when it was written).
  const std::string& last_video_error() const { return video_.error; }
  void CancelVideo();
  /// The file browser as the Files panel's scene buttons open it.
  void BrowseScene(bool save) override;
  FileBrowser& browser() override { return browser_; }
  const std::string& last_screenshot_error() const { return screenshot_error_; }
  /// Stops the running solve; the last good result stays.
  void CancelSolve() { state_.CancelSolve(); }
  /// A load or a solve is under way.
  bool solving() const;
  /// Blocks until loads and the solve are done and takes their outcome (scripts, headless).
  void WaitForSolve();
  bool has_current_result() const { return state_.has_current_result(); }
  const ResultView* result() const { return state_.view(); }
  void SetPlayback(double time, bool playing);
  bool playing() const { return playback_.playing; }
  bool shortcuts_shown() const { return view_.show_shortcuts; }
  bool timings_shown() const { return view_.show_timings; }
  void FitView() override;
  void SetWeights(double alpha, double beta, double gamma, int control_points);
  /// The limit settings of the document (an undoable edit; re-solves).
  void SetLimits(double limit_scale, bool jerk_limits);
  /// Collision settings and obstacles as one undoable edit (for scripts).
  void SetCollision(const CollisionSettings& collision);
  /// View toggles (scripts): "color" speed|binding, "plot" speed|phase,
  /// "joints" position|acceleration.
  Status SetView(const std::string& what, const std::string& value);
  /// Screen position (pixels, top-left origin) of a link's origin; nullopt if off screen.
  std::optional<Eigen::Vector2d> LinkScreenPosition(const std::string& link) const;
  /// Screen position of the active stroke's sample at `fraction` of its arc
  /// length; nullopt with no drawn active stroke or off screen.
  std::optional<Eigen::Vector2d> StrokeScreenPosition(double fraction) const;
  /// Screen position (pixels) of a world point; nullopt off screen.
  std::optional<Eigen::Vector2d> ScreenPosition(const Eigen::Vector3d& world) const { return viewport_.Project(world); }
  void set_edit_stroke(bool on) { viewport_.edit_stroke = on; }
  void set_playback_speed(float speed) { playback_.speed = speed; }
  const std::string& message() const { return messages_.text(); }
  /// The speed legend's maximum (m/s): the plots' when there is a result.
  double LegendSpeed() const { return MaxDisplayedSpeed(); }
  /// Shows how an export from the Files panel ended: `done` (e.g. "wrote
  /// F"), or its refusal, which stays until the result or the document changes.
  void ReportExport(const Status& status, const std::string& done) override;
  /// An autosave left by a session that did not exit cleanly, offered for restore.
  bool has_restore_offer() const { return autosave_.offer().has_value(); }
  /// The offered autosave's mark ("" for a crash; else the signal that closed it).
  std::string restore_offer_closed_by() const;
  bool RestoreAutosave();
  void DiscardAutosave();
  /// This session's autosave file ("" when autosave is off).
  std::string autosave_path() const;
  const Document& document() const { return state_.doc(); }
  /// What the last frame cut off (panels past the sidebar's edge, combos too narrow for their choice).
  const std::vector<std::string>& clipped() const { return widgets_.clipped(); }
  EditorState& state() { return state_; }
  const OrbitCamera& camera() const { return viewport_.camera; }
  const Playback& playback() const { return playback_; }
  const MusicPlayer& music() const { return music_; }
  /// The joint the plots show.
  int plotted_joint() const { return view_.joint_plot; }
  /// Onion skin on and its number of poses (0 when off).
  int onion_poses() const { return view_.onion_skin ? view_.onion_poses : 0; }
  void set_onion_poses(int n) {
    view_.onion_skin = n >= 2;
    if (view_.onion_skin) view_.onion_poses = std::min(n, 24);
  }
  /// Exports and videos of the loop range only (the Files panel's checkbox).
  void set_export_range_only(bool on) { view_.export_range_only = on; }
  /// The pointer's moves since the last frame (a stroke records every one).
  void set_pointer_samples(std::vector<InputQueue::PointerSample> samples) { pointer_samples_ = std::move(samples); }
  /// Screen rectangle (pixels) of the widget drawn last frame whose label
  /// starts with `prefix` ("beta" for "beta (timing)"; scripts drag sliders by
  /// it); false if none was drawn.
  bool WidgetRect(const std::string& prefix, Eigen::Vector4d* rect) const { return widgets_.Rect(prefix, rect); }
  void Undo() { state_.Undo(); }
  void Redo() { state_.Redo(); }

 private:
  std::vector<InputQueue::PointerSample> pointer_samples_;
  /// The panels' view of the editor this frame (panels/panels.hpp).
  PanelContext Context();
  void FollowMusic(double now);
  // [SECTION] Frame parts (app.cpp)
  void Layout(int width, int height);
  void StartLoad(uint64_t id, bool attach_default_sketch = false);
  /// Applies the finished load the editor waits for, if any: how it went (a
  /// failure is also shown as the message, and the document stays).
  Status TakeLoad();
  /// TakeLoad each frame: a failure is shown as the message already.
  void TakeLoads() { (void)TakeLoad(); }
  void TakeResults();
  void ShowResults(bool had_result, bool new_result);
  Status ApplyLoad(LoadOutcome outcome);
  void SyncRobot();
  void HandleKeys();
  void MaybeAutosave(double now);
  void SetMessage(const std::string& text, bool error, MessageTie tie = MessageTie::kDocument) {
    messages_.Set(text, error, tie);
  }
  /// The pose on screen now (display_pose_: no forward kinematics while a result plays).
  const RobotData& ShownPose() const;
  std::optional<Eigen::Vector3d> PointWorld(int point) const;
  double MaxDisplayedSpeed() const;
  // [SECTION] The sidebar (app_sidebar.cpp; its panels are free functions, panels/panels.hpp) and drawing
  void PanelSidebar();
  // EditorActions for the panels (app_sidebar.cpp).
  void LoadRobotInBackground(const std::string& urdf_path) override;
  void LoadSceneInBackground(const std::string& path) override;
  std::string Loading() const override;
  const std::vector<std::string>& robot_paths() const override { return robot_paths_; }
  const std::vector<std::string>& example_paths() const override { return example_paths_; }
  void DrawObstacles();    // app_render.cpp
  void OverlayViewport();  // app_overlay.cpp
  void DrawOnionSkin(const RobotModel& model);
  void DrawComparedTake(const RobotModel& model);
  void DrawReplayGhost(const RobotModel& model);
  void DrawReachShell(const RobotModel& model);
  // A standing robot's support polygon, centre of mass and ZMP (app_stance.cpp).
  const Stance* ShownStance() const;
  void DrawStance(const RobotModel& model, const RobotData& data, double shown);

  AppOptions options_;
  RobotLibrary library_;
  EditorState state_;
  Renderer renderer_;
  RobotView robot_view_;
  std::shared_ptr<const RobotGeometry> uploaded_;  ///< Geometry on the GPU (follows state_.robot()).
  std::shared_ptr<const RobotModel> posed_model_;  ///< Model the joint sliders q_ are for.
  GpuMesh marker_mesh_;
  GpuMesh box_mesh_, cylinder_mesh_;                ///< Unit shapes for obstacles.
  Eigen::VectorXd q_;                              ///< Joint sliders (the pose without a result).
  /// The pose the last frame drew: a press picks against what the user saw
  /// when pressing, not the pose playback advanced to since (at 7 fps a
  /// playing robot moves 140 ms between them, off a thin link).
  std::vector<Transform> drawn_bodies_;
  const RobotModel* drawn_model_ = nullptr;  ///< The robot drawn_bodies_ are of.
  mutable DisplayPose display_pose_;         ///< The pose shown and its links near a collision.
  std::vector<std::string> robot_paths_, example_paths_;  ///< Offered in the robot menu.
  Viewport viewport_;
  Playback playback_;
  FileBrowser browser_;
  MocapDialog mocap_;
  // Loads: the newest one wins; older ones are dropped when they arrive.
  uint64_t pending_load_ = 0;
  bool attach_default_sketch_ = false;
  AutosaveSession autosave_;  ///< Autosave and the restore offer.
  /// The scene file opened or last saved ("" for none): where file dialogs start until one is used.
  void SetSceneFile(const std::string& path);
  uint64_t clean_revision_ = 0;    ///< state_.revision() when last opened or saved to a scene (0: never).
  // Messages, screenshot and layout.
  MessageBoard messages_;
  MusicPlayer music_;  ///< After state_: it reads the document's music each frame.
  Playback sketch_clock_;  ///< The music's clock while a stroke is drawn (from its first sample).
  Playback silent_clock_;  ///< Without a result (never playing).
  std::string screenshot_path_, screenshot_error_;
  struct VideoRecording {
    bool active = false, with_plots = false;
    std::string path, error;
    std::unique_ptr<VideoWriter> writer;
    int frame = 0, frames = 0, fps = 30;
    double start = 0.0;     ///< Robot time of the first frame (the loop range's in point, or 0).
    uint64_t revision = 0;  ///< The result recorded (a new one cancels it).
  } video_;
  /// The loop range, when set and the Files panel asks for it only: [from, to]; else to = 0.
  std::pair<double, double> ExportSection() const;
  void CaptureVideoFrame(int framebuffer_width, int framebuffer_height);
  double last_now_ = -1.0;
  int sidebar_width_ = 340, plots_height_ = 210, framebuffer_height_ = 1;
  bool sidebar_chosen_ = false;  ///< The user dragged the sidebar's edge.
  double last_frame_real_ = -1.0, frame_ms_ = 0.0;
  static constexpr int kKeyF1 = 290;  ///< GLFW_KEY_F1: the backend's key codes index ImGui's keys.
  static constexpr int kKeyF3 = 292;
  static constexpr int kKeyF4 = 293;
  static constexpr int kKeyPad0 = 320;  ///< GLFW_KEY_KP_0 (KP_1 .. KP_9 follow).
  static constexpr int kTimelineHeight = 58;
  int timeline_height_ = 0;  ///< The timeline's strip under the viewport (0 without a result).
  ReachShells reach_;  ///< The reach shells of the points picked.
  struct ReachCut {  ///< The drawn outline of the last shell cut (DrawReachShell).
    const ReachShell* shell = nullptr;
    Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    std::vector<LinePoint> line;
  } reach_cut_;
  ViewSettings view_;
  PanelMemory panel_memory_;
  Widgets widgets_;
};

}  // namespace sketchmimic::ui
