#include "viewport/viewport.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/kinematics.hpp"
#include "sketch/stroke_edit.hpp"

namespace sketchmimic::ui {

Eigen::Vector3d PlaneNormal(DrawingPlane plane, const OrbitCamera& camera) {
  switch (plane) {
    case DrawingPlane::kXY: return Eigen::Vector3d::UnitZ();
    case DrawingPlane::kXZ: return Eigen::Vector3d::UnitY();
    case DrawingPlane::kYZ: return Eigen::Vector3d::UnitX();
    case DrawingPlane::kFacingCamera: break;
  }
  return -camera.Forward();
}

std::optional<Eigen::Vector3d> RayPlane(const Ray& ray, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const double denom = normal.dot(ray.direction);
  if (std::abs(denom) < 1e-9) return std::nullopt;
  const double t = normal.dot(point - ray.origin) / denom;
  if (t <= 0.0) return std::nullopt;
  return ray.origin + t * ray.direction;
}

void Viewport::HandleMouse(EditorState& state, const RobotData& data, Playback& playback, double now,
                           bool& add_point_mode, const std::vector<InputQueue::PointerSample>& samples) {
  ImGuiIO& io = ImGui::GetIO();
  const double mx = io.MousePos.x - x_, my = io.MousePos.y;
  const bool inside = mx >= 0 && mx < width_ && my >= 0 && my < height_;
  const Ray ray = camera.PixelRay(mx, my, width_, height_);
  const RobotModel* model = state.model();
  hover_link_ = -1;
  if (!model || !state.robot().geometry) return;
  if (gesture_ == Gesture::kNone && !io.WantCaptureMouse && inside) {
    const auto hit = PickRobot(*model, data, *state.robot().geometry, ray.origin, ray.direction);
    const bool on_robot = hit && model->links()[hit->link].body != 0;
    if (on_robot) hover_link_ = hit->link;
    const int near_sample = edit_stroke ? NearestStrokeSample(state, mx, my) : -1;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyShift && near_sample >= 0) {
      // Grab the stroke: the plane through the sample, as the stroke was drawn.
      const Document& doc = state.doc();
      edit_original_ = doc.points[doc.active_point].stroke;
      grabbed_ = near_sample;
      grab_point_ = edit_original_.x[near_sample];
      plane_point_ = grab_point_;
      plane_normal_ = PlaneNormal(doc.plane, camera);
      gesture_ = Gesture::kEditing;
      playback.playing = false;
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyShift &&
               ObstacleUnderRay(state, ray, on_robot ? hit->distance : std::numeric_limits<double>::infinity()) >= 0 &&
               (add_point_mode || NearestPointMarker(state, data, mx, my) < 0)) {
      // An obstacle in front of the robot (and not under a point's marker) is dragged.
      StartObstacleDrag(state, ObstacleUnderRay(state, ray, std::numeric_limits<double>::infinity()), ray);
      playback.playing = false;
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyShift) {
      const int near_point = add_point_mode ? -1 : NearestPointMarker(state, data, mx, my);
      if (near_point >= 0 || on_robot) {
        // The stroke starts when the button went down (the window's report),
        // and the frame's moves after it are its first samples.
        double pressed_at = now;
        for (const InputQueue::PointerSample& s : samples) {
          if (s.press == ImGuiMouseButton_Left) {
            pressed_at = std::min(now, s.time);
            break;
          }
        }
        if (near_point >= 0) {
          // A press on (or beside) a point's marker redraws that point, even
          // where the ray hits the link under it or misses a thin one.
          Document& doc = state.edit();
          doc.active_point = near_point;
          const RobotPoint p = doc.points[near_point].point;
          StartStroke(state, p.link, PointPosition(*model, data, p), p.offset, pressed_at, add_point_mode);
        } else {
          StartStroke(state, hit->link, hit->world_point, hit->link_offset, pressed_at, add_point_mode);
        }
        playback.playing = false;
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
    if (io.MouseWheel != 0.0f) camera.Zoom(io.MouseWheel);
  }
  if (gesture_ == Gesture::kOrbit || gesture_ == Gesture::kPan || io.MouseWheel != 0.0f) camera_moved_ = true;
  // The frame's own sample (the pointer where it is now) only in frames
  // without reported moves: GLFW's cursor position is the server's current
  // one, ahead of the moves still queued, and a sample of it at `now` would
  // put the stroke ahead of them (and drop them: time must increase).
  frame_sample_ = samples.empty();
  if (gesture_ == Gesture::kDrawing) {
    for (const InputQueue::PointerSample& s : samples) {
      if (s.press < 0 && s.time <= now) AddStrokeSample(camera.PixelRay(s.x - x_, s.y, width_, height_), s.time);
    }
  }
  ContinueGesture(state, ray, playback, now);
}

// The index i < n whose world position at(i) is within `reach` pixels of
// (mx, my) on screen, the nearest; -1: none.
template <typename At>
int Viewport::NearestOnScreen(int n, const At& at, double mx, double my, double reach) const {
  int best = -1;
  double best_d = reach * reach;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = camera.Project(at(i), width_, height_);
    if (p.z() < -1.0 || p.z() > 1.0) continue;
    const double d = (p.x() - mx) * (p.x() - mx) + (p.y() - my) * (p.y() - my);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

int Viewport::NearestPointMarker(const EditorState& state, const RobotData& data, double mx, double my) const {
  const Document& doc = state.doc();
  const RobotModel* model = state.model();
  if (!model) return -1;
  const int links = static_cast<int>(model->links().size());
  constexpr double kReach = 9.0;  // px: about the marker's size on screen
  const auto at = [&](int i) {
    const RobotPoint& p = doc.points[i].point;
    // A point on no link of this robot is nowhere on screen (NaN is never near).
    return p.link >= 0 && p.link < links ? PointPosition(*model, data, p)
                                         : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  };
  return NearestOnScreen(static_cast<int>(doc.points.size()), at, mx, my, kReach);
}

int Viewport::NearestStrokeSample(const EditorState& state, double mx, double my) const {
  const Document& doc = state.doc();
  if (doc.active_point < 0 || doc.active_point >= static_cast<int>(doc.points.size())) return -1;
  const Sketch& s = doc.points[doc.active_point].stroke;
  constexpr double kReach = 10.0;  // px
  return NearestOnScreen(static_cast<int>(s.size()), [&](int k) { return s.x[k]; }, mx, my, kReach);
}

void Viewport::ContinueEdit(EditorState& state, const Ray& ray) {
  Document& doc = state.edit();
  if (doc.active_point < 0 || doc.active_point >= static_cast<int>(doc.points.size())) {
    gesture_ = Gesture::kNone;
    return;
  }
  if (const auto p = RayPlane(ray, plane_point_, plane_normal_)) {
    doc.points[doc.active_point].stroke = MoveStrokeSamples(edit_original_, grabbed_, *p - grab_point_, falloff);
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    gesture_ = Gesture::kNone;
    grabbed_ = -1;
    const bool moved = !(doc.points[doc.active_point].stroke == edit_original_);
    if (moved) state.CommitStrokeEdit();
  }
}

void Viewport::AddStrokeSample(const Ray& ray, double time) {
  const auto p = RayPlane(ray, plane_point_, plane_normal_);
  if (!p) return;
  const double t = time - stroke_start_time_;
  if ((*p - live_stroke_.x.back()).norm() > 1e-9 && t > live_stroke_.t.back()) {
    live_stroke_.t.push_back(t);
    live_stroke_.x.push_back(*p);
  }
}

// The paper's gesture: the press on the robot picks the point, the drag is its stroke.
void Viewport::StartStroke(EditorState& state, int link, const Eigen::Vector3d& world, const Eigen::Vector3d& offset,
                           double now, bool& add_point_mode) {
  Document& doc = state.edit();
  if (add_point_mode || doc.active_point < 0) {
    doc.points.push_back(MimicTarget{RobotPoint{link, offset}, Sketch{}, 1.0});
    doc.active_point = static_cast<int>(doc.points.size()) - 1;
    add_point_mode = false;
  } else {
    doc.points[doc.active_point].point = RobotPoint{link, offset};
  }
  plane_point_ = world;
  plane_normal_ = PlaneNormal(doc.plane, camera);
  live_stroke_ = Sketch{};
  live_stroke_.source = "stroke drawn in the editor";
  stroke_start_time_ = now;
  live_stroke_.t.push_back(0.0);
  live_stroke_.x.push_back(world);
  gesture_ = Gesture::kDrawing;
  state.BeginDrawing();
}

void Viewport::ContinueGesture(EditorState& state, const Ray& ray, Playback& playback, double now) {
  const ImVec2 d = ImGui::GetIO().MouseDelta;
  switch (gesture_) {
    case Gesture::kOrbit:
      camera.Orbit(d.x, d.y);
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
        gesture_ = Gesture::kNone;
      }
      break;
    case Gesture::kPan:
      camera.Pan(d.x, d.y, height_);
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
        gesture_ = Gesture::kNone;
      }
      break;
    case Gesture::kDrawing: {
      if (frame_sample_) AddStrokeSample(ray, now);
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        gesture_ = Gesture::kNone;
        Document& doc = state.edit();
        if (live_stroke_.size() >= 2 && live_stroke_.Length() > 1e-4) doc.SetStroke(doc.active_point, live_stroke_);
        live_stroke_ = Sketch{};
        playback.playing = true;
        state.CommitEdit();
      }
      break;
    }
    case Gesture::kEditing: ContinueEdit(state, ray); break;
    case Gesture::kObstacle: ContinueObstacleDrag(state, ray); break;
    case Gesture::kNone: break;
  }
}

void Viewport::Fit(const EditorState& state, const RobotData& data) {
  const RobotModel* model = state.model();
  if (!model || !state.robot().geometry) return;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  const auto add = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& part : state.robot().geometry->parts) {
    const auto [mlo, mhi] = part.mesh->Bounds();
    const Transform pose = LinkPose(*model, data, part.link) * part.link_from_part;
    for (int corner = 0; corner < 8; ++corner) {
      add(pose * Eigen::Vector3d((corner & 1) ? mhi.x() : mlo.x(), (corner & 2) ? mhi.y() : mlo.y(),
                                 (corner & 4) ? mhi.z() : mlo.z()));
    }
  }
  for (int l = 0; l < static_cast<int>(model->links().size()); ++l) add(LinkPose(*model, data, l).translation);
  for (const MimicTarget& p : state.doc().points) {
    for (const auto& x : p.stroke.x) add(x);
  }
  if (const ResultView* view = state.view()) {
    for (const Eigen::Vector3d& p : view->link_positions) add(p);  // every pose of the motion (sampled)
  }
  constexpr double kRoomToSketch = 1.3;  // the frame leaves space around the robot to draw in
  camera.Fit(0.5 * (lo + hi), kRoomToSketch * std::max(0.1, 0.5 * (hi - lo).norm()));
  camera_moved_ = false;
  grid_z_ = std::min(0.0, lo.z());
}

void Viewport::Restore(const OrbitCamera& saved, const EditorState& state, const RobotData& data) {
  Fit(state, data);
  camera.target = saved.target;
  camera.distance = saved.distance;
  camera.yaw = saved.yaw;
  camera.pitch = saved.pitch;
  camera.orthographic = saved.orthographic;
  camera_moved_ = true;
}

bool Viewport::ViewFrom(Preset preset, DrawingPlane plane) {
  if (preset == Preset::kPlane) {
    switch (plane) {
      case DrawingPlane::kFacingCamera: return false;
      case DrawingPlane::kXY: preset = Preset::kTop; break;
      case DrawingPlane::kXZ: preset = Preset::kFront; break;
      case DrawingPlane::kYZ: preset = Preset::kSide; break;
    }
  }
  switch (preset) {
    case Preset::kFront: camera.LookAlong(Eigen::Vector3d::UnitY()); break;
    case Preset::kSide: camera.LookAlong(-Eigen::Vector3d::UnitX()); break;
    case Preset::kTop:
      camera.yaw = -1.5707963267948966;  // +x to the right, +y up on screen
      camera.pitch = 1.5707;
      break;
    case Preset::kPlane: break;
  }
  camera_moved_ = true;
  return true;
}

DrawingPlane Viewport::LookAt(const RobotModel& model, RobotData& data) {
  // A planar robot (all joint axes parallel) is viewed face on; others from a 3/4 view.
  PoseBodies(model, data, model.NeutralConfiguration());
  std::optional<Eigen::Vector3d> common_axis;
  bool planar = model.nq() > 0;
  for (int b = 1; b < static_cast<int>(model.bodies().size()); ++b) {
    const Eigen::Vector3d axis = data.world_from_body[b].rotation * model.bodies()[b].axis;
    if (!common_axis) common_axis = axis;
    planar = planar && model.bodies()[b].type != JointType::kPrismatic && std::abs(axis.dot(*common_axis)) > 1 - 1e-9;
  }
  DrawingPlane plane = DrawingPlane::kFacingCamera;
  // Strokes for a planar robot are drawn in its plane.
  if (planar) {
    const Eigen::Vector3d a = common_axis->cwiseAbs();
    if (a.y() > 1 - 1e-9) plane = DrawingPlane::kXZ;
    if (a.z() > 1 - 1e-9) plane = DrawingPlane::kXY;
    if (a.x() > 1 - 1e-9) plane = DrawingPlane::kYZ;
  }
  if (planar && std::abs(common_axis->z()) < 0.9) {
    // Look along the axis, with +x to the right on screen when it can.
    Eigen::Vector3d f = *common_axis;
    if (f.y() < -1e-9 || (std::abs(f.y()) <= 1e-9 && f.x() > 0)) f = -f;
    camera.yaw = std::atan2(-f.y(), -f.x());
    camera.pitch = 0.12;
  } else {
    camera.yaw = -2.2;
    camera.pitch = 0.35;
  }
  return plane;
}

std::optional<Eigen::Vector2d> Viewport::Project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d s = camera.Project(world, width_, height_);
  if (s.z() < -1.0 || s.z() > 1.0) return std::nullopt;
  return Eigen::Vector2d(s.x() + x_, s.y());
}

}  // namespace sketchmimic::ui
