#include "io/scene_replay.hpp"

#include "core/text.hpp"
#include "io/collision_io.hpp"
#include "io/scene_io.hpp"

namespace sketchmimic {

std::vector<SimulatedPoint> SceneReplay::SimulatedPoints() const {
  std::vector<SimulatedPoint> out;
  for (size_t k = 0; k < points.size(); ++k) {
    out.push_back({point_names[k], points[k], k < strokes.size() ? &strokes[k] : nullptr});
  }
  return out;
}

Expected<SceneReplay> LoadSceneReplay(const std::string& path, bool collisions) {
  auto scene = ReadSceneFile(path);
  if (!scene.ok()) return scene.status();
  if (!scene->result) return InvalidInput(path + ": the scene has no solved result to replay (solve it first)");
  SceneReplay r;
  r.model = scene->model;
  auto trajectory = SceneTrajectory(*scene->result, *r.model);
  if (!trajectory.ok()) return Status(trajectory.status().code(), path + ": " + trajectory.status().message());
  auto planned = SampleTrajectory(*r.model, *trajectory, 1000.0);
  if (!planned.ok()) return planned.status();
  r.planned = std::move(planned).value();
  if (scene->collision && (collisions || scene->collision->stance.enabled())) {
    CollisionSettings c = *scene->collision;
    if (!collisions) {  // --no-collision: only the stance (the floor under the feet) is kept
      c.self = c.floor = false;
      c.obstacles.clear();
      c.allowed.clear();
    }
    auto world = LoadCollisionWorld(*r.model, c, &r.warnings, path);
    if (!world.ok()) return world.status();
    r.world = *world;
    if (r.world && r.world->stance()) {  // it stands on its feet: replayed on a free base
      r.model = std::make_shared<const RobotModel>(WithStance(*r.model, r.world->stance()));
    }
  }
  for (const MimicTarget& t : scene->points) {
    if (!t.drawn()) continue;
    std::string name = r.model->links()[t.point.link].name;
    if (!t.point.offset.isZero()) {
      name += "@" + FormatNumber(t.point.offset.x()) + "," + FormatNumber(t.point.offset.y()) + "," +
              FormatNumber(t.point.offset.z());
    }
    r.point_names.push_back(name);
    r.points.push_back(t.point);
    r.strokes.push_back(t.stroke);
  }
  return r;
}

}  // namespace sketchmimic
