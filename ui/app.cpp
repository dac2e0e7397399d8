#include "app.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "colors.hpp"
#include "io/file_util.hpp"
#include "io/path_io.hpp"
#include "io/robot_loader.hpp"
#include "io/scene_io.hpp"
#include "io/trajectory_io.hpp"
#include "render/gl.hpp"
#include "io/png_io.hpp"
#include "solve/profiles.hpp"
#include "robot/dynamics.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

namespace {

// Intersection of a ray with a plane; nullopt if parallel or behind.
std::optional<Eigen::Vector3d> RayPlane(const Ray& ray, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const double denom = normal.dot(ray.direction);
  if (std::abs(denom) < 1e-9) return std::nullopt;
  const double t = normal.dot(point - ray.origin) / denom;
  if (t <= 0.0) return std::nullopt;
  return ray.origin + t * ray.direction;
}

std::vector<float> SampleSpeeds(const Sketch& s) {
  std::vector<float> v(s.size(), 0.0f);
  for (size_t i = 0; i < s.size(); ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = std::min(s.size() - 1, i + 1);
    const double dt = s.t[b] - s.t[a];
    v[i] = dt > 0 ? static_cast<float>((s.x[b] - s.x[a]).norm() / dt) : 0.0f;
  }
  return v;
}

}  // namespace

App::App(AppOptions options) : options_(std::move(options)) {
  if (options_.robots_dir.empty()) options_.robots_dir = std::string(SKETCHMIMIC_SOURCE_DIR) + "/robots";
  if (options_.robot_path.empty()) options_.robot_path = options_.robots_dir + "/planar4.urdf";
}

App::~App() = default;

std::string App::Init() {
  const std::string err = renderer_.Init();
  if (!err.empty()) return err;
  marker_mesh_ = renderer_.Upload(MakeSphereMesh(1.0, 12, 24));
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(options_.robots_dir, ec)) {
    if (entry.path().extension() == ".urdf") robot_paths_.push_back(entry.path().string());
  }
  std::sort(robot_paths_.begin(), robot_paths_.end());
  for (const auto& entry : fs::directory_iterator(std::string(SKETCHMIMIC_SOURCE_DIR) + "/assets/scenes", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 11 && name.compare(name.size() - 11, 11, ".scene.json") == 0) {
      example_paths_.push_back(entry.path().string());
    }
  }
  std::sort(example_paths_.begin(), example_paths_.end());
  if (!options_.scene_path.empty()) {
    if (!OpenScene(options_.scene_path)) return message_;
    return {};
  }
  if (!OpenRobot(options_.robot_path)) return message_;
  // The built-in default: planar4's tip follows the example stroke.
  if (options_.default_sketch && model_->name == "planar4") {
    auto stroke = ReadSketchCsv(std::string(SKETCHMIMIC_SOURCE_DIR) + "/assets/sketches/planar4_loops.csv");
    const auto tip = model_->FindLink("tip");
    if (stroke.ok() && tip) {
      doc_.points.push_back(MimicPoint{*tip, Eigen::Vector3d::Zero(), 1.0, *stroke});
      doc_.active_point = 0;
      CommitEdit();
    }
  }
  return {};
}

void App::Shutdown() {
  worker_.Cancel();
  // A clean exit leaves no autosave behind: nothing to restore next time.
  if (autosave_) Autosave::Remove(autosave_->path());
  view_mesh_.Release(renderer_);
  renderer_.Release(marker_mesh_);
}

// [SECTION] Document and solving

void App::SetMessage(const std::string& text, bool error) {
  message_ = text;
  message_is_error_ = error;
}

bool App::OpenRobot(const std::string& urdf_path, bool keep_points) {
  RobotLoadOptions load;
  if (keep_points) load.limits_path = doc_.limits_path;
  auto loaded = LoadRobot(urdf_path, load);
  if (!loaded.ok()) {
    SetMessage(loaded.status().message(), true);
    return false;
  }
  worker_.Cancel();
  model_ = *loaded;
  data_ = std::make_unique<RobotData>(*model_);
  geometry_ = std::make_unique<RobotGeometry>(LoadRobotGeometry(*model_));
  view_mesh_.Upload(renderer_, *geometry_);
  q_ = model_->NeutralConfiguration();
  std::string warnings;
  for (const auto& w : model_->warnings) warnings += "warning: " + w + "\n";
  for (const auto& w : geometry_->warnings) warnings += "warning: " + w + "\n";
  SetMessage(warnings, false);
  if (!keep_points) {
    doc_.points.clear();
    doc_.active_point = -1;
    doc_.robot_path = urdf_path;
    view_.reset();
  }
  // A planar robot (all joint axes parallel) is viewed face on; others from a 3/4 view.
  (void)ForwardKinematics(*model_, *data_, q_);
  std::optional<Eigen::Vector3d> common_axis;
  bool planar = model_->nq() > 0;
  for (int b = 1; b < static_cast<int>(model_->bodies.size()); ++b) {
    const Eigen::Vector3d axis = data_->world_from_body[b].rotation * model_->bodies[b].axis;
    if (!common_axis) common_axis = axis;
    planar = planar && model_->bodies[b].type != JointType::kPrismatic && std::abs(axis.dot(*common_axis)) > 1 - 1e-9;
  }
  // Strokes for a planar robot are drawn in its plane by default.
  if (planar && !keep_points) {
    const Eigen::Vector3d a = common_axis->cwiseAbs();
    if (a.y() > 1 - 1e-9) doc_.plane = DrawingPlane::kXZ;
    if (a.z() > 1 - 1e-9) doc_.plane = DrawingPlane::kXY;
    if (a.x() > 1 - 1e-9) doc_.plane = DrawingPlane::kYZ;
  } else if (!keep_points) {
    doc_.plane = DrawingPlane::kFacingCamera;
  }
  if (planar && std::abs(common_axis->z()) < 0.9) {
    // Look along the axis, with +x to the right on screen when it can.
    Eigen::Vector3d f = *common_axis;
    if (f.y() < -1e-9 || (std::abs(f.y()) <= 1e-9 && f.x() > 0)) f = -f;
    camera_.yaw = std::atan2(-f.y(), -f.x());
    camera_.pitch = 0.12;
  } else {
    camera_.yaw = -2.2;
    camera_.pitch = 0.35;
  }
  FitView();
  ++targets_revision_;
  if (!keep_points) {
    ++revision_;
    undo_.Reset(doc_);
  }
  return true;
}

std::vector<SketchTarget> App::Targets() const {
  std::vector<SketchTarget> targets;
  for (const MimicPoint& p : doc_.points) {
    if (p.stroke.size() >= 2) targets.push_back(SketchTarget{RobotPoint{p.link, p.offset}, p.stroke, p.weight});
  }
  return targets;
}

void App::RequestSolve() {
  if (!model_) return;
  std::vector<SketchTarget> targets = Targets();
  submitted_revision_ = revision_;
  if (targets.empty()) {
    worker_.Cancel();
    awaiting_ = false;
    return;
  }
  SolveRequest request;
  request.revision = revision_;
  request.targets_revision = targets_revision_;
  request.model = model_;
  request.targets = std::move(targets);
  request.options.geometric.alpha = doc_.alpha;
  request.options.geometric.control_points = doc_.control_points;
  request.options.timing.beta = doc_.beta;
  request.options.timing.gamma = doc_.gamma;
  solve_error_.clear();
  awaiting_ = true;
  worker_.Submit(std::move(request));
}

bool App::solving() const { return awaiting_ || worker_.progress().busy.load(); }

void App::CancelSolve() {
  worker_.Cancel();
  if (awaiting_) solve_error_ = "solve cancelled";
  awaiting_ = false;
}

void App::WaitForSolve() {
  worker_.WaitIdle();
  DrainOutcomes();
}

void App::CommitEdit() {
  const Document& before = undo_.current();
  bool targets_changed = before.robot_path != doc_.robot_path || before.points.size() != doc_.points.size();
  for (size_t i = 0; !targets_changed && i < doc_.points.size(); ++i) {
    const MimicPoint &a = before.points[i], &b = doc_.points[i];
    targets_changed = a.link != b.link || a.offset != b.offset || a.weight != b.weight || a.stroke.t != b.stroke.t ||
                      a.stroke.x != b.stroke.x;
  }
  const bool weights_changed = before.alpha != doc_.alpha || before.beta != doc_.beta || before.gamma != doc_.gamma ||
                               before.control_points != doc_.control_points;
  if (!undo_.Commit(doc_)) return;
  if (targets_changed) ++targets_revision_;
  if (targets_changed || weights_changed) {
    ++revision_;
    result_stale_ = view_ != nullptr;
    if (doc_.DrawnPoints() == 0) {
      view_.reset();
      result_stale_ = false;
    }
    RequestSolve();
  }
}

void App::Undo() {
  if (!undo_.CanUndo()) return;
  const std::string robot = doc_.robot_path;
  doc_ = undo_.Undo();
  if (doc_.robot_path != robot) OpenRobot(doc_.robot_path, true);
  ++targets_revision_;
  ++revision_;
  result_stale_ = view_ != nullptr;
  RequestSolve();
}

void App::Redo() {
  if (!undo_.CanRedo()) return;
  const std::string robot = doc_.robot_path;
  doc_ = undo_.Redo();
  if (doc_.robot_path != robot) OpenRobot(doc_.robot_path, true);
  ++targets_revision_;
  ++revision_;
  result_stale_ = view_ != nullptr;
  RequestSolve();
}

void App::SetWeights(double alpha, double beta, double gamma, int control_points) {
  doc_.alpha = alpha;
  doc_.beta = beta;
  doc_.gamma = gamma;
  doc_.control_points = control_points;
  CommitEdit();
}

void App::DrainOutcomes() {
  while (auto outcome = worker_.Poll()) {
    if (outcome->revision != revision_) continue;  // superseded by a newer edit
    awaiting_ = false;
    if (outcome->result) {
      BuildView(std::move(*outcome->result), outcome->revision);
      result_stale_ = false;
      solve_error_.clear();
    } else if (outcome->status.code() == StatusCode::kCancelled) {
      solve_error_ = "solve cancelled";
    } else {
      solve_error_ = outcome->status.message();
    }
  }
}

void App::BuildView(SolveResult result, uint64_t revision) {
  auto view = std::make_unique<ResultView>();
  view->revision = revision;
  const Trajectory& tr = result.trajectory;
  RobotData data(*model_);
  const double duration = tr.duration();
  // Executed paths of the mimicked points and their speeds (200 Hz).
  const int samples = std::clamp(static_cast<int>(duration * 200.0), 2, 20000);
  Eigen::Matrix3Xd jac(3, model_->nq());
  for (const MimicPoint& p : doc_.points) {
    std::vector<Eigen::Vector3f> path;
    std::vector<float> speed;
    for (int k = 0; k <= samples; ++k) {
      const TrajectoryPoint tp = tr.At(duration * k / samples);
      (void)ForwardKinematics(*model_, data, tp.q);
      const RobotPoint rp{p.link, p.offset};
      path.push_back(PointPosition(*model_, data, rp).cast<float>());
      (void)PointJacobian(*model_, data, rp, jac);
      speed.push_back(static_cast<float>((jac * tp.qd).norm()));
    }
    view->tip_paths.push_back(std::move(path));
    view->tip_speeds.push_back(std::move(speed));
  }
  // Joint plots (100 Hz).
  const int plot_samples = std::clamp(static_cast<int>(duration * 100.0), 2, 5000);
  const int n = model_->nq();
  view->q.assign(n, {});
  view->qd.assign(n, {});
  view->tau.assign(n, {});
  Eigen::VectorXd tau(n);
  for (int k = 0; k <= plot_samples; ++k) {
    const double t = duration * k / plot_samples;
    const TrajectoryPoint tp = tr.At(t);
    view->t.push_back(static_cast<float>(t));
    if (model_->has_inertials) (void)InverseDynamics(*model_, data, tp.q, tp.qd, tp.qdd, tau);
    for (int j = 0; j < n; ++j) {
      view->q[j].push_back(static_cast<float>(tp.q[j]));
      view->qd[j].push_back(static_cast<float>(tp.qd[j]));
      view->tau[j].push_back(model_->has_inertials ? static_cast<float>(tau[j]) : 0.0f);
    }
  }
  // Tip speed along s for the active (or first drawn) point: desired vs executed.
  std::vector<SketchTarget> targets = Targets();
  int active = std::clamp(doc_.active_point, 0, static_cast<int>(doc_.points.size()) - 1);
  if (active >= 0 && doc_.points[active].stroke.size() < 2) active = -1;
  for (int i = 0; active < 0 && i < static_cast<int>(doc_.points.size()); ++i) {
    if (doc_.points[i].stroke.size() >= 2) active = i;
  }
  if (active >= 0) {
    std::vector<const Sketch*> sketches;
    std::vector<double> weights;
    int index_in_targets = 0;
    for (int i = 0; i < static_cast<int>(doc_.points.size()); ++i) {
      if (doc_.points[i].stroke.size() < 2) continue;
      if (i == active) index_in_targets = static_cast<int>(sketches.size());
      sketches.push_back(&doc_.points[i].stroke);
      weights.push_back(doc_.points[i].weight);
    }
    auto param = SketchParameterization::Create(sketches, weights);
    if (param.ok()) {
      const RobotPoint rp{doc_.points[active].link, doc_.points[active].offset};
      auto profile = PointSpeedProfile(*model_, *param, index_in_targets, rp, tr, 200);
      if (profile.ok()) {
        for (size_t k = 0; k < profile->s.size(); ++k) {
          view->s.push_back(static_cast<float>(profile->s[k]));
          view->speed_desired.push_back(static_cast<float>(profile->desired[k]));
          view->speed_executed.push_back(static_cast<float>(profile->executed[k]));
        }
      }
    }
  }
  view->result = std::move(result);
  const bool first = !view_;
  view_ = std::move(view);
  if (first || play_time_ > duration) play_time_ = 0.0;
  // Frame the motion once per robot, unless the user has moved the camera.
  if (first && !camera_moved_) FitView();
}

Eigen::VectorXd App::DisplayedConfiguration() const {
  if (view_) return view_->result.trajectory.At(play_time_).q;
  return q_;
}

bool App::PointWorld(int point, const RobotData& data, Eigen::Vector3d& out) const {
  if (point < 0 || point >= static_cast<int>(doc_.points.size())) return false;
  out = PointPosition(*model_, data, RobotPoint{doc_.points[point].link, doc_.points[point].offset});
  return true;
}

double App::MaxDisplayedSpeed() const {
  double v = 1e-6;
  for (const MimicPoint& p : doc_.points) {
    for (float s : SampleSpeeds(p.stroke)) v = std::max(v, static_cast<double>(s));
  }
  if (view_) {
    for (const auto& speeds : view_->tip_speeds) {
      for (float s : speeds) v = std::max(v, static_cast<double>(s));
    }
  }
  return v;
}

void App::SetPlayback(double time, bool playing) {
  play_time_ = std::max(0.0, time);
  if (view_) play_time_ = std::min(play_time_, view_->result.trajectory.duration());
  playing_ = playing;
}

void App::AdvancePlayback(double dt) {
  if (!view_ || !playing_) return;
  const double duration = view_->result.trajectory.duration();
  play_time_ += dt * play_speed_;
  if (play_time_ > duration + 0.75) {  // hold the last pose briefly
    play_time_ = loop_ ? 0.0 : duration;
    if (!loop_) playing_ = false;
  }
}

// [SECTION] Frame

void App::Layout(int width, int height) {
  sidebar_width_ = std::clamp(width / 4, 260, 360);
  viewport_x_ = std::min(sidebar_width_, width - 1);
  viewport_width_ = std::max(1, width - viewport_x_);
  plots_height_ = std::clamp(height / 4, 150, 240);
  // The 3D view sits above the plots when they are shown (GL's y is from the bottom).
  const int plots = (show_plots_ && view_) ? plots_height_ : 0;
  viewport_height_ = std::max(1, height - plots);
  viewport_y_ = plots;
  framebuffer_height_ = height;
}

void App::Frame(int width, int height, double now) {
  if (!autosave_ && !options_.state_dir.empty()) {
    // First frame: look for a session that did not exit cleanly.
    autosave_ = std::make_unique<Autosave>(options_.state_dir);
    std::string error;
    if (!autosave_->Prepare(error)) {
      SetMessage("autosave is off: " + error, true);
      autosave_ = std::make_unique<Autosave>("");
    } else {
      restore_offer_ = autosave_->FindOrphan();
      restore_popup_ = restore_offer_.has_value();
    }
  }
  Layout(width, height);
  const double dt = last_now_ < 0 ? 0.0 : std::clamp(now - last_now_, 0.0, 0.25);
  last_now_ = now;
  DrainOutcomes();
  AdvancePlayback(dt);
  PanelSidebar();
  OverlayViewport();
  browser_.Draw();
  PopupRestore();
  HandleViewportInput(now);
  MaybeAutosave(now);
}

std::string App::autosave_path() const { return autosave_ ? autosave_->path() : std::string(); }

void App::MaybeAutosave(double now) {
  if (!autosave_ || !autosave_->enabled() || !model_) return;
  // Saved half a second after the last edit (or new result), not on every frame of a drag.
  const uint64_t key = revision_ * 2 + (has_current_result() ? 1 : 0);
  if (key != autosave_key_seen_) {
    autosave_key_seen_ = key;
    autosave_changed_at_ = now;
  }
  if (key == autosave_key_saved_ || now - autosave_changed_at_ < 0.5) return;
  autosave_key_saved_ = key;
  const Status s = SaveScene(autosave_->path());
  if (!s.ok() && !autosave_error_shown_) {
    autosave_error_shown_ = true;
    SetMessage("autosave failed: " + s.message(), true);
  }
}

bool App::RestoreAutosave() {
  if (!restore_offer_) return false;
  const std::string path = *restore_offer_;
  restore_offer_.reset();
  restore_popup_ = false;
  if (!OpenScene(path)) return false;  // the message says why; the file stays for a later look
  Autosave::Remove(path);
  SetMessage("restored the session that did not exit cleanly", false);
  return true;
}

void App::DiscardAutosave() {
  if (restore_offer_) Autosave::Remove(*restore_offer_);
  restore_offer_.reset();
  restore_popup_ = false;
}

void App::FitView() {
  if (!model_) return;
  (void)ForwardKinematics(*model_, *data_, DisplayedConfiguration());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  const auto add = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& part : geometry_->parts) {
    const auto [mlo, mhi] = part.mesh->Bounds();
    const Transform pose = LinkPose(*model_, *data_, part.link) * part.link_from_part;
    for (int corner = 0; corner < 8; ++corner) {
      add(pose * Eigen::Vector3d((corner & 1) ? mhi.x() : mlo.x(), (corner & 2) ? mhi.y() : mlo.y(),
                                 (corner & 4) ? mhi.z() : mlo.z()));
    }
  }
  for (int l = 0; l < static_cast<int>(model_->links.size()); ++l) add(LinkPose(*model_, *data_, l).translation);
  for (const MimicPoint& p : doc_.points) {
    for (const auto& x : p.stroke.x) add(x);
  }
  if (view_) {
    // Also every pose of the result's motion (sampled).
    RobotData data(*model_);
    const Trajectory& tr = view_->result.trajectory;
    for (int k = 0; k <= 20; ++k) {
      (void)ForwardKinematics(*model_, data, tr.At(tr.duration() * k / 20).q);
      for (int l = 0; l < static_cast<int>(model_->links.size()); ++l) add(LinkPose(*model_, data, l).translation);
    }
  }
  camera_.Fit(0.5 * (lo + hi), std::max(0.1, 0.5 * (hi - lo).norm()));
  camera_moved_ = false;
  grid_z_ = std::min(0.0, lo.z());
}

std::optional<Eigen::Vector2d> App::LinkScreenPosition(const std::string& link) const {
  if (!model_) return std::nullopt;
  const auto index = model_->FindLink(link);
  if (!index) return std::nullopt;
  RobotData data(*model_);
  (void)ForwardKinematics(*model_, data, DisplayedConfiguration());
  const Eigen::Vector3d p = LinkPose(*model_, data, *index).translation;
  const Eigen::Vector3d s = camera_.Project(p, viewport_width_, viewport_height_);
  if (s.z() < -1.0 || s.z() > 1.0) return std::nullopt;
  return Eigen::Vector2d(s.x() + viewport_x_, s.y());
}

void App::HandleViewportInput(double now) {
  ImGuiIO& io = ImGui::GetIO();
  const double mx = io.MousePos.x - viewport_x_, my = io.MousePos.y;
  const bool inside = mx >= 0 && mx < viewport_width_ && my >= 0 && my < viewport_height_;
  const Ray ray = camera_.PixelRay(mx, my, viewport_width_, viewport_height_);
  if (!model_) return;
  (void)ForwardKinematics(*model_, *data_, DisplayedConfiguration());
  hover_link_ = -1;
  if (gesture_ == Gesture::kNone && !io.WantCaptureMouse && inside) {
    const auto hit = PickRobot(*model_, *data_, *geometry_, ray.origin, ray.direction);
    if (hit && model_->links[hit->link].body != 0) hover_link_ = hit->link;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyShift) {
      if (hit && model_->links[hit->link].body != 0) {
        // The paper's gesture: press on the robot picks the point, the drag is its stroke.
        if (add_point_mode_ || doc_.active_point < 0) {
          doc_.points.push_back(MimicPoint{hit->link, hit->link_offset, 1.0, Sketch{}});
          doc_.active_point = static_cast<int>(doc_.points.size()) - 1;
          add_point_mode_ = false;
        } else {
          MimicPoint& p = doc_.points[doc_.active_point];
          p.link = hit->link;
          p.offset = hit->link_offset;
        }
        plane_point_ = hit->world_point;
        switch (doc_.plane) {
          case DrawingPlane::kFacingCamera: plane_normal_ = -camera_.Forward(); break;
          case DrawingPlane::kXY: plane_normal_ = Eigen::Vector3d::UnitZ(); break;
          case DrawingPlane::kXZ: plane_normal_ = Eigen::Vector3d::UnitY(); break;
          case DrawingPlane::kYZ: plane_normal_ = Eigen::Vector3d::UnitX(); break;
        }
        live_stroke_ = Sketch{};
        live_stroke_.source = "stroke drawn in the editor";
        stroke_start_time_ = now;
        live_stroke_.t.push_back(0.0);
        live_stroke_.x.push_back(hit->world_point);
        gesture_ = Gesture::kDrawing;
        playing_ = false;
      } else {
        gesture_ = Gesture::kOrbit;
      }
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && io.KeyShift) {
      gesture_ = Gesture::kPan;
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
      gesture_ = Gesture::kOrbit;
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
      gesture_ = Gesture::kPan;
    }
    if (io.MouseWheel != 0.0f) camera_.Zoom(io.MouseWheel);
  }
  const ImVec2 d = io.MouseDelta;
  if (gesture_ == Gesture::kOrbit || gesture_ == Gesture::kPan || io.MouseWheel != 0.0f) camera_moved_ = true;
  switch (gesture_) {
    case Gesture::kOrbit:
      camera_.Orbit(d.x, d.y);
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right)) gesture_ = Gesture::kNone;
      break;
    case Gesture::kPan:
      camera_.Pan(d.x, d.y, viewport_height_);
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) gesture_ = Gesture::kNone;
      break;
    case Gesture::kDrawing: {
      if (const auto p = RayPlane(ray, plane_point_, plane_normal_)) {
        const double t = now - stroke_start_time_;
        if ((*p - live_stroke_.x.back()).norm() > 1e-9 && t > live_stroke_.t.back()) {
          live_stroke_.t.push_back(t);
          live_stroke_.x.push_back(*p);
        }
      }
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        gesture_ = Gesture::kNone;
        if (live_stroke_.size() >= 2 && live_stroke_.Length() > 1e-4) {
          doc_.points[doc_.active_point].stroke = live_stroke_;
        }
        live_stroke_ = Sketch{};
        playing_ = true;
        CommitEdit();
      }
      break;
    }
    case Gesture::kNone: break;
  }
  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home)) || ImGui::IsKeyPressed('F')) FitView();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space))) playing_ = !playing_;
    if (io.KeyCtrl && ImGui::IsKeyPressed('Z')) io.KeyShift ? Redo() : Undo();
    if (io.KeyCtrl && ImGui::IsKeyPressed('Y')) Redo();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) CancelSolve();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete)) && doc_.active_point >= 0) {
      doc_.points.erase(doc_.points.begin() + doc_.active_point);
      doc_.active_point = doc_.points.empty() ? -1 : 0;
      CommitEdit();
    }
  }
}

// [SECTION] Scene drawing

void App::RenderScene(int width, int height) {
  Layout(width, height);
  renderer_.BeginFrame(viewport_x_, viewport_y_, viewport_width_, viewport_height_, camera_);
  const double extent = std::max(2.0, camera_.distance);
  renderer_.DrawGrid(std::ceil(extent), extent > 8 ? 1.0 : 0.25, grid_z_);
  if (!model_) return;
  (void)ForwardKinematics(*model_, *data_, DisplayedConfiguration());
  view_mesh_.Draw(renderer_, *model_, *data_, 1.0f, hover_link_);
  const double vmax = MaxDisplayedSpeed();
  glDisable(GL_DEPTH_TEST);  // strokes and markers stay visible through the robot
  // Desired strokes, coloured by their own speed.
  for (size_t i = 0; i < doc_.points.size(); ++i) {
    const Sketch& s = doc_.points[i].stroke;
    if (s.size() < 2) continue;
    const std::vector<float> speeds = SampleSpeeds(s);
    std::vector<LinePoint> line;
    for (size_t k = 0; k < s.size(); ++k) line.push_back({s.x[k].cast<float>(), SpeedColor(speeds[k] / vmax)});
    renderer_.DrawPolyline(line, static_cast<int>(i) == doc_.active_point ? 4.0f : 3.0f);
  }
  if (live_stroke_.size() >= 2) {
    const std::vector<float> speeds = SampleSpeeds(live_stroke_);
    std::vector<LinePoint> line;
    for (size_t k = 0; k < live_stroke_.size(); ++k) {
      line.push_back({live_stroke_.x[k].cast<float>(), SpeedColor(speeds[k] / vmax)});
    }
    renderer_.DrawPolyline(line, 4.0f);
  }
  // Executed paths (thinner, translucent; dimmer while stale).
  if (view_) {
    const float alpha = result_stale_ ? 0.35f : 0.85f;
    for (size_t i = 0; i < view_->tip_paths.size(); ++i) {
      std::vector<LinePoint> line;
      for (size_t k = 0; k < view_->tip_paths[i].size(); ++k) {
        line.push_back({view_->tip_paths[i][k], SpeedColor(view_->tip_speeds[i][k] / vmax, alpha)});
      }
      renderer_.DrawPolyline(line, 1.8f);
    }
  }
  // Markers: mimicked points on the robot, and ghosts on the sketches at the sketch's own timing.
  const float scale = static_cast<float>(0.012 * camera_.distance);
  for (size_t i = 0; i < doc_.points.size(); ++i) {
    Eigen::Vector3d w;
    if (!PointWorld(static_cast<int>(i), *data_, w)) continue;
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topLeftCorner<3, 3>() *= scale;
    m.topRightCorner<3, 1>() = w.cast<float>();
    renderer_.DrawMesh(marker_mesh_, m, PointColor(static_cast<int>(i)));
    const Sketch& s = doc_.points[i].stroke;
    if (s.size() >= 2 && view_) {
      const Eigen::Vector3d ghost = s.PositionAt(s.t.front() + std::min(play_time_, s.duration()));
      m.topLeftCorner<3, 3>() = Eigen::Matrix3f::Identity() * scale * 0.8f;
      m.topRightCorner<3, 1>() = ghost.cast<float>();
      Eigen::Vector4f c = PointColor(static_cast<int>(i));
      c.w() = 0.55f;
      renderer_.DrawMesh(marker_mesh_, m, c);
    }
  }
  glEnable(GL_DEPTH_TEST);
}

void App::AfterRender(int width, int height) {
  if (screenshot_path_.empty()) return;
  const Status status = WritePng(screenshot_path_, width, height, ReadPixels(width, height));
  screenshot_error_ = status.ok() ? "" : status.message();
  if (!status.ok()) SetMessage(status.message(), true);
  screenshot_path_.clear();
}

// [SECTION] Files

Status App::ExportTrajectory(const std::string& path, const std::string& format_name) {
  if (!view_ || result_stale_) return InvalidInput("no current result to export (solve first)");
  auto format = ParseTrajectoryFormat(format_name);
  if (!format.ok()) return format.status();
  if (!view_->result.metrics.feasible) {
    return Status(StatusCode::kInfeasible, "the result breaks a limit at 1 kHz; not exported");
  }
  auto sampled = SampleTrajectory(*model_, view_->result.trajectory, 250.0);
  if (!sampled.ok()) return sampled.status();
  sampled->header_notes.push_back("sketchmimic trajectory for robot '" + model_->name + "' (editor export)");
  return WriteTrajectory(path, *sampled, *format);
}

Status App::AddPoint(const std::string& link, const Eigen::Vector3d& offset) {
  const auto index = model_ ? model_->FindLink(link) : std::nullopt;
  if (!index) return InvalidInput("robot has no link '" + link + "'");
  if (model_->links[*index].body == 0) return InvalidInput("link '" + link + "' is fixed to the robot's base");
  doc_.points.push_back(MimicPoint{*index, offset, 1.0, Sketch{}});
  doc_.active_point = static_cast<int>(doc_.points.size()) - 1;
  CommitEdit();
  return Status::Ok();
}

Status App::ImportSketch(const std::string& path) {
  auto sketch = ReadSketchCsv(path);
  if (!sketch.ok()) return sketch.status();
  if (doc_.active_point < 0) return InvalidInput("pick a point on the robot first");
  doc_.points[doc_.active_point].stroke = *sketch;
  CommitEdit();
  return Status::Ok();
}

Status App::ExportPath(const std::string& path) {
  if (!view_ || result_stale_) return InvalidInput("no current result to export (solve first)");
  return WritePathJson(path, view_->result.trajectory.path, model_->DofNames());
}

Status App::SaveScene(const std::string& path) {
  SceneFile scene;
  std::error_code ec;
  const fs::path base = fs::absolute(fs::path(path).parent_path(), ec);
  const auto relative = [&](const std::string& p) {
    if (p.empty()) return p;
    const fs::path rel = fs::relative(fs::absolute(p, ec), base, ec);
    return ec || rel.empty() ? fs::absolute(p, ec).string() : rel.string();
  };
  scene.robot = relative(doc_.robot_path);
  scene.limits = relative(doc_.limits_path);
  for (const MimicPoint& p : doc_.points) {
    scene.points.push_back(ScenePoint{model_->links[p.link].name, p.offset, p.weight, p.stroke});
  }
  scene.alpha = doc_.alpha;
  scene.beta = doc_.beta;
  scene.gamma = doc_.gamma;
  scene.control_points = doc_.control_points;
  scene.camera = SceneCamera{camera_.target, camera_.distance, camera_.yaw, camera_.pitch};
  scene.joints.assign(q_.data(), q_.data() + q_.size());
  if (view_ && !result_stale_) {
    scene.result = MakeSceneResult(model_->DofNames(), view_->result.trajectory);
  }
  return WriteSceneFile(path, scene);
}

bool App::OpenScene(const std::string& path) {
  auto scene = ReadSceneFile(path);
  if (!scene.ok()) {
    SetMessage(scene.status().message(), true);
    return false;
  }
  // Validate against the robot before touching the current document.
  RobotLoadOptions load;
  load.limits_path = scene->limits_resolved;
  auto robot = LoadRobot(scene->robot_resolved, load);
  if (!robot.ok()) {
    SetMessage(path + ": " + robot.status().message(), true);
    return false;
  }
  for (const ScenePoint& p : scene->points) {
    if (!(*robot)->FindLink(p.link)) {
      SetMessage(path + ": point on unknown link '" + p.link + "'", true);
      return false;
    }
  }
  ApplyScene(*scene);
  return true;
}

void App::ApplyScene(const SceneFile& scene) {
  doc_.limits_path = scene.limits_resolved;
  OpenRobot(scene.robot_resolved, true);
  doc_.robot_path = scene.robot_resolved;
  doc_.points.clear();
  for (const ScenePoint& p : scene.points) {
    doc_.points.push_back(MimicPoint{*model_->FindLink(p.link), p.offset, p.weight, p.sketch});
  }
  doc_.active_point = doc_.points.empty() ? -1 : 0;
  doc_.alpha = scene.alpha;
  doc_.beta = scene.beta;
  doc_.gamma = scene.gamma;
  doc_.control_points = scene.control_points;
  if (static_cast<int>(scene.joints.size()) == model_->nq()) q_ = Eigen::Map<const Eigen::VectorXd>(scene.joints.data(), model_->nq());
  if (scene.camera) {
    camera_.target = scene.camera->target;
    camera_.distance = scene.camera->distance;
    camera_.yaw = scene.camera->yaw;
    camera_.pitch = scene.camera->pitch;
  } else {
    FitView();
  }
  undo_.Reset(doc_);
  ++targets_revision_;
  ++revision_;
  view_.reset();
  result_stale_ = false;
  bool restored = false;
  if (scene.result && static_cast<int>(scene.result->joints.size()) == model_->nq()) {
    // Restore the saved result as current (no re-solve), checked against today's limits.
    auto basis = BSplineBasis::Create(scene.result->knots);
    if (basis.ok() && static_cast<int>(scene.result->control_points.size()) == basis->num_control_points()) {
      JointPath path{*basis, Eigen::MatrixXd(basis->num_control_points(), model_->nq())};
      bool ok = true;
      for (int i = 0; i < path.control_points.rows() && ok; ++i) {
        ok = static_cast<int>(scene.result->control_points[i].size()) == model_->nq();
        for (int j = 0; ok && j < model_->nq(); ++j) path.control_points(i, j) = scene.result->control_points[i][j];
      }
      auto solver = SketchSolver::Create(model_, Targets());
      if (ok && solver.ok()) {
        SolveResult r;
        r.trajectory = Trajectory{path, TimeScaling(scene.result->scaling)};
        r.metrics = ComputeMetrics(*model_, (*solver)->path_targets(), (*solver)->parameterization(), r.trajectory,
                                   true, 1e-3);
        BuildView(std::move(r), revision_);
        submitted_revision_ = revision_;
        restored = true;
      }
    }
  }
  if (!restored) RequestSolve();
}

}  // namespace sketchmimic::ui
