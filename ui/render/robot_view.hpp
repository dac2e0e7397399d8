// GPU copies of a robot's visual geometry (robot_geometry.hpp) and drawing at a configuration.
#pragma once

#include <memory>
#include <vector>

#include "render/renderer.hpp"
#include "state/robot_geometry.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic::ui {

class RobotView {
 public:
  void Upload(Renderer& renderer, std::shared_ptr<const RobotGeometry> geometry);
  void Release(Renderer& renderer);
  /// Draws every part at the pose held in `data` (after ForwardKinematics).
  /// Links in `touching` are drawn red (they come within the collision margin).
  void Draw(Renderer& renderer, const RobotModel& model, const RobotData& data, const std::vector<int>& touching,
            float alpha = 1.0f, int highlight_link = -1) const;
  void Draw(Renderer& renderer, const RobotModel& model, const RobotData& data, float alpha = 1.0f,
            int highlight_link = -1) const;

 private:
  std::vector<GpuMesh> gpu_;
  std::shared_ptr<const RobotGeometry> geometry_;
};

Eigen::Matrix4f ToMatrix4f(const Transform& t);

}  // namespace sketchmimic::ui
