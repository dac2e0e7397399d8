#include "render/robot_view.hpp"

#include "io/mesh_loader.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

Eigen::Matrix4f ToMatrix4f(const Transform& t) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = t.rotation.cast<float>();
  m.topRightCorner<3, 1>() = t.translation.cast<float>();
  return m;
}

RobotGeometry LoadRobotGeometry(const RobotModel& model) {
  RobotGeometry out;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> cache;
  const Eigen::Vector4f default_color(0.72f, 0.73f, 0.76f, 1.0f);
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l) {
    const Link& link = model.links[l];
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

void RobotView::Upload(Renderer& renderer, const RobotGeometry& geometry) {
  Release(renderer);
  geometry_ = &geometry;
  for (const auto& part : geometry.parts) gpu_.push_back(renderer.Upload(*part.mesh));
}

void RobotView::Release(Renderer& renderer) {
  for (auto& g : gpu_) renderer.Release(g);
  gpu_.clear();
  geometry_ = nullptr;
}

void RobotView::Draw(Renderer& renderer, const RobotModel& model, const RobotData& data, float alpha,
                     int highlight_link) const {
  if (!geometry_) return;
  for (size_t i = 0; i < gpu_.size() && i < geometry_->parts.size(); ++i) {
    const auto& part = geometry_->parts[i];
    const Transform pose = LinkPose(model, data, part.link) * part.link_from_part;
    Eigen::Vector4f color = part.color;
    if (part.link == highlight_link) color.head<3>() = 0.6f * color.head<3>() + Eigen::Vector3f(0.4f, 0.4f, 0.2f);
    color.w() *= alpha;
    renderer.DrawMesh(gpu_[i], ToMatrix4f(pose), color);
  }
}

}  // namespace sketchmimic::ui
