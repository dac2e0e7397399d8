// Drawing the 3D scene: the robot at the displayed pose, the strokes coloured
// by their own speed, the executed paths, and the point markers with their
// ghosts on the strokes at the sketch's own timing.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/app.hpp"
#include "core/text.hpp"
#include "panels/colors.hpp"
#include "io/png_io.hpp"
#include "render/gl.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

namespace {

std::vector<float> SampleSpeeds(const Sketch& s) {
  std::vector<float> v(s.size(), 0.0f);
  for (size_t i = 0; i < s.size(); ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = std::min(s.size() - 1, i + 1);
    const double dt = s.t[b] - s.t[a];
    v[i] = dt > 0 ? static_cast<float>((s.x[b] - s.x[a]).norm() / dt) : 0.0f;
  }
  return v;
}

// Out of reach: the stroke's samples beyond the point's reach shell.
const Eigen::Vector4f kOutOfReach(0.9f, 0.25f, 0.85f, 1.0f);

std::vector<LinePoint> SpeedLine(const Sketch& s, double vmax, float alpha = 1.0f, const ReachShell* shell = nullptr) {
  const std::vector<float> speeds = SampleSpeeds(s);
  std::vector<LinePoint> line;
  for (size_t k = 0; k < s.size(); ++k) {
    Eigen::Vector4f color = SpeedColor(speeds[k] / vmax, alpha);
    if (shell && !shell->Contains(s.x[k])) color = Eigen::Vector4f(kOutOfReach.x(), kOutOfReach.y(), kOutOfReach.z(), alpha);
    line.push_back({s.x[k].cast<float>(), color});
  }
  return line;
}

}  // namespace

void App::RenderScene(int width, int height) {
  SyncRobot();  // the GPU meshes always belong to the robot drawn
  Layout(width, height);
  const int below = ((view_.show_plots && state_.view()) ? plots_height_ : 0) + timeline_height_;  // GL's y is from the bottom
  renderer_.BeginFrame(viewport_.x(), below, viewport_.width(), viewport_.height(), viewport_.camera);
  const double extent = std::max(2.0, viewport_.camera.distance);
  renderer_.DrawGrid(std::ceil(extent), extent > 8 ? 1.0 : 0.25, viewport_.grid_z());
  const RobotModel* model = state_.model();
  if (!model) return;
  const RobotData& data = ShownPose();
  drawn_bodies_ = data.world_from_body;
  drawn_model_ = model;
  robot_view_.Draw(renderer_, *model, data, display_pose_.Touching(state_.collision_world()), 1.0f,
                   viewport_.hover_link());
  DrawOnionSkin(*model);
  DrawComparedTake(*model);
  DrawReplayGhost(*model);
  DrawObstacles();
  const double vmax = std::max(1e-6, MaxDisplayedSpeed());
  const Document& doc = state_.doc();
  const ResultView* view = state_.view();
  glDisable(GL_DEPTH_TEST);  // strokes and markers stay visible through the robot
  // Coloured by binding limit, the executed path is what matters: the strokes recede.
  const bool by_binding_shown = view && view_.color_by_binding && !view->tip_binding.empty();
  // Strokes (tinted where they leave the point's reach), and the reach shell's
  // cut by the drawing plane while one is drawn.
  for (size_t i = 0; i < doc.points.size(); ++i) {
    if (!doc.points[i].drawn()) continue;
    renderer_.DrawPolyline(SpeedLine(doc.points[i].stroke, vmax, by_binding_shown ? 0.25f : 1.0f,
                                     reach_.Of(state_.robot().model, doc.points[i].point)),
                           static_cast<int>(i) == doc.active_point ? 4.0f : 3.0f);
  }
  if (viewport_.drawing() && doc.active_point >= 0) DrawReachShell(*model);
  if (viewport_.live_stroke().size() >= 2 && doc.active_point >= 0) {
    renderer_.DrawPolyline(SpeedLine(viewport_.live_stroke(), vmax, 1.0f, reach_.Of(state_.robot().model, doc.points[doc.active_point].point)),
                           4.0f);
  }
  // Executed paths (thinner, translucent; dimmer while out of date).
  if (view) {
    const float alpha = has_current_result() ? 0.85f : 0.35f;
    for (size_t i = 0; i < view->tip_paths.size(); ++i) {
      std::vector<LinePoint> line;
      const bool by_binding = view_.color_by_binding && i < view->tip_binding.size();
      for (size_t k = 0; k < view->tip_paths[i].size(); ++k) {
        line.push_back({view->tip_paths[i][k], by_binding ? BindingColor(view->tip_binding[i][k], alpha)
                                                          : SpeedColor(view->tip_speeds[i][k] / vmax, alpha)});
      }
      renderer_.DrawPolyline(line, by_binding ? 3.5f : 1.8f);
    }
  }
  // Markers on the robot, and ghosts on the strokes at the sketch's own timing.
  const float scale = static_cast<float>(0.012 * viewport_.camera.distance);
  // While a stroke is drawn, the others play back at their own timing beside
  // it (the shared timeline: a second take is drawn against the first).
  const bool drawing = viewport_.drawing() && !viewport_.live_stroke().t.empty();
  const double shown = drawing ? viewport_.live_stroke().t.back()
                               : view ? playback_.Shown(view->result.trajectory.duration()) : 0.0;
  for (size_t i = 0; i < doc.points.size(); ++i) {
    const Eigen::Vector3d w = PointPosition(*model, data, doc.points[i].point);
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topLeftCorner<3, 3>() *= scale;
    m.topRightCorner<3, 1>() = w.cast<float>();
    renderer_.DrawMesh(marker_mesh_, m, PointColor(static_cast<int>(i)));
    const Sketch& s = doc.points[i].stroke;
    const bool redrawn = drawing && static_cast<int>(i) == doc.active_point;
    if (s.size() >= 2 && (view || drawing) && !redrawn) {
      const Eigen::Vector3d ghost = s.PositionAt(s.t.front() + std::min(shown, s.duration()));
      m.topLeftCorner<3, 3>() = Eigen::Matrix3f::Identity() * scale * 0.8f;
      m.topRightCorner<3, 1>() = ghost.cast<float>();
      Eigen::Vector4f c = PointColor(static_cast<int>(i));
      c.w() = 0.55f;
      renderer_.DrawMesh(marker_mesh_, m, c);
    }
  }
  DrawStance(*model, data, shown);
  // Pose pins: a small white marker on each pinned sample (green or red once
  // the result says it is met or missed).
  for (int i = 0; i < static_cast<int>(doc.pins.size()); ++i) {
    const PosePin& pin = doc.pins[i];
    if (pin.target < 0 || pin.target >= static_cast<int>(doc.points.size())) continue;
    const Sketch& s = doc.points[pin.target].stroke;
    if (pin.sample < 0 || pin.sample >= static_cast<int>(s.size())) continue;
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topLeftCorner<3, 3>() *= scale * 0.6f;
    m.topRightCorner<3, 1>() = s.x[pin.sample].cast<float>();
    const PinOutcome* o = state_.PinResult(i);
    const Eigen::Vector4f c = !o ? Eigen::Vector4f(0.95f, 0.95f, 0.95f, 1.0f)
                              : o->met() ? Eigen::Vector4f(0.45f, 0.9f, 0.5f, 1.0f) : Eigen::Vector4f(1.0f, 0.35f, 0.3f, 1.0f);
    renderer_.DrawMesh(marker_mesh_, m, c);
  }
  glEnable(GL_DEPTH_TEST);
}

// The workspace envelope in the drawing plane: where the point can go at all.
void App::DrawReachShell(const RobotModel& model) {
  const ReachShell* shell = reach_.Of(state_.robot().model, state_.doc().points[state_.doc().active_point].point);
  if (!shell) return;
  // The plane stays put while a stroke is drawn: cut once per stroke, not per frame.
  ReachCut& cut = reach_cut_;
  if (cut.shell != shell || cut.point != viewport_.plane_point() || cut.normal != viewport_.plane_normal()) {
    cut = {shell, viewport_.plane_point(), viewport_.plane_normal(), {}};
    for (const Eigen::Vector3d& p : shell->PlaneCut(cut.point, cut.normal)) {
      cut.line.push_back({p.cast<float>(), Eigen::Vector4f(0.55f, 0.85f, 1.0f, 0.55f)});
    }
    if (!cut.line.empty()) cut.line.push_back(cut.line.front());
  }
  if (cut.line.size() >= 4) renderer_.DrawPolyline(cut.line, 1.5f);
}

// Onion skin: the robot ghosted at evenly spaced times of the motion, start
// and end included, drawn after the solid robot without writing depth.
void App::DrawOnionSkin(const RobotModel& model) {
  const ResultView* view = state_.view();
  if (!view_.onion_skin || !view || view_.onion_poses < 2 || view->poses.empty()) return;
  const double duration = view->result.trajectory.duration();
  RobotData ghost(model);
  glDepthMask(GL_FALSE);
  for (int k = 0; k < view_.onion_poses; ++k) {
    view->poses.At(duration * k / (view_.onion_poses - 1), ghost);  // the worker's poses
    robot_view_.Draw(renderer_, model, ghost, 0.18f, -1);
  }
  glDepthMask(GL_TRUE);
}

// A compared take (the Takes panel): its robot ghosted at the playhead's
// time (held at its last pose once it ends) and its path, drawn violet.
void App::DrawComparedTake(const RobotModel& model) {
  const ResultView* other = state_.compare_view();
  const ResultView* view = state_.view();
  if (!other || other->poses.empty()) return;
  const double t = view ? playback_.Shown(view->result.trajectory.duration()) : 0.0;
  RobotData ghost(model);
  other->poses.At(std::min(t, other->result.trajectory.duration()), ghost);
  glDepthMask(GL_FALSE);
  robot_view_.Draw(renderer_, model, ghost, 0.3f, -1);
  glDepthMask(GL_TRUE);
  const Eigen::Vector4f violet(0.7f, 0.45f, 1.0f, 0.8f);
  for (const auto& path : other->tip_paths) {
    std::vector<LinePoint> line;
    for (const Eigen::Vector3f& p : path) line.push_back({p, violet});
    renderer_.DrawPolyline(line, 1.8f);
  }
}

// The robot as MuJoCo moved it, at the playhead (held at its pose after the
// motion through the hold): a ghost beside the planned one.
void App::DrawReplayGhost(const RobotModel& model) {
  const ReplayView* replay = state_.replay();
  const ResultView* view = state_.view();
  if (!replay || !view || replay->poses.empty()) return;
  RobotData ghost(model);
  replay->poses.At(playback_.Shown(view->result.trajectory.duration()), ghost);
  glDepthMask(GL_FALSE);
  robot_view_.Draw(renderer_, model, ghost, replay->report.tracked ? 0.25f : 0.45f, -1);
  glDepthMask(GL_TRUE);
}

void App::DrawObstacles() {
  using Kind = CollisionShape::Kind;
  const Eigen::Vector4f color(0.55f, 0.6f, 0.7f, 0.55f);
  std::vector<Obstacle> shown = state_.doc().collision.obstacles;
  if (state_.doc().collision.floor) {  // the floor as the solve sees it (under the robot)
    if (auto world = state_.collision_world()) {
      for (const CollisionWorld::Object& object : world->objects()) {
        if (object.link < 0 && object.name == "floor" && !object.shapes.empty()) {
          Obstacle floor;
          floor.name = "floor";
          floor.shape = object.shapes.front();
          shown.push_back(std::move(floor));
          break;
        }
      }
    }
  }
  for (const Obstacle& o : shown) {
    const CollisionShape& s = o.shape;
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topLeftCorner<3, 3>() = s.frame_from_shape.rotation.cast<float>();
    m.topRightCorner<3, 1>() = s.frame_from_shape.translation.cast<float>();
    Eigen::Vector3f scale = Eigen::Vector3f::Ones();
    const GpuMesh* mesh = &box_mesh_;
    switch (s.kind) {
      case Kind::kBox: scale = s.box_size.cast<float>(); break;
      case Kind::kSphere: mesh = &marker_mesh_; scale.setConstant(static_cast<float>(s.radius)); break;
      case Kind::kCylinder:
      case Kind::kCapsule:
        mesh = &cylinder_mesh_;
        scale = Eigen::Vector3f(static_cast<float>(s.radius), static_cast<float>(s.radius),
                                static_cast<float>(s.length + (s.kind == Kind::kCapsule ? 2 * s.radius : 0.0)));
        break;
      case Kind::kPlane: {
        // A thin square 4 m across (the floor: 8 m), centred on the point of the plane nearest the origin.
        const Eigen::Vector3d n = s.normal;
        const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
        m.topLeftCorner<3, 3>() << u.cast<float>(), v.cast<float>(), n.cast<float>();
        m.topRightCorner<3, 1>() = (s.offset * n).cast<float>();
        const float side = &o == &shown.back() && state_.doc().collision.floor && o.name == "floor" ? 8.0f : 4.0f;  
        scale = Eigen::Vector3f(side, side, 0.002f);
        break;
      }
      case Kind::kConvex: {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;  // its bounding box
        for (const Eigen::Vector3d& p : s.vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        if (s.vertices.empty()) continue;
        m.topRightCorner<3, 1>() += (s.frame_from_shape.rotation * (0.5 * (lo + hi))).cast<float>();
        scale = (hi - lo).cast<float>();
        break;
      }
    }
    m.topLeftCorner<3, 3>() = m.topLeftCorner<3, 3>() * scale.asDiagonal();
    const bool floor = &o == &shown.back() && state_.doc().collision.floor && o.name == "floor";
    renderer_.DrawMesh(*mesh, m, floor ? Eigen::Vector4f(0.45f, 0.5f, 0.6f, 0.22f) : color);
  }
}

void App::AfterRender(int width, int height) {
  CaptureVideoFrame(width, height);
  if (screenshot_path_.empty()) return;
  const Status status = WritePng(screenshot_path_, width, height, ReadPixels(width, height));
  screenshot_error_ = status.ok() ? "" : status.message();
  if (!status.ok()) SetMessage(status.message(), true);
  screenshot_path_.clear();
}

}  // namespace sketchmimic::ui
