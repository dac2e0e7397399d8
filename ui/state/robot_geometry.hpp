// A robot's visual geometry on the CPU (no GL): loaded once per robot, used
// for picking and uploaded to the GPU by render/robot_view.hpp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "collision/shapes.hpp"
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

/// A robot's collision shapes and its pairs never checked (NAME.collision.json),
/// loaded once per robot. When they cannot be loaded, `error` says why and
/// solves check no collisions.
struct RobotCollision {
  std::vector<LinkShapes> shapes;
  CollisionPairs pairs;
  std::vector<std::string> warnings;
  std::string error;
};
std::shared_ptr<const RobotCollision> LoadRobotCollision(const RobotModel& model);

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

}  // namespace sketchmimic::ui
