#include "io/collision_io.hpp"

#include <algorithm>

#include <filesystem>

#include "collision/stance_contacts.hpp"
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

namespace {

// The one builder of a world from settings, for the command line and for
// scenes: the floor first (FloorObstacle), then the obstacles; links against
// each other when c.self. A contact with the floor while the floor is off is
// dropped when `keep_floor_contacts` (a scene keeps it for when the floor is
// back) and refused as an unknown name otherwise (a typo on the command line).
// `source` names the obstacles' file in errors.
Expected<std::shared_ptr<const CollisionWorld>> BuildWorld(const RobotModel& model,
                                                           const std::vector<LinkShapes>& shapes,
                                                           const CollisionPairs& pairs, const CollisionSettings& c,
                                                           bool keep_floor_contacts, const std::string& source) {
  CollisionOptions options;
  options.self = c.self;
  options.obstacles = true;
  options.margin = c.margin;
  options.allowed = c.allowed;
  const bool floor_obstacle = std::any_of(c.obstacles.begin(), c.obstacles.end(),
                                          [](const Obstacle& o) { return o.name == "floor"; });
  if (keep_floor_contacts && !c.floor && !floor_obstacle) {
    std::erase_if(options.allowed, [](const DisabledPair& p) { return p.link_a == "floor" || p.link_b == "floor"; });
  }
  // The floor supports the robot: links on it in the neutral pose (the base,
  // a humanoid's feet) may touch it.
  ObstacleSet obstacles;
  obstacles.source_path = source;
  if (c.floor) obstacles.obstacles.push_back(FloorObstacle(model, shapes));
  obstacles.obstacles.insert(obstacles.obstacles.end(), c.obstacles.begin(), c.obstacles.end());
  auto world = CollisionWorld::Create(model, shapes, obstacles, c.self ? pairs : CollisionPairs{}, options);
  if (!world.ok()) return world.status();
  if (c.stance.enabled()) {
    auto stance = BuildStance(model, shapes, FloorObstacle(model, shapes), c.stance);
    if (!stance.ok()) return stance.status();
    world->set_stance(std::make_shared<const Stance>(std::move(*stance)));
  }
  return std::make_shared<const CollisionWorld>(std::move(*world));
}

}  // namespace

Expected<std::shared_ptr<const CollisionWorld>> LoadCollisionWorld(const RobotModel& model,
                                                                   const ObstacleSet& obstacles,
                                                                   const CollisionOptions& options,
                                                                   std::vector<std::string>* warnings, bool floor) {
  CollisionSettings c;
  c.self = options.self;
  c.floor = floor && options.obstacles;
  c.margin = options.margin;
  if (options.obstacles) c.obstacles = obstacles.obstacles;
  c.allowed = options.allowed;
  return LoadCollisionWorld(model, c, warnings, obstacles.source_path);
}

Expected<std::shared_ptr<const CollisionWorld>> LoadCollisionWorld(const RobotModel& model,
                                                                   const CollisionSettings& c,
                                                                   std::vector<std::string>* warnings,
                                                                   const std::string& obstacles_source) {
  if (!c.self && !c.floor && c.obstacles.empty() && !c.stance.enabled()) return std::shared_ptr<const CollisionWorld>();
  auto shapes = LoadRobotCollisionShapes(model, warnings);
  if (!shapes.ok()) return shapes.status();
  if (c.floor) {
    const std::string source = obstacles_source.empty() ? std::string("obstacles") : obstacles_source;
    for (const Obstacle& o : c.obstacles) {
      if (o.name == "floor") return InvalidInput(source + ": has an obstacle named 'floor' and the floor is asked for too");
    }
  }
  CollisionPairs pairs;
  if (c.self) {
    auto loaded = LoadCollisionPairsFor(model, *shapes, warnings);
    if (!loaded.ok()) return loaded.status();
    pairs = std::move(*loaded);
  }
  auto world = BuildWorld(model, *shapes, pairs, c, /*keep_floor_contacts=*/false, obstacles_source);
  if (!world.ok()) return world.status();
  if (warnings) {
    for (const std::string& pair : (*world)->always_near()) {
      warnings->push_back(pair + " are within the margin in every configuration (mounted or built that close): not checked");
    }
  }
  return world;
}

Expected<std::shared_ptr<const CollisionWorld>> SceneCollisionWorld(const RobotModel& model,
                                                                    const std::vector<LinkShapes>& shapes,
                                                                    const CollisionPairs& pairs,
                                                                    const CollisionSettings& c) {
  if (!c.self && !c.floor && c.obstacles.empty() && !c.stance.enabled()) return std::shared_ptr<const CollisionWorld>();
  return BuildWorld(model, shapes, pairs, c, /*keep_floor_contacts=*/true, "");
}

Expected<std::shared_ptr<const RobotModel>> StandingModel(std::shared_ptr<const RobotModel> model,
                                                          const StanceSettings& settings,
                                                          const std::vector<LinkShapes>* shapes) {
  if (!settings.enabled()) return model;
  std::vector<LinkShapes> loaded;
  if (!shapes) {
    auto l = LoadRobotCollisionShapes(*model, nullptr);
    if (!l.ok()) return l.status();
    loaded = std::move(*l);
    shapes = &loaded;
  }
  auto stance = BuildStance(*model, *shapes, FloorObstacle(*model, *shapes), settings);
  if (!stance.ok()) return stance.status();
  return std::make_shared<const RobotModel>(WithStance(*model, std::make_shared<const Stance>(std::move(*stance))));
}

}  // namespace sketchmimic
