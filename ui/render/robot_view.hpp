// GPU copies of a robot's visual geometry and drawing at a configuration.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/renderer.hpp"
#include "robot/mesh.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic::ui {

/// CPU-side visual geometry of a robot, loaded once per robot (meshes through
/// assimp; primitives generated; a missing or broken mesh becomes a box
/// fallback and a warning). Also used for picking.
struct RobotGeometry {
  struct Part {
    int link = 0;
    Transform link_from_part;
    std::shared_ptr<const TriangleMesh> mesh;
    Eigen::Vector4f color;
  };
  std::vector<Part> parts;
  std::vector<std::string> warnings;
};

RobotGeometry LoadRobotGeometry(const RobotModel& model);

/// Result of a ray cast against the robot's triangles.
struct RobotHit {
  int link = -1;
  double distance = 0.0;
  Eigen::Vector3d world_point;
  Eigen::Vector3d link_offset;  ///< The hit point in the link frame.
};

/// Closest hit of a ray with the robot at the pose held in `data`.
std::optional<RobotHit> PickRobot(const RobotModel& model, const RobotData& data, const RobotGeometry& geometry,
                                  const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

class RobotView {
 public:
  void Upload(Renderer& renderer, const RobotGeometry& geometry);
  void Release(Renderer& renderer);
  /// Draws every part at the pose held in `data` (after ForwardKinematics).
  void Draw(Renderer& renderer, const RobotModel& model, const RobotData& data, float alpha = 1.0f,
            int highlight_link = -1) const;

 private:
  std::vector<GpuMesh> gpu_;
  const RobotGeometry* geometry_ = nullptr;
};

Eigen::Matrix4f ToMatrix4f(const Transform& t);

}  // namespace sketchmimic::ui
