#include "state/robot_geometry.hpp"

#include "io/collision_io.hpp"

#include <map>

#include "io/mesh_loader.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

RobotGeometry LoadRobotGeometry(const RobotModel& model) {
  RobotGeometry out;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> cache;
  const Eigen::Vector4f default_color(0.72f, 0.73f, 0.76f, 1.0f);
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    const Link& link = model.links()[l];
    for (const Geometry& g : link.visuals) {
      RobotGeometry::Part part;
      part.link = l;
      part.link_from_part = g.link_from_geometry;
      part.color = g.rgba ? g.rgba->cast<float>() : default_color;
      if (g.kind == Geometry::Kind::kMesh) {
        const std::string key = g.mesh_path + "|" + std::to_string(g.mesh_scale.x()) + "," +
                                std::to_string(g.mesh_scale.y()) + "," + std::to_string(g.mesh_scale.z());
        auto it = cache.find(key);
        if (it == cache.end()) {
          std::shared_ptr<const TriangleMesh> mesh;
          if (g.mesh_path.empty()) {
            out.warnings.push_back("link '" + link.name + "': mesh '" + g.mesh_uri + "' not found; drawn as a box");
          } else {
            auto loaded = LoadMesh(g.mesh_path, g.mesh_scale);
            if (loaded.ok()) {
              mesh = std::make_shared<TriangleMesh>(std::move(loaded).value());
            } else {
              out.warnings.push_back("link '" + link.name + "': " + loaded.status().message() + "; drawn as a box");
            }
          }
          it = cache.emplace(key, mesh).first;
        }
        part.mesh = it->second;
        if (!part.mesh) part.mesh = std::make_shared<TriangleMesh>(MakeBoxMesh(Eigen::Vector3d::Constant(0.05)));
      } else {
        part.mesh = std::make_shared<TriangleMesh>(MakePrimitiveMesh(g));
      }
      out.parts.push_back(part);
    }
  }
  return out;
}

std::optional<RobotHit> PickRobot(const RobotModel& model, const RobotData& data, const RobotGeometry& geometry,
                                  const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  std::optional<RobotHit> best;
  for (const auto& part : geometry.parts) {
    const Transform pose = LinkPose(model, data, part.link) * part.link_from_part;
    const auto t = IntersectRay(*part.mesh, pose, origin, direction);
    if (t && (!best || *t < best->distance)) {
      RobotHit hit;
      hit.link = part.link;
      hit.distance = *t;
      hit.world_point = origin + *t * direction;
      hit.link_offset = LinkPose(model, data, part.link).Inverse() * hit.world_point;
      best = hit;
    }
  }
  return best;
}

std::shared_ptr<const RobotCollision> LoadRobotCollision(const RobotModel& model) {
  auto out = std::make_shared<RobotCollision>();
  auto shapes = LoadRobotCollisionShapes(model, &out->warnings);
  if (!shapes.ok()) {
    out->error = shapes.status().message();
    return out;
  }
  out->shapes = std::move(*shapes);
  auto pairs = LoadCollisionPairsFor(model, out->shapes, &out->warnings);
  if (!pairs.ok()) {
    out->error = pairs.status().message();
    out->shapes.clear();
    return out;
  }
  out->pairs = std::move(*pairs);
  return out;
}

}  // namespace sketchmimic::ui
