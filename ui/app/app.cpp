#include "app/app.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "core/file_util.hpp"
#include "core/text.hpp"
#include "io/sketch_io.hpp"
#include "panels/panels.hpp"
#include "platform/sdl_audio.hpp"
#include "robot/kinematics.hpp"
#include "state/clock.hpp"
#include "state/scene_document.hpp"
#include "sketch/stroke_edit.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

App::App(AppOptions options)
    : options_(std::move(options)), state_(library_), music_(MakeSoundDevice(options_.silent), SteadySeconds) {
  if (options_.robots_dir.empty()) options_.robots_dir = std::string(SKETCHMIMIC_SOURCE_DIR) + "/robots";
  if (options_.robot_path.empty()) options_.robot_path = options_.robots_dir + "/planar4.urdf";
}

App::~App() = default;

Status App::Init() {
  SM_RETURN_IF_ERROR(renderer_.Init());
  marker_mesh_ = renderer_.Upload(MakeSphereMesh(1.0, 12, 24));
  box_mesh_ = renderer_.Upload(MakeBoxMesh(Eigen::Vector3d::Ones()));
  cylinder_mesh_ = renderer_.Upload(MakeCylinderMesh(1.0, 1.0, 32));
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(options_.robots_dir, ec)) {
    if (entry.path().extension() == ".urdf") robot_paths_.push_back(entry.path().string());
  }
  std::sort(robot_paths_.begin(), robot_paths_.end());
  for (const auto& entry : fs::directory_iterator(std::string(SKETCHMIMIC_SOURCE_DIR) + "/assets/scenes", ec)) {
    if (EndsWith(entry.path().filename().string(), ".scene.json")) example_paths_.push_back(entry.path().string());
  }
  std::sort(example_paths_.begin(), example_paths_.end());
  if (!options_.scene_path.empty()) {
    StartLoad(library_.LoadScene(options_.scene_path));
  } else {
    // The built-in default: planar4's tip follows the example stroke.
    StartLoad(library_.LoadRobot(options_.robot_path, ""), options_.default_sketch);
  }
  if (!options_.blocking_load) return Status::Ok();
  library_.WaitIdle();
  return TakeLoad();
}

void App::Shutdown() {
  state_.CancelSolve();
  // A clean exit leaves no autosave behind: nothing to restore next time.
  autosave_.Finish();
  robot_view_.Release(renderer_);
  renderer_.Release(marker_mesh_);
  renderer_.Release(box_mesh_);
  renderer_.Release(cylinder_mesh_);
}

// [SECTION] Loading robots and scenes

void App::StartLoad(uint64_t id, bool attach_default_sketch) {
  pending_load_ = id;
  attach_default_sketch_ = attach_default_sketch;
}

Status App::TakeLoad() {
  Status applied;
  while (auto outcome = library_.Poll()) {
    if (outcome->id != pending_load_) continue;  // superseded by a newer load
    pending_load_ = 0;
    applied = ApplyLoad(std::move(*outcome));
  }
  return applied;
}

Status App::ApplyLoad(LoadOutcome outcome) {
  if (!outcome.status.ok()) {
    SetMessage(outcome.status.message(), true);  // the document the user has stays
    return outcome.status;
  }
  LoadedRobot robot = std::move(*outcome.robot);
  std::string warnings;
  for (const auto& w : robot.model->warnings()) warnings += "warning: " + w + "\n";
  for (const auto& w : robot.geometry->warnings) warnings += "warning: " + w + "\n";
  SetMessage(warnings, false);
  RobotData data(*robot.model);
  const DrawingPlane plane = viewport_.LookAt(*robot.model, data);
  Document doc;
  std::optional<SceneCamera> camera;
  std::vector<double> joints;
  if (outcome.scene) {
    doc = DocumentFromScene(*outcome.scene);
    if (!outcome.scene->drawing_plane) doc.plane = plane;
    camera = outcome.scene->camera;
    joints = outcome.scene->joints;
  } else {
    doc.robot_path = robot.path;
    doc.plane = plane;
    const auto tip = robot.model->FindLink("tip");
    if (attach_default_sketch_ && robot.model->name() == "planar4" && tip) {
      auto stroke = ReadSketchCsv(std::string(SKETCHMIMIC_SOURCE_DIR) + "/assets/sketches/planar4_loops.csv");
      if (stroke.ok()) {
        doc.points.push_back(MimicTarget{RobotPoint{*tip, Eigen::Vector3d::Zero()}, *stroke, 1.0});
        doc.active_point = 0;
      }
    }
  }
  attach_default_sketch_ = false;
  state_.Replace(std::move(doc), robot, outcome.restored);
  clean_revision_ = state_.revision();
  // File dialogs start in the scene's folder until one is used.
  SetSceneFile(outcome.scene ? outcome.scene_path : std::string());
  SyncRobot();
  if (static_cast<int>(joints.size()) == robot.model->nq()) q_ = Eigen::Map<const Eigen::VectorXd>(joints.data(), joints.size());
  playback_.time = 0.0;
  ++playback_.jumps;
  if (camera) {
    // As the user left it: the first result of the scene's strokes does not refit it.
    OrbitCamera saved = viewport_.camera;
    saved.target = camera->target;
    saved.distance = camera->distance;
    saved.yaw = camera->yaw;
    saved.pitch = camera->pitch;
    saved.orthographic = camera->orthographic;
    viewport_.Restore(saved, state_, ShownPose());
  } else {
    FitView();
  }
  return Status::Ok();
}

// Keeps the GPU meshes and the joint sliders with the state's robot (which
// undo and redo may switch).
void App::SyncRobot() {
  if (uploaded_ != state_.robot().geometry) {
    robot_view_.Upload(renderer_, state_.robot().geometry);
    uploaded_ = state_.robot().geometry;
  }
  if (posed_model_ != state_.robot().model) {
    posed_model_ = state_.robot().model;
    q_ = posed_model_ ? posed_model_->NeutralConfiguration() : Eigen::VectorXd();
    view_.joint_plot_chosen = false;
    playback_.ClearRange();
    if (posed_model_) {
      // Another robot (a load, or undo across a switch): look at it afresh.
      RobotData data(*posed_model_);
      (void)viewport_.LookAt(*posed_model_, data);
      FitView();
    }
  }
}

Status App::OpenRobot(const std::string& urdf_path) {
  StartLoad(library_.LoadRobot(urdf_path, ""));
  library_.WaitIdle();
  return TakeLoad();
}

Status App::OpenScene(const std::string& path) {
  StartLoad(library_.LoadScene(path));
  library_.WaitIdle();
  return TakeLoad();
}

// [SECTION] Frame

void App::ReportExport(const Status& status, const std::string& done) {
  SetMessage(status.ok() ? done : status.message(), !status.ok(), MessageTie::kResult);
}

// The music follows the robot's clock, or, while a stroke is drawn, the
// sketch's (from the stroke's first sample), so the stroke can be drawn to it.
void App::FollowMusic(double now) {
  const bool drawing = viewport_.drawing() && view_.music_while_drawing;
  if (drawing && !sketch_clock_.playing) ++sketch_clock_.jumps;  // a new stroke: the music from its start
  sketch_clock_.playing = drawing;
  if (drawing) sketch_clock_.time = now - viewport_.stroke_start_time();
  silent_clock_.playing = false;
  Playback& followed = drawing ? sketch_clock_ : state_.view() ? playback_ : silent_clock_;
  music_.Follow(followed, state_.doc().audio, state_.audio().shared_audio());
}

PanelContext App::Context() {
  return PanelContext{state_, view_, panel_memory_, widgets_, messages_, playback_, viewport_, reach_, q_, music_};
}

void App::Layout(int width, int height) {
  // The sidebar: about 28 % of the window until its edge is dragged.
  if (!sidebar_chosen_) sidebar_width_ = std::clamp(width * 7 / 25, 280, 420);
  sidebar_width_ = std::clamp(sidebar_width_, 240, std::max(240, width / 2));
  const int viewport_x = std::min(sidebar_width_, width - 1);
  plots_height_ = std::clamp(height / 4, 150, 240);
  // The 3D view sits above the timeline and the plots (when there is a result).
  const int plots = (view_.show_plots && state_.view()) ? plots_height_ : 0;
  timeline_height_ = state_.view() ? kTimelineHeight : 0;
  viewport_.SetRect(viewport_x, std::max(1, width - viewport_x), std::max(1, height - plots - timeline_height_));
  framebuffer_height_ = height;
}

void App::Frame(int width, int height, double now) {
  if (!autosave_.started() && !options_.state_dir.empty()) {
    // First frame: look for a session that did not exit cleanly.
    const Status started = autosave_.Start(options_.state_dir);
    if (!started.ok()) {
      SetMessage("autosave is off: " + started.message(), true);
    } else {
      browser_.set_recent_file((fs::path(options_.state_dir) / "recent-files.txt").string());
    }
  }
  TakeLoads();
  TakeResults();
  messages_.SetTime(last_now_);
  messages_.Age(state_.revision(), state_.view());
  const ResultView* view = state_.view();
  Layout(width, height);
  const double dt = last_now_ < 0 ? 0.0 : std::clamp(now - last_now_, 0.0, 0.25);
  last_now_ = now;
  messages_.SetTime(now);
  if (view) playback_.Advance(dt, view->result.trajectory.duration());
  FollowMusic(now);
  PanelSidebar();
  SyncRobot();  // an undo in a panel may have switched the robot
  PanelTimeline(Context(), timeline_height_);
  OverlayViewport();
  PanelShortcuts(Context());
  PanelMessageLog(Context());
  browser_.Draw();
  if (autosave_.offer()) {
    const RestoreChoice choice = DrawRestorePopup(*autosave_.offer(), autosave_.offer_popup());
    if (choice == RestoreChoice::kRestore) RestoreAutosave();
    if (choice == RestoreChoice::kDiscard) DiscardAutosave();
  }
  if (state_.model()) {
    // Picked against the pose on screen when the button went down (the
    // last frame's), drawn again this frame at the advanced time.
    RobotData data(*state_.model());
    const bool drawn = drawn_model_ == state_.model() && drawn_bodies_.size() == data.world_from_body.size();
    data.world_from_body = drawn ? drawn_bodies_ : ShownPose().world_from_body;
    const bool was_drawing = viewport_.drawing();
    viewport_.HandleMouse(state_, data, playback_, now, panel_memory_.add_point, pointer_samples_);
    if (viewport_.drawing()) state_.DrawingUpdate(viewport_.live_stroke());  // solve while drawing
    // A stroke of another length than the others: say how they share the timeline.
    if (was_drawing && !viewport_.drawing()) {
      const std::string note = state_.doc().AlignmentNote(state_.model());
      if (!note.empty()) SetMessage(note + " (Mimicked points: strokes' timing)", false);
      // A stroke partly beyond the point's reach: it is magenta there; say so in words.
      const Document& doc = state_.doc();
      if (note.empty() && doc.active_point >= 0) {
        const std::string reach = reach_.Note(state_.robot().model, doc.points[doc.active_point]);
        if (!reach.empty()) SetMessage(reach, false);
      }
    }
  }
  HandleKeys();
  SyncRobot();
  MaybeAutosave(now);
}

// Every shortcut acts once per press: holding a key does not repeat it (a held
// Ctrl+Z must not undo the whole history).
void App::HandleKeys() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || !state_.model()) return;
  const auto pressed = [](int key) { return ImGui::IsKeyPressed(key, /*repeat=*/false); };
  if (pressed(ImGui::GetKeyIndex(ImGuiKey_Home)) || pressed('F')) FitView();
  if (pressed(ImGui::GetKeyIndex(ImGuiKey_Space))) playback_.playing = !playback_.playing;
  if (io.KeyCtrl && pressed('Z')) io.KeyShift ? state_.Redo() : state_.Undo();
  if (io.KeyCtrl && pressed('Y')) state_.Redo();
  if (pressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) recording() ? CancelVideo() : state_.CancelSolve();
  if (pressed(kKeyF1)) view_.show_shortcuts = !view_.show_shortcuts;
  // View presets, numpad style (the top-row digits too): 1 front, 3 side,
  // 7 top, 9 along the drawing plane, 5 orthographic on or off.
  const auto digit = [&](int d) { return pressed('0' + d) || pressed(kKeyPad0 + d); };
  if (digit(1)) ViewPreset(Context(), Viewport::Preset::kFront);
  if (digit(3)) ViewPreset(Context(), Viewport::Preset::kSide);
  if (digit(7)) ViewPreset(Context(), Viewport::Preset::kTop);
  if (digit(9)) ViewPreset(Context(), Viewport::Preset::kPlane);
  if (digit(5)) viewport_.camera.orthographic = !viewport_.camera.orthographic;
  if (pressed('E')) viewport_.edit_stroke = !viewport_.edit_stroke;
  if (pressed('P')) PinAtPlayhead(Context());
  if (pressed('M')) AddMarkerAtPlayhead(Context());
  // The timeline: a frame back or on (arrows), the loop range's in and out
  // at the playhead (I, O; Alt+I or Alt+O clears it).
  if (const ResultView* view = state_.view()) {
    const double duration = view->result.trajectory.duration();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) playback_.Step(-1, duration, state_.doc().frame_rate);  // repeats
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) playback_.Step(1, duration, state_.doc().frame_rate);
    if ((pressed('I') || pressed('O')) && io.KeyAlt) {
      playback_.ClearRange();
    } else if (pressed('I')) {
      playback_.range_in = playback_.Shown(duration);
      if (playback_.range_out >= 0.0 && playback_.range_out < playback_.range_in) playback_.range_out = -1.0;
    } else if (pressed('O')) {
      playback_.range_out = std::max(playback_.Shown(duration), playback_.RangeIn(duration));
    }
  }
  if (pressed(kKeyF3)) view_.show_timings = !view_.show_timings;
  if (pressed(kKeyF4)) view_.show_message_log = !view_.show_message_log;
  if (pressed(ImGui::GetKeyIndex(ImGuiKey_Delete)) && state_.doc().active_point >= 0) {
    // Destructive, so it says what it did and how to take it back.
    Document& doc = state_.edit();
    const RobotModel& model = *state_.model();
    const RobotPoint& point = doc.points[doc.active_point].point;
    const std::string name = point.link >= 0 && point.link < static_cast<int>(model.links().size())
                                 ? model.links()[point.link].name
                                 : "point";
    doc.ErasePoint(doc.active_point);
    doc.active_point = doc.points.empty() ? -1 : 0;
    state_.CommitEdit();
    SetMessage("deleted the point on " + name + " and its stroke (Ctrl+Z brings them back)", false);
  }
}

bool App::solving() const {
  return pending_load_ != 0 || state_.solve_state() == SolveState::kSolving;
}

void App::WaitForSolve() {
  library_.WaitIdle();
  TakeLoads();
  SyncRobot();
  const bool had_result = state_.view() != nullptr;
  const bool new_result = state_.WaitForSolve();
  ShowResults(had_result, new_result);
}

void App::TakeResults() {
  const bool had_result = state_.view() != nullptr;
  ShowResults(had_result, state_.Poll());
}

void App::ShowResults(bool had_result, bool new_result) {
  SyncRobot();
  const ResultView* view = state_.view();
  if (!new_result || !view) return;
  if (!had_result || playback_.time > view->result.trajectory.duration()) {
    playback_.time = 0.0;
    ++playback_.jumps;
  }
  // Frame the first result of a robot's strokes, unless the user has moved the camera.
  if (!had_result && !viewport_.camera_moved()) FitView();
}

void App::SetWeights(double alpha, double beta, double gamma, int control_points) {
  Document& doc = state_.edit();
  doc.settings.alpha = alpha;
  doc.settings.beta = beta;
  doc.settings.gamma = gamma;
  doc.settings.control_points = control_points;
  state_.CommitEdit();
}

void App::SetLimits(double limit_scale, bool jerk_limits) {
  Document& doc = state_.edit();
  doc.settings.limit_scale = limit_scale;
  doc.settings.jerk_limits = jerk_limits;
  state_.CommitEdit();
}

void App::SetCollision(const CollisionSettings& collision) {
  state_.edit().collision = collision;
  state_.CommitEdit();
}

Status App::SetView(const std::string& what, const std::string& value) {
  const auto pick = [&](bool& flag, const char* off, const char* on) -> Status {
    if (value != off && value != on) return InvalidInput("view " + what + " takes " + off + " or " + on);
    flag = value == on;
    return Status::Ok();
  };
  if (what == "color") return pick(view_.color_by_binding, "speed", "binding");
  if (what == "plot") {
    if (value != "speed" && value != "phase" && value != "clearance" && value != "balance") {
      return InvalidInput("view plot takes speed, phase, clearance or balance");
    }
    view_.phase_plane = value == "phase";
    view_.clearance_plot = value == "clearance";
    view_.balance_plot = value == "balance";
    return Status::Ok();
  }
  if (what == "balance") return pick(view_.show_balance, "off", "on");
  if (what == "joints") return pick(view_.joint_derivatives, "position", "acceleration");
  if (what == "panels") {
    if (value != "open") return InvalidInput("view panels takes open");
    widgets_.OpenAllPanels();
    return Status::Ok();
  }
  return InvalidInput("unknown view '" + what + "' (color, plot, balance, joints or panels)");
}

void App::SetPlayback(double time, bool playing) {
  const ResultView* view = state_.view();
  playback_.Seek(time, view ? view->result.trajectory.duration() : 0.0, playing);
}

const RobotData& App::ShownPose() const {
  const ResultView* view = state_.view();
  const double time = view ? playback_.Shown(view->result.trajectory.duration()) : 0.0;
  return display_pose_.Pose(state_.robot().model, view, time, q_);
}

std::optional<Eigen::Vector3d> App::PointWorld(int point) const {
  const RobotModel* model = state_.model();
  if (!model || point < 0 || point >= static_cast<int>(state_.doc().points.size())) return std::nullopt;
  return PointPosition(*model, ShownPose(), state_.doc().points[point].point);
}

void App::FitView() {
  const RobotModel* model = state_.model();
  if (!model) return;
  viewport_.Fit(state_, ShownPose());
}

std::optional<Eigen::Vector2d> App::LinkScreenPosition(const std::string& link) const {
  const RobotModel* model = state_.model();
  if (!model) return std::nullopt;
  const auto index = model->FindLink(link);
  if (!index) return std::nullopt;
  return viewport_.Project(LinkPose(*model, ShownPose(), *index).translation);
}

std::optional<Eigen::Vector2d> App::StrokeScreenPosition(double fraction) const {
  const Document& d = state_.doc();
  if (d.active_point < 0 || d.active_point >= static_cast<int>(d.points.size()) || !d.points[d.active_point].drawn()) {
    return std::nullopt;
  }
  const Sketch& s = d.points[d.active_point].stroke;
  const std::vector<double> arc = ArcLengths(s);
  size_t k = 0;
  while (k + 1 < arc.size() && arc[k] < fraction * arc.back()) ++k;
  return viewport_.Project(s.x[k]);
}

// [SECTION] Autosave

std::string App::autosave_path() const { return autosave_.path(); }

void App::MaybeAutosave(double now) {
  if (!autosave_.enabled() || !state_.model()) return;
  // Saved half a second after the last edit (or new result), not on every frame of a drag.
  // The camera is part of the session too: a move alone is saved as well.
  const OrbitCamera& c = viewport_.camera;
  const uint64_t camera = std::hash<std::string>{}(StrFormat("%.6g %.6g %.6g %.6g %.6g %.6g %.6g %d", c.target.x(),
                                                             c.target.y(), c.target.z(), c.distance, c.yaw, c.pitch,
                                                             static_cast<double>(state_.doc().plane),
                                                             c.orthographic ? 1 : 0));
  const uint64_t key = (state_.revision() * 2 + (has_current_result() ? 1 : 0)) ^ (camera * 0x9e3779b97f4a7c15ULL);
  if (!autosave_.Due(key, now)) return;
  const std::string error = autosave_.Saved(SaveScene(autosave_.path()));
  if (!error.empty()) SetMessage(error, true);
}

bool App::RestoreAutosave() {
  const std::optional<std::string> offer = autosave_.TakeOffer();
  if (!offer) return false;
  const std::string path = *offer;
  const std::string closed_by = Autosave::ClosedBy(path);
  if (!OpenScene(path).ok()) return false;  // the message says why; the file stays for a later look
  Autosave::Remove(path);
  SetSceneFile("");     // not the state folder: the session's own scene file is not known
  clean_revision_ = 0;  // what was restored is in no scene file but this session's autosave
  SetMessage(closed_by.empty() ? "restored the session that did not exit cleanly"
                               : "restored the session closed by " + closed_by,
             false);
  return true;
}

void App::SetSceneFile(const std::string& path) {
  browser_.state().set_scene_dir(path.empty() ? std::string() : fs::path(path).parent_path().string());
}

std::string App::restore_offer_closed_by() const {
  return autosave_.offer() ? Autosave::ClosedBy(*autosave_.offer()) : std::string();
}

bool App::has_unsaved_edits() const { return state_.model() && state_.revision() != clean_revision_; }

bool App::CloseBySignal(int signal_number) {
  if (!autosave_.enabled() || !has_unsaved_edits()) return false;  // Shutdown removes the autosave
  // The last edit may be younger than the autosave's half second.
  (void)SaveScene(autosave_.path());  // if it fails, the last autosave (if any) is still better than none
  return autosave_.KeepForSignal(FileExists(autosave_.path()), SignalName(signal_number));
}

void App::DiscardAutosave() {
  autosave_.DiscardOffer();
}

double App::MaxDisplayedSpeed() const {
  // The plots' figures when there is a result (the legend and the speed plot
  // agree), else the strokes' speed over 30 ms (a single mouse step says little).
  double v = 0.0;
  if (const ResultView* view = state_.view()) {
    // One point: exactly the speed plot's figures; several: every point's executed speed too.
    if (state_.doc().points.size() != 1 || view->speed_desired.empty()) {
      for (const auto& speeds : view->tip_speeds) {
        for (float s : speeds) v = std::max(v, static_cast<double>(s));
      }
    }
    for (const auto* series : {&view->speed_desired, &view->speed_executed}) {
      for (float s : *series) v = std::max(v, static_cast<double>(s));
    }
    return v;
  }
  constexpr double kWindow = 0.03;
  for (const MimicTarget& p : state_.doc().points) {
    const Sketch& s = p.stroke;
    size_t a = 0;
    for (size_t b = 1; b < s.size(); ++b) {
      while (a + 1 < b && s.t[b] - s.t[a + 1] >= kWindow) ++a;
      const double dt = s.t[b] - s.t[a];
      if (dt >= kWindow || (a == 0 && b + 1 == s.size() && dt > 0.0)) v = std::max(v, (s.x[b] - s.x[a]).norm() / dt);
    }
  }
  return v;
}

}  // namespace sketchmimic::ui
