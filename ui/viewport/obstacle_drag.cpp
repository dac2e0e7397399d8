// Obstacles dragged in the viewport (issue 27, item 13): a press on a box,
// sphere, cylinder, capsule or mesh obstacle (nearer than the robot under
// the pointer) grabs it; dragging moves it in the drawing plane through its
// centre, with Ctrl held along the plane's normal. The release is one undo
// step and re-solves with the obstacle where it was left.
#include <imgui.h>

#include <cmath>
#include <limits>

#include "viewport/viewport.hpp"

namespace sketchmimic::ui {

namespace {

// The parameter u of the point of the line c + u n nearest the ray; none
// when the line points (nearly) at the eye.
std::optional<double> AlongLine(const Ray& ray, const Eigen::Vector3d& c, const Eigen::Vector3d& n) {
  const Eigen::Vector3d w = c - ray.origin;
  const double b = n.dot(ray.direction), denom = 1.0 - b * b;  // both unit
  if (denom < 0.05) return std::nullopt;
  return (b * ray.direction.dot(w) - n.dot(w)) / denom;
}

}  // namespace

int Viewport::ObstacleUnderRay(const EditorState& state, const Ray& ray, double before) const {
  const std::vector<Obstacle>& obstacles = state.doc().collision.obstacles;
  int best = -1;
  double best_t = before;
  for (int i = 0; i < static_cast<int>(obstacles.size()); ++i) {
    const CollisionShape& shape = obstacles[i].shape;
    if (shape.kind == CollisionShape::Kind::kPlane) continue;
    // Its bounding sphere: a press on the obstacle, or just beside a corner.
    const Eigen::Vector3d c = shape.frame_from_shape.translation;
    const double r = shape.BoundingRadius();
    const double along = (c - ray.origin).dot(ray.direction);
    const double miss2 = (c - ray.origin).squaredNorm() - along * along;
    if (!(along > 0.0) || miss2 > r * r) continue;
    const double t = along - std::sqrt(std::max(0.0, r * r - miss2));
    if (t < best_t) {
      best_t = t;
      best = i;
    }
  }
  return best;
}

void Viewport::StartObstacleDrag(EditorState& state, int obstacle, const Ray& ray) {
  const Obstacle& o = state.doc().collision.obstacles[obstacle];
  dragged_obstacle_ = obstacle;
  obstacle_original_ = o.shape.frame_from_shape.translation;
  plane_normal_ = PlaneNormal(state.doc().plane, camera);
  AnchorObstacleDrag(state, ray);
  gesture_ = Gesture::kObstacle;
}

void Viewport::AnchorObstacleDrag(const EditorState& state, const Ray& ray) {
  const Eigen::Vector3d c = state.doc().collision.obstacles[dragged_obstacle_].shape.frame_from_shape.translation;
  along_normal_ = ImGui::GetIO().KeyCtrl;
  anchor_centre_ = c;
  plane_point_ = c;
  anchor_y_ = ImGui::GetIO().MousePos.y;
  // Metres per pixel at the obstacle's depth (for a normal that points at the eye).
  const Eigen::Vector3d forward = camera.Forward();
  const double depth = (c - ray.origin).dot(forward) / std::max(1e-9, ray.direction.dot(forward));
  metres_per_pixel_ = depth * 2.0 * std::tan(0.5 * camera.fov_y) / std::max(1, height_);
  if (along_normal_) {
    const auto u = AlongLine(ray, c, plane_normal_);
    normal_by_line_ = u.has_value();
    anchor_u_ = u.value_or(0.0);
  } else {
    anchor_hit_ = RayPlane(ray, c, plane_normal_).value_or(c);
  }
}

void Viewport::ContinueObstacleDrag(EditorState& state, const Ray& ray) {
  Document& doc = state.edit();
  if (dragged_obstacle_ < 0 || dragged_obstacle_ >= static_cast<int>(doc.collision.obstacles.size())) {
    gesture_ = Gesture::kNone;
    return;
  }
  if (ImGui::GetIO().KeyCtrl != along_normal_) AnchorObstacleDrag(state, ray);  // the modifier changed: go on from here
  Obstacle& o = doc.collision.obstacles[dragged_obstacle_];
  if (along_normal_) {
    if (normal_by_line_) {
      if (const auto u = AlongLine(ray, anchor_centre_, plane_normal_)) {
        o.shape.frame_from_shape.translation = anchor_centre_ + (*u - anchor_u_) * plane_normal_;
      }
    } else {  // the normal points at the eye: up the screen is towards it
      const double up = anchor_y_ - ImGui::GetIO().MousePos.y;
      const double toward = plane_normal_.dot(-camera.Forward()) >= 0.0 ? 1.0 : -1.0;
      o.shape.frame_from_shape.translation = anchor_centre_ + toward * up * metres_per_pixel_ * plane_normal_;
    }
  } else if (const auto p = RayPlane(ray, anchor_centre_, plane_normal_)) {
    o.shape.frame_from_shape.translation = anchor_centre_ + (*p - anchor_hit_);
  }
  if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) return;
  gesture_ = Gesture::kNone;
  const Eigen::Vector3d moved = o.shape.frame_from_shape.translation - obstacle_original_;
  dragged_obstacle_ = -1;
  if (moved.norm() > 0.0) state.CommitEdit();
}

}  // namespace sketchmimic::ui
