#include "collision/robot_shapes.hpp"

#include <map>

#include "collision/convex_hull.hpp"

namespace sketchmimic {
namespace {

Expected<CollisionShape> ShapeOf(const Geometry& g, const MeshVertexLoader& load, const std::string& what,
                                 std::map<std::string, CollisionShape>* hulls) {
  CollisionShape shape;
  switch (g.kind) {
    case Geometry::Kind::kBox:
      shape.kind = CollisionShape::Kind::kBox;
      shape.box_size = g.box_size;
      break;
    case Geometry::Kind::kCylinder:
      shape.kind = CollisionShape::Kind::kCylinder;
      shape.radius = g.radius;
      shape.length = g.length;
      break;
    case Geometry::Kind::kSphere:
      shape.kind = CollisionShape::Kind::kSphere;
      shape.radius = g.radius;
      break;
    case Geometry::Kind::kMesh: {
      if (g.mesh_path.empty()) return NotFound(what + ": mesh '" + g.mesh_uri + "' was not found");
      const std::string key = g.mesh_path + "|" + std::to_string(g.mesh_scale.x()) + "," +
                              std::to_string(g.mesh_scale.y()) + "," + std::to_string(g.mesh_scale.z());
      auto cached = hulls->find(key);
      if (cached == hulls->end()) {
        auto vertices = load(g);
        if (!vertices.ok()) return vertices.status().WithContext(what);
        auto hull = ConvexHullShape(*vertices, what + ": mesh '" + g.mesh_uri + "'");
        if (!hull.ok()) return hull.status();
        cached = hulls->emplace(key, std::move(*hull)).first;
      }
      shape = cached->second;
      break;
    }
  }
  shape.frame_from_shape = g.link_from_geometry;
  return shape;
}

}  // namespace

Expected<std::vector<LinkShapes>> RobotCollisionShapes(const RobotModel& model, const MeshVertexLoader& load,
                                                       std::vector<std::string>* warnings) {
  std::vector<LinkShapes> out;
  std::map<std::string, CollisionShape> hulls;
  std::vector<std::string> from_visuals;
  for (int i = 0; i < static_cast<int>(model.links().size()); ++i) {
    const Link& link = model.links()[i];
    const bool use_visuals = link.collisions.empty();
    const std::vector<Geometry>& geometry = use_visuals ? link.visuals : link.collisions;
    if (geometry.empty()) continue;
    LinkShapes shapes{i, {}, use_visuals};
    const std::string what = "link '" + link.name + "'";
    for (const Geometry& g : geometry) {
      auto shape = ShapeOf(g, load, what, &hulls);
      if (!shape.ok()) return shape.status();
      shapes.shapes.push_back(std::move(*shape));
    }
    if (use_visuals) from_visuals.push_back(link.name);
    out.push_back(std::move(shapes));
  }
  if (!from_visuals.empty() && warnings) {
    std::string names;
    for (const std::string& n : from_visuals) names += (names.empty() ? "" : ", ") + n;
    warnings->push_back("no <collision> geometry for " + names + ": their visual geometry is used for collisions");
  }
  return out;
}

}  // namespace sketchmimic
