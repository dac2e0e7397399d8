#include "io/obstacles_io.hpp"

#include <nlohmann/json.hpp>

#include "core/file_util.hpp"
#include "core/guard.hpp"
#include "io/json_util.hpp"
#include "io/obstacles_json.hpp"

namespace sketchmimic {

namespace {

Expected<ObstacleSet> ParseObstaclesUnguarded(const std::string& text, const std::string& source,
                                              const std::string& base_dir) {
  auto parsed = ParseJson(text, source, kObstaclesJsonMaxDepth);
  if (!parsed.ok()) return parsed.status();
  const nlohmann::json doc = std::move(parsed).value();
  if (!doc.is_object()) return InvalidInput(source + ": expected a JSON object at the top level");
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() != "obstacles" && !IsFreeTextKey(it.key())) {
      return InvalidInput(source + ": unknown key " + ShownJson(it.key()) + " (expected obstacles)");
    }
  }
  if (!doc.contains("obstacles")) return InvalidInput(source + ": missing the \"obstacles\" array");
  auto obstacles = ObstaclesFromJson(doc["obstacles"], source, base_dir);
  if (!obstacles.ok()) return obstacles.status();
  ObstacleSet set;
  set.source_path = source;
  set.obstacles = std::move(obstacles).value();
  return set;
}

}  // namespace

Expected<ObstacleSet> ParseObstacles(const std::string& text, const std::string& path_for_messages,
                                     const std::string& base_dir) {
  return GuardJsonReader(path_for_messages,
                         [&] { return ParseObstaclesUnguarded(text, path_for_messages, base_dir); });
}

Expected<ObstacleSet> ReadObstaclesFile(const std::string& path) {
  auto text = ReadFile(path, size_t(16) << 20);
  if (!text.ok()) return text.status();
  return ParseObstacles(*text, path, DirectoryOf(path));
}

std::string ObstaclesToJsonText(const ObstacleSet& obstacles) {
  // One obstacle per line.
  const nlohmann::json list = ObstaclesToJson(obstacles.obstacles);
  std::string text = "{\"obstacles\": [";
  for (size_t i = 0; i < list.size(); ++i) text += (i ? ",\n  " : "\n  ") + list[i].dump();
  text += list.empty() ? "]}\n" : "\n]}\n";
  return text;
}

Status WriteObstaclesFile(const ObstacleSet& obstacles, const std::string& path) {
  return GuardApi("writing obstacles", [&]() -> Status { return WriteFileAtomic(path, ObstaclesToJsonText(obstacles)); });
}

}  // namespace sketchmimic
