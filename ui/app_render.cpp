// Drawing the 3D scene: the robot at the displayed pose, the strokes coloured
// by their own speed, the executed paths, and the point markers with their
// ghosts on the strokes at the sketch's own timing.
#include <algorithm>
#include <cmath>

#include "app.hpp"
#include "colors.hpp"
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

std::vector<LinePoint> SpeedLine(const Sketch& s, double vmax, float alpha = 1.0f) {
  const std::vector<float> speeds = SampleSpeeds(s);
  std::vector<LinePoint> line;
  for (size_t k = 0; k < s.size(); ++k) line.push_back({s.x[k].cast<float>(), SpeedColor(speeds[k] / vmax, alpha)});
  return line;
}

}  // namespace

void App::RenderScene(int width, int height) {
  SyncRobot();  // the GPU meshes always belong to the robot drawn
  Layout(width, height);
  const int plots = (show_plots_ && state_.view()) ? plots_height_ : 0;  // GL's y is from the bottom
  renderer_.BeginFrame(viewport_.x(), plots, viewport_.width(), viewport_.height(), viewport_.camera);
  const double extent = std::max(2.0, viewport_.camera.distance);
  renderer_.DrawGrid(std::ceil(extent), extent > 8 ? 1.0 : 0.25, viewport_.grid_z());
  const RobotModel* model = state_.model();
  if (!model) return;
  RobotData data(*model);
  (void)ForwardKinematics(*model, data, DisplayedConfiguration());
  robot_view_.Draw(renderer_, *model, data, TouchingLinks(*model, data), 1.0f, viewport_.hover_link());
  DrawObstacles();
  const double vmax = MaxDisplayedSpeed();
  const Document& doc = state_.doc();
  const ResultView* view = state_.view();
  glDisable(GL_DEPTH_TEST);  // strokes and markers stay visible through the robot
  // Coloured by binding limit, the executed path is what matters: the strokes recede.
  const bool by_binding_shown = view && color_by_binding_ && !view->tip_binding.empty();
  for (size_t i = 0; i < doc.points.size(); ++i) {
    if (!doc.points[i].drawn()) continue;
    renderer_.DrawPolyline(SpeedLine(doc.points[i].stroke, vmax, by_binding_shown ? 0.25f : 1.0f),
                           static_cast<int>(i) == doc.active_point ? 4.0f : 3.0f);
  }
  if (viewport_.live_stroke().size() >= 2) renderer_.DrawPolyline(SpeedLine(viewport_.live_stroke(), vmax), 4.0f);
  // Executed paths (thinner, translucent; dimmer while out of date).
  if (view) {
    const float alpha = has_current_result() ? 0.85f : 0.35f;
    for (size_t i = 0; i < view->tip_paths.size(); ++i) {
      std::vector<LinePoint> line;
      const bool by_binding = color_by_binding_ && i < view->tip_binding.size();
      for (size_t k = 0; k < view->tip_paths[i].size(); ++k) {
        line.push_back({view->tip_paths[i][k], by_binding ? BindingColor(view->tip_binding[i][k], alpha)
                                                          : SpeedColor(view->tip_speeds[i][k] / vmax, alpha)});
      }
      renderer_.DrawPolyline(line, by_binding ? 3.5f : 1.8f);
    }
  }
  // Markers on the robot, and ghosts on the strokes at the sketch's own timing.
  const float scale = static_cast<float>(0.012 * viewport_.camera.distance);
  const double shown = view ? playback_.Shown(view->result.trajectory.duration()) : 0.0;
  for (size_t i = 0; i < doc.points.size(); ++i) {
    const Eigen::Vector3d w = PointPosition(*model, data, doc.points[i].point);
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topLeftCorner<3, 3>() *= scale;
    m.topRightCorner<3, 1>() = w.cast<float>();
    renderer_.DrawMesh(marker_mesh_, m, PointColor(static_cast<int>(i)));
    const Sketch& s = doc.points[i].stroke;
    if (s.size() >= 2 && view) {
      const Eigen::Vector3d ghost = s.PositionAt(s.t.front() + std::min(shown, s.duration()));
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

}  // namespace sketchmimic::ui
