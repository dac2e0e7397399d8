#include "io/collision_io.hpp"

#include <algorithm>

#include <filesystem>

#include "io/collision_pairs_io.hpp"
#include "io/mesh_loader.hpp"

namespace sketchmimic {

Expected<std::vector<LinkShapes>> LoadRobotCollisionShapes(const RobotModel& model, std::vector<std::string>* warnings) {
  const MeshVertexLoader load = [](const Geometry& g) -> Expected<std::vector<Eigen::Vector3d>> {
    auto mesh = LoadMesh(g.mesh_path, g.mesh_scale);
    if (!mesh.ok()) return mesh.status();
    std::vector<Eigen::Vector3d> vertices;
    vertices.reserve(mesh->positions.size());
    for (const Eigen::Vector3f& p : mesh->positions) vertices.push_back(p.cast<double>());
    return vertices;
  };
  return RobotCollisionShapes(model, load, warnings);
}

Expected<CollisionPairs> LoadCollisionPairsFor(const RobotModel& model, const std::vector<LinkShapes>& shapes,
                                               std::vector<std::string>* warnings) {
  const std::string path = model.source_path().empty() ? std::string() : CollisionPairsPathFor(model.source_path());
  std::error_code ec;
  if (!path.empty() && std::filesystem::exists(path, ec)) {
    auto pairs = ReadCollisionPairsFile(path);
    if (!pairs.ok()) return pairs.status();
    SM_RETURN_IF_ERROR(CheckCollisionPairs(*pairs, model));
    return pairs;
  }
  if (warnings) {
    warnings->push_back("no " + (path.empty() ? std::string("collision pairs file") : path) +
                        ": only adjacent links are skipped (make one with `sketchmimic robot collision-pairs`)");
  }
  return ComputeCollisionPairs(model, shapes, 0, 0, {});
}

Expected<std::shared_ptr<const CollisionWorld>> LoadCollisionWorld(const RobotModel& model,
                                                                   const ObstacleSet& obstacles,
                                                                   const CollisionOptions& options,
                                                                   std::vector<std::string>* warnings, bool floor) {
  const bool any_obstacles = options.obstacles && (!obstacles.obstacles.empty() || floor);
  if (!options.self && !any_obstacles) return std::shared_ptr<const CollisionWorld>();
  auto shapes = LoadRobotCollisionShapes(model, warnings);
  if (!shapes.ok()) return shapes.status();
  ObstacleSet with_floor;
  if (floor) {
    const std::string source = obstacles.source_path.empty() ? std::string("obstacles") : obstacles.source_path;
    for (const Obstacle& o : obstacles.obstacles) {
      if (o.name == "floor") return InvalidInput(source + ": has an obstacle named 'floor' and the floor is asked for too");
    }
    with_floor = obstacles;
    with_floor.obstacles.push_back(FloorObstacle(model, *shapes));
  }
  const ObstacleSet& all = floor ? with_floor : obstacles;
  CollisionPairs pairs;
  if (options.self) {
    auto loaded = LoadCollisionPairsFor(model, *shapes, warnings);
    if (!loaded.ok()) return loaded.status();
    pairs = std::move(*loaded);
  }
  auto world = CollisionWorld::Create(model, *shapes, all, pairs, options);
  if (!world.ok()) return world.status();
  if (warnings) {
    for (const std::string& pair : world->always_near()) {
      warnings->push_back(pair + " are within the margin in every configuration (mounted or built that close): not checked");
    }
  }
  return std::make_shared<const CollisionWorld>(std::move(*world));
}

Expected<std::shared_ptr<const CollisionWorld>> SceneCollisionWorld(const RobotModel& model,
                                                                    const std::vector<LinkShapes>& shapes,
                                                                    const CollisionPairs& pairs,
                                                                    const CollisionSettings& c) {
  if (!c.self && !c.floor && c.obstacles.empty()) return std::shared_ptr<const CollisionWorld>();
  ObstacleSet obstacles;
  CollisionOptions options;
  options.self = c.self;
  options.obstacles = true;
  options.margin = c.margin;
  options.allowed = c.allowed;
  const bool floor_obstacle = std::any_of(c.obstacles.begin(), c.obstacles.end(),
                                          [](const Obstacle& o) { return o.name == "floor"; });
  if (!c.floor && !floor_obstacle) {  // contacts with a floor switched off are kept for when it is back
    std::erase_if(options.allowed, [](const DisabledPair& p) { return p.link_a == "floor" || p.link_b == "floor"; });
  }
  // The floor supports the robot: links on it in the neutral pose (the base,
  // a humanoid's feet) may touch it.
  if (c.floor) obstacles.obstacles.push_back(FloorObstacle(model, shapes));
  obstacles.obstacles.insert(obstacles.obstacles.end(), c.obstacles.begin(), c.obstacles.end());
  auto world = CollisionWorld::Create(model, shapes, obstacles, c.self ? pairs : CollisionPairs{}, options);
  if (!world.ok()) return world.status();
  return std::make_shared<const CollisionWorld>(std::move(*world));
}

}  // namespace sketchmimic
