#include <algorithm>

#include "render/robot_view.hpp"

#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

Eigen::Matrix4f ToMatrix4f(const Transform& t) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = t.rotation.cast<float>();
  m.topRightCorner<3, 1>() = t.translation.cast<float>();
  return m;
}

void RobotView::Upload(Renderer& renderer, std::shared_ptr<const RobotGeometry> geometry) {
  Release(renderer);
  geometry_ = std::move(geometry);
  if (!geometry_) return;
  for (const auto& part : geometry_->parts) gpu_.push_back(renderer.Upload(*part.mesh));
}

void RobotView::Release(Renderer& renderer) {
  for (auto& g : gpu_) renderer.Release(g);
  gpu_.clear();
  geometry_.reset();
}

void RobotView::Draw(Renderer& renderer, const RobotModel& model, const RobotData& data, float alpha,
                     int highlight_link) const {
  Draw(renderer, model, data, {}, alpha, highlight_link);
}

void RobotView::Draw(Renderer& renderer, const RobotModel& model, const RobotData& data,
                     const std::vector<int>& touching, float alpha, int highlight_link) const {
  if (!geometry_) return;
  for (size_t i = 0; i < gpu_.size() && i < geometry_->parts.size(); ++i) {
    const auto& part = geometry_->parts[i];
    const Transform pose = LinkPose(model, data, part.link) * part.link_from_part;
    Eigen::Vector4f color = part.color;
    if (part.link == highlight_link) color.head<3>() = 0.6f * color.head<3>() + Eigen::Vector3f(0.4f, 0.4f, 0.2f);
    if (std::find(touching.begin(), touching.end(), part.link) != touching.end()) {
      color.head<3>() = Eigen::Vector3f(0.95f, 0.15f, 0.1f);
    }
    color.w() *= alpha;
    renderer.DrawMesh(gpu_[i], ToMatrix4f(pose), color);
  }
}

}  // namespace sketchmimic::ui
