// Collision shapes, obstacles and the list of link pairs that are never
// checked: plain data, no FCL. The robot's shapes come from its URDF
// (collision/robot_shapes.hpp), obstacles from a JSON file (io/obstacles_io),
// the skipped pairs from NAME.collision.json (io/collision_pairs_io).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "robot/robot_model.hpp"

namespace sketchmimic {

/// One convex (or half-space) shape, placed in its owner's frame: the link
/// frame for a robot shape, the world (root) frame for an obstacle.
struct CollisionShape {
  enum class Kind { kSphere, kBox, kCylinder, kCapsule, kConvex, kPlane };
  Kind kind = Kind::kSphere;
  Transform frame_from_shape;                 ///< Placement (ignored for planes).
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  double radius = 0.0;                        ///< Sphere, cylinder or capsule.
  double length = 0.0;                        ///< Cylinder or capsule (its segment), along local z.
  std::vector<Eigen::Vector3d> vertices;      ///< Convex: hull vertices in the shape frame.
  std::vector<int> faces;                     ///< Convex: per face its vertex count, then the indices.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< Plane: unit normal of the free side.
  double offset = 0.0;                        ///< Plane: free where normal . p >= offset.

  bool operator==(const CollisionShape& other) const = default;

  /// Radius of a sphere about the shape frame's origin that holds the shape
  /// (infinite for a plane).
  double BoundingRadius() const;
};

const char* ShapeKindName(CollisionShape::Kind kind);

/// A fixed obstacle in the world frame.
struct Obstacle {
  std::string name;                           ///< As given, or "obstacle N" (1-based).
  CollisionShape shape;
  std::string mesh_file;                      ///< Mesh obstacles: the file as written.
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  /// The robot stands on it or is mounted on it (a floor, a table): links
  /// mounted on it (fixed to the world, or within the margin in every pose)
  /// and links resting on it in the neutral pose may touch it
  /// (CollisionWorld::Create). Every other contact with an obstacle is a
  /// collision unless allowed by name.
  bool support = false;
  /// Metres the robot keeps from it; unset: the world's margin
  /// (CollisionOptions::margin). A glass case may want 5 cm, a workpiece none.
  std::optional<double> margin;
  bool operator==(const Obstacle& other) const = default;
};

/// The obstacles of a scene (an --obstacles file or the scene's own list).
struct ObstacleSet {
  std::string source_path;                    ///< File they came from (may be empty).
  std::vector<Obstacle> obstacles;
};

/// A pair of links that is never checked, and why.
struct DisabledPair {
  std::string link_a, link_b;
  std::string reason;                         ///< "adjacent", "default", "always", "never", "user" (NAME.collision.json) or "scene" (allowed contacts).
  bool operator==(const DisabledPair& other) const = default;
};

/// NAME.collision.json: the robot's pairs that are never checked.
struct CollisionPairs {
  std::string source_path;
  std::string robot;                          ///< Robot name the file was made for.
  int samples = 0;                            ///< Random configurations used (0: none).
  unsigned seed = 0;
  std::vector<DisabledPair> disabled;
};

/// One link's collision shapes in its link frame. `from_visuals` when the
/// link had no <collision> element and its visual geometry stands in.
struct LinkShapes {
  int link = 0;
  std::vector<CollisionShape> shapes;
  bool from_visuals = false;
};

}  // namespace sketchmimic
