// The collision world of a robot and a scene, from files: the robot's
// collision shapes (meshes loaded through assimp and turned into convex
// hulls), its NAME.collision.json beside the URDF, and the obstacles.
#pragma once

#include "robot/stance.hpp"

#include <memory>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "collision/robot_shapes.hpp"
#include "core/status.hpp"
#include "io/scene_io.hpp"

namespace sketchmimic {

/// The robot's collision shapes (warnings: links that use their visuals).
Expected<std::vector<LinkShapes>> LoadRobotCollisionShapes(const RobotModel& model, std::vector<std::string>* warnings);

/// NAME.collision.json beside the robot's URDF, checked against the robot;
/// when there is none, only adjacent pairs are skipped and a warning says so.
Expected<CollisionPairs> LoadCollisionPairsFor(const RobotModel& model, const std::vector<LinkShapes>& shapes,
                                               std::vector<std::string>* warnings);

/// Everything together (the settings overload below, from an obstacle set and
/// the world's options); with `floor`, the robot's floor (FloorObstacle: the
/// support plane the editor puts under it) is added to the obstacles.
/// Returns null when options check neither self collisions nor obstacles (or
/// there are no obstacles and self is off).
Expected<std::shared_ptr<const CollisionWorld>> LoadCollisionWorld(const RobotModel& model,
                                                                   const ObstacleSet& obstacles,
                                                                   const CollisionOptions& options,
                                                                   std::vector<std::string>* warnings,
                                                                   bool floor = false);

/// The world collision settings describe (the command line's), loading the
/// robot's shapes and skipped pairs from files; `obstacles_source` names the
/// file the obstacles came from in errors. A contact allowed with a floor that
/// is off is refused (an unknown name), and the warnings name the pairs
/// within the margin in every configuration.
Expected<std::shared_ptr<const CollisionWorld>> LoadCollisionWorld(const RobotModel& model,
                                                                   const CollisionSettings& c,
                                                                   std::vector<std::string>* warnings,
                                                                   const std::string& obstacles_source = "");

/// The world a scene's collision settings describe, from the robot's shapes
/// and skipped pairs (loaded once, e.g. by the editor's library thread): the
/// floor (FloorObstacle) when c.floor, then c.obstacles; links against each
/// other when c.self; c.allowed left unchecked. Null when nothing is checked.
Expected<std::shared_ptr<const CollisionWorld>> SceneCollisionWorld(const RobotModel& model,
                                                                    const std::vector<LinkShapes>& shapes,
                                                                    const CollisionPairs& pairs,
                                                                    const CollisionSettings& c);

/// The robot standing on its floor (FloorObstacle) on `settings.links`
/// (collision/stance_contacts.hpp): the model with its stance
/// (WithStance), or the model itself when no link is named.
Expected<std::shared_ptr<const RobotModel>> StandingModel(std::shared_ptr<const RobotModel> model,
                                                          const StanceSettings& settings,
                                                          const std::vector<LinkShapes>* shapes = nullptr);

}  // namespace sketchmimic
