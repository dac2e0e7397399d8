// A scene's "points" entries, for io/ only: a mimicked point with its stroke,
// its pins and its takes (io/scene_io.hpp documents the format), and the
// field checks every part of a scene file shares.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "core/status.hpp"
#include "io/scene_io.hpp"

namespace sketchmimic {
namespace scene_json {

/// "source: field: problem".
Status Field(const std::string& source, const std::string& field, const std::string& problem);

/// Numbers that reach geometry or timing stay within 10 km (10^4), like sketch positions.
inline constexpr double kMaxMagnitude = 1e4;

/// A finite number within max_magnitude.
Expected<double> Number(const nlohmann::json& j, const std::string& source, const std::string& field,
                        double max_magnitude = kMaxMagnitude);
Expected<Eigen::Vector3d> Vec3(const nlohmann::json& j, const std::string& source, const std::string& field);

}  // namespace scene_json

/// Entry `index` of "points" into scene.points[index] (which must exist),
/// its pins into scene.pins and its takes into scene.takes; the link's name
/// goes to `link` (resolved once the robot is loaded).
Status ParseScenePoint(const nlohmann::json& p, const std::string& source, int index, SceneFile& scene,
                       std::string& link);

/// The entry for scene.points[index] (its link must exist in scene.model).
nlohmann::json ScenePointToJson(const SceneFile& scene, int index);

}  // namespace sketchmimic
