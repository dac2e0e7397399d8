#include "scene_document.hpp"

#include <filesystem>

namespace sketchmimic::ui {

namespace fs = std::filesystem;

Document DocumentFromScene(const SceneFile& scene) {
  Document doc;
  doc.robot_path = scene.robot_resolved;
  doc.limits_path = scene.limits_resolved;
  doc.points = scene.points;
  doc.active_point = doc.points.empty() ? -1 : 0;
  doc.alpha = scene.alpha;
  doc.beta = scene.beta;
  doc.gamma = scene.gamma;
  doc.control_points = scene.control_points;
  doc.limit_scale = scene.limit_scale;
  doc.jerk_limits = scene.jerk_limits;
  doc.tempo = scene.tempo;
  doc.time_aware = scene.time_aware;
  doc.align = scene.align;
  // A scene from before collisions were checked keeps its meaning: none.
  doc.collision = scene.collision ? *scene.collision : SceneCollision{false, false, 0.01, {}, {}};
  if (scene.drawing_plane) doc.plane = DrawingPlaneFromKey(*scene.drawing_plane);
  return doc;
}

SceneFile SceneFromDocument(const Document& doc, std::shared_ptr<const RobotModel> model,
                            const std::string& scene_path) {
  SceneFile scene;
  std::error_code ec;
  const fs::path base = fs::absolute(fs::path(scene_path).parent_path(), ec);
  const auto relative = [&](const std::string& p) {
    if (p.empty()) return p;
    const fs::path rel = fs::relative(fs::absolute(p, ec), base, ec);
    return ec || rel.empty() ? fs::absolute(p, ec).string() : rel.string();
  };
  scene.robot = relative(doc.robot_path);
  scene.limits = relative(doc.limits_path);
  scene.model = std::move(model);
  scene.points = doc.points;
  scene.alpha = doc.alpha;
  scene.beta = doc.beta;
  scene.gamma = doc.gamma;
  scene.control_points = doc.control_points;
  scene.limit_scale = doc.limit_scale;
  scene.jerk_limits = doc.jerk_limits;
  scene.tempo = doc.tempo;
  scene.time_aware = doc.time_aware;
  scene.align = doc.align;
  scene.collision = doc.collision;
  scene.drawing_plane = DrawingPlaneKey(doc.plane);
  return scene;
}

}  // namespace sketchmimic::ui
