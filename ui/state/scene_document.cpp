#include "state/scene_document.hpp"

#include <filesystem>

namespace sketchmimic::ui {

namespace fs = std::filesystem;

Document DocumentFromScene(const SceneFile& scene) {
  Document doc;
  doc.robot_path = scene.robot_resolved;
  doc.limits_path = scene.limits_resolved;
  doc.points = scene.points;
  doc.pins = scene.pins;
  doc.takes = scene.takes;
  doc.active_point = doc.points.empty() ? -1 : 0;
  doc.settings = scene.settings;
  // A scene from before collisions were checked keeps its meaning: none.
  doc.collision = scene.collision ? *scene.collision : CollisionSettings{false, false, 0.01, {}, {}};
  if (scene.drawing_plane) doc.plane = DrawingPlaneFromKey(*scene.drawing_plane);
  if (scene.audio) doc.audio = *scene.audio;
  if (scene.frame_rate) doc.frame_rate = *scene.frame_rate;
  doc.markers = scene.markers;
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
  scene.pins = doc.pins;
  scene.takes = doc.takes;
  scene.settings = doc.settings;
  scene.collision = doc.collision;
  scene.drawing_plane = DrawingPlaneKey(doc.plane);
  if (doc.frame_rate != 30) scene.frame_rate = doc.frame_rate;
  scene.markers = doc.markers;
  if (!doc.audio.file_resolved.empty() || doc.audio.beats.on()) {
    scene.audio = doc.audio;
    scene.audio->file = relative(doc.audio.file_resolved);
  }
  return scene;
}

}  // namespace sketchmimic::ui
